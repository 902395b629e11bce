#include "sinew/optimisation/primal_newton.hpp"

#include "sinew/optimisation/scaling.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace sinew {

namespace {
// A face is solved when every free muscle's relative complementarity (z = ∇f_i - M_iᵀμ over
// |∇f_i| + Σ_j |M_ji μ_j|, times y_i / h_i where z > 0, (h_i - y_i) / h_i where z < 0) is below
// this and every axis is met to torque_tolerance (as dual_newton.hpp).
constexpr double face_tolerance = 1e-13;
constexpr double torque_tolerance = 1e-13;
// A muscle at a bound is released when its multiplier has the wrong sign by more than this,
// relative as above.
constexpr double release_tolerance = 1e-12;
// Curvature floor relative to the largest on the face (p > 2: a muscle released at y = 0 has
// none); its inverse caps the curvature (p < 2: a muscle at y = 0 has infinite curvature).
constexpr double curvature_floor = 1e-14;
// The constraint rows of the equilibrated KKT matrix (entries <= 1) get this on the diagonal,
// only to keep the LU defined when no free muscle acts about an axis: a row may ask for a
// torque 1e-15 of its strength, and a free muscle may have a vanishing curvature (p > 2,
// y ≈ 0), so anything coarser, or relative to the Schur diagonal Σ M²/H, would bias the step.
constexpr double row_regularisation = 1e-30;
// Newton corrections of the torques alone, without improvement, before the torque rounding
// floor is taken as reached.
constexpr int max_torque_corrections = 3;
// Steps of iterative refinement of each KKT solve.
constexpr int refinement_steps = 2;
// The line search stops when the cost's slope along d is below this fraction of its start.
constexpr double primal_line_search_tolerance = 1e-6;
constexpr int primal_line_search_steps = 100;
}  // namespace

PrimalNewton::PrimalNewton(int rows, int cols)
    : kkt_(rows + cols, rows + cols), lu_(rows + cols), rhs_(rows + cols), solution_(rows + cols),
      gradient_(cols), hessian_(cols), direction_(cols), residual_(rows), torque_scale_(rows),
      unit_(rows + cols), refinement_(rows + cols), correction_(rows + cols), torque_step_(rows + cols),
      bound_(static_cast<std::size_t>(cols)) {}

double PrimalNewton::slope(double p, const Eigen::VectorXd& y, double alpha) const {
  double s = 0.0;
  for (Eigen::Index i = 0; i < y.size(); ++i) {
    if (bound_[static_cast<std::size_t>(i)] != 0 || direction_[i] == 0.0) continue;
    const double t = std::max(y[i] + alpha * direction_[i], 0.0);
    s += p * std::pow(t, p - 1.0) * direction_[i];
  }
  return s;
}

double PrimalNewton::line_search(double p, const Eigen::VectorXd& y, double alpha_max) const {
  const double s0 = slope(p, y, 0.0);
  if (!(s0 < 0.0)) return std::min(1.0, alpha_max);  // not a descent direction: the Newton step
  double lo = 0.0, s_lo = s0, hi = alpha_max;
  if (!std::isfinite(hi)) {  // (h is finite, so only for d = 0 on every bounded side)
    hi = 1.0;
    while (slope(p, y, hi) < 0.0 && hi < 1e30) hi *= 4.0;
  }
  double s_hi = slope(p, y, hi);
  if (s_hi <= 0.0) return hi;  // the cost still falls at the bound: go there
  if (hi > 1.0) {              // the Newton step first: near the solution it is the answer
    const double s1 = slope(p, y, 1.0);
    if (std::abs(s1) <= primal_line_search_tolerance * -s0) return 1.0;
    if (s1 < 0.0) { lo = 1.0; s_lo = s1; } else { hi = 1.0; s_hi = s1; }
  }
  // Illinois regula falsi on the increasing slope (Dowell & Jarratt 1971).
  int side = 0;
  for (int k = 0; k < primal_line_search_steps; ++k) {
    double alpha = (lo * s_hi - hi * s_lo) / (s_hi - s_lo);
    if (!(alpha > lo && alpha < hi)) alpha = 0.5 * (lo + hi);
    const double s = slope(p, y, alpha);
    if (std::abs(s) <= primal_line_search_tolerance * -s0 || hi - lo <= 1e-14 * hi) return alpha;
    if (s < 0.0) {
      lo = alpha;
      s_lo = s;
      if (side == -1) s_hi *= 0.5;
      side = -1;
    } else {
      hi = alpha;
      s_hi = s;
      if (side == 1) s_lo *= 0.5;
      side = 1;
    }
  }
  return 0.5 * (lo + hi);
}

PrimalStatus PrimalNewton::solve(const Eigen::MatrixXd& M, const Eigen::VectorXd& b, double p,
                                 const Eigen::VectorXd& h, Eigen::VectorXd& y,
                                 Eigen::VectorXd& mu) {
  const Eigen::Index m = M.rows(), n = M.cols();
  for (Eigen::Index i = 0; i < n; ++i) {
    y[i] = std::clamp(y[i], 0.0, h[i]);
    bound_[static_cast<std::size_t>(i)] = y[i] <= 0.0 ? -1 : y[i] >= h[i] ? 1 : 0;
  }
  int stalls = 0;
  Eigen::Index released = -1, held = -1;  // the last release; one that was blocked at once
  int corrections = 0;
  double best_torque_error = std::numeric_limits<double>::infinity();
  for (iterations_ = 0; iterations_ < max_iterations; ++iterations_) {
    double h_max = 0.0;
    for (Eigen::Index i = 0; i < n; ++i) {
      gradient_[i] = p == 2.0 ? 2.0 * y[i] : p * std::pow(y[i], p - 1.0);
      hessian_[i] = bound_[static_cast<std::size_t>(i)] != 0 ? 0.0
                  : p == 2.0                                 ? 2.0
                                                             : p * (p - 1.0) * std::pow(y[i], p - 2.0);
      if (std::isfinite(hessian_[i])) h_max = std::max(h_max, hessian_[i]);
    }
    // p < 2: a muscle released at y = 0 has infinite curvature; it gets curvature_cap instead.
    const double floor = curvature_floor * (h_max > 0.0 ? h_max : 1.0);
    const double cap = (h_max > 0.0 ? h_max : 1.0) / curvature_floor;
    for (Eigen::Index i = 0; i < n; ++i) hessian_[i] = std::min(hessian_[i], cap);
    residual_ = b;
    torque_scale_ = b.cwiseAbs();
    for (Eigen::Index i = 0; i < n; ++i) {
      if (y[i] == 0.0) continue;
      residual_.noalias() -= y[i] * M.col(i);
      torque_scale_.noalias() += y[i] * M.col(i).cwiseAbs();
    }
    double torque_error = 0.0, torque_in_play = 0.0;
    Eigen::Index worst_axis = -1;
    for (Eigen::Index j = 0; j < m; ++j) {
      const double unit = torque_units ? (*torque_units)[j] : 1.0;
      torque_in_play = std::max(torque_in_play, unit * torque_scale_[j]);
      if (unit * std::abs(residual_[j]) > torque_error) {
        torque_error = unit * std::abs(residual_[j]);
        worst_axis = j;
      }
    }
    if (torque_error > 0.0) torque_error /= torque_in_play;
    bool torques_met = torque_error <= torque_tolerance;

    // The Newton KKT system of the face; bound muscles get d_i = 0.
    kkt_.setZero();
    rhs_.setZero();
    for (Eigen::Index i = 0; i < n; ++i) {
      if (bound_[static_cast<std::size_t>(i)] != 0) {
        kkt_(i, i) = 1.0;
        continue;
      }
      // With own_scale_floor, a muscle whose own multiplier scale |∇f_i| + Σ_j |M_ji μ_j| is far
      // below the face's largest curvature (the girdle's, acting only about axes asked for no
      // torque) gets a floor from that scale instead: under the face-wide floor its step is
      // (Mᵀμ)_i / floor, 1e-4 of its activation per step on the default model at p = 20, a crawl
      // of thousands of steps to a bound it would reach in one. (μ of the last step; none at
      // the first.)
      double muscle_floor = floor;
      if (own_scale_floor > 0.0 && iterations_ > 0 && y[i] > 0.0) {
        const double own = gradient_[i] + M.col(i).cwiseAbs().dot(mu.cwiseAbs());
        if (own > 0.0) muscle_floor = std::min(floor, own_scale_floor * own / y[i]);
      }
      hessian_[i] = std::max(hessian_[i], muscle_floor);
      kkt_(i, i) = hessian_[i];
      kkt_.block(i, n, 1, m) = -M.col(i).transpose();
      kkt_.block(n, i, m, 1) = M.col(i);
      rhs_[i] = -gradient_[i];
    }
    rhs_.tail(m) = residual_;
    // Two-sided scaling D K D (D x̃) = D rhs with D = diag(y_F, 1 / max_i |M_ji y_i|): each step
    // in units of its own muscle's activation, so a muscle whose activation is 1e-16 of the
    // others' (a huge moment arm) is resolved to its own precision, not to the largest one's.
    double y_max = 0.0;
    for (Eigen::Index i = 0; i < n; ++i) y_max = std::max(y_max, y[i]);
    // (a muscle just released at 0 has no size of its own: the largest activation's)
    for (Eigen::Index i = 0; i < n; ++i)
      unit_[i] = bound_[static_cast<std::size_t>(i)] != 0 ? 1.0
               : inverse_power_of_two(1.0 / (y[i] > 0.0 ? y[i] : y_max > 0.0 ? y_max : 1.0));
    for (Eigen::Index j = 0; j < m; ++j) {
      double largest = 0.0;
      for (Eigen::Index i = 0; i < n; ++i)
        if (bound_[static_cast<std::size_t>(i)] == 0) largest = std::max(largest, std::abs(M(j, i)) * unit_[i]);
      unit_[n + j] = inverse_power_of_two(largest);
    }
    for (Eigen::Index c = 0; c < n + m; ++c) kkt_.col(c) = kkt_.col(c).cwiseProduct(unit_) * unit_[c];
    for (Eigen::Index j = 0; j < m; ++j) {
      bool acted = false;
      for (Eigen::Index i = 0; i < n && !acted; ++i)
        acted = bound_[static_cast<std::size_t>(i)] == 0 && M(j, i) != 0.0;
      kkt_(n + j, n + j) = acted ? row_regularisation : 1.0;  // a row nobody free acts on: μ_j = r_j
    }
    rhs_ = rhs_.cwiseProduct(unit_);
    lu_.compute(kkt_);
    solution_ = lu_.solve(rhs_);
    // Iterative refinement in working precision makes the LU solution componentwise backward
    // stable (Skeel 1980, Math. Comp. 35:817): each muscle's stationarity row then holds to its
    // own rounding, however small its terms are next to the other rows'.
    for (int k = 0; k < refinement_steps; ++k) {
      refinement_ = rhs_;
      refinement_.noalias() -= kkt_ * solution_;
      correction_ = lu_.solve(refinement_);
      solution_ += correction_;
    }
    solution_ = solution_.cwiseProduct(unit_);
    if (!solution_.allFinite()) break;
    mu = solution_.tail(m);
    // With separate_torque_step: the part of the step that restores the torques, K⁻¹ [0; b - M y],
    // apart (the same LU), so that the line search below scales only the descent part. Scaled
    // with it, a nearly stationary face's tiny step is stretched 1e9-fold and the torque
    // correction with it, which the next step must undo (the cycle seen at p = 30.8).
    bool split = false;
    if (separate_torque_step && residual_.cwiseAbs().maxCoeff() > 0.0) {
      refinement_.head(n).setZero();
      refinement_.tail(m) = residual_.cwiseProduct(unit_.tail(m));
      torque_step_ = lu_.solve(refinement_);
      for (int k = 0; k < refinement_steps; ++k) {
        correction_ = refinement_;
        correction_.noalias() -= kkt_ * torque_step_;
        torque_step_ += lu_.solve(correction_);
      }
      torque_step_ = torque_step_.cwiseProduct(unit_);
      split = torque_step_.allFinite();
      // only where the torque step stays inside the box
      for (Eigen::Index i = 0; i < n && split; ++i) {
        if (bound_[static_cast<std::size_t>(i)] != 0) continue;
        const double t = y[i] + torque_step_[i];
        split = t >= 0.0 && t <= h[i];
      }
    }

    // Stationarity on the face, and the bound muscle that most wants to move inwards.
    double face_error = 0.0, worst_release = release_tolerance;
    Eigen::Index release = -1;
    // With stationarity_floor: the face's largest terms of stationarity, the floor's reference.
    double largest_scale = 0.0;
    if (stationarity_floor > 0.0)
      for (Eigen::Index i = 0; i < n; ++i)
        largest_scale = std::max(largest_scale, gradient_[i] + M.col(i).cwiseAbs().dot(mu.cwiseAbs()));
    for (Eigen::Index i = 0; i < n; ++i) {
      double s = 0.0, s_scale = 0.0;
      for (Eigen::Index j = 0; j < m; ++j) {
        s += M(j, i) * mu[j];
        s_scale += std::abs(M(j, i) * mu[j]);
      }
      const double scale = std::max(gradient_[i] + s_scale, stationarity_floor * largest_scale);
      if (scale <= 0.0) continue;
      const double z = (gradient_[i] - s) / scale;
      const signed char at = bound_[static_cast<std::size_t>(i)];
      // Free muscles: the relative complementarity of certificates.hpp's power_kkt_error (a
      // muscle at 1e-16 that only wants to go down is as good as at its bound).
      if (at == 0) face_error = std::max(face_error, (z > 0.0 ? z * y[i] : -z * (h[i] - y[i])) / h[i]);
      else if (at * z > worst_release && i != held) {  // at 0 wants z >= 0, at h wants z <= 0
        worst_release = at * z;
        release = i;
      }
    }
    const bool stationary = face_error <= face_tolerance;
    if (stationary && !torques_met) {
      // Only the torques are off. A row that no free muscle acts on is repaired by releasing
      // the bound muscle that moves its torque the right way most; otherwise Newton corrections
      // run until they stop helping (the rounding floor).
      bool free_on_row = false;
      Eigen::Index repair = -1;
      double strongest = 0.0;
      for (Eigen::Index i = 0; i < n; ++i) {
        const double a = M(worst_axis, i);
        if (a == 0.0) continue;
        const signed char at = bound_[static_cast<std::size_t>(i)];
        if (at == 0) free_on_row = true;
        else if ((at < 0) == (a * residual_[worst_axis] > 0.0) && std::abs(a) * h[i] > strongest) {
          strongest = std::abs(a) * h[i];
          repair = i;
        }
      }
      if (!free_on_row && repair >= 0) {
        bound_[static_cast<std::size_t>(repair)] = 0;
        continue;
      }
      corrections = torque_error < best_torque_error ? 0 : corrections + 1;
      best_torque_error = std::min(best_torque_error, torque_error);
      if (corrections >= max_torque_corrections) torques_met = true;
    } else {
      corrections = 0;
      best_torque_error = std::numeric_limits<double>::infinity();
    }
    if (stationary && torques_met) {
      if (!release_bounds) release = -1;
      if (release < 0) return held < 0 ? PrimalStatus::converged : PrimalStatus::stalled;
      bound_[static_cast<std::size_t>(release)] = 0;
      released = release;
      stalls = 0;
      continue;
    }

    // Step: the exact minimiser along d within the box (or the plain Newton step when the face
    // is already stationary and only the torques drifted).
    double alpha_max = std::numeric_limits<double>::infinity();
    Eigen::Index blocking = -1;
    double torque_moved = 0.0;
    if (split && !stationary) {
      for (Eigen::Index i = 0; i < n; ++i) {
        if (bound_[static_cast<std::size_t>(i)] != 0) continue;
        const double before = y[i];
        y[i] = std::clamp(y[i] + torque_step_[i], 0.0, h[i]);
        torque_moved = std::max(torque_moved, std::abs(y[i] - before));
        solution_[i] -= torque_step_[i];  // the descent part alone
      }
    }
    for (Eigen::Index i = 0; i < n; ++i) {
      direction_[i] = bound_[static_cast<std::size_t>(i)] == 0 ? solution_[i] : 0.0;
      const double d = direction_[i];
      const double room = d < 0.0 ? -y[i] / d : d > 0.0 ? (h[i] - y[i]) / d
                                                        : std::numeric_limits<double>::infinity();
      if (room < alpha_max) {
        alpha_max = std::max(room, 0.0);
        blocking = i;
      }
    }
    const double alpha = stationary ? std::min(1.0, alpha_max) : line_search(p, y, alpha_max);
    double moved = torque_moved;
    for (Eigen::Index i = 0; i < n; ++i) {
      if (bound_[static_cast<std::size_t>(i)] != 0 || direction_[i] == 0.0) continue;
      const double before = y[i];
      y[i] = std::clamp(y[i] + alpha * direction_[i], 0.0, h[i]);
      moved = std::max(moved, std::abs(y[i] - before));
      if (y[i] <= 0.0) bound_[static_cast<std::size_t>(i)] = -1;
      else if (y[i] >= h[i]) bound_[static_cast<std::size_t>(i)] = 1;
    }
    if (blocking >= 0 && alpha >= alpha_max) {
      const bool down = direction_[blocking] < 0.0;
      y[blocking] = down ? 0.0 : h[blocking];
      bound_[static_cast<std::size_t>(blocking)] = down ? -1 : 1;
      // A muscle released and pushed straight back (its multiplier's sign was rounding) is not
      // released again until the iterate moves: no cycling.
      if (blocking == released && moved == 0.0) held = blocking;
      moved = 1.0;  // an active-set change is progress
    } else if (moved > 0.0) {
      held = -1;
    }
    released = -1;
    stalls = moved > 0.0 ? 0 : stalls + 1;
    if (stalls > 2) break;
  }
  return PrimalStatus::stalled;
}

}  // namespace sinew
