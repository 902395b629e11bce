#include "sinew/optimisation/static_optimisation.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "sinew/error.hpp"
#include "sinew/optimisation/model_problem.hpp"

namespace sinew {

bool girdle_balanced(const Model& model, bool seven_axes, bool axes_given, bool balance_sc_y, bool no_conoid,
                     bool torque_series, const GirdleOptionNames& names) {
  if (seven_axes && axes_given)
    throw InputError(names.source, 0, names.seven_axes,
                     "names the seed's axes, and " + names.axes + " names others: give one of them");
  if (seven_axes && !has_girdle_equilibrium(model))
    throw InputError(names.source, 0, names.seven_axes, "the model " + model.source_file +
                     " has no scapulothoracic contact, so there is no girdle equilibrium to leave out");
  const bool balanced = has_girdle_equilibrium(model) && !seven_axes && !axes_given;
  const std::string leaves_out =
      seven_axes ? names.seven_axes : axes_given ? names.axes : std::string("this model");
  if (balance_sc_y && !balanced)
    throw InputError(names.source, 0, names.balance_sc_y,
                     "balances SC.y within the girdle's equilibrium, which " + leaves_out + " leaves out");
  if (no_conoid && !balanced)
    throw InputError(names.source, 0, names.no_conoid,
                     "leaves the conoid ligament out of the girdle's equilibrium, which " + leaves_out + " leaves out");
  if (no_conoid && !model.scapulothoracic.conoid.enabled)
    throw InputError(names.source, 0, names.no_conoid,
                     "the model " + model.source_file + " has no conoid ligament (scapulothoracic.conoid) to leave out");
  if (balance_sc_y && balanced && model.scapulothoracic.conoid.enabled && !no_conoid)
    throw InputError(names.source, 0, names.balance_sc_y,
                     "balances SC.y without the conoid ligament, and the ligament, held by default, "
                     "balances it already: leave it out first (" + names.no_conoid + ")");
  if (torque_series && (seven_axes || balance_sc_y || no_conoid))
    throw InputError(names.source, 0, seven_axes ? names.seven_axes : balance_sc_y ? names.balance_sc_y : names.no_conoid,
                     "torques from a file are solved about their own axes; the girdle's equilibrium is for a hand load");
  return balanced;
}

namespace {
int rows_of(const std::optional<GirdleEquilibrium>& girdle, bool stability, const Model& model) {
  return (girdle ? girdle->supports : 0) + (stability ? glenoid_stability_rows(model) : 0);
}

// The solver sized for the problem's axes and rows (a helper so that the member initialises in order).
ActivationSolver sized_solver(const Model& model, const std::vector<int>& axes, int rows) {
  return ActivationSolver(static_cast<int>(axes.size()), static_cast<int>(model.lines.size()), rows);
}
}  // namespace

StaticOptimisation make_static_optimisation(const Model& model, const Data& data,
                                            const StaticOptimisationSettings& settings) {
  // Every criterion takes the rows (the girdle's contact, the glenoid cone).
  const bool girdle = settings.girdle && has_girdle_equilibrium(model) && settings.axes.empty();
  const bool stability = settings.stability && model.glenoid.enabled;
  std::optional<GirdleEquilibrium> equilibrium;
  if (girdle) {
    // The ligament held where the model has it (the default), SC and AC are balanced about every
    // axis. Without it SC.y, the protraction, stays free unless asked; the seed's problem frees
    // SC.x, the axial rotation, instead (loads/girdle_equilibrium.hpp counts both).
    const bool conoid = settings.conoid && model.scapulothoracic.conoid.enabled;
    const int free = conoid || settings.balance_sc_y ? -1 : model.coordinate_index("SC.y");
    equilibrium = make_girdle_equilibrium(model, data, 0, free, conoid);
  }
  std::vector<int> axes = girdle                  ? equilibrium->axes
                          : settings.axes.empty() ? default_constrained_axes(model)
                                                  : settings.axes;
  const int rows = rows_of(equilibrium, stability, model);
  StaticOptimisation so{girdle, stability, axes,
                        std::move(equilibrium), std::nullopt, ActivationProblem{}, sized_solver(model, axes, rows),
                        Eigen::VectorXd::Zero(static_cast<Eigen::Index>(axes.size())),
                        Eigen::VectorXd::Zero(static_cast<Eigen::Index>(axes.size())), ActivationSolution{},
                        ActivationProblem{}, std::nullopt};
  const auto n_axes = static_cast<int>(axes.size());
  make_activation_problem(model, n_axes, so.problem);
  so.problem.cost = settings.cost;
  so.problem.exponent = settings.exponent;
  so.problem.inequality_matrix = Eigen::MatrixXd::Zero(rows, static_cast<Eigen::Index>(model.lines.size()));
  so.problem.inequality_bounds = Eigen::VectorXd::Zero(rows);
  if (stability)
    so.glenoid_stability = make_glenoid_stability(model, n_axes, girdle ? so.girdle_equilibrium->supports : 0);
  so.indeterminate.status = SolveStatus::not_converged;
  return so;
}

namespace {
// "AC.z, AC.y and AC.x": the girdle's pivots.
std::string pivot_names(const Model& model, const GirdleEquilibrium& g) {
  std::string out;
  for (int k = 0; k < g.supports; ++k)
    out += (k == 0 ? "" : k + 1 == g.supports ? " and " : ", ") + model.coordinates[g.pivot[static_cast<size_t>(k)]].name;
  return out;
}
}  // namespace

const ActivationSolution& solve_static_optimisation(const Model& model, const Data& data,
                                                    const Eigen::VectorXd& torques, const HandLoad& hand,
                                                    bool weights, StaticOptimisation& so) {
  fill_activation_problem(model, data, so.axes, torques, so.problem);
  if (so.girdle) {
    GirdleEquilibrium& g = *so.girdle_equilibrium;
    if (!fill_girdle_equilibrium(model, data, torques, g, so.problem)) {
      char text[280];
      std::snprintf(text, sizeof text,
                    "the thorax contact forces%s are not determined at this posture: the %s balance sees "
                    "them through a matrix of conditioning %.2g (below %.0e); --seven-axes solves without them",
                    g.conoid ? " and the conoid's tension" : "", pivot_names(model, g).c_str(), g.conditioning,
                    kGirdlePivotConditioning);
      so.indeterminate.reason = text;
      so.requested = so.problem.torques;
      return so.indeterminate;
    }
    so.offsets = g.row_offsets;
  }
  if (so.stability) fill_glenoid_stability(model, data, hand, weights, *so.glenoid_stability, so.problem);
  so.requested = so.problem.torques + so.offsets;
  return so.solver.solve(so.problem);
}

const ThoraxContact* thorax_contact(StaticOptimisation& so, const ActivationSolution& solution) {
  if (!so.girdle || solution.status != SolveStatus::optimal) return nullptr;
  girdle_supports(*so.girdle_equilibrium, solution.activations);
  return &so.girdle_equilibrium->contact;
}

namespace {
// Why an unstable request fails, with the nearest reachable force's angle outside the rim.
std::string dislocation(const Model& model, StaticOptimisation& so) {
  Eigen::VectorXd a;
  GlenoidLoad load;
  if (!nearest_glenoid_force(model, *so.glenoid_stability, so.problem, a, load))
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

// Whether the torques are out of reach with the first `rows` of G alone (the girdle's supports
// come first: the contact rows, then the ligament's; the stability rows follow).
bool out_of_reach_with(StaticOptimisation& so, int rows) {
  const Eigen::Index all = so.problem.inequality_matrix.rows();
  so.contact_only = so.problem;
  so.contact_only.inequality_matrix.bottomRows(all - rows).setZero();
  so.contact_only.inequality_bounds.tail(all - rows).setOnes();
  if (!so.contact_only_solver)
    so.contact_only_solver.emplace(static_cast<int>(so.axes.size()), static_cast<int>(so.problem.max_force.size()),
                                   static_cast<int>(all));
  const ActivationSolution& s = so.contact_only_solver->solve(so.contact_only);
  return s.status == SolveStatus::infeasible && s.inequalities_unmet;
}
}  // namespace

std::string inequality_cause(const Model& model, StaticOptimisation& so, const ActivationSolution& solution) {
  if (solution.status != SolveStatus::infeasible || !solution.inequalities_unmet) return "";
  if (so.girdle) {
    const GirdleEquilibrium& g = *so.girdle_equilibrium;
    const bool supports_alone = !so.stability && !g.conoid;
    if (supports_alone || out_of_reach_with(so, kGirdleContactSupports))
      return "the scapula would lift off the thorax: no activations that meet the torques keep both guide points "
             "(TS, AI) pressed on it";
    if (g.conoid && (!so.stability || out_of_reach_with(so, g.supports)))
      return "the conoid ligament would have to push: the activations that meet the torques with the scapula "
             "pressed on the thorax need a compressive force between the clavicle and the coracoid";
  }
  if (so.stability) return dislocation(model, so);
  return "the torques are within reach, but not with the inequalities";
}

std::string describe_girdle(const Model& model, const StaticOptimisation& so) {
  if (!so.girdle) return "";
  const GirdleEquilibrium& g = *so.girdle_equilibrium;
  const std::string free =
      g.free_coordinate < 0 ? "SC" : "SC (but about " + model.coordinates[g.free_coordinate].name + ", which the joint carries)";
  return "girdle in equilibrium: " + free +
         " and AC balanced about every axis, the thorax pressing on the scapula at TS and AI" +
         (g.conoid ? " and the conoid ligament pulling it to the clavicle" : "") + " (their forces from the " +
         pivot_names(model, g) + " balance); --seven-axes for the seed's problem";
}

std::string describe_stability(const Model& model, const StaticOptimisation& so) {
  if (!so.stability) return "";
  char text[240];
  std::snprintf(text, sizeof text,
                "glenohumeral stability: on (GH force inside a %d-sided cone inscribed in the %.2f x %.2f deg "
                "glenoid ellipse, %.2f deg short of it at most; --no-stability for none)",
                glenoid_polygon_sides, model.glenoid.half_angle_y * 180.0 / M_PI,
                model.glenoid.half_angle_z * 180.0 / M_PI,
                polygon_angular_error(model.glenoid, glenoid_polygon_sides) * 180.0 / M_PI);
  return text;
}

}  // namespace sinew
