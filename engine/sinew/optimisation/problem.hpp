#pragma once
// The static-optimisation problem in the generic form the solvers work on (SPEC §4,
// seed eqs. 3.11-3.14): which activations a (0 <= a <= 1) make the muscles produce the
// requested torques about the constrained joint axes, at least cost. Independent of the
// muscle model: the model fills torque_per_activation, a file or a test can fill it directly.
#include <string>
#include <vector>

#include <Eigen/Core>

namespace sinew {

enum class Cost {
  sum_squares,          // Σ w_i a_i²                              (seed eq. 3.11)
  sum_power,            // Σ w_i a_i^p, p >= 1
  stress,               // Σ w_i (F_i / PCSA_i)^n, F_i = a_i F_max,i (Crowninshield & Brand 1981)
  force_ratio_squared,  // Σ w_i (F_i / F_max,i)²; equal to sum_squares since F_i = a_i F_max,i
  min_max,              // minimise max_i w_i a_i (an LP), ties broken by the least Σ a_i²
};

struct ActivationProblem {
  Eigen::MatrixXd torque_per_activation;  // [axes x muscles] N·m per unit activation
  Eigen::VectorXd torques;                // [axes] N·m, requested
  Eigen::VectorXd max_force;              // [muscles] N, or empty (stress: 600 kPa·PCSA, seed eq. 3.16)
  Eigen::VectorXd pcsa;                   // [muscles] m², or empty (needed by Cost::stress)
  Eigen::VectorXd weights;                // [muscles] >= 0, or empty for all ones
  Cost cost = Cost::sum_squares;
  double exponent = 2.0;                  // p of sum_power, n of stress (3 in C&B 1981)
  // General linear inequalities G a <= g on top of the torques and the bounds (e.g. the
  // glenohumeral stability cone, loads/glenoid_stability.hpp), rows in a unit of the caller's
  // (N for the cone). Empty (0 rows) for none.
  Eigen::MatrixXd inequality_matrix;      // [inequalities x muscles] G
  Eigen::VectorXd inequality_bounds;      // [inequalities] g
};

// Every status is a claim checked after solving in the problem's own units
// (certificates.hpp, docs/optimisation.md "What a status claims").
enum class SolveStatus {
  optimal,        // torques met, bounds hold, KKT conditions (or LP duality gap) checked
  infeasible,     // a Farkas ray proves no 0 <= a <= 1 meets the torques (and the
                  // inequalities): see failing_axes, nearest_torques, inequalities_unmet
  not_converged,  // neither could be checked: see reason; activations are not a solution
};

const char* to_string(SolveStatus status);

// What the checks measured (relative, see ClaimTolerances).
struct SolveCheck {
  double torque = 0.0;      // largest per-axis relative torque residual of the activations
  double bounds = 0.0;      // largest bound violation
  double optimality = 0.0;  // relative KKT complementarity, or LP duality gap
  double farkas = 0.0;      // infeasible: relative margin of the verified Farkas ray
  double inequality = 0.0;  // largest relative violation of G a <= g
};

struct ActivationSolution {
  SolveStatus status = SolveStatus::not_converged;
  Eigen::VectorXd activations;       // [muscles] in [0, 1]; meaningful only when optimal
  Eigen::VectorXd torque_residual;   // [axes] N·m, A a - τ
  Eigen::VectorXd axis_multipliers;  // [axes] λ of A a = τ (cost units per N·m; may over- or
                                     // underflow for extreme exponents, e.g. stress with n = 100)
  // Power costs: the same multipliers for the cost divided by its largest term at the
  // activations, max_i w_i a_i^p (finite for every exponent):
  // axis_multipliers = exp(cost_log_scale) scaled_multipliers.
  Eigen::VectorXd scaled_multipliers;  // [axes]
  double cost_log_scale = 0.0;         // log max_i w_i a_i^p
  double objective = 0.0;            // the chosen cost at the activations (inf where it exceeds
                                     // a double, e.g. stress in Pa^n with n = 100: see log10)
  double objective_log10 = 0.0;      // log10 of objective, finite for every exponent (-inf at 0)
  int iterations = 0;
  Eigen::VectorXd inequality_multipliers;  // [inequalities] >= 0, of G a <= g (cost units per
                                           // unit of g); empty without inequalities
  // infeasible: the torques are within reach of the box (nearest_torques = τ, no failing
  // axes), but not with G a <= g as well; activations are then the Σ a² ones without them.
  bool inequalities_unmet = false;
  std::vector<int> failing_axes;     // infeasible: axes whose nearest torque misses τ
  Eigen::VectorXd nearest_torques;   // [axes] N·m, infeasible: A a of min |A a - τ|² over the box
  std::string reason;                // not_converged: what failed, with the measured numbers
  SolveCheck check;
};

// The feasible torque about one axis with the other axes held at their requested values.
enum class RangeStatus {
  ok,
  others_infeasible,  // no box activation meets the other axes' torques
  not_converged,      // simplex iteration limit, or its answer failed the check
};
const char* to_string(RangeStatus status);

struct AxisRange {
  RangeStatus status = RangeStatus::ok;
  double min = 0.0;  // N·m
  double max = 0.0;  // N·m
};

}  // namespace sinew
