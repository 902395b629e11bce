#pragma once
// Dual active-set Newton method for the separable power-cost problem in scaled units
//
//   min Σ y_i^p   s.t.  M y = b,  0 <= y_i <= h_i        (p > 1)
//
// (the caller scales: y = κ a with κ_i^p the cost weights, rows of M equilibrated; see
// activation_solver.cpp). It covers Σ a² (seed eqs. 3.11-3.14), Σ a^p and muscle stress
// (Crowninshield & Brand 1981). Minimising the Lagrangian over the box separates per muscle, so
// the dual is a smooth concave function of the axis multipliers μ alone (~7 unknowns):
//   s = Mᵀμ,  y_i(s_i) = clamp((s_i / p)^(1/(p-1)), 0, h_i),
//   g(μ) = Σ (y_i^p - s_i y_i) + μᵀb,  ∇g = b - M y,  ∇²g = -M D Mᵀ,
// D_i = dy_i/ds_i (zero for muscles at a bound). A Newton step with the active set fixed
// solves the reduced KKT system; an Armijo line search on g makes it global. For p = 2 the
// dual is piecewise quadratic and, once the active set is right, one step is exact. The
// previous μ is the warm start, i.e. the previous active set.
//
// Its limit: y_i(s_i) has relative sensitivity 1/((p-1) s_i), so a muscle whose s_i is small
// next to |M_i||μ| is known only to ε |M_i||μ| / ((p-1) s_i). For p <= 2 that error shrinks with
// y_i; for p > 2 it grows as y_i^(2-p), and for large p the activations of all but the
// strongest-loaded muscles are not representable through μ (primal_newton.hpp takes over).
//
// Infeasibility: by weak duality g(μ) <= f(y*) <= Σ h_i^p for any feasible problem, so a dual
// value above that bound says that no box activation meets b; μ is then a Farkas ray, which the
// caller verifies in the problem's own units. All work arrays are sized at construction;
// solving allocates nothing.
#include <vector>

#include <Eigen/Cholesky>
#include <Eigen/Core>

namespace sinew {

enum class DualStatus {
  converged,   // torques met to settings.tolerance (relative, as ClaimTolerances::torque)
  infeasible,  // dual value above the feasible bound: μ is a candidate Farkas ray
  stalled,     // iteration limit or no further progress: the caller checks what it has
};

struct DualNewtonSettings {
  int max_iterations = 100;
  // Stop when |M y - b|_inf <= tolerance max_j (|b_j| + Σ_i |M_ji| y_i): far inside the 1e-9
  // of the claim check, a few hundred roundings of a 35-term sum.
  double tolerance = 1e-13;
};

class DualNewton {
 public:
  DualNewton(int rows, int cols);

  // mu: warm start on entry (cold start if !warm), multipliers on exit; y: activations.
  DualStatus solve(const Eigen::MatrixXd& M, const Eigen::VectorXd& b, double p,
                   const Eigen::VectorXd& h, bool warm, Eigen::VectorXd& mu, Eigen::VectorXd& y);

  // General inequalities: the rows of M from `equalities` on are M_k y <= b_k. Their
  // multipliers are kept <= 0 (the Lagrangian is Σ y^p - μᵀ(M y - b), so μ_k <= 0 prices an
  // inequality), and the dual becomes a concave maximisation over that orthant: the Newton step
  // is taken over the equality rows and the inequality rows that are binding (μ_k < 0, or
  // μ_k = 0 with M_k y > b_k), the others held at 0, and the line search projects onto the
  // orthant (Bertsekas 1982, projected Newton). The warm start carries the binding set.
  // Call before solve(); the default (all rows) is the equality-only problem.
  void set_equality_rows(Eigen::Index equalities) { equalities_ = equalities; }

  // Nearest achievable torques: a of min |A a - τ|²/2 + δ|a/c|²/2 over the box, with c the
  // columns' norms (column scaling: the metric stays N·m) and δ a 1e-9 tie-break, by a primal
  // active set on the bounds. a: start on entry (e.g. the failed solve's activations),
  // minimiser on exit. Returns converged or stalled.
  DualStatus nearest(const Eigen::MatrixXd& A, const Eigen::VectorXd& tau,
                     const Eigen::VectorXd& upper, Eigen::VectorXd& a);

  int iterations() const { return iterations_; }
  DualNewtonSettings settings;
  // [rows] or null: N·m per unit of each scaled row, so that the stopping test weighs the
  // rows as the claim check does in the problem's units (not as the equilibrated rows).
  const Eigen::VectorXd* torque_units = nullptr;

 private:
  // y, D and g at μ.
  double evaluate(const Eigen::MatrixXd& M, const Eigen::VectorXd& b, double p,
                  const Eigen::VectorXd& h, const Eigen::VectorXd& mu, Eigen::VectorXd& y);
  // grad_ = b - M y and whether every axis meets the tolerance.
  bool residual(const Eigen::MatrixXd& M, const Eigen::VectorXd& b, const Eigen::VectorXd& y,
                const Eigen::VectorXd& mu);
  // |r|² without the slack of the inequality rows that μ holds at 0.
  double projected_norm2(const Eigen::VectorXd& r, const Eigen::VectorXd& mu) const;
  void cold_start(const Eigen::MatrixXd& M, const Eigen::VectorXd& b, Eigen::VectorXd& mu);
  DualStatus iterate(const Eigen::MatrixXd& M, const Eigen::VectorXd& b, double p,
                     const Eigen::VectorXd& h, Eigen::VectorXd& mu, Eigen::VectorXd& y);

  Eigen::VectorXd s_, d_, trial_mu_, trial_y_, grad_, step_, residual_trial_, column_scale_;
  Eigen::MatrixXd hessian_, scaled_;
  Eigen::LDLT<Eigen::MatrixXd> ldlt_;
  // With inequalities: the Newton step over the rows in play (into step_), and its workspace:
  // those rows of M, their gradient, their indices, and one factorisation per system size
  // (so that none reallocates).
  void inequality_step(const Eigen::MatrixXd& M, const Eigen::VectorXd& mu);
  Eigen::MatrixXd compact_;
  Eigen::VectorXd compact_rhs_;
  std::vector<int> in_play_;
  std::vector<Eigen::LDLT<Eigen::MatrixXd>> sized_ldlt_;
  double strength_ = 0.0;  // max_j units_j (|b_j| + Σ_i |M_ji| h_i) of the current solve
  Eigen::Index equalities_ = Eigen::Index(1) << 40;  // rows before the inequality rows
  // Projects μ onto the inequality rows' orthant (μ_k <= 0).
  void project(Eigen::VectorXd& mu) const;
  // Row k is an inequality held at μ_k = 0 this step (slack: M_k y <= b_k).
  bool held(Eigen::Index k, const Eigen::VectorXd& mu) const {
    return k >= equalities_ && mu[k] >= -release_margin_ && grad_[k] >= 0.0;
  }
  double release_margin_ = 0.0;  // ε of the ε-active rows, this step (inequality_step)
  int iterations_ = 0;
};

}  // namespace sinew
