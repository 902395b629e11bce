// The activation solver with general inequalities G a <= g (problem.hpp) beside the torques and
// the bounds: the dual method of dual_newton.hpp over the stacked rows [A; G], whose
// inequality multipliers stay of one sign (DualNewton::set_equality_rows). The Lagrangian still
// separates per muscle, so the dual keeps its size (axes + inequalities unknowns) and its warm
// start; for Σ a² it is piecewise quadratic, and one Newton step is exact once the binding
// inequalities and the muscles at a bound are known.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <vector>

#include "sinew/optimisation/activation_solver.hpp"
#include "sinew/optimisation/interior_point.hpp"
#include "sinew/optimisation/scaling.hpp"

namespace sinew {

namespace {
// Slack (relative) at or below which a row of the start is taken as binding (finish_on_rows).
constexpr double row_start_binding = 1e-9;
}  // namespace

void ActivationSolver::stack_rows(const ActivationProblem& problem) {
  const Eigen::Index m = axes_, k = inequalities_;
  stacked_.topRows(m) = problem.torque_per_activation;
  stacked_.bottomRows(k) = problem.inequality_matrix;
  stacked_rhs_.head(m) = problem.torques;
  stacked_rhs_.tail(k) = problem.inequality_bounds;
  // Columns by κ, rows by Jacobi equilibration of M Mᵀ / 2 (as scale(), by powers of two).
  // (unweighted, the frame-loop case: no division per entry)
  const bool unweighted = (kappa_.array() == 1.0).all();
  stacked_b_.setZero();
  for (Eigen::Index i = 0; i < muscles_; ++i) {
    if (unweighted) stacked_b_.noalias() += stacked_.col(i).cwiseAbs2();
    else stacked_b_.noalias() += stacked_.col(i).cwiseAbs2() / (kappa_[i] * kappa_[i]);
  }
  for (Eigen::Index j = 0; j < m + k; ++j) stacked_row_[j] = inverse_power_of_two(std::sqrt(0.5 * stacked_b_[j]));
  if (unweighted)
    stacked_scaled_.noalias() = stacked_row_.asDiagonal() * stacked_;
  else
    for (Eigen::Index i = 0; i < muscles_; ++i)
      stacked_scaled_.col(i) = stacked_row_.cwiseProduct(stacked_.col(i)) / kappa_[i];
  stacked_b_ = stacked_row_.cwiseProduct(stacked_rhs_);
  stacked_units_ = stacked_row_.cwiseInverse();
  h_ = kappa_.cwiseProduct(upper_);
}

void ActivationSolver::solve_with_inequalities(const ActivationProblem& problem, double p, double log_scale) {
  const Eigen::Index m = axes_, k = inequalities_;
  stack_rows(problem);
  // Warm from the last solve's multipliers when it had this exponent; a warm start that ends
  // unsolved is retried cold once (a frame loop's previous active set can lead the projected
  // Newton steps astray where a cold start converges: examples/arm_raise at t = 0.6 s).
  // Exponents beyond the dual's limit: the Σ y² answer names the binding rows and starts the
  // primal method on them (finish_on_rows), as solve_power starts it from the dual's answer.
  const bool beyond = p > settings.dual_exponent_limit;
  const double p_dual = beyond ? 2.0 : p;
  DualStatus status = DualStatus::stalled;
  solution_.iterations = 0;
  for (bool warm = stable_warm_exponent_ == p_dual;; warm = false) {
    if (warm) stacked_mu_ = stacked_nu_.cwiseQuotient(stacked_row_);
    status = stable_newton_.solve(stacked_scaled_, stacked_b_, p_dual, h_, warm, stacked_mu_, y_);
    solution_.iterations += stable_newton_.iterations();
    solution_.activations = y_.cwiseQuotient(kappa_).cwiseMin(1.0).cwiseMax(0.0);
    stacked_nu_ = stacked_row_.cwiseProduct(stacked_mu_);
    stable_warm_exponent_ = status == DualStatus::converged ? p_dual : 0.0;
    if (status != DualStatus::infeasible) {
      if (!beyond && check_with_inequalities(problem, p, log_scale)) return;
      if (beyond && status == DualStatus::converged) {
        interior_y_ = y_;  // (the Σ y² answer is kept as the next solve's warm start)
        interior_mu_ = stacked_mu_;
        if (finish_on_rows(problem, p, log_scale, interior_y_, interior_mu_)) {
          stable_warm_exponent_ = 0.0;  // stacked_nu_ now holds the multipliers at p
          return;
        }
        y_ = interior_y_;
        stacked_mu_ = interior_mu_;
        stacked_nu_ = stacked_row_.cwiseProduct(stacked_mu_);
      }
    }
    stable_warm_exponent_ = 0.0;
    if (!warm) break;
  }
  // Unsolved. A Farkas ray of the stacked system (inequality part of one sign) proves that no
  // box activation meets both; then whether the torques alone are within reach says which.
  for (Eigen::Index j = m; j < m + k; ++j) stacked_nu_[j] = std::min(stacked_nu_[j], 0.0);
  double margin = status == DualStatus::infeasible
                      ? farkas_margin(stacked_, stacked_rhs_, zeros_, ones_, stacked_nu_)
                      : 0.0;
  // Neither an answer nor a ray that checks out (the dual's infeasibility test can be wrong
  // where it stalls): IPOPT, then the LP's phase 1 for a ray.
  if (!(margin > settings.tolerances.farkas)) {
    if (settings.interior_point_fallback && solve_interior_point(problem, p, log_scale)) return;
    margin = feasibility_margin(problem);
  }
  solution_.check.farkas = margin;
  char why[400];
  if (!(margin > settings.tolerances.farkas)) {
    // The residuals are quoted only where they were computed: beyond the dual's limit its Σ y²
    // answer is not the claim, and the finishes at p (over the binding rows, then IPOPT) check
    // points of their own.
    char residuals[120] = "";
    if (!beyond)
      std::snprintf(residuals, sizeof residuals, " (torque residual %.2g, inequality violation %.2g, KKT residual %.2g)",
                    solution_.check.torque, solution_.check.inequality, solution_.check.optimality);
    std::snprintf(why, sizeof why, "%s%s after %d steps%s; the simplex's phase 1 finds no proof of infeasibility",
                  status == DualStatus::infeasible
                      ? "the dual Newton method with inequalities found the request infeasible but its ray failed the check"
                  : beyond ? "the primal method at this exponent, from the Σ a² answer's binding rows, did not converge"
                           : "the dual Newton method with inequalities did not converge",
                  settings.interior_point_fallback ? ", nor did IPOPT," : "", solution_.iterations, residuals);
    report_unsolved(problem, why, nullptr);
    if (solution_.status == SolveStatus::infeasible) return;  // the torques alone are out of reach
    solution_.status = SolveStatus::not_converged;
    return;
  }
  rows_infeasible(problem);
}

void ActivationSolver::rows_infeasible(const ActivationProblem& problem) {
  const Eigen::MatrixXd& A = problem.torque_per_activation;
  // Proven infeasible with the inequalities (solution_.check.farkas set). Without them (Σ a²,
  // the plain problem's path):
  scale(problem, upper_);
  const DualStatus plain = newton_.solve(*matrix_, b_, 2.0, h_, false, mu_, y_);
  solution_.iterations += newton_.iterations();
  warm_exponent_ = 0.0;
  solution_.activations = y_.cwiseQuotient(kappa_).cwiseMin(1.0).cwiseMax(0.0);
  const double reach = relative_residual(A, problem.torques, solution_.activations, residual_);
  if (plain == DualStatus::converged && reach <= settings.tolerances.torque) {
    solution_.status = SolveStatus::infeasible;
    solution_.inequalities_unmet = true;
    solution_.nearest_torques.noalias() = A * solution_.activations;
    return;
  }
  ray_ = row_.cwiseProduct(mu_);
  report_unsolved(problem, "the torques are out of reach even without the inequalities",
                  plain == DualStatus::infeasible ? &ray_ : nullptr);
}

bool ActivationSolver::solve_interior_point(const ActivationProblem& problem, double p, double log_scale) {
  // IPOPT from the stalled point (interior_point.hpp), then the dual Newton method warm from its
  // multipliers: with the binding rows and the muscles at a bound now known, one or two steps
  // give the exact face solution, where the interior point stops a tolerance short of the bounds.
  // Beyond the dual's limit in units where the start's largest activation is 1, so that Σ y^p
  // is O(1) for IPOPT's absolute tolerances (Σ y^100 at y = 0.5 is 1e-30); the multipliers are
  // then those of Σ (y/β)^p, which only name the binding rows for finish_on_rows.
  const bool beyond = p > settings.dual_exponent_limit;
  double beta = beyond ? y_.maxCoeff() : 1.0;
  if (!(beta > 0.0)) beta = 1.0;
  if (beyond) {
    y_ /= beta;
    shrunk_stacked_b_ = stacked_b_ / beta;
    shrunk_h_ = h_ / beta;
  }
  const InteriorPointResult ip = interior_point_power_cost(stacked_scaled_, beyond ? shrunk_stacked_b_ : stacked_b_,
                                                           axes_, p, beyond ? shrunk_h_ : h_, y_, stacked_mu_);
  y_ *= beta;
  solution_.iterations += ip.iterations;
  solution_.activations = y_.cwiseQuotient(kappa_).cwiseMin(1.0).cwiseMax(0.0);
  stacked_nu_ = stacked_row_.cwiseProduct(stacked_mu_);
  if (!ip.converged) return false;
  interior_mu_ = stacked_mu_;
  interior_y_ = y_;
  if (beyond) return finish_on_rows(problem, p, log_scale, interior_y_, interior_mu_);
  const DualStatus polish = stable_newton_.solve(stacked_scaled_, stacked_b_, p, h_, true, stacked_mu_, y_);
  solution_.iterations += stable_newton_.iterations();
  if (polish != DualStatus::infeasible) {
    solution_.activations = y_.cwiseQuotient(kappa_).cwiseMin(1.0).cwiseMax(0.0);
    stacked_nu_ = stacked_row_.cwiseProduct(stacked_mu_);
    if (check_with_inequalities(problem, p, log_scale)) {
      stable_warm_exponent_ = p;
      return true;
    }
  }
  // The interior point's answer finished by a working set over the rows (row_working_set.hpp):
  // it stops a tolerance short of the binding rows and the bounds, where the claim asks for
  // exact complementarity.
  return finish_on_rows(problem, p, log_scale, interior_y_, interior_mu_);
}

bool ActivationSolver::finish_on_rows(const ActivationProblem& problem, double p, double log_scale,
                                      const Eigen::VectorXd& y, const Eigen::VectorXd& mu) {
  // A working set over the inequality rows (a primal–dual active-set method on the rows;
  // Nocedal & Wright 2006, §16.5, with the bounds left to the inner solver): the rows taken as
  // binding are held as equalities, and that problem, which has no inequalities, is solved by
  // a solver of its size with every method and check of the equality-only path (the dual, the
  // primal active-set and the barrier methods: exact where the projected dual over all rows
  // stalls at a kink and where an interior point stops a tolerance short of the binding rows).
  // Then the most violated slack row joins, or the held row whose multiplier has the wrong
  // sign leaves, and again; there are few rows (~20). Allocates: it runs only where the dual
  // method with inequalities has not given the answer.
  const Eigen::Index m = axes_, k = inequalities_;
  const Eigen::MatrixXd& G = problem.inequality_matrix;
  const Eigen::VectorXd& g = problem.inequality_bounds;
  std::vector<char> held(static_cast<std::size_t>(k));
  // The start's binding rows: those whose slack is below their multiplier's weight (both
  // relative; the strict-complementarity indicator of El-Bakry, Tapia & Zhang 1994, J Optim
  // Theory Appl 81:163, which reads an interior point's active set), or met to rounding.
  auto slack = [&](Eigen::Index j, const Eigen::VectorXd& at) {  // stacked row j, scaled units
    const double extent = std::abs(stacked_b_[j]) + stacked_scaled_.row(j).cwiseAbs().dot(at.cwiseAbs());
    return extent > 0.0 ? (stacked_b_[j] - stacked_scaled_.row(j).dot(at)) / extent : 0.0;
  };
  double weight_scale = 0.0;
  for (Eigen::Index j = 0; j < m + k; ++j)
    weight_scale = std::max(weight_scale, std::abs(mu[j]) * stacked_scaled_.row(j).cwiseAbs().maxCoeff());
  for (Eigen::Index r = 0; r < k; ++r) {
    const Eigen::Index j = m + r;
    const double weight = weight_scale > 0.0
                              ? -std::min(mu[j], 0.0) * stacked_scaled_.row(j).cwiseAbs().maxCoeff() / weight_scale
                              : 0.0;
    const double s = slack(j, y);
    held[static_cast<std::size_t>(r)] = s <= row_start_binding || s <= weight;
  }
  ActivationProblem face = problem;
  face.inequality_matrix.resize(0, muscles_);
  face.inequality_bounds.resize(0);
  const int max_passes = 2 * static_cast<int>(k) + 2;
  for (int pass = 0; pass < max_passes; ++pass) {
    std::vector<Eigen::Index> rows;
    for (Eigen::Index r = 0; r < k; ++r)
      if (held[static_cast<std::size_t>(r)]) rows.push_back(r);
    const Eigen::Index w = static_cast<Eigen::Index>(rows.size());
    face.torque_per_activation.resize(m + w, muscles_);
    face.torques.resize(m + w);
    face.torque_per_activation.topRows(m) = problem.torque_per_activation;
    face.torques.head(m) = problem.torques;
    for (Eigen::Index r = 0; r < w; ++r) {
      face.torque_per_activation.row(m + r) = G.row(rows[static_cast<std::size_t>(r)]);
      face.torques[m + r] = g[rows[static_cast<std::size_t>(r)]];
    }
    ActivationSolver inner(static_cast<int>(m + w), muscles_);
    inner.settings = settings;
    const ActivationSolution& s = inner.solve(face);
    solution_.iterations += s.iterations;
    if (s.status != SolveStatus::optimal) return false;
    solution_.activations = s.activations;
    // The multipliers of the cost over its largest term (the inner check's), as the stacked ν
    // of Σ (κ a / β)^p with β the largest κ a; the slack rows' are 0.
    double beta = 0.0;
    for (Eigen::Index i = 0; i < muscles_; ++i) beta = std::max(beta, kappa_[i] * s.activations[i]);
    if (!(beta > 0.0)) beta = 1.0;
    stacked_nu_.setZero();
    stacked_nu_.head(m) = s.scaled_multipliers.head(m);
    for (Eigen::Index r = 0; r < w; ++r) stacked_nu_[m + rows[static_cast<std::size_t>(r)]] = s.scaled_multipliers[m + r];
    // The most violated slack row joins; else the held row of the most wrong sign (ν > 0) leaves.
    y_ = kappa_.cwiseProduct(s.activations);
    Eigen::Index join = -1, leave = -1;
    double worst_violation = settings.tolerances.torque, worst_sign = settings.tolerances.kkt;
    // A held row's multiplier of the wrong sign (ν_r > 0) is judged by what clipping it to 0
    // would change in the stationarity of each muscle it acts on, relative to that muscle's terms
    // |∇f_i| + Σ_j |S_ji ν_j| (S = [A; G]; the cost over its largest term), as the claim judges
    // each muscle. Relative to the largest row's weight instead, the cone's rows over the
    // rotator cuff, whose terms are 1e-12 of the elbow's at p = 40 (solve_by_blocks), kept
    // multipliers of the wrong sign at their own scale, which the check clipped and then found
    // the cuff unstationary (KKT 0.8).
    Eigen::VectorXd terms(muscles_);
    for (Eigen::Index i = 0; i < muscles_; ++i) {
      const double y = kappa_[i] * s.activations[i] / beta;
      terms[i] = (p == 1.0 ? kappa_[i] / beta : p * kappa_[i] / beta * std::pow(y, p - 1.0)) +
                 stacked_.col(i).cwiseAbs().dot(stacked_nu_.cwiseAbs());
    }
    for (Eigen::Index r = 0; r < k; ++r) {
      if (!held[static_cast<std::size_t>(r)]) {
        double row = 0.0, extent = std::abs(g[r]), strongest = 0.0;  // as inequality_check
        for (Eigen::Index i = 0; i < muscles_; ++i) {
          row += G(r, i) * s.activations[i];
          extent += std::abs(G(r, i) * s.activations[i]);
          strongest = std::max(strongest, std::abs(G(r, i)));
        }
        extent = std::max(extent, strongest * s.activations.maxCoeff());
        const double violation = extent > 0.0 ? (row - g[r]) / extent : 0.0;
        if (violation > worst_violation) {
          worst_violation = violation;
          join = r;
        }
      } else if (stacked_nu_[m + r] > 0.0) {
        double wrong = 0.0;  // what clipping ν_r to 0 would change in a muscle's relative stationarity
        for (Eigen::Index i = 0; i < muscles_; ++i)
          if (G(r, i) != 0.0 && terms[i] > 0.0) wrong = std::max(wrong, stacked_nu_[m + r] * std::abs(G(r, i)) / terms[i]);
        if (wrong > worst_sign) {
          worst_sign = wrong;
          leave = r;
        }
      }
    }
    if (join < 0 && leave < 0) {
      for (Eigen::Index r = 0; r < k; ++r) stacked_nu_[m + r] = std::min(stacked_nu_[m + r], 0.0);
      return check_with_inequalities(problem, p, log_scale, beta);
    }
    if (join >= 0) held[static_cast<std::size_t>(join)] = 1;
    else held[static_cast<std::size_t>(leave)] = 0;
  }
  return false;
}

double ActivationSolver::feasibility_margin(const ActivationProblem& problem) {
  // Phase 1 of the simplex on A a = τ, G a + w = g, a in the box, 0 <= w <= W: W_k is more slack
  // than any box activation leaves (slack_capacity), so this system is feasible exactly when
  // the request is, and an infeasible answer comes with phase 1's Farkas ray, verified by the LP
  // (dense_lp.hpp). Where the dual method neither converges nor finds a ray that checks out.
  slack_system(problem);
  const LpStatus status =
      feasibility_lp_.solve(slack_e_, slack_b_, feasibility_c_, slack_lower_, slack_upper_);
  return status == LpStatus::infeasible ? feasibility_lp_.check().farkas : 0.0;
}

bool ActivationSolver::check_with_inequalities(const ActivationProblem& problem, double p, double log_scale,
                                               double beta) {
  const Eigen::MatrixXd& A = problem.torque_per_activation;
  const Eigen::Index m = axes_, k = inequalities_;
  SolveCheck& c = solution_.check;
  c.torque = relative_residual(A, problem.torques, solution_.activations, residual_);
  c.bounds = bound_violation(solution_.activations, zeros_, ones_);
  // Stationarity ∇f = Aᵀν + Gᵀ(-λ) with the stacked multipliers, complementarity of the bounds
  // (power_kkt_error) and of the inequalities (λ = -ν_G >= 0).
  c.optimality = power_kkt_error(stacked_, kappa_, p, beta, ones_, solution_.activations, stacked_nu_);
  solution_.inequality_multipliers = -stacked_nu_.tail(k);
  const InequalityCheck g = inequality_check(problem.inequality_matrix, problem.inequality_bounds,
                                             solution_.activations, solution_.inequality_multipliers);
  c.inequality = g.violation;
  c.optimality = std::max(c.optimality, g.complementarity);
  const ClaimTolerances& t = settings.tolerances;
  if (!(c.torque <= t.torque && c.bounds <= 0.0 && c.inequality <= t.torque && c.optimality <= t.kkt)) {
    solution_.inequality_multipliers.setZero();
    return false;
  }
  solution_.status = SolveStatus::optimal;
  // Multipliers of the cost itself, exp(log_scale) β^p ν, and of the cost over its largest term,
  // as check_power.
  double largest = 0.0;
  for (Eigen::Index i = 0; i < muscles_; ++i) largest = std::max(largest, kappa_[i] * solution_.activations[i]);
  const double scale = std::exp(log_scale + p * std::log(beta));
  solution_.axis_multipliers = scale * stacked_nu_.head(m);
  solution_.inequality_multipliers *= scale;
  if (largest > 0.0) {
    solution_.cost_log_scale = log_scale + p * std::log(largest);
    solution_.scaled_multipliers = std::exp(p * (std::log(beta) - std::log(largest))) * stacked_nu_.head(m);
  } else {
    solution_.cost_log_scale = -std::numeric_limits<double>::infinity();
    solution_.scaled_multipliers.setZero();
  }
  return true;
}

}  // namespace sinew
