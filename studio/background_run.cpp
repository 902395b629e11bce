#include "background_run.hpp"

#include <sys/resource.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <exception>

#include "sinew/error.hpp"
#include "sinew/io/read_table.hpp"
#include "sinew/optimisation/model_problem.hpp"

namespace sinew::studio {

namespace {
// The run's threads yield to the window's (and to those of a software OpenGL rasteriser,
// which draws on every core): a nice value per thread, as Linux keeps it, inherited by the
// threads the run starts.
constexpr int kRunNiceness = 10;
void lower_this_threads_priority() {
#ifdef __linux__
  setpriority(PRIO_PROCESS, static_cast<id_t>(syscall(SYS_gettid)), kRunNiceness);
#endif
}

// The criterion, stability and threads of a run, as the studio's own solve has them.
void set_run_settings(const Document& doc, int threads, RunSettings& s) {
  ActivationProblem cost;
  set_cost(doc.settings.criterion, cost);
  s.cost = cost.cost;
  s.exponent = cost.exponent;
  s.stability = doc.settings.stability;
  s.threads = std::max(threads, 1);
}

// `sinew run` adds the segment weights to every hand load: a run cannot leave them out, as the
// studio's own solve can.
InputError weights_left_out() {
  return InputError("", 0, "segment weights",
                    "a run adds the segment weights to a hand load (as `sinew run --hand-load`), and they are "
                    "switched off: switch them on, or run torques");
}

// As `sinew run --hand-load FILE` (columns force.x, ...: the segment weights added, the girdle
// in equilibrium with the seed's axes) or `sinew run --torques FILE` (about the constrained
// axes, which need a column each; no girdle equilibrium, as the command line's).
RunRequest run_request_from_file(const Document& doc, RunRequest r, const std::vector<int>& axes, int threads,
                                 const std::string& path) {
  const Model& m = doc.model;
  const Table table = read_table(path, "run loads");
  set_run_settings(doc, threads, r.settings);
  r.use_hand = table.column_index("force.x") >= 0 || table.column_index("force_x") >= 0;
  r.torques.axes = axes;
  if (r.use_hand) {
    if (m.hand_body < 0) throw InputError(path, 0, "force.x", "the model has no hand for the load to act on");
    if (!doc.settings.segment_weights) throw weights_left_out();
    r.hand = hand_loads_from_table(table, r.motion);
    std::vector<int> seed = default_constrained_axes(m);
    std::sort(seed.begin(), seed.end());
    r.settings.girdle = axes == seed;
    r.description = "the hand load of " + path + " and the segment weights, " + criterion_name(doc.settings.criterion);
  } else {
    r.torques = torques_from_table(m, table, axes, r.motion);
    r.settings.girdle = false;
    r.description = "the torques of " + path + " about the constrained axes, " + criterion_name(doc.settings.criterion);
  }
  return r;
}

}  // namespace

RunLoads RunRequest::loads() const {
  RunLoads l;
  l.axes = torques.axes;
  if (use_hand) l.hand = &hand;
  else l.torques = &torques;
  return l;
}

RunRequest make_run_request(const Document& doc, const Motion& motion, int threads, const std::string& loads_file) {
  const Model& m = doc.model;
  RunRequest r;
  r.model = doc.model;  // a copy: PCSA and σ_max may be edited while the run goes on
  r.motion = motion;
  std::vector<int> axes;
  for (int c = 0; c < int(m.coordinates.size()); ++c)
    if (doc.settings.constrained[c]) axes.push_back(c);
  if (axes.empty()) throw InputError("", 0, "constrained axes", "no axis is constrained: there is nothing to solve");
  if (!loads_file.empty()) return run_request_from_file(doc, std::move(r), axes, threads, loads_file);
  r.use_hand = doc.loads.use_hand_load;
  if (r.use_hand && !doc.settings.segment_weights) throw weights_left_out();
  if (r.use_hand && m.hand_body < 0)
    throw InputError("", 0, "hand load", "the model has no hand for the load to act on");
  set_run_settings(doc, threads, r.settings);
  std::vector<int> seed = default_constrained_axes(m);
  std::sort(seed.begin(), seed.end());
  // As the studio's own solve (activations.cpp): the girdle in equilibrium with the seed's axes.
  r.settings.girdle = axes == seed;
  const int frames = motion.frames();
  r.torques.source = r.hand.source = "the studio's loads";
  r.torques.axes = axes;
  if (r.use_hand) {
    const Vec3 f = doc.loads.use_hand_load ? doc.loads.hand_force : Vec3::Zero();
    r.hand.values.reserve(std::size_t(frames) * 6);
    for (int k = 0; k < frames; ++k) r.hand.values.insert(r.hand.values.end(), {f.x(), f.y(), f.z(), 0.0, 0.0, 0.0});
    char d[160];
    std::snprintf(d, sizeof d, "hand load (%.0f, %.0f, %.0f) N and the segment weights, %s", f.x(), f.y(), f.z(),
                  criterion_name(doc.settings.criterion));
    r.description = d;
  } else {
    r.torques.tau.reserve(std::size_t(frames) * axes.size());
    for (int k = 0; k < frames; ++k)
      for (int c : axes) r.torques.tau.push_back(doc.loads.torque[c]);
    r.description = std::string("the requested torques about the constrained axes, ") + criterion_name(doc.settings.criterion);
  }
  return r;
}

BackgroundRun::~BackgroundRun() {
  cancel();
  join();
}

void BackgroundRun::join() {
  if (thread_.joinable()) thread_.join();
}

void BackgroundRun::cancel() { cancel_ = true; }

void BackgroundRun::start(RunRequest request) {
  cancel();
  join();
  cancel_ = false;
  done_ = 0;
  frames_ = request.motion.frames();
  reported_ = false;
  description_ = request.description;
  {
    std::lock_guard lock(mutex_);
    result_ = {};
    error_.clear();
    seconds_ = 0;
  }
  running_ = true;
  thread_ = std::thread([this, r = std::move(request)]() mutable {
    lower_this_threads_priority();
    const auto t0 = std::chrono::steady_clock::now();
    MotionActivations out;
    std::string error;
    try {
      const RunLoads loads = r.loads();
      RunSettings settings = r.settings;
      settings.cancel = &cancel_;
      const RunLayout layout = make_run_layout(r.model, settings, loads);
      const int nl = static_cast<int>(r.model.lines.size());
      const long width = static_cast<long>(layout.columns.size()) + 1;  // time first
      const auto at = [&](const std::string& c) {
        return 1 + static_cast<long>(std::find(layout.columns.begin(), layout.columns.end(), c) - layout.columns.begin());
      };
      const long status = at("status");
      std::vector<long> activation(nl);
      for (int i = 0; i < nl; ++i) activation[i] = at(r.model.lines[i].name + ".activation");
      out.reset(nl, r.motion.frames());
      out.source = "sinew run in the studio: " + r.description;
      long frame = 0;
      run_motion_values(r.model, r.motion, loads, settings, [&](const double* rows, long n, long done) {
        for (long k = 0; k < n; ++k, ++frame) {
          const double* row = rows + k * width;
          const int s = static_cast<int>(row[status]);
          out.status[frame] = s;
          out.known[frame] = s == static_cast<int>(FrameStatus::optimal) || s == static_cast<int>(FrameStatus::infeasible);
          for (int i = 0; i < nl; ++i) out.activation(i, frame) = row[activation[i]];
        }
        done_ = done;
      });
    } catch (const std::exception& e) {
      error = cancel_ ? "cancelled" : e.what();
      out = {};
    }
    std::lock_guard lock(mutex_);
    result_ = std::move(out);
    error_ = error;
    seconds_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    running_ = false;
  });
}

bool BackgroundRun::finished() {
  if (reported_ || running_) return false;
  join();
  reported_ = true;
  return true;
}

MotionActivations BackgroundRun::take_result() {
  std::lock_guard lock(mutex_);
  return std::move(result_);
}

}  // namespace sinew::studio
