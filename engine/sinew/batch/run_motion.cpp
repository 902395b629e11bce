#include "sinew/batch/run_motion.hpp"

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <thread>

#include "sinew/evaluate.hpp"
#include "sinew/io/write_table.hpp"
#include "sinew/loads/joint_reactions.hpp"
#include "sinew/loads/static_torques.hpp"
#include "sinew/optimisation/activation_solver.hpp"

namespace sinew {

namespace {

// Bodies a line's tension acts on: origin, insertion, via points and obstacles.
std::vector<int> path_bodies(const Model& model, int line) {
  const ActionLine& l = model.lines[line];
  std::vector<int> bodies{l.origin.body, l.insertion.body};
  for (const PathElement& e : l.path)
    bodies.push_back(e.kind == PathElement::Kind::via ? e.via.body : model.obstacles[e.obstacle].body);
  return bodies;
}

bool is_within(const Model& model, int body, int root) {
  for (int b = body; b >= 0; b = model.bodies[b].parent)
    if (b == root) return true;
  return false;
}

// Everything one thread needs to compute blocks: its own Data, solver and row buffer.
struct Worker {
  Worker(const Model& model, const Data& fresh, const RunLayout& layout, const RunSettings& settings,
         const RunLoads& loads)
      : data(fresh),
        row(layout.columns.size()),
        all_torques(Eigen::VectorXd::Zero(static_cast<Eigen::Index>(model.coordinates.size()))),
        tensions(Eigen::VectorXd::Zero(static_cast<Eigen::Index>(model.lines.size()))),
        reactions(make_joint_reactions(model)),
        so(make_run_optimisation(model, settings, loads)) {}
  Data data;
  std::vector<double> row;
  Eigen::VectorXd all_torques;  // [n_coordinates] N·m, requested (only the axes' entries are used)
  Eigen::VectorXd tensions;     // [lines] N, activation × F_max
  HandLoad hand;                // this frame's hand load (zero with torques)
  JointReactions reactions;     // [joints]
  StaticOptimisation so;        // warm-started from the previous frame of the block
};

// The torques the muscles must produce about the axes at frame f (the posture is evaluated).
void requested_torques(const Model& model, const RunLoads& loads, int f, Worker& w) {
  if (loads.torques) {
    const double* tau = loads.torques->frame(f);
    for (size_t k = 0; k < loads.torques->axes.size(); ++k) w.all_torques[loads.torques->axes[k]] = tau[k];
  } else {
    const double* h = loads.hand->frame(f);
    w.hand = HandLoad{Vec3(h[0], h[1], h[2]), Vec3(h[3], h[4], h[5])};
    static_torques(model, w.data, w.hand, true, w.all_torques);
  }
}

// Appends the block's rows to `values`: time, then the layout's columns, per frame.
void run_block(const Model& model, const Motion& motion, const RunLoads& loads, const RunLayout& layout,
               const RunSettings& settings, const Data& fresh, long block, Worker& w, std::vector<double>& values,
               RunSummary& counts) {
  // Cold start at a fixed frame: the block's results do not depend on who ran the one before.
  w.data = fresh;
  w.so.solver.reset_warm_start();
  const int first = static_cast<int>(block * kColdStartBlock);
  const int end = std::min(motion.frames(), first + kColdStartBlock);
  const int n_lines = static_cast<int>(model.lines.size());
  for (int f = first; f < end; ++f) {
    Data& d = w.data;
    evaluate_frame(model, motion, f, d);
    const bool posture_ok = d.scapulothoracic.status == ScapulothoracicStatus::converged ||
                            d.scapulothoracic.status == ScapulothoracicStatus::disabled;
    int clamped = 0;
    for (const LimitReport r : d.limit_report) clamped += r != LimitReport::within;
    FrameStatus status = posture_ok ? FrameStatus::optimal : FrameStatus::invalid_posture;

    double* row = w.row.data();
    int c = 0;
    row[c++] = static_cast<double>(status);
    row[c++] = clamped;
    for (const int q : layout.solved) row[c++] = posture_ok ? d.q[q] : 0.0;
    if (loads.any()) {
      const ActivationSolution* solution = nullptr;
      if (posture_ok) {
        requested_torques(model, loads, f, w);
        // A = F_max × moment arm about each constrained axis (seed eq. 3.15), τ as requested, and
        // the girdle's and the glenoid's rows.
        solution = &solve_static_optimisation(model, d, w.all_torques, w.hand, loads.hand != nullptr, w.so);
        status = solution->status == SolveStatus::optimal      ? FrameStatus::optimal
                 : solution->status == SolveStatus::infeasible ? FrameStatus::infeasible
                                                               : FrameStatus::not_converged;
      }
      const Eigen::VectorXd& requested = w.so.requested;
      for (Eigen::Index k = 0; k < requested.size(); ++k) row[c++] = posture_ok ? requested[k] : 0.0;
      // Activations of an optimal frame; of an infeasible one, those giving the nearest torques
      // (flagged by status and the failing axes); none (0) when the solver did not converge.
      const bool usable = status == FrameStatus::optimal || status == FrameStatus::infeasible;
      const Eigen::VectorXd& max_force = w.so.problem.max_force;
      for (int i = 0; i < n_lines; ++i) row[c++] = usable ? solution->activations[i] : 0.0;
      for (int i = 0; i < n_lines; ++i) row[c++] = usable ? solution->activations[i] * max_force[i] : 0.0;
      for (Eigen::Index k = 0; k < requested.size(); ++k) {
        bool failing = false;
        if (status == FrameStatus::infeasible)
          for (const int a : solution->failing_axes) failing = failing || a == k;
        row[c++] = failing;
      }
      // The thorax's push at TS and AI of an optimal frame.
      const ThoraxContact* contact = status == FrameStatus::optimal ? thorax_contact(w.so, *solution) : nullptr;
      if (layout.contact)
        for (int k = 0; k < 2; ++k) row[c++] = contact ? contact->forces[k].norm() : 0.0;
      if (layout.conoid) row[c++] = contact ? contact->conoid.tension : 0.0;
      if (layout.reactions) {
        // The reactions of the written tensions against the loads the torques came from: the
        // hand load and the weights with a hand load, nothing else with torques from a file.
        if (usable) {
          w.tensions = solution->activations.cwiseProduct(max_force);
          compute_joint_reactions(model, d, w.tensions, w.hand, loads.hand != nullptr, w.reactions, contact);
        }
        for (const JointReaction& r : w.reactions.joints) {
          for (int k = 0; k < 3; ++k) row[c++] = usable ? r.force[k] : 0.0;
          for (int k = 0; k < 3; ++k) row[c++] = usable ? r.moment[k] : 0.0;
        }
        if (model.glenoid.enabled) {
          row[c++] = usable ? w.reactions.glenoid.angle : 0.0;
          row[c++] = usable && w.reactions.glenoid.inside;
        }
      }
    }
    // Values of an invalid posture are written as 0: the status column says they mean nothing.
    if (settings.lengths)
      for (int i = 0; i < n_lines; ++i) row[c++] = posture_ok ? d.lines[i].length : 0.0;
    for (const auto& [q, i] : layout.moment_arms) row[c++] = posture_ok ? d.moment_arms(q, i) : 0.0;
    row[0] = static_cast<double>(status);  // known only after the solve
    values.push_back(motion.time[f]);
    values.insert(values.end(), row, row + c);

    ++counts.frames;
    if (clamped && counts.first_clamped < 0) counts.first_clamped = f;
    counts.clamped_frames += clamped > 0;
    if (status == FrameStatus::invalid_posture && counts.first_invalid < 0) counts.first_invalid = f;
    counts.invalid_postures += status == FrameStatus::invalid_posture;
    if (status == FrameStatus::infeasible && counts.first_infeasible < 0) counts.first_infeasible = f;
    counts.infeasible += status == FrameStatus::infeasible;
    counts.not_converged += status == FrameStatus::not_converged;
  }
}

void merge(RunSummary& total, const RunSummary& part) {
  auto first = [](long a, long b) { return a < 0 ? b : a; };
  total.frames += part.frames;
  total.infeasible += part.infeasible;
  total.not_converged += part.not_converged;
  total.invalid_postures += part.invalid_postures;
  total.clamped_frames += part.clamped_frames;
  total.first_infeasible = first(total.first_infeasible, part.first_infeasible);
  total.first_invalid = first(total.first_invalid, part.first_invalid);
  total.first_clamped = first(total.first_clamped, part.first_clamped);
}

}  // namespace

bool line_crosses(const Model& model, int line, int coordinate) {
  const int child = model.joints[model.coordinates[coordinate].joint].child;
  bool inside = false, outside = false;
  for (int b : path_bodies(model, line)) (is_within(model, b, child) ? inside : outside) = true;
  return inside && outside;
}

RunLayout make_run_layout(const Model& model, const RunSettings& settings, const RunLoads& loads) {
  RunLayout layout;
  layout.columns = {"status", "clamped"};
  for (int q = 0; q < static_cast<int>(model.coordinates.size()); ++q)
    if (model.coordinates[q].driver == CoordinateDriver::scapulothoracic) {
      layout.solved.push_back(q);
      layout.columns.push_back(model.coordinates[q].name);
    }
  if (loads.any()) {
    const StaticOptimisation so = make_run_optimisation(model, settings, loads);
    layout.axes = so.axes;
    layout.contact = so.girdle;
    layout.conoid = so.girdle && so.girdle_equilibrium->conoid;
    for (const int q : layout.axes) layout.columns.push_back(model.coordinates[q].name + ".torque");
    for (const auto& l : model.lines) layout.columns.push_back(l.name + ".activation");
    for (const auto& l : model.lines) layout.columns.push_back(l.name + ".force");
    for (const int q : layout.axes) layout.columns.push_back(model.coordinates[q].name + ".failing");
    if (layout.contact)
      for (const char* point : {"TS", "AI"}) layout.columns.push_back(std::string("thorax_contact.") + point);
    if (layout.conoid) layout.columns.push_back("conoid.tension");
    layout.reactions = settings.reactions;
    if (layout.reactions) {
      for (const Joint& j : model.joints)
        for (const char* part : {"fx", "fy", "fz", "mx", "my", "mz"}) layout.columns.push_back(j.name + ".reaction." + part);
      if (model.glenoid.enabled) {
        const std::string& gh = model.joints[model.glenoid.joint].name;
        layout.columns.push_back(gh + ".reaction.angle");
        layout.columns.push_back(gh + ".reaction.inside_glenoid");
      }
    }
  }
  const int n_lines = static_cast<int>(model.lines.size());
  if (settings.lengths)
    for (const auto& l : model.lines) layout.columns.push_back(l.name + ".length");
  if (settings.moment_arms)
    for (int i = 0; i < n_lines; ++i)
      for (int q = 0; q < static_cast<int>(model.coordinates.size()); ++q)
        if (line_crosses(model, i, q)) {
          layout.moment_arms.emplace_back(q, i);
          layout.columns.push_back(model.lines[i].name + ".moment_arm." + model.coordinates[q].name);
        }
  return layout;
}

StaticOptimisation make_run_optimisation(const Model& model, const RunSettings& settings, const RunLoads& loads) {
  StaticOptimisationSettings o;
  o.cost = settings.cost;
  o.exponent = settings.exponent;
  o.girdle = settings.girdle && !loads.torques;
  o.conoid = settings.conoid;
  o.balance_sc_y = settings.balance_sc_y;
  o.stability = settings.stability;
  if (!(o.girdle && has_girdle_equilibrium(model))) o.axes = loads.torques ? loads.torques->axes : loads.axes;
  Data probe = make_data(model);
  evaluate(model, probe);
  return make_static_optimisation(model, probe, o);
}

void evaluate_frame(const Model& model, const Motion& motion, int f, Data& data) {
  const double* q = motion.frame(f);
  for (size_t k = 0; k < motion.coordinates.size(); ++k) data.q[motion.coordinates[k]] = q[k];
  evaluate(model, data);
}

namespace {

// A block's results: its rows as values and, when the caller wants text, formatted.
struct BlockOutput {
  std::vector<double> values;  // [frames x (1 + columns)] time first
  std::string text;
};
using BlockSink = std::function<void(const BlockOutput& block, long frames_done)>;

// Computes the blocks on settings.threads threads and hands them to `sink` in frame order.
// With `format`, each worker also formats its block's rows as text.
RunSummary run_blocks(const Model& model, const Motion& motion, const RunLoads& loads, const RunSettings& settings,
                      const TableFormat* format, const BlockSink& sink) {
  const auto start = std::chrono::steady_clock::now();
  const RunLayout layout = make_run_layout(model, settings, loads);
  const Data fresh = make_data(model);
  const long n_blocks = (motion.frames() + kColdStartBlock - 1) / kColdStartBlock;
  const int threads = static_cast<int>(std::clamp<long>(settings.threads, 1, std::max(1L, n_blocks)));
  const long ring = 2L * threads;  // blocks computed ahead of the writer, bounding memory

  struct Slot {
    BlockOutput output;
    RunSummary counts;
    bool ready = false;
  };
  std::vector<Slot> slots(ring);
  std::mutex mutex;
  std::condition_variable changed;
  long next = 0, written = 0;
  bool stop = false;
  std::exception_ptr failure;

  auto work = [&] {
    Worker w(model, fresh, layout, settings, loads);
    BlockOutput output;
    while (true) {
      long block = 0;
      {
        std::unique_lock lock(mutex);
        changed.wait(lock, [&] { return stop || next >= n_blocks || next < written + ring; });
        if (stop || next >= n_blocks) return;
        block = next++;
      }
      RunSummary counts;
      output.values.clear();
      output.text.clear();
      try {
        run_block(model, motion, loads, layout, settings, fresh, block, w, output.values, counts);
        if (format) {
          const size_t width = layout.columns.size() + 1;
          for (size_t r = 0; r < output.values.size(); r += width)
            append_row(output.text, *format, output.values[r], output.values.data() + r + 1,
                       static_cast<int>(width - 1));
        }
      } catch (...) {
        std::lock_guard lock(mutex);
        if (!failure) failure = std::current_exception();
        stop = true;
        changed.notify_all();
        return;
      }
      std::lock_guard lock(mutex);
      Slot& s = slots[block % ring];
      std::swap(s.output, output);
      s.counts = counts;
      s.ready = true;
      changed.notify_all();
    }
  };
  std::vector<std::thread> pool;
  for (int t = 0; t < threads; ++t) pool.emplace_back(work);

  // This thread writes the blocks in frame order as they complete.
  RunSummary summary;
  bool cancelled = false;
  BlockOutput output;
  for (long b = 0; b < n_blocks; ++b) {
    {
      std::unique_lock lock(mutex);
      changed.wait(lock, [&] { return stop || slots[b % ring].ready; });
      if (stop) break;
      Slot& s = slots[b % ring];
      std::swap(output, s.output);
      merge(summary, s.counts);
      s.ready = false;
      written = b + 1;
    }
    changed.notify_all();
    try {
      sink(output, summary.frames);
    } catch (...) {
      std::lock_guard lock(mutex);
      if (!failure) failure = std::current_exception();
      stop = true;
    }
    if (settings.cancel && settings.cancel->load()) {
      std::lock_guard lock(mutex);
      cancelled = stop = true;
    }
    if (stop) {
      changed.notify_all();
      break;
    }
  }
  for (auto& t : pool) t.join();
  if (failure) std::rethrow_exception(failure);
  if (cancelled) throw std::runtime_error("interrupted");
  summary.threads = threads;
  summary.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return summary;
}

}  // namespace

RunSummary run_motion(const Model& model, const Motion& motion, const RunLoads& loads, const RunSettings& settings,
                      TableFormat format, const RowSink& sink) {
  return run_blocks(model, motion, loads, settings, &format,
                    [&](const BlockOutput& block, long done) { sink(block.text, done); });
}

RunSummary run_motion_values(const Model& model, const Motion& motion, const RunLoads& loads,
                             const RunSettings& settings, const ValueSink& sink) {
  const long width = static_cast<long>(make_run_layout(model, settings, loads).columns.size()) + 1;
  return run_blocks(model, motion, loads, settings, nullptr, [&](const BlockOutput& block, long done) {
    sink(block.values.data(), static_cast<long>(block.values.size()) / width, done);
  });
}

}  // namespace sinew
