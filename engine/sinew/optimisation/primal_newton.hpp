#pragma once
// Primal active-set Newton method for the power cost (any p > 1; the method of choice for
// p > 2), in the scaled units of dual_newton.hpp:
//
//   min Σ y_i^p   s.t.  M y = b,  0 <= y_i <= h_i,
//
// started from the dual's answer (the Σ y² optimum for p > 2). Why primal: the dual map
// y(s) = (s/p)^(1/(p-1)) cannot represent muscles with small s (dual_newton.hpp: for p > 2
// the lightly loaded muscles; for any p a muscle whose tiny activation carries a huge moment
// arm), while here y is the unknown itself. A start that misses the torques is corrected by
// the Newton steps (their right-hand side carries b - M y). Each step solves the Newton KKT system of the current face (free
// muscles F, the others at a bound) in full, [H_F  -M_Fᵀ; M_F  0] [d; μ] = [-∇f_F; b - M y],
// by LU: H_i = p(p-1) y_i^(p-2) vanishes for the lightly loaded muscles, which leaves the
// system well posed (they act as an LP basis would) where the Schur complement M H⁻¹ Mᵀ would
// not be. Along d the cost is minimised exactly (a 1-D convex root find), which matters for
// large p: the Newton model of y^p under-estimates how far the largest activation may fall
// (its step is y/(p-1)), so unit steps would crawl. A bound hit fixes the muscle; on a face
// whose stationarity holds, the bound muscle whose multiplier has the wrong sign is released
// (as in any primal active-set method; Nocedal & Wright 2006, §16.5). The cost falls
// monotonically. Workspace sized at construction; solving allocates nothing.
#include <vector>

#include <Eigen/Core>
#include <Eigen/LU>

namespace sinew {

enum class PrimalStatus {
  converged,  // stationary on the face, bound multipliers of the right sign
  stalled,    // iteration limit or no progress
};

class PrimalNewton {
 public:
  PrimalNewton(int rows, int cols);

  // y: start on entry (clamped into the box; ideally M y = b), minimiser on exit;
  // mu: multipliers of M y = b on exit.
  PrimalStatus solve(const Eigen::MatrixXd& M, const Eigen::VectorXd& b, double p,
                     const Eigen::VectorXd& h, Eigen::VectorXd& y, Eigen::VectorXd& mu);

  int iterations() const { return iterations_; }
  int max_iterations = 400;
  // false: stay on the start's face (bounds are still added when a step hits one); the caller
  // checks the signs of the bound multipliers itself.
  bool release_bounds = true;
  // c > 0: a free muscle's curvature floor is at most c (|∇f_i| + Σ_j |M_ji μ_j|) / y_i, i.e.
  // relative to its own terms of stationarity, not only to the face's largest curvature
  // (the step of a muscle whose reduced cost is its whole scale is then at most y_i / c).
  // 0: the face-wide floor alone.
  double own_scale_floor = 0.0;
  // true: the torque-restoring part of each step is taken whole and only the descent part is
  // line-searched (where that keeps the box), instead of the line search scaling both.
  bool separate_torque_step = false;
  // c > 0: each muscle's stationarity (and the sign of a bound muscle's multiplier) is judged
  // relative to at least c times the largest muscle's terms of stationarity, not to its own
  // alone: a block of muscles whose terms are all far below the others' (acting only about axes
  // whose multipliers are negligible) is then left unresolved, to be solved apart at its own
  // scale (ActivationSolver::solve_by_blocks). 0: every muscle to its own scale.
  double stationarity_floor = 0.0;
  // [rows] or null: N·m per unit of each scaled row (as DualNewton::torque_units).
  const Eigen::VectorXd* torque_units = nullptr;

 private:
  // The α in [0, alpha_max] minimising Σ_F (y + α d)^p.
  double line_search(double p, const Eigen::VectorXd& y, double alpha_max) const;
  double slope(double p, const Eigen::VectorXd& y, double alpha) const;  // d/dα of the cost

  Eigen::MatrixXd kkt_;
  Eigen::PartialPivLU<Eigen::MatrixXd> lu_;
  Eigen::VectorXd rhs_, solution_, gradient_, hessian_, direction_, residual_, torque_scale_;
  Eigen::VectorXd unit_;  // [cols + rows] the diagonal scaling of the KKT system
  Eigen::VectorXd refinement_, correction_, torque_step_;
  std::vector<signed char> bound_;  // -1 at 0, +1 at h, 0 free
  int iterations_ = 0;
};

}  // namespace sinew
