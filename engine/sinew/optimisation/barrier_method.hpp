#pragma once
// Log-barrier interior-point method for the power cost, any p > 1, in the scaled units of
// dual_newton.hpp:
//
//   min Σ y_i^p   s.t.  M y = b,  0 <= y_i <= h_i.
//
// Why: for p > 3 the dual cannot represent the answer (dual_newton.hpp: a muscle at half the
// largest activation has s_i = 2^-(p-1) s_max, far below the rounding of Mᵀμ for p = 100), and
// an active-set method on y must guess which muscles sit at a bound. The barrier method needs
// no guess: every muscle stays strictly inside its box, and the bounds enter as
//   φ_τ(y) = Σ [y_i^p / p - τ log y_i - τ log(h_i - y_i)]
// (Fiacco & McCormick 1968; Boyd & Vandenberghe 2004, §11.3), minimised over M y = b for a
// falling sequence of τ. φ_τ is strictly convex with bounded sublevel sets, so Newton's method
// with a line search converges on it from any strictly interior point (B&V §9.5, §10.2): the
// method is globally convergent by construction, for every p. Two choices make it work for
// large p, where y^p is far from its quadratic model (its Newton step on a muscle is
// y/(p-1), i.e. a crawl):
//   - the line search is exact along the Newton direction (a bracketed root of the convex
//     φ_τ'(α), which may lie far beyond α = 1), not Armijo backtracking from α = 1;
//   - units in which the largest activation is about 1 (y = β x): x^p neither over- nor
//     underflows, and τ is relative to the cost's own scale.
// Each Newton step solves the equality-constrained system by its Schur complement
// (M D⁻¹ Mᵀ) Δμ = ..., D = ∇²φ_τ diagonal and positive, an axes x axes LDLT. The answer is
// accepted when the relative KKT complementarity of certificates.hpp (and the torques) hold
// to face_tolerance in these units; the caller then checks the claim in the problem's own.
// Needs a strictly interior start with M y ≈ b (a residual is corrected by the Newton steps).
// All work arrays are sized at construction; solving allocates nothing.
#include <vector>

#include <Eigen/Core>

namespace sinew {

enum class BarrierStatus {
  converged,  // torques and relative KKT complementarity within tolerance
  stalled,    // iteration limit, or no progress (the caller checks what it has)
};

class BarrierMethod {
 public:
  BarrierMethod(int rows, int cols);

  // y: strictly interior start on entry (0 < y < h), minimiser on exit. mu: on exit the
  // multipliers of M y = b for the normalised cost Σ (y / beta())^p.
  BarrierStatus solve(const Eigen::MatrixXd& M, const Eigen::VectorXd& b, double p,
                      const Eigen::VectorXd& h, Eigen::VectorXd& y, Eigen::VectorXd& mu);

  int iterations() const { return iterations_; }
  double beta() const { return beta_; }  // the unit of y the cost was normalised by
  int max_iterations = 400;
  // Converged when every muscle's relative complementarity and every axis's relative torque
  // residual is below this: well inside the 1e-9 of the claim check.
  double tolerance = 1e-11;
  // [rows] or null: N·m per unit of each scaled row (as DualNewton::torque_units).
  const Eigen::VectorXd* torque_units = nullptr;

 private:
  // ∇φ_τ, D = ∇²φ_τ and the cost gradient at x.
  void derivatives(double p, double tau);
  // d/dα φ_τ(x + α d) (+inf outside the box).
  double slope(double p, double tau, double alpha) const;
  double line_search(double p, double tau, double slope0, double alpha_max) const;
  // LU of the Newton system with the stiff muscles eliminated (column_ = D⁻¹ for those, 0 for
  // the flat ones listed in flat_).
  void factorise(const Eigen::MatrixXd& M, double p);
  void newton_step(const Eigen::MatrixXd& M, const Eigen::VectorXd& r, bool gradient, Eigen::VectorXd& mu,
                   Eigen::VectorXd& d);
  void lu_solve(Eigen::Index k);  // solution_.head(k) in place
  double complementarity_scale(const Eigen::MatrixXd& M, const Eigen::VectorXd& mu) const;
  // d = D⁻¹ (Mᵀμ - ∇φ_τ) (gradient) or D⁻¹ Mᵀμ.
  void direction(const Eigen::MatrixXd& M, const Eigen::VectorXd& mu, bool gradient, Eigen::VectorXd& d) const;
  // Torque residual r = c - M x relative to the torques in play (and r written).
  double torque_error(const Eigen::MatrixXd& M);
  // Relative complementarity with z = x^(p-1) - Mᵀμ.
  double kkt_error(const Eigen::MatrixXd& M, const Eigen::VectorXd& mu) const;

  Eigen::VectorXd x_, u_, c_, gradient_, barrier_gradient_, curvature_, direction_, correction_;
  Eigen::VectorXd lower_z_, upper_z_;  // [cols] bound multipliers of the primal-dual curvature
  Eigen::VectorXd residual_, dual_r_, rhs_, dual_, in_play_, column_, correction_step_;
  Eigen::MatrixXd system_;   // [(rows + cols)²] capacity of the reduced Newton system
  Eigen::VectorXd solution_;  // [rows + cols]
  std::vector<int> pivots_, flat_;
  Eigen::Index flats_ = 0;
  double beta_ = 1.0;
  int iterations_ = 0;
};

}  // namespace sinew
