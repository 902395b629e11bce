#pragma once
// Static optimisation of one evaluated posture (SPEC §4, §10), as `sinew pose`, `sinew run` and
// the library's users do it: the constrained axes, the girdle in equilibrium with the thorax
// contact (loads/girdle_equilibrium.hpp) and glenohumeral stability (loads/glenoid_stability.hpp)
// where the model has them and the criterion allows, assembled into one activation problem and
// solved. Made once per model and settings; solving allocates nothing, and warm-starts from the
// previous solve.
//
//   StaticOptimisation so = make_static_optimisation(model, data, settings);  // data evaluated
//   static_torques(model, data, hand, weights, torques);
//   const ActivationSolution& s = solve_static_optimisation(model, data, torques, hand, weights, so);
//   compute_joint_reactions(model, data, tensions, hand, weights, reactions, thorax_contact(so, s));
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "sinew/loads/girdle_equilibrium.hpp"
#include "sinew/loads/glenoid_stability.hpp"
#include "sinew/loads/static_torques.hpp"
#include "sinew/model/data.hpp"
#include "sinew/model/model.hpp"
#include "sinew/optimisation/activation_solver.hpp"
#include "sinew/optimisation/problem.hpp"

namespace sinew {

struct StaticOptimisationSettings {
  Cost cost = Cost::sum_squares;
  double exponent = 2.0;                // p of sum_power, n of stress
  std::vector<int> axes;                // explicit constrained axes (no girdle equilibrium then);
                                        // empty: the girdle's rows, or the seed's axes
  bool girdle = true;                   // the girdle in equilibrium, where the model has the contact
  bool conoid = true;                   // with it, the conoid ligament's tension a support, where the
                                        // model has the ligament: SC and AC then balanced about every axis
  bool balance_sc_y = false;            // with it but without the ligament, SC.y (the clavicle's
                                        // protraction, which the seed's problem leaves free) balanced too
  bool stability = true;                // glenohumeral stability, where the model has a glenoid
};

// How a client names the girdle's options in its messages (the command line: "--seven-axes",
// "--axes", "--balance-sc-y", "--no-conoid"; Python: "seven_axes", ..., "conoid"), and where they came from.
struct GirdleOptionNames {
  std::string source;  // InputError's file ("" for the command line, "solve()" ...)
  std::string seven_axes, axes, balance_sc_y, no_conoid;
};

// Whether the girdle is balanced for these options on this model: where it has the contact,
// unless the seed's axes or other axes are asked for. Throws InputError naming the option when
// the options contradict each other (seven axes and axes), change nothing (seven axes on a model
// without the contact; SC.y or leaving out the conoid without the girdle; leaving out the
// conoid on a model without one; SC.y with the ligament held, which balances it already), or
// meet torques from a file, which keep their own axes (`torque_series`). `no_conoid`: the
// ligament, held by default where the model has it, asked to be left out.
bool girdle_balanced(const Model& model, bool seven_axes, bool axes_given, bool balance_sc_y, bool no_conoid,
                     bool torque_series, const GirdleOptionNames& names);

struct StaticOptimisation {
  // What is applied: the settings, as far as the model and the criterion allow.
  bool girdle = false;
  bool stability = false;
  std::vector<int> axes;           // the problem's rows (Model::coordinates indices)
  std::optional<GirdleEquilibrium> girdle_equilibrium;
  std::optional<GlenoidStability> glenoid_stability;
  ActivationProblem problem;
  ActivationSolver solver;
  Eigen::VectorXd requested;       // [axes] N·m, the torques as asked about each axis
  Eigen::VectorXd offsets;         // [axes] N·m, requested − problem.torques (the girdle rows'
                                   // contact share; zero without the girdle)
  ActivationSolution indeterminate;  // returned when the contact forces are not determined
  // Workspace of the lift-off check (inequality_cause).
  ActivationProblem contact_only;
  std::optional<ActivationSolver> contact_only_solver;
};

// Chooses what applies, the axes and the girdle's pivots (at the posture in `data`, evaluated).
StaticOptimisation make_static_optimisation(const Model& model, const Data& data,
                                            const StaticOptimisationSettings& settings);

// Fills the problem for the evaluated posture in `data` and solves it. `torques` [n_coordinates]
// N·m: what the muscles must produce about each coordinate (e.g. static_torques of `hand` and,
// if `weights`, the segment weights, plus any torques asked); `hand` and `weights` name the loads
// the stability rows see. When the thorax contact forces are not determined at this posture the
// result is so.indeterminate (not_converged, with the reason). Allocation-free but for the
// solver's IPOPT fallback, where the dual method stalls (activation_solver.hpp).
const ActivationSolution& solve_static_optimisation(const Model& model, const Data& data,
                                                    const Eigen::VectorXd& torques, const HandLoad& hand,
                                                    bool weights, StaticOptimisation& so);

// After an optimal solve with the girdle in equilibrium: the contact forces and the conoid's
// tension (written into so.girdle_equilibrium->contact), for compute_joint_reactions. Null otherwise.
const ThoraxContact* thorax_contact(StaticOptimisation& so, const ActivationSolution& solution);

// Why an infeasible solve with the torques in reach failed (solution.inequalities_unmet):
// "the scapula would lift off the thorax: ...", "the conoid ligament would have to push: ..." or
// "the humerus would dislocate: ...". Solves the contact rows alone once, and with the
// ligament's row (not allocation-free).
std::string inequality_cause(const Model& model, StaticOptimisation& so, const ActivationSolution& solution);

// One line on how the girdle and the glenohumeral joint entered the solve, or "" where they
// do not apply.
std::string describe_girdle(const Model& model, const StaticOptimisation& so);
std::string describe_stability(const Model& model, const StaticOptimisation& so);

}  // namespace sinew
