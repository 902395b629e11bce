#include "sinew/optimisation/dual_newton.hpp"

#include <algorithm>
#include <cmath>

namespace sinew {

namespace {
// Armijo sufficient-increase constant and backtracking limit of the dual line search.
constexpr double armijo_fraction = 1e-4;
constexpr int max_backtracks = 40;
// Newton systems are regularised by this fraction of their mean diagonal, so a step stays
// defined when the free muscles do not span all axes (it only slows convergence there). The
// rows are equilibrated by the caller, so the mean diagonal is the scale of every row.
constexpr double hessian_regularisation = 1e-12;
// One Newton step may move no dual slope s_i by more than this many saturation slopes
// p h^(p-1): beyond that every muscle is already at a bound, so longer steps say nothing.
constexpr double max_slope_step = 10.0;
// Relative rounding margin of the weak-duality infeasibility test.
constexpr double certificate_margin = 1e-9;
// The nearest-torque problem weighs |a/c|² by this (columns of unit norm: a tie-break only).
constexpr double nearest_tie_break = 1e-9;
// The ε of the ε-active rows is at most this fraction of the largest multiplier.
constexpr double release_fraction = 1e-6;
}  // namespace

DualNewton::DualNewton(int rows, int cols)
    : s_(cols), d_(cols), trial_mu_(rows), trial_y_(cols), grad_(rows), step_(rows), residual_trial_(rows),
      column_scale_(cols), hessian_(rows, rows), scaled_(rows, cols), ldlt_(rows), compact_(rows, cols),
      compact_rhs_(rows), in_play_(static_cast<std::size_t>(rows)) {
  sized_ldlt_.reserve(static_cast<std::size_t>(rows) + 1);
  for (int k = 0; k <= rows; ++k) sized_ldlt_.emplace_back(k);
}

double DualNewton::evaluate(const Eigen::MatrixXd& M, const Eigen::VectorXd& b, double p,
                            const Eigen::VectorXd& h, const Eigen::VectorXd& mu,
                            Eigen::VectorXd& y) {
  s_.noalias() = M.transpose() * mu;
  const bool quadratic = p == 2.0;
  const double q = 1.0 / (p - 1.0);
  double g = mu.dot(b);
  for (Eigen::Index i = 0; i < s_.size(); ++i) {
    const double s = s_[i];
    if (s <= 0.0) {  // the muscle would only add cost: at its lower bound
      y[i] = 0.0;
      d_[i] = 0.0;
      continue;
    }
    // Stationarity p y^(p-1) = s solved for y (seed eq. 3.11 for p = 2: y = s / 2).
    const double raw = quadratic ? 0.5 * s : std::pow(s / p, q);
    if (raw >= h[i]) {
      y[i] = h[i];
      d_[i] = 0.0;
    } else {
      y[i] = raw;
      d_[i] = quadratic ? 0.5 : q * raw / s;  // dy/ds
    }
    g += (quadratic ? y[i] * y[i] : std::pow(y[i], p)) - s * y[i];
  }
  return g;
}

void DualNewton::project(Eigen::VectorXd& mu) const {
  for (Eigen::Index k = equalities_; k < mu.size(); ++k) mu[k] = std::min(mu[k], 0.0);
}

double DualNewton::projected_norm2(const Eigen::VectorXd& r, const Eigen::VectorXd& mu) const {
  // The part of the residual a solution must remove: an inequality row's slack (r_k > 0 with
  // μ_k = 0) is allowed.
  if (equalities_ >= r.size()) return r.squaredNorm();
  double sum = r.head(equalities_).squaredNorm();
  for (Eigen::Index k = equalities_; k < r.size(); ++k) {
    const double v = mu[k] < 0.0 ? r[k] : std::min(r[k], 0.0);
    sum += v * v;
  }
  return sum;
}

bool DualNewton::residual(const Eigen::MatrixXd& M, const Eigen::VectorXd& b,
                          const Eigen::VectorXd& y, const Eigen::VectorXd& mu) {
  grad_ = b;
  grad_.noalias() -= M * y;
  double miss = 0.0;
  if (equalities_ >= M.rows()) {
    miss = torque_units ? grad_.cwiseProduct(*torque_units).lpNorm<Eigen::Infinity>()
                        : grad_.lpNorm<Eigen::Infinity>();
  } else {
    // Inequality rows: binding ones (μ_k < 0) must hold with equality, the others only as <=.
    for (Eigen::Index k = 0; k < M.rows(); ++k) {
      const double v = k < equalities_ || mu[k] < 0.0 ? grad_[k] : std::min(grad_[k], 0.0);
      miss = std::max(miss, std::abs(v) * (torque_units ? (*torque_units)[k] : 1.0));
    }
  }
  // The torques in play, |b_j| + Σ_i |M_ji| y_i, only when the miss could be within them
  // (bounded above by |b_j| + Σ_i |M_ji| h_i, cached per solve): most iterations skip them.
  if (miss > settings.tolerance * strength_) return false;
  step_ = b.cwiseAbs();
  for (Eigen::Index i = 0; i < M.cols(); ++i)
    if (y[i] != 0.0) step_.noalias() += y[i] * M.col(i).cwiseAbs();
  const double in_play = torque_units ? step_.cwiseProduct(*torque_units).lpNorm<Eigen::Infinity>()
                                      : step_.lpNorm<Eigen::Infinity>();
  return miss <= settings.tolerance * in_play;
}

void DualNewton::cold_start(const Eigen::MatrixXd& M, const Eigen::VectorXd& b,
                            Eigen::VectorXd& mu) {
  // The Σ y² optimum without bounds, y = Mᵀμ / 2: (M Mᵀ / 2) μ = b, over the equality rows
  // (the inequalities start slack, μ_k = 0).
  hessian_.setZero();
  hessian_.selfadjointView<Eigen::Lower>().rankUpdate(M, 0.5);
  for (Eigen::Index k = equalities_; k < M.rows(); ++k) {
    hessian_.row(k).setZero();
    hessian_.col(k).setZero();
    hessian_(k, k) = 1.0;
  }
  const double scale = hessian_.diagonal().sum() / static_cast<double>(std::max<Eigen::Index>(1, M.rows()));
  hessian_.diagonal().array() += hessian_regularisation * scale + 1e-300;
  ldlt_.compute(hessian_);
  step_ = b;
  for (Eigen::Index k = equalities_; k < M.rows(); ++k) step_[k] = 0.0;
  mu = ldlt_.solve(step_);
}

DualStatus DualNewton::iterate(const Eigen::MatrixXd& M, const Eigen::VectorXd& b, double p,
                               const Eigen::VectorXd& h, Eigen::VectorXd& mu,
                               Eigen::VectorXd& y) {
  const Eigen::Index n = M.cols();
  const bool quadratic = p == 2.0;
  double slope_max = 0.0, cost_max = 0.0;  // saturation slope, largest feasible cost
  for (Eigen::Index i = 0; i < n; ++i) {
    const double h_p1 = quadratic ? h[i] : std::pow(h[i], p - 1.0);
    slope_max = std::max(slope_max, p * h_p1);
    cost_max += h_p1 * h[i];
  }

  step_ = b.cwiseAbs();  // the strength bound of residual()
  for (Eigen::Index i = 0; i < n; ++i)
    if (h[i] != 0.0) step_.noalias() += h[i] * M.col(i).cwiseAbs();
  strength_ = torque_units ? step_.cwiseProduct(*torque_units).lpNorm<Eigen::Infinity>()
                           : step_.lpNorm<Eigen::Infinity>();
  double g = evaluate(M, b, p, h, mu, y);
  iterations_ = 0;
  for (; iterations_ < settings.max_iterations; ++iterations_) {
    if (residual(M, b, y, mu)) return DualStatus::converged;
    // Weak duality: g <= Σ h^p for every feasible problem.
    const double rounding = certificate_margin * (cost_max + std::abs(mu.dot(b)) + s_.cwiseAbs().dot(y));
    if (g > cost_max + rounding) return DualStatus::infeasible;
    // Newton step with the active set fixed: (M D Mᵀ + εI) step = ∇g.
    if (equalities_ < M.rows()) {
      inequality_step(M, mu);
    } else {
      hessian_.setZero();
      for (Eigen::Index i = 0; i < n; ++i)
        if (d_[i] > 0.0) hessian_.selfadjointView<Eigen::Lower>().rankUpdate(M.col(i), d_[i]);
      const double scale = hessian_.diagonal().sum() / static_cast<double>(std::max<Eigen::Index>(1, M.rows()));
      hessian_.diagonal().array() += hessian_regularisation * scale + 1e-300;
      ldlt_.compute(hessian_);
      step_ = ldlt_.solve(grad_);
    }
    const double slope = grad_.dot(step_);
    trial_y_.noalias() = M.transpose() * step_;  // Δs, to cap the step
    const double ds = trial_y_.lpNorm<Eigen::Infinity>();
    double t = ds > max_slope_step * slope_max ? max_slope_step * slope_max / ds : 1.0;
    const double grad_norm = projected_norm2(grad_, mu);
    const bool inequalities = equalities_ < M.rows();
    bool accepted = false;
    for (int k = 0; k < max_backtracks; ++k, t *= 0.5) {
      trial_mu_ = mu + t * step_;
      // (on the orthant: the ascent the projected step achieves, not the step's own slope)
      const double ascent = inequalities ? (project(trial_mu_), grad_.dot(trial_mu_ - mu)) : t * slope;
      const double g_trial = evaluate(M, b, p, h, trial_mu_, trial_y_);
      if (g_trial >= g + armijo_fraction * ascent) {
        accepted = true;
      } else if (g_trial >= g - 1e-15 * (std::abs(g) + cost_max)) {
        // Within rounding of g: accept if the torque error shrinks.
        Eigen::VectorXd& r = residual_trial_;
        r = b;
        r.noalias() -= M * trial_y_;
        accepted = projected_norm2(r, trial_mu_) < grad_norm;
      }
      if (accepted) {
        mu = trial_mu_;
        y = trial_y_;
        g = g_trial;
        break;
      }
    }
    if (!accepted) break;
    evaluate(M, b, p, h, mu, y);  // restore d_ and s_ at the accepted μ
  }
  return residual(M, b, y, mu) ? DualStatus::converged : DualStatus::stalled;
}

void DualNewton::inequality_step(const Eigen::MatrixXd& M, const Eigen::VectorXd& mu) {
  // Over the rows in play only (the equalities and the binding inequalities; a slack one keeps
  // μ_k = 0 this step): their rows copied together, so the system is as small as they are.
  Eigen::Index r = 0;
  // ε-active rows (Bertsekas 1982): a slack row whose multiplier is within ε of 0 is released
  // this step (its μ_k taken to 0) rather than kept in the Newton system, whose step would carry
  // it across 0 at once and be cut to nothing by the projection. ε is the distance a projected
  // gradient step moves μ, capped relative to μ.
  // (only where some slack row has a multiplier below 0: the warm frame loop's usual step has none)
  double moved = 0.0;
  bool candidates = false;
  for (Eigen::Index k = equalities_; k < M.rows(); ++k) {
    const double step = std::min(mu[k] + grad_[k], 0.0) - mu[k];
    moved += step * step;
    candidates |= mu[k] < 0.0 && grad_[k] > 0.0;
  }
  release_margin_ = candidates ? std::min(std::sqrt(moved + grad_.head(equalities_).squaredNorm()),
                                          release_fraction * mu.cwiseAbs().maxCoeff())
                               : 0.0;
  for (Eigen::Index k = 0; k < M.rows(); ++k)
    if (!held(k, mu)) {
      in_play_[static_cast<std::size_t>(r)] = static_cast<int>(k);
      compact_.row(r) = M.row(k);
      compact_rhs_[r] = grad_[k];
      ++r;
    }
  auto H = hessian_.topLeftCorner(r, r);
  H.setZero();
  for (Eigen::Index i = 0; i < M.cols(); ++i)
    if (d_[i] > 0.0) H.selfadjointView<Eigen::Lower>().rankUpdate(compact_.col(i).head(r), d_[i]);
  const double scale = H.diagonal().sum() / static_cast<double>(std::max<Eigen::Index>(1, r));
  H.diagonal().array() += hessian_regularisation * scale + 1e-300;
  Eigen::LDLT<Eigen::MatrixXd>& ldlt = sized_ldlt_[static_cast<std::size_t>(r)];
  ldlt.compute(H);
  auto x = compact_rhs_.head(r);
  ldlt.solveInPlace(x);
  step_.setZero();
  if (release_margin_ > 0.0)
    for (Eigen::Index k = equalities_; k < M.rows(); ++k)
      if (mu[k] < 0.0 && held(k, mu)) step_[k] = -mu[k];
  for (Eigen::Index j = 0; j < r; ++j) step_[in_play_[static_cast<std::size_t>(j)]] = x[j];
}

DualStatus DualNewton::solve(const Eigen::MatrixXd& M, const Eigen::VectorXd& b, double p,
                             const Eigen::VectorXd& h, bool warm, Eigen::VectorXd& mu,
                             Eigen::VectorXd& y) {
  if (!warm || !mu.allFinite()) cold_start(M, b, mu);
  DualStatus status = iterate(M, b, p, h, mu, y);
  if (status == DualStatus::stalled && warm) {
    // A stale warm start can sit far away (e.g. after a jump); retry once from cold.
    const int used = iterations_;
    cold_start(M, b, mu);
    status = iterate(M, b, p, h, mu, y);
    iterations_ += used;
  }
  return status;
}

DualStatus DualNewton::nearest(const Eigen::MatrixXd& A, const Eigen::VectorXd& tau,
                               const Eigen::VectorXd& upper, Eigen::VectorXd& a) {
  // Primal active set on the bounds for min |Â x - τ|²/2 + δ|x|²/2, Â = A diag(1/c) with unit
  // columns, x = c a (δ only breaks ties): fix the muscles at a bound, minimise over the free
  // ones, step back to the first bound hit or release the bound whose gradient points inwards
  // most. The free-set minimiser uses (Â_Fᵀ Â_F + δI)⁻¹ Â_Fᵀ = Â_Fᵀ (Â_F Â_Fᵀ + δI)⁻¹, an axes x
  // axes system.
  const Eigen::Index n = A.cols();
  for (Eigen::Index i = 0; i < n; ++i) {
    const double norm = A.col(i).norm();
    column_scale_[i] = norm > 0.0 && std::isfinite(norm) ? norm : 1.0;
    scaled_.col(i) = A.col(i) / column_scale_[i];
  }
  const Eigen::MatrixXd& S = scaled_;
  const double delta = nearest_tie_break;
  const double gradient_tolerance = 1e-12 * (1.0 + tau.norm());
  // Work in x = c a; trial_y_ holds the direction, d_ marks the free muscles, s_ the upper bounds.
  for (Eigen::Index i = 0; i < n; ++i) {
    s_[i] = upper[i] * column_scale_[i];
    a[i] = std::clamp(a[i], 0.0, upper[i]) * column_scale_[i];
    d_[i] = a[i] > 0.0 && a[i] < s_[i] ? 1.0 : 0.0;  // 1 = free
  }
  Eigen::VectorXd& x = a;
  const int limit = 4 * static_cast<int>(n) + 50;
  DualStatus status = DualStatus::stalled;
  for (iterations_ = 0; iterations_ < limit; ++iterations_) {
    grad_ = tau;  // rhs of the free problem: τ minus the fixed muscles' torque
    hessian_.setZero();
    for (Eigen::Index i = 0; i < n; ++i) {
      if (d_[i] > 0.0) hessian_.selfadjointView<Eigen::Lower>().rankUpdate(S.col(i), 1.0);
      else if (x[i] != 0.0) grad_.noalias() -= x[i] * S.col(i);
    }
    hessian_.diagonal().array() += delta;
    ldlt_.compute(hessian_);
    step_ = ldlt_.solve(grad_);
    double alpha = 1.0;
    Eigen::Index blocking = -1;
    for (Eigen::Index i = 0; i < n; ++i) {
      if (d_[i] == 0.0) continue;
      trial_y_[i] = S.col(i).dot(step_) - x[i];  // direction to the free minimiser
      const double room = trial_y_[i] < 0.0 ? -x[i] / trial_y_[i]
                        : trial_y_[i] > 0.0 ? (s_[i] - x[i]) / trial_y_[i] : 1.0;
      if (room < alpha) {
        alpha = std::max(room, 0.0);
        blocking = i;
      }
    }
    for (Eigen::Index i = 0; i < n; ++i)
      if (d_[i] > 0.0) x[i] += alpha * trial_y_[i];
    if (blocking >= 0) {
      x[blocking] = trial_y_[blocking] < 0.0 ? 0.0 : s_[blocking];
      d_[blocking] = 0.0;
      continue;
    }
    // At the free minimiser: release the bound that most wants to move inwards.
    grad_.noalias() = S * x;
    grad_ -= tau;
    trial_y_.noalias() = S.transpose() * grad_;  // gradient of |r|²/2
    Eigen::Index release = -1;
    double worst = gradient_tolerance;
    for (Eigen::Index i = 0; i < n; ++i) {
      if (d_[i] > 0.0) continue;
      const double g = trial_y_[i] + delta * x[i];
      const double inwards = x[i] <= 0.0 ? -g : g;
      if (inwards > worst && !(x[i] <= 0.0 && s_[i] <= 0.0)) {
        worst = inwards;
        release = i;
      }
    }
    if (release < 0) {
      status = DualStatus::converged;
      break;
    }
    d_[release] = 1.0;
  }
  for (Eigen::Index i = 0; i < n; ++i)
    a[i] = d_[i] == 0.0 && x[i] >= s_[i] ? upper[i] : std::clamp(x[i] / column_scale_[i], 0.0, upper[i]);
  return status;
}

}  // namespace sinew
