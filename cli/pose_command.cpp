// `sinew pose`: evaluate one posture of the model and report it: coordinates, the solved AC
// angles, bone placements, line lengths, moment arms, max torques and, with torques or a hand
// load, the activations that the chosen criterion predicts and the joint reactions they give.
#include <cstdio>
#include <memory>

#include "commands.hpp"
#include "exit_codes.hpp"
#include "load_options.hpp"
#include "muscle_report.hpp"
#include "posture_options.hpp"
#include "reaction_report.hpp"
#include "report.hpp"
#include "sinew/error.hpp"
#include "sinew/evaluate.hpp"
#include "sinew/loads/glenoid_stability.hpp"
#include "sinew/loads/joint_reactions.hpp"
#include "sinew/model/load_model.hpp"
#include "sinew/optimisation/activation_solver.hpp"
#include "sinew/optimisation/feasible_range.hpp"
#include "sinew/optimisation/model_problem.hpp"

namespace sinew::cli {

namespace {
struct PoseOptions {
  PostureOptions posture;
  LoadOptions loads;
  bool json = false;
};

bool stability_supported(const ActivationProblem& problem) {
  switch (problem.cost) {
    case Cost::sum_squares:
    case Cost::force_ratio_squared: return true;
    case Cost::sum_power:
    case Cost::stress: return problem.exponent > 1.0 && problem.exponent <= ActivationSolverSettings{}.dual_exponent_limit;
    case Cost::min_max: return false;
  }
  return false;
}

std::string format_stability(const Model& model) {
  char text[200];
  std::snprintf(text, sizeof text,
                "glenohumeral stability: on (GH force inside a %d-sided cone inscribed in the %.2f x %.2f deg "
                "glenoid ellipse, %.2f deg short of it at most; --no-stability for none)",
                glenoid_polygon_sides, model.glenoid.half_angle_y * 180.0 / M_PI, model.glenoid.half_angle_z * 180.0 / M_PI,
                polygon_angular_error(model.glenoid, glenoid_polygon_sides) * 180.0 / M_PI);
  return text;
}

// Why an unstable request fails, with the nearest reachable force's angle outside the rim.
std::string dislocation(const Model& model, GlenoidStability& stability, const ActivationProblem& problem) {
  Eigen::VectorXd a;
  GlenoidLoad load;
  if (!nearest_glenoid_force(model, stability, problem, a, load))
    return "the humerus would dislocate: no activations that meet the torques keep the GH force inside the glenoid";
  char text[240];
  if (!load.compressive)
    std::snprintf(text, sizeof text,
                  "the humerus would dislocate: the nearest reachable force pulls the head out of the socket "
                  "(%.1f deg from the glenoid normal)", load.angle * 180.0 / M_PI);
  else
    std::snprintf(text, sizeof text,
                  "the humerus would dislocate: the nearest reachable force points %.1f deg outside the glenoid rim "
                  "(%.1f deg from the normal, %.0f N)",
                  degrees_outside_rim(load), load.angle * 180.0 / M_PI, load.force.norm());
  return text;
}

// kExitSuccess: solved or nothing asked; kExitUnsolved: the torques are infeasible or the solver failed.
int run_pose(const GlobalOptions& global, const PoseOptions& options) {
  Model model = load_model_or_default(global.model_file);
  options.posture.adjust_model(model);
  options.loads.require_loads_for_criterion(model, options.loads.requested(), "--torque or --hand-load");
  Data data = make_data(model);
  options.posture.apply(model, data);
  const Eigen::VectorXd asked = data.q;
  evaluate(model, data);
  require_scapula_solved(data);

  const std::vector<int> axes = options.loads.constrained_axes(model);
  ActivationReport report;
  report.axes = axes;
  ActivationProblem problem;
  options.loads.set_cost(problem);
  // Glenohumeral stability: on when the model has a glenoid, unless --no-stability; for the
  // costs the solver handles with inequalities (the dual's: p <= 3).
  const bool stable = model.glenoid.enabled && !options.loads.no_stability && stability_supported(problem);
  const int rows = stable ? glenoid_stability_rows(model) : 0;
  if (stable)
    report.stability = format_stability(model);
  else if (model.glenoid.enabled && !options.loads.no_stability)
    report.stability = "glenohumeral stability: not applied (not yet solved with this cost; --cost sum_squares, "
                       "or sum_power/stress with an exponent up to 3)";
  ActivationSolver solver(static_cast<int>(axes.size()), static_cast<int>(model.lines.size()), rows);
  FeasibleRanges ranges(static_cast<int>(axes.size()), static_cast<int>(model.lines.size()));
  const bool solve = options.loads.requested();
  std::unique_ptr<GlenoidStability> stability;
  if (solve) {
    const Eigen::VectorXd tau = options.loads.requested_torques(model, data);
    for (const std::string& t : options.loads.torques) {
      const int c = model.coordinate_index(t.substr(0, t.find('=')));
      if (std::find(axes.begin(), axes.end(), c) == axes.end())
        throw InputError("", 0, "--torque " + t, "'" + model.coordinates[c].name +
                         "' is not a constrained axis (add it with --axes)");
    }
    make_activation_problem(model, static_cast<int>(axes.size()), problem);
    options.loads.set_cost(problem);
    LoadOptions::check_cost_magnitudes(model, problem);
    fill_activation_problem(model, data, axes, tau, problem);
    if (stable) {
      stability = std::make_unique<GlenoidStability>(make_glenoid_stability(model, static_cast<int>(axes.size())));
      fill_glenoid_stability(model, data, options.loads.hand(), options.loads.weights(), *stability, problem);
    }
    report.requested = problem.torques;
    report.solution = &solver.solve(problem);
    if (stable && report.solution->inequalities_unmet) report.infeasible_cause = dislocation(model, *stability, problem);
    report.ranges = &ranges.compute(problem.torque_per_activation, problem.torques);
    report.cost = problem.cost;
  }
  // The reactions of the solved tensions against the loads the torques were computed from.
  JointReactions reactions = make_joint_reactions(model);
  const bool reacted = solve && report.solution->status == SolveStatus::optimal;
  if (reacted)
    compute_joint_reactions(model, data, report.solution->activations.cwiseProduct(problem.max_force),
                            options.loads.hand(), options.loads.weights(), reactions);
  if (options.json) {
    JsonWriter json;
    json.begin_object().key("model").value(model.name);
    kinematics_json(json, model, data, asked);
    lines_json(json, model, data);
    if (solve) activations_json(json, model, report);
    if (reacted) reactions_json(json, model, reactions);
    json.end_object();
    std::printf("%s\n", json.str().c_str());
  } else {
    std::printf("sinew pose: %s\n\n%s", model.name.c_str(), kinematics_table(model, data, asked).c_str());
    if (!model.lines.empty()) std::printf("\n%s", lines_table(model, data, axes).c_str());
    if (solve) std::printf("%s", activations_table(model, report).c_str());
    if (reacted) std::printf("%s", reactions_table(model, reactions).c_str());
  }
  return solve && report.solution->status != SolveStatus::optimal ? kExitUnsolved : kExitSuccess;
}
}  // namespace

void add_pose_command(CLI::App& app, GlobalOptions& global) {
  auto options = std::make_shared<PoseOptions>();
  CLI::App* cmd = app.add_subcommand("pose", "Evaluate one posture: bones, lines, moment arms, max torques, activations");
  options->posture.add_to(*cmd);
  options->loads.add_to(*cmd);
  cmd->add_flag("--json", options->json, "Print JSON instead of tables");
  cmd->callback([&global, options] {
    const int status = run_pose(global, *options);
    if (status != 0) throw CLI::RuntimeError(status);
  });
}

}  // namespace sinew::cli
