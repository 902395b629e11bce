#pragma once
// Static optimisation of muscle activations (SPEC §4, seed eqs. 3.11-3.14) for any of the
// costs of problem.hpp. Made once for a size; solve() warm-starts from the previous call, so
// a frame loop or a batch loop re-solves a slowly changing problem in a step or two.
// Every solve allocates nothing after construction, except the rare one that falls back on IPOPT
// (ActivationSolverSettings::interior_point_fallback), and beyond the dual's exponent limit
// those that need the working set over the rows or the block split (solve_by_blocks).
//
// Every status is checked after solving, in the problem's own units (certificates.hpp):
// optimal only when the torques are met, the bounds hold and the KKT conditions (or the LP
// duality gap) check out; infeasible only with a verified Farkas ray; otherwise not_converged
// with the reason in the solution.
#include <string>

#include <Eigen/Core>

#include "sinew/optimisation/barrier_method.hpp"
#include "sinew/optimisation/certificates.hpp"
#include "sinew/optimisation/dense_lp.hpp"
#include "sinew/optimisation/dual_newton.hpp"
#include "sinew/optimisation/primal_newton.hpp"
#include "sinew/optimisation/problem.hpp"

namespace sinew {

// The Σ (κ_i a_i)^p form of a smooth cost (every cost but min_max):
//   cost = exp(log_scale) Σ (κ_i a_i)^p,  max κ = 1
// (the stress weights (F_max/PCSA)^n reach 1e600 for n = 100, hence the logarithm). κ is the
// activation scaling that makes the cost unweighted; it must have problem-size capacity.
// Returns false for min_max.
bool power_form(const ActivationProblem& problem, Eigen::VectorXd& kappa, double& p,
                double& log_scale);

// The problem's own cost at a (inf where it exceeds the double range).
double objective(const ActivationProblem& problem, const Eigen::VectorXd& a);

// Empty if the problem is well formed; otherwise "field: what is wrong".
std::string validate(const ActivationProblem& problem);

struct ActivationSolverSettings {
  // An axis of an infeasible request "cannot be met" where the nearest torque misses by more
  // than this, relative to the torque scale max_j (|τ_j| + Σ_i |A_ji| a_i).
  double failing_axis_tolerance = 1e-6;
  // Exponents up to this are solved on the dual (fast, warm-started); above it, or when the
  // dual's answer fails its check, by the barrier method (barrier_method.hpp).
  double dual_exponent_limit = 3.0;
  // With inequalities: where the dual Newton method stalls, IPOPT (interior_point.hpp), which
  // allocates and takes milliseconds; false leaves such requests not_converged.
  bool interior_point_fallback = true;
  // Without inequalities, where the barrier method and its finish fail (large p): the primal
  // active-set method along exponents rising from 2 (solve_by_continuation); false skips it.
  bool exponent_continuation = true;
  ClaimTolerances tolerances;
};

class ActivationSolver {
 public:
  // inequalities: the number of rows of G a <= g the problems carry (0: none; a problem must
  // have either none or exactly this many).
  ActivationSolver(int axes, int muscles, int inequalities = 0);

  // Solves (sizes must match the constructor's). Infeasible requests come back with status
  // infeasible, the failing axes, the nearest achievable torques and, in activations, the
  // box activations that produce them: never a solution.
  const ActivationSolution& solve(const ActivationProblem& problem);
  const ActivationSolution& solution() const { return solution_; }
  void reset_warm_start() { warm_exponent_ = stable_warm_exponent_ = 0.0; }

  DualNewtonSettings& newton_settings() { return newton_.settings; }
  BarrierMethod& barrier_method() { return barrier_; }
  PrimalNewton& primal_method() { return primal_; }
  ActivationSolverSettings settings;

 private:
  // A request that a = 0 meets (no torque asked, every inequality met at a = 0): a = 0, the
  // least value of every power cost, checked as any answer. The warm start is left as it was.
  bool solve_at_rest(const ActivationProblem& problem, double p, double log_scale);
  void solve_power(const ActivationProblem& problem, double p, double log_scale);
  bool solve_primal(const ActivationProblem& problem, double p, double log_scale);
  void solve_barrier(const ActivationProblem& problem, double p, double log_scale);
  // Where the barrier and its finish fail: the primal method along exponents rising from 2.
  bool solve_by_continuation(const ActivationProblem& problem, double p, double log_scale);
  // Beyond the dual's limit, where the barrier method's point fails its check (before the
  // finish and the continuation above): the muscles acting only about rows of negligible
  // multipliers solved apart, at their own scale, after the others.
  bool solve_by_blocks(const ActivationProblem& problem, double p, double log_scale);
  // From a coarse answer (solution_.activations, nu_ of the last solve_primal): the block of the
  // rows of weight at most `weight` of the largest split off, solved, joined and checked.
  bool split_block(const ActivationProblem& problem, double p, double log_scale, double weight);
  // From an unfinished barrier point (y_, mu_): the primal method on the faces it suggests.
  bool cross_over(const ActivationProblem& problem, double p, double log_scale);
  // The LP criteria; with G a <= g its rows join the LP with slack columns (as phase 1 below).
  void solve_linear(const ActivationProblem& problem, double log_scale);
  void solve_min_max(const ActivationProblem& problem);
  // The upper bound W_k of the slack r_k of G_k a + r_k = g_k in the LPs: more slack than any
  // box activation leaves (|g_k| + Σ_i |G_ki| + 1), so adding r changes no answer.
  static double slack_capacity(const ActivationProblem& problem, Eigen::Index k);
  void slack_system(const ActivationProblem& problem);
  // [A; G] stacked and scaled (columns by κ, rows equilibrated), h_ = κ upper_.
  void stack_rows(const ActivationProblem& problem);
  // M = diag(row) A diag(1/κ), b = row τ, h = κ upper: the dual's and primal's scaled units.
  void scale(const ActivationProblem& problem, const Eigen::VectorXd& upper);
  // Checks a power-cost answer (activations set) against multipliers ν of Σ (κ a / β)^p.
  bool check_power(const ActivationProblem& problem, double p, double log_scale, double beta);
  // Decides an unsolved request: infeasible if a Farkas ray (the nearest-torque residual, or
  // the solver's own ray) checks out, else not_converged with `why` in the reason.
  void report_unsolved(const ActivationProblem& problem, const char* why, const Eigen::VectorXd* ray);
  void set_reason(const char* format, ...);
  // With G a <= g (activation_solver_inequalities.cpp): the dual method over the stacked rows
  // [A; G], the inequality multipliers kept of one sign, for power costs with p up to
  // dual_exponent_limit; beyond it the Σ a² answer, finished at p on its binding rows.
  void solve_with_inequalities(const ActivationProblem& problem, double p, double log_scale);
  // nu: stacked_nu_, the multipliers of Σ (κ a / β)^p.
  bool check_with_inequalities(const ActivationProblem& problem, double p, double log_scale, double beta = 1.0);
  // From an approximate answer (scaled units y, stacked multipliers mu): the working set over the
  // rows (row_working_set.hpp), then the check.
  bool finish_on_rows(const ActivationProblem& problem, double p, double log_scale, const Eigen::VectorXd& y,
                      const Eigen::VectorXd& mu);
  bool solve_interior_point(const ActivationProblem& problem, double p, double log_scale);
  // Proven infeasible with the inequalities: infeasible with inequalities_unmet if the torques
  // alone are within reach, else as report_unsolved.
  void rows_infeasible(const ActivationProblem& problem);
  // The verified Farkas margin of the request with its inequalities by an LP's phase 1 (0 when
  // the LP finds it feasible or cannot prove otherwise).
  double feasibility_margin(const ActivationProblem& problem);

  int axes_, muscles_;
  DualNewton newton_;
  PrimalNewton primal_;
  BarrierMethod barrier_;
  DenseLp linear_lp_;   // Σ κ a (p = 1); rows: A a = τ, G a + r = g; cols: a, r
  DenseLp min_max_lp_;  // rows: A a = τ, w_i a_i - t + s_i = 0, G a + r = g; cols: a, t, s, r
  // [A 0; G I] [a; r] = [τ; g], 0 <= a <= upper_, 0 <= r <= W (slack_system): the rows with
  // slack columns, for the linear cost's LP and the phase 1 of feasibility_margin.
  Eigen::MatrixXd slack_e_;
  Eigen::VectorXd slack_b_, slack_lower_, slack_upper_;
  Eigen::VectorXd linear_c_, linear_duals_;
  Eigen::MatrixXd min_max_e_, scaled_;
  Eigen::VectorXd min_max_b_, min_max_duals_, min_max_c_, min_max_lower_, min_max_upper_;
  Eigen::VectorXd kappa_, row_, b_, h_, y_, torque_units_, mu_, nu_, ray_, residual_;
  Eigen::VectorXd ones_, zeros_, upper_, nearest_a_, shrunk_b_, shrunk_h_, barrier_point_;
  const Eigen::MatrixXd* matrix_ = nullptr;  // M: the problem's A or scaled_
  double warm_exponent_ = 0.0;  // the exponent nu_ belongs to (0: no warm start)
  PrimalStatus last_primal_ = PrimalStatus::stalled;  // of solve_primal's last call, and its β
  double last_primal_beta_ = 1.0;
  Eigen::VectorXd block_rows_;  // [axes] the rows' weights in solve_by_blocks
  // With inequalities: [A; G] in the problem's units and scaled, their right-hand sides, row
  // factors, multipliers (ν of the stacked rows, problem units), and their warm start.
  int inequalities_;
  DualNewton stable_newton_;
  Eigen::MatrixXd stacked_, stacked_scaled_;
  Eigen::VectorXd stacked_rhs_, stacked_b_, stacked_row_, stacked_units_, stacked_mu_, stacked_nu_;
  Eigen::VectorXd interior_mu_, interior_y_;  // the interior point's answer while it is polished
  Eigen::VectorXd shrunk_stacked_b_;
  // Zero multipliers for solve_at_rest's check, swapped with nu_ or stacked_nu_ while it runs.
  Eigen::VectorXd rest_nu_, rest_stacked_nu_;
  // Phase 1 on the slack system (feasibility_margin): no cost.
  DenseLp feasibility_lp_;
  Eigen::VectorXd feasibility_c_;
  double stable_warm_exponent_ = 0.0;
  ActivationSolution solution_;
};

}  // namespace sinew
