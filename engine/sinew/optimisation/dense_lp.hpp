#pragma once
// A small dense bounded-variable primal simplex for
//
//   min cᵀx  s.t.  E x = b,  l <= x <= u   (all bounds finite, so never unbounded)
//
// sized for static optimisation (a few rows, tens of columns): the feasible ranges of the
// axes and the min/max criterion. Phase 1 starts from one artificial per row. The
// tableau is kept whole (rows x (cols + rows)): at these sizes a dense pivot costs less than
// bookkeeping a factorisation. Workspace sized at construction.
//
// Rows and columns are equilibrated (Ruiz, scaling.hpp) and the cost normalised before the
// simplex runs, and every status is checked afterwards in the caller's units
// (certificates.hpp): optimal only when E x = b holds row by row, the bounds hold and the
// duality gap of (x, y) is small; infeasible only when phase 1's duals form a verified
// Farkas ray. Anything else is not_verified, with the measured numbers in check().
// Solving allocates nothing but in the last resort of a cold solve whose restarts all fail
// their check (COIN-OR CLP, solve()).
#include <Eigen/Core>
#include <vector>

#include "sinew/optimisation/certificates.hpp"

namespace sinew {

enum class LpStatus { optimal, infeasible, iteration_limit, not_verified };
const char* to_string(LpStatus status);

// A simplex basis, to start a later solve of a problem of the same shape from (a warm start):
// the column basic in each row and, for the others, whether they sit at their upper bound.
// Sized by its owner (rows, cols); basis() and solve() only write and read it.
struct LpBasis {
  std::vector<int> basic;      // [rows] column index (< cols: no artificials)
  std::vector<char> at_upper;  // [cols]
  bool valid = false;
};

// What the last solve measured in the caller's units.
struct LpCheck {
  double residual = 0.0;        // relative_residual of E x = b
  double bounds = 0.0;          // bound_violation of x
  double gap = 0.0;             // relative duality gap (optimal) ...
  double dual_bound = 0.0;      // ... and the lower bound on the optimum it proves
  double farkas = 0.0;          // relative Farkas margin of phase 1's duals (infeasible)
};

class DenseLp {
 public:
  DenseLp(int max_rows, int max_cols);

  // E may have fewer rows/cols than the capacity (its first rows()/cols() are used).
  // start: optional hint [cols]; a column starts at its upper bound where start is nearer it.
  // warm: optional basis of an earlier solve of the same shape. Where it is nonsingular and
  // primal feasible for this E, b and bounds, phase 1 is skipped and phase 2 starts there
  // (warm_started()); otherwise the solve starts as without it. Either way the answer is
  // certified as below, so a warm start changes the pivots, not what is claimed. A cold
  // answer that fails its check (a drifted tableau, or cycling to max_iterations) is solved
  // again from its own basis refactored from E, then from the plain bounds (no start), and
  // where those stay unverified by COIN-OR CLP, whose answer is certified the same way (this
  // last resort allocates).
  LpStatus solve(const Eigen::Ref<const Eigen::MatrixXd>& E,
                 const Eigen::Ref<const Eigen::VectorXd>& b,
                 const Eigen::Ref<const Eigen::VectorXd>& c,
                 const Eigen::Ref<const Eigen::VectorXd>& lower,
                 const Eigen::Ref<const Eigen::VectorXd>& upper,
                 const Eigen::VectorXd* start = nullptr, const LpBasis* warm = nullptr);
  // The last solve's final basis (valid = false unless it ended optimal with no artificial
  // basic). `out` must be sized [rows], [cols].
  void basis(LpBasis& out) const;
  bool warm_started() const { return warm_started_; }
  // [cols] the solution in the caller's units.
  Eigen::Ref<const Eigen::VectorXd> x() const { return solution_.head(cols_); }
  double objective() const { return objective_; }
  // [rows] multipliers y of E x = b at the optimum (y = B⁻ᵀ c_B): c - Eᵀy >= 0 at lower
  // bounds; after an infeasible solve, phase 1's (the Farkas ray).
  void duals(Eigen::Ref<Eigen::VectorXd> y) const { y = duals_.head(rows_); }
  const LpCheck& check() const { return check_; }
  int iterations() const { return iterations_; }
  int max_iterations = 5000;
  ClaimTolerances tolerances;
  // true: the next solve keeps the last solve's equilibration. Only for the same E and the same
  // |c| (e.g. the min after the max of one objective); it changes no check, only the units.
  bool keep_scaling = false;

 private:
  // A cold solve that failed its check, solved again (rescue_solve).
  LpStatus rescue_solve(LpStatus status, const Eigen::Ref<const Eigen::MatrixXd>& E,
                        const Eigen::Ref<const Eigen::VectorXd>& b, const Eigen::Ref<const Eigen::VectorXd>& c,
                        const Eigen::Ref<const Eigen::VectorXd>& lower, const Eigen::Ref<const Eigen::VectorXd>& upper,
                        const Eigen::VectorXd* start);
  LpBasis rescue_;    // the failed solve's final basis, refactored from E (capacity: max sizes)
  bool rescuing_ = false;
  // Where the restarts stay unverified too: CLP's answer, certified as the tableau's (allocates).
  LpStatus solve_by_clp(const Eigen::Ref<const Eigen::MatrixXd>& E, const Eigen::Ref<const Eigen::VectorXd>& b,
                        const Eigen::Ref<const Eigen::VectorXd>& c, const Eigen::Ref<const Eigen::VectorXd>& lower,
                        const Eigen::Ref<const Eigen::VectorXd>& upper);
  bool by_clp_ = false;  // the last answer is CLP's (no basis to give)
  LpStatus run();
  // Phase 1's start: nonbasic columns at the bound `high` picks, one artificial per row
  // carrying the residual. Returns the scale of the rows (phase 1's feasibility test).
  template <class High>
  double start_phase_one(const Eigen::Ref<const Eigen::VectorXd>& lower,
                         const Eigen::Ref<const Eigen::VectorXd>& upper, High high);
  // From phase 1's start, the warm basis pivoted in and its basic values computed: true when
  // every row took its column (then every artificial is nonbasic at zero).
  bool pivot_in(const LpBasis& warm);
  // The row of the basic variable furthest beyond a bound (target: that bound), or -1.
  int infeasible_row(double& target) const;
  // From a dual feasible basis, the dual simplex until the basic values are within their
  // bounds: true when they are; false when the basis is not dual feasible or it fails.
  bool dual_repair();
  void phase_two(const Eigen::Ref<const Eigen::VectorXd>& c);  // artificials fixed, costs c
  void pivot(int leave, int enter);  // the tableau's rows only
  void price();   // reduced costs d = c - Tᵀ c_B
  void refine();  // basic values recomputed from the residual of E x = b
  void scaled_duals(Eigen::Ref<Eigen::VectorXd> y, bool phase_one) const;
  // The optimality claim of solution_ and duals_ (the caller's units): E x = b row by row, the
  // bounds, and the duality gap.
  LpStatus verify(const Eigen::Ref<const Eigen::MatrixXd>& E, const Eigen::Ref<const Eigen::VectorXd>& b,
                  const Eigen::Ref<const Eigen::VectorXd>& c, const Eigen::Ref<const Eigen::VectorXd>& lower,
                  const Eigen::Ref<const Eigen::VectorXd>& upper);
  // Unscales x and y and checks the claim in the caller's units.
  LpStatus certify(LpStatus status, const Eigen::Ref<const Eigen::MatrixXd>& E,
                   const Eigen::Ref<const Eigen::VectorXd>& b,
                   const Eigen::Ref<const Eigen::VectorXd>& c,
                   const Eigen::Ref<const Eigen::VectorXd>& lower,
                   const Eigen::Ref<const Eigen::VectorXd>& upper);

  int rows_ = 0, cols_ = 0;
  // [rows x (cols + rows)] B⁻¹ [E  S], S = diag(±1) artificials; row-major: pivots sweep rows
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> tableau_;
  Eigen::MatrixXd e_;          // [rows x cols] scaled copy of E, for refinement
  Eigen::VectorXd b_, sign_, residual_;  // [rows]
  Eigen::VectorXd x_;          // [cols + rows] current values (scaled units)
  Eigen::VectorXd lower_, upper_, cost_, reduced_, reduced_scale_;
  // Scaled units: Ê = diag(row) E diag(col), x = col x̂, c normalised by cost_scale_.
  Eigen::VectorXd row_scale_, col_scale_, solution_, duals_, check_residual_, cost_in_;
  double cost_scale_ = 1.0, cost_factor_ = 1.0;
  LpCheck check_;
  std::vector<int> basis_;     // [rows] column basic in each row
  std::vector<char> is_basic_;
  double objective_ = 0.0;
  int iterations_ = 0;
  bool warm_started_ = false;
  bool optimal_ = false;  // the last solve ended optimal (basis() has a basis to give)
};

}  // namespace sinew
