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
#include "sinew/loads/girdle_equilibrium.hpp"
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

std::string format_girdle(const Model& model, const GirdleEquilibrium& girdle) {
  const bool sc_y = std::find(girdle.axes.begin(), girdle.axes.end(), model.coordinate_index("SC.y")) != girdle.axes.end();
  return std::string("girdle in equilibrium: ") + (sc_y ? "SC" : "SC (but about SC.y, which the joint carries)") +
         " and AC balanced about every axis, the thorax pressing on the scapula at TS and AI (their forces from the " +
         model.coordinates[girdle.pivot[0]].name + " and " + model.coordinates[girdle.pivot[1]].name +
         " balance); --seven-axes for the seed's problem";
}

std::string girdle_indeterminate(const Model& model, const GirdleEquilibrium& girdle) {
  char text[200];
  std::snprintf(text, sizeof text, "the thorax contact forces are not determined at this posture: the %s and %s "
                "balance see them through a matrix of conditioning %.2g (below %.0e); --seven-axes solves without them",
                model.coordinates[girdle.pivot[0]].name.c_str(), model.coordinates[girdle.pivot[1]].name.c_str(),
                girdle.conditioning, kGirdlePivotConditioning);
  return text;
}

// Whether the torques are out of reach with the thorax contact compressive alone (rows [0,
// contact_end) of G), the other inequality rows left out.
bool lifts_off(const ActivationProblem& problem, int contact_end, int rows) {
  ActivationProblem contact_only = problem;
  contact_only.inequality_matrix.bottomRows(rows - contact_end).setZero();
  contact_only.inequality_bounds.tail(rows - contact_end).setOnes();
  ActivationSolver solver(static_cast<int>(problem.torques.size()), static_cast<int>(problem.max_force.size()), rows);
  const ActivationSolution& s = solver.solve(contact_only);
  return s.status == SolveStatus::infeasible && s.inequalities_unmet;
}

std::string lift_off(const Model& model) {
  (void)model;
  return "the scapula would lift off the thorax: no activations that meet the torques keep both guide points "
         "(TS, AI) pressed on it";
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

  ActivationProblem problem;
  options.loads.set_cost(problem);
  // Glenohumeral stability and the girdle's contact rows need the solver with inequalities: the
  // dual's costs (p <= 3). The whole girdle in equilibrium with the thorax contact, or the axes
  // asked for (the seed's).
  const bool inequalities = stability_supported(problem);
  const bool girdle_asked = options.loads.girdle_equilibrium(model);
  const bool balanced = girdle_asked && inequalities;
  std::unique_ptr<GirdleEquilibrium> girdle;
  if (balanced) girdle = std::make_unique<GirdleEquilibrium>(make_girdle_equilibrium(model, data, 0, options.loads.balance_sc_y));
  const std::vector<int> axes = balanced ? girdle->axes : options.loads.constrained_axes(model);
  ActivationReport report;
  report.axes = axes;
  if (balanced)
    report.girdle = format_girdle(model, *girdle);
  else if (girdle_asked)
    report.girdle = "girdle in equilibrium: not applied (not yet solved with this cost; --cost sum_squares, or "
                    "sum_power/stress with an exponent up to 3): the seed's seven axes";
  const bool stable = model.glenoid.enabled && !options.loads.no_stability && inequalities;
  const int contact_rows = balanced ? girdle_contact_rows : 0;
  const int rows = contact_rows + (stable ? glenoid_stability_rows(model) : 0);
  if (stable)
    report.stability = format_stability(model);
  else if (model.glenoid.enabled && !options.loads.no_stability)
    report.stability = "glenohumeral stability: not applied (not yet solved with this cost; --cost sum_squares, "
                       "or sum_power/stress with an exponent up to 3)";
  ActivationSolver solver(static_cast<int>(axes.size()), static_cast<int>(model.lines.size()), rows);
  FeasibleRanges ranges(static_cast<int>(axes.size()), static_cast<int>(model.lines.size()));
  std::vector<AxisRange> shown_ranges;
  const bool solve = options.loads.requested();
  std::unique_ptr<GlenoidStability> stability;
  if (solve) {
    const Eigen::VectorXd tau = options.loads.requested_torques(model, data);
    for (const std::string& t : options.loads.torques) {
      const int c = model.coordinate_index(t.substr(0, t.find('=')));
      const bool pivot = balanced && (c == girdle->pivot[0] || c == girdle->pivot[1]);
      if (!pivot && std::find(axes.begin(), axes.end(), c) == axes.end())
        throw InputError("", 0, "--torque " + t, "'" + model.coordinates[c].name +
                         "' is not a constrained axis (add it with --axes)");
    }
    make_activation_problem(model, static_cast<int>(axes.size()), problem);
    options.loads.set_cost(problem);
    LoadOptions::check_cost_magnitudes(model, problem);
    problem.inequality_matrix = Eigen::MatrixXd::Zero(rows, static_cast<Eigen::Index>(model.lines.size()));
    problem.inequality_bounds = Eigen::VectorXd::Zero(rows);
    fill_activation_problem(model, data, axes, tau, problem);
    if (balanced && !fill_girdle_equilibrium(model, data, tau, *girdle, problem)) {
      std::fprintf(stderr, "sinew: unsolved: %s\n", girdle_indeterminate(model, *girdle).c_str());
      return kExitUnsolved;
    }
    if (stable) {
      stability = std::make_unique<GlenoidStability>(
          make_glenoid_stability(model, static_cast<int>(axes.size()), contact_rows));
      fill_glenoid_stability(model, data, options.loads.hand(), options.loads.weights(), *stability, problem);
    }
    // Asked and achieved torques about each axis as the user gave them (the girdle rows' right-hand
    // sides have the contact's share of the pivots' torques taken out).
    report.requested = problem.torques;
    if (balanced) {
      report.offsets = girdle->row_offsets;
      report.requested += report.offsets;
    }
    report.solution = &solver.solve(problem);
    if (report.solution->inequalities_unmet)
      report.infeasible_cause = balanced && lifts_off(problem, stable ? stability->first_row : rows, rows)
                                    ? lift_off(model)
                                    : stable ? dislocation(model, *stability, problem) : std::string();
    shown_ranges = ranges.compute(problem.torque_per_activation, problem.torques);
    if (balanced)
      for (size_t k = 0; k < shown_ranges.size(); ++k) {
        shown_ranges[k].min += girdle->row_offsets[static_cast<Eigen::Index>(k)];
        shown_ranges[k].max += girdle->row_offsets[static_cast<Eigen::Index>(k)];
      }
    report.ranges = &shown_ranges;
    report.cost = problem.cost;
  }
  // The reactions of the solved tensions against the loads the torques were computed from, and
  // the thorax contact that balances the girdle.
  JointReactions reactions = make_joint_reactions(model);
  const bool reacted = solve && report.solution->status == SolveStatus::optimal;
  const ThoraxContact* contact = nullptr;
  if (reacted && balanced) {
    thorax_contact_forces(*girdle, report.solution->activations);
    contact = &girdle->contact;
  }
  if (reacted)
    compute_joint_reactions(model, data, report.solution->activations.cwiseProduct(problem.max_force),
                            options.loads.hand(), options.loads.weights(), reactions, contact);
  if (options.json) {
    JsonWriter json;
    json.begin_object().key("model").value(model.name);
    kinematics_json(json, model, data, asked);
    lines_json(json, model, data);
    if (solve) activations_json(json, model, report);
    if (reacted) reactions_json(json, model, reactions, contact);
    json.end_object();
    std::printf("%s\n", json.str().c_str());
  } else {
    std::printf("sinew pose: %s\n\n%s", model.name.c_str(), kinematics_table(model, data, asked).c_str());
    if (!model.lines.empty()) std::printf("\n%s", lines_table(model, data, axes).c_str());
    if (solve) std::printf("%s", activations_table(model, report).c_str());
    if (reacted) std::printf("%s", reactions_table(model, reactions, contact).c_str());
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
