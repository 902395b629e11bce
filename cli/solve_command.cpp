// `sinew solve --problem FILE [--json]`: static optimisation of a generic problem
// (torque-per-activation matrix, requested torques, cost), with the feasible range of every
// axis. Exit status (exit_codes.hpp): 0 solved, 2 infeasible or not converged (the report is
// still printed), 1 bad input.
#include <cmath>
#include <cstdio>
#include <string>

#include "commands.hpp"
#include "exit_codes.hpp"
#include "sinew/optimisation/activation_solver.hpp"
#include "sinew/optimisation/feasible_range.hpp"
#include "sinew/optimisation/problem_file.hpp"
#include "text_format.hpp"

namespace sinew::cli {

namespace {

std::string json_string(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    if (static_cast<unsigned char>(c) < 0x20) continue;
    out += c;
  }
  return out + "\"";
}

// JSON has no inf or nan: a cost beyond the double range (stress with a large n) is null.
std::string json_number(double x) {
  if (!std::isfinite(x)) return "null";
  char text[32];
  std::snprintf(text, sizeof text, "%.17g", x);
  return text;
}

void print_json(const ProblemFile& f, const ActivationSolution& s, const std::vector<AxisRange>& ranges) {
  const ActivationProblem& p = f.problem;
  std::printf("{\n  \"status\": \"%s\",\n", to_string(s.status));
  if (s.status == SolveStatus::not_converged) std::printf("  \"reason\": %s,\n", json_string(s.reason).c_str());
  std::printf("  \"cost\": \"%s\",\n  \"objective\": %s,\n  \"objective_log10\": %s,\n  \"iterations\": %d,\n",
              to_string(p.cost), json_number(s.objective).c_str(), json_number(s.objective_log10).c_str(),
              s.iterations);
  std::printf("  \"activations\": {");
  for (std::size_t i = 0; i < f.muscles.size(); ++i)
    std::printf("%s\n    %s: %.17g", i ? "," : "", json_string(f.muscles[i]).c_str(),
                s.activations[static_cast<Eigen::Index>(i)]);
  std::printf("\n  },\n  \"axes\": {");
  for (std::size_t j = 0; j < f.axes.size(); ++j) {
    const auto k = static_cast<Eigen::Index>(j);
    std::printf("%s\n    %s: {\"requested\": %.17g, \"residual\": %.17g, \"nearest\": %.17g, "
                "\"range\": {\"status\": \"%s\", \"min\": %.17g, \"max\": %.17g}}",
                j ? "," : "", json_string(f.axes[j]).c_str(), p.torques[k], s.torque_residual[k],
                s.nearest_torques[k], to_string(ranges[j].status), ranges[j].min, ranges[j].max);
  }
  std::printf("\n  },\n  \"failing_axes\": [");
  for (std::size_t j = 0; j < s.failing_axes.size(); ++j)
    std::printf("%s%s", j ? ", " : "", json_string(f.axes[static_cast<std::size_t>(s.failing_axes[j])]).c_str());
  std::printf("]\n}\n");
}

void print_table(const ProblemFile& f, const ActivationSolution& s, const std::vector<AxisRange>& ranges) {
  const ActivationProblem& p = f.problem;
  std::printf("status: %s   cost: %s   objective: %s   iterations: %d\n", to_string(s.status),
              to_string(p.cost), format_magnitude(s.objective, s.objective_log10).c_str(), s.iterations);
  if (s.status == SolveStatus::not_converged) std::printf("reason: %s\n", s.reason.c_str());
  if (s.status == SolveStatus::infeasible)
    std::printf("(activations below produce the nearest achievable torques; they are not a solution)\n");
  else if (s.status != SolveStatus::optimal)
    std::printf("(activations below are the solver's last iterate; they are not a solution)\n");
  std::printf("\n%-24s %10s\n", "muscle", "activation");
  for (std::size_t i = 0; i < f.muscles.size(); ++i)
    std::printf("%-24s %10.4f\n", f.muscles[i].c_str(), s.activations[static_cast<Eigen::Index>(i)]);
  std::printf("\n%-12s %11s %11s %11s %11s %11s\n", "axis", "requested", "residual", "nearest",
              "range min", "range max");
  std::printf("%-12s %12s %12s %12s %12s %12s\n", "", "N·m", "N·m", "N·m", "N·m", "N·m");  // · is 2 bytes
  for (std::size_t j = 0; j < f.axes.size(); ++j) {
    const auto k = static_cast<Eigen::Index>(j);
    std::printf("%-12s %11.4f %11.2e %11.4f ", f.axes[j].c_str(), p.torques[k], s.torque_residual[k],
                s.nearest_torques[k]);
    if (ranges[j].status == RangeStatus::ok) std::printf("%11.4f %11.4f\n", ranges[j].min, ranges[j].max);
    else std::printf("%23s\n", to_string(ranges[j].status));
  }
  if (!s.failing_axes.empty()) {
    std::printf("\ncannot be met:");
    for (int j : s.failing_axes) std::printf(" %s", f.axes[static_cast<std::size_t>(j)].c_str());
    std::printf("\n");
  }
}

}  // namespace

void add_solve_command(CLI::App& app, GlobalOptions& /*global*/) {
  struct Options {
    std::string problem;
    bool json = false;
  };
  auto options = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand(
      "solve", "Static optimisation of a generic problem: activations, residuals, feasible ranges");
  cmd->add_option("--problem", options->problem, "Problem file (YAML or JSON)")->required();
  cmd->add_flag("--json", options->json, "Print JSON instead of a table");
  cmd->callback([options] {
    const ProblemFile file = load_problem_file(options->problem);
    const auto m = static_cast<int>(file.axes.size()), n = static_cast<int>(file.muscles.size());
    ActivationSolver solver(m, n);
    const ActivationSolution& s = solver.solve(file.problem);
    FeasibleRanges ranges(m, n);
    ranges.compute(file.problem.torque_per_activation, file.problem.torques);
    if (options->json) print_json(file, s, ranges.ranges());
    else print_table(file, s, ranges.ranges());
    std::fflush(stdout);
    if (s.status != SolveStatus::optimal) throw CLI::RuntimeError(kExitUnsolved);
  });
}

}  // namespace sinew::cli
