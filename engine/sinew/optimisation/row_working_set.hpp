#pragma once
// The power-cost problem with general inequalities, in the scaled units of dual_newton.hpp,
//
//   min Σ y_i^p   s.t.  M_E y = b_E,  M_I y <= b_I,  0 <= y_i <= h_i,
//
// finished exactly from an approximate answer (an interior point's, or the Σ y² answer for a
// higher exponent) by a working set over the inequality rows: the rows taken as binding are
// held as equalities and the equality-only problem is solved by the methods that are exact on
// it (the dual Newton method for p <= dual_limit, the primal active-set Newton method beyond,
// both deciding the bounds themselves); then the most violated slack row joins the set, or the
// held row whose multiplier has the wrong sign leaves it, and the problem is solved again
// (a primal–dual active-set method on the rows; Nocedal & Wright 2006, §16.5, with the bounds
// left to the inner method). Why: the projected dual Newton method over all rows can stall
// where the piecewise-smooth dual has kinks, and an interior point stops a tolerance short of
// the binding rows, while the claim check asks for exact complementarity. There are few rows
// (~20), so the loop is short. Allocates (it runs in the fallback, after IPOPT).
#include <Eigen/Core>

namespace sinew {

struct RowWorkingSetResult {
  bool converged = false;  // the inner method converged, no slack row violated, signs right
  int iterations = 0;      // inner iterations, all passes
  int passes = 0;          // working sets tried
  // The units of y and mu on exit: y holds the activations (scaled units as on entry), mu the
  // multipliers of min Σ (y/beta)^p s.t. M y/beta = b/beta (as ActivationSolver::solve_primal).
  double beta = 1.0;
};

// equalities: the first rows of M. y: start on entry (read for the binding rows, and the primal
// method's start), answer on exit; mu: multipliers on entry (a row starts in the working set if
// its multiplier is negative or it is met with equality), on exit as RowWorkingSetResult::beta
// says (μ <= 0 on the inequalities). torque_units: as DualNewton::torque_units, or null.
RowWorkingSetResult solve_on_row_working_set(const Eigen::MatrixXd& M, const Eigen::VectorXd& b,
                                             Eigen::Index equalities, double p, const Eigen::VectorXd& h,
                                             double dual_limit, const Eigen::VectorXd* torque_units,
                                             Eigen::VectorXd& y, Eigen::VectorXd& mu);

}  // namespace sinew
