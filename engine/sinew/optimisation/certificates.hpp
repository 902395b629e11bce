#pragma once
// The checks behind every solver status, made after solving in the problem's own units
// (N·m, activations), whatever scaling or method the solver used inside. A status is claimed
// only when its check passes (docs/optimisation.md, "What a status claims").
#include <Eigen/Core>

namespace sinew {

struct ClaimTolerances {
  // optimal: |A a - τ|_j <= torque · max_k (|τ_k| + Σ_i |A_ki| a_i) on every axis: relative to
  // the torques in play (what rounding A a can resolve), not to the muscles' strength.
  double torque = 1e-9;
  // optimal, power costs: relative complementarity of the KKT conditions (power_kkt_error).
  double kkt = 1e-9;
  // optimal, linear programmes: duality gap relative to the objective's spread over the box (lp_gap).
  double gap = 1e-9;
  // infeasible: the Farkas margin must exceed this fraction of its own rounding scale, a
  // few hundred times the worst-case rounding of a 35-term sum (farkas_margin).
  double farkas = 1e-12;
};

// |E x - b|_inf / max_j (|b_j| + Σ_k |E_jk x_k|) (0 where both are 0): the residual relative
// to the sizes of the terms that meet in the rows. Writes E x - b into residual.
double relative_residual(const Eigen::Ref<const Eigen::MatrixXd>& E,
                         const Eigen::Ref<const Eigen::VectorXd>& b,
                         const Eigen::Ref<const Eigen::VectorXd>& x,
                         Eigen::Ref<Eigen::VectorXd> residual);

// Largest bound violation max(l - x, x - u, 0) relative to max(1, |bound|).
double bound_violation(const Eigen::Ref<const Eigen::VectorXd>& x,
                       const Eigen::Ref<const Eigen::VectorXd>& lower,
                       const Eigen::Ref<const Eigen::VectorXd>& upper);

// KKT conditions of min Σ (κ_i a_i / β)^p (p >= 1; any positive multiple of the cost has the
// same ones) s.t. A a = τ, 0 <= a <= u, at (a, ν). With z = ∇f - Aᵀν split into bound
// multipliers μ_lower = max(z, 0), μ_upper = max(-z, 0), stationarity and dual feasibility hold
// by construction; returns the complementarity max_i max(μ_lower a_i, μ_upper (u_i - a_i)),
// each relative to (|∇f_i| + Σ_j |A_ji ν_j|) u_i.
double power_kkt_error(const Eigen::MatrixXd& A, const Eigen::VectorXd& kappa, double p,
                       double beta, const Eigen::VectorXd& upper, const Eigen::VectorXd& a,
                       const Eigen::VectorXd& nu);

// Farkas certificate that no l <= x <= u has E x = b: for any y,
//   F(y) = yᵀb - Σ_k max(l_k (Eᵀy)_k, u_k (Eᵀy)_k) > 0
// proves it (every reachable E x has yᵀE x <= yᵀb - F). Returns F(y) divided by its rounding
// scale Σ_j |y_j b_j| + Σ_k |x̄_k| Σ_j |E_jk y_j| (x̄_k the bound attaining the max), so
// > tolerance means proven.
double farkas_margin(const Eigen::Ref<const Eigen::MatrixXd>& E,
                     const Eigen::Ref<const Eigen::VectorXd>& b,
                     const Eigen::Ref<const Eigen::VectorXd>& lower,
                     const Eigen::Ref<const Eigen::VectorXd>& upper,
                     const Eigen::Ref<const Eigen::VectorXd>& y);

// Inequalities G a <= g with multipliers λ >= 0 at a: the largest violation of a row, relative
// to |g_k| + Σ_i |G_ki a_i| (what rounding the row can resolve), or to max_i |G_ki| · max_i a_i
// where that is larger (the row's strongest muscle working at the answer's largest activation:
// a row whose muscles are all at the rounding level of the others, e.g. the scapula's when the
// forearm alone is asked for a torque, is judged by what it would carry, not by its own noise);
// and the largest complementarity λ_k (g_k - G_k a), relative to λ_k times the same scale.
struct InequalityCheck {
  double violation = 0.0;
  double complementarity = 0.0;
};
InequalityCheck inequality_check(const Eigen::Ref<const Eigen::MatrixXd>& G,
                                 const Eigen::Ref<const Eigen::VectorXd>& g,
                                 const Eigen::Ref<const Eigen::VectorXd>& a,
                                 const Eigen::Ref<const Eigen::VectorXd>& lambda);

struct LpGap {
  double relative = 0.0;    // (cᵀx - bound) / Σ_k |c_k| (u_k - l_k): of the objective's spread
                            // over the box
  double dual_bound = 0.0;  // bᵀy + Σ_k min(l_k d_k, u_k d_k), d = c - Eᵀy: <= the LP optimum
};
// Weak duality of min cᵀx s.t. E x = b, l <= x <= u (finite bounds): for any y the bound above
// is a lower bound on the optimum, so a small gap proves x optimal to that accuracy.
LpGap lp_gap(const Eigen::Ref<const Eigen::MatrixXd>& E, const Eigen::Ref<const Eigen::VectorXd>& b,
             const Eigen::Ref<const Eigen::VectorXd>& c, const Eigen::Ref<const Eigen::VectorXd>& lower,
             const Eigen::Ref<const Eigen::VectorXd>& upper, const Eigen::Ref<const Eigen::VectorXd>& x,
             const Eigen::Ref<const Eigen::VectorXd>& y);

}  // namespace sinew
