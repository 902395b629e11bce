// `sinew bench`: median time per pipeline stage on a model, measured in this process over a
// smooth motion through many postures (optimisation: Σa² for torques the muscles can produce). A stage is timed as the difference between the
// pipeline up to and including it and the pipeline before it, so no timer sits inside the
// loop; each figure is the median over rounds of the mean over all postures.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <functional>
#include <memory>

#include "checked_options.hpp"
#include "commands.hpp"
#include "json_writer.hpp"
#include "sinew/batch/run_motion.hpp"
#include "sinew/batch/sweep.hpp"
#include "sinew/evaluate.hpp"
#include "sinew/model/load_model.hpp"
#include "sinew/muscles/moment_arms.hpp"
#include "sinew/optimisation/activation_solver.hpp"
#include "sinew/wrapping/wrap_lines.hpp"

namespace sinew::cli {

namespace {

struct BenchOptions {
  bool json = false;
  int postures = 2000;
  int rounds = 15;
};

// What the optimisation stage needs: the problem for the constrained axes and, per posture,
// torques the muscles can produce there (A·a for a fixed activation pattern).
struct Context {
  Context(const Model& model, const Motion& motion) : axes(default_constrained_axes(model)),
      solver(static_cast<int>(axes.size()), static_cast<int>(model.lines.size())) {
    const auto n = static_cast<Eigen::Index>(model.lines.size());
    problem.torque_per_activation = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(axes.size()), n);
    problem.torques = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(axes.size()));
    Data d = make_data(model);
    const Eigen::VectorXd a = Eigen::VectorXd::Constant(n, 0.2);
    for (int f = 0; f < motion.frames(); ++f) {
      evaluate_frame(model, motion, f, d);
      const Eigen::VectorXd all = d.max_torques * a;
      Eigen::VectorXd t(static_cast<Eigen::Index>(axes.size()));
      for (size_t k = 0; k < axes.size(); ++k) t[static_cast<Eigen::Index>(k)] = all[axes[k]];
      torques.push_back(t);
    }
  }
  std::vector<int> axes;
  ActivationProblem problem;
  ActivationSolver solver;
  std::vector<Eigen::VectorXd> torques;  // [postures] N·m per axis
  int frame = 0;
};

struct Stage {
  const char* name;
  std::function<void(const Model&, Data&, Context&)> pipeline;  // every stage up to and including this one
};

void solve(const Model&, Data& d, Context& c) {
  for (size_t k = 0; k < c.axes.size(); ++k)
    c.problem.torque_per_activation.row(static_cast<Eigen::Index>(k)) = d.max_torques.row(c.axes[k]);
  c.problem.torques = c.torques[c.frame];
  c.solver.solve(c.problem);
}

std::vector<Stage> stages() {
  return {
      {"kinematics", [](const Model& m, Data& d, Context&) { evaluate_kinematics(m, d); }},
      {"wrapping",
       [](const Model& m, Data& d, Context&) {
         evaluate_kinematics(m, d);
         place_obstacles(m, d);
         wrap_lines(m, d);
       }},
      {"moment arms",
       [](const Model& m, Data& d, Context&) {
         evaluate_kinematics(m, d);
         place_obstacles(m, d);
         wrap_lines(m, d);
         compute_moment_arms(m, d);
       }},
      {"optimisation",
       [](const Model& m, Data& d, Context& c) {
         evaluate(m, d);
         solve(m, d, c);
       }},
  };
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

// Median over rounds of the mean time per posture, µs.
double time_pipeline(const Model& model, const Motion& motion, const Stage& stage, int rounds) {
  Data data = make_data(model);
  Context context(model, motion);
  std::vector<double> per_frame;
  for (int r = 0; r < rounds; ++r) {
    const auto start = std::chrono::steady_clock::now();
    for (int f = 0; f < motion.frames(); ++f) {
      const double* q = motion.frame(f);
      for (size_t k = 0; k < motion.coordinates.size(); ++k) data.q[motion.coordinates[k]] = q[k];
      context.frame = f;
      stage.pipeline(model, data, context);
    }
    per_frame.push_back(std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start).count() /
                        motion.frames());
  }
  return median(per_frame);
}

void run_bench(const GlobalOptions& global, const BenchOptions& o) {
  const Model model = load_model_or_default(global.model_file);
  const Motion motion = sweep_motion(model, o.postures);
  std::vector<std::pair<std::string, double>> cumulative;
  for (const Stage& s : stages()) cumulative.emplace_back(s.name, time_pipeline(model, motion, s, o.rounds));
  // Stage = its pipeline minus the one before; the whole frame is the last pipeline.
  std::vector<std::pair<std::string, double>> rows;
  for (size_t i = 0; i < cumulative.size(); ++i)
    rows.emplace_back(cumulative[i].first,
                      i == 0 ? cumulative[i].second : std::max(0.0, cumulative[i].second - cumulative[i - 1].second));
  rows.emplace_back("whole frame", cumulative.back().second);
  if (o.json) {
    JsonWriter json;
    json.begin_object().key("model").value(model.name).key("postures").value(o.postures).key("rounds").value(o.rounds);
    json.key("median_us").begin_object();
    for (const auto& [name, us] : rows) json.key(name).value(us);
    json.end_object().end_object();
    std::printf("%s\n", json.str().c_str());
    return;
  }
  std::printf("sinew bench: %s, %d postures of a smooth motion, median of %d rounds, one thread\n\n", model.name.c_str(),
              o.postures, o.rounds);
  std::printf("  %-14s %10s\n", "stage", "µs/frame");
  for (const auto& [name, us] : rows) std::printf("  %-14s %10.3f\n", name.c_str(), us);
  std::printf("\n  whole frame (posture, wrapping, moment arms, Σa² solve, warm): %.0f frames/s per core, no file I/O\n",
              1e6 / rows.back().second);
}

}  // namespace

void add_bench_command(CLI::App& app, GlobalOptions& global) {
  auto o = std::make_shared<BenchOptions>();
  CLI::App* cmd = app.add_subcommand("bench", "Median time per pipeline stage on the model, in this process");
  cmd->add_flag("--json", o->json, "Print JSON");
  // Bounded so that a run stays within minutes and its motion within some 100 MB.
  add_whole_number(*cmd, "--postures", o->postures, "Postures per round", 1, 1000000)->capture_default_str();
  add_whole_number(*cmd, "--rounds", o->rounds, "Rounds (the median is reported)", 1, 1000)->capture_default_str();
  cmd->callback([&global, o] { run_bench(global, *o); });
}

}  // namespace sinew::cli
