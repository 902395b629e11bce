#include "sinew/optimisation/activation_solver.hpp"

#include <algorithm>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <vector>

#include "sinew/optimisation/scaling.hpp"

namespace sinew {

namespace {
// Muscle stress at full activation when only PCSA is known: f_max = 600 kPa · PCSA
// (seed eq. 3.16, Berme et al. 1987).
constexpr double specific_tension = 600e3;  // Pa
// min_max: the tie-breaking Σ a² solve may exceed the LP's optimal t by this fraction (well
// inside the gap tolerance the claim is checked to).
constexpr double min_max_slack = 1e-10;
// Rows whose dual-Hessian diagonals are within this factor of each other are left unscaled.
constexpr double row_balance = 1024.0;
// Room for the reason text, reserved once so that writing it allocates nothing.
constexpr std::size_t reason_capacity = 400;
// Margins δ (fractions of each bound) of the barrier method's strictly interior start, tried
// in turn: the wider one first, a start well inside the box.
constexpr double interior_margins[] = {1e-3, 1e-9};
// From an unfinished barrier point, activations below these fractions of the largest (or this
// close to their upper bound, relative) start the primal active-set method at the bound.
constexpr double crossover_snaps[] = {1e-6, 1e-4, 1e-2};
// Ratio of successive exponents in the continuation (solve_by_continuation).
constexpr double continuation_ratio = 1.2;
// Beyond the dual's limit, the primal steps after the barrier method (its finish and the
// continuation) floor each muscle's curvature by its own multiplier scale
// (PrimalNewton::own_scale_floor; docs/optimisation.md, Limits).
constexpr double own_scale_floor = 1.0;
// Rows whose weight |ν_j| max_i |A_ji| / κ_i is at most this fraction of the largest row's hold
// the block that solve_by_blocks solves apart; tried in turn (on the default model the girdle's
// rows are 1e-15 … 1e-88 of the elbow's when only the arm is loaded, and between 1e-10 and 1e-6
// under a hand load, with the arm's at 1e-35 below them).
constexpr double block_weights[] = {1e-10, 1e-6, 1e-13};
// The first, coarse solve of solve_by_blocks judges each muscle's stationarity relative to at
// least this fraction of the largest muscle's terms (PrimalNewton::stationarity_floor): above
// the first of block_weights, so that a muscle left out of the block but whose terms are small
// (down to 1e-10 of the largest) is still resolved to the face tolerance times 100 at its own scale.
constexpr double block_stationarity = 1e-8;

double weight(const ActivationProblem& problem, Eigen::Index i) {
  return problem.weights.size() ? problem.weights[i] : 1.0;
}

}  // namespace

const char* to_string(SolveStatus status) {
  switch (status) {
    case SolveStatus::optimal: return "optimal";
    case SolveStatus::infeasible: return "infeasible";
    case SolveStatus::not_converged: return "not_converged";
  }
  return "unknown";
}

const char* to_string(RangeStatus status) {
  switch (status) {
    case RangeStatus::ok: return "ok";
    case RangeStatus::others_infeasible: return "others_infeasible";
    case RangeStatus::not_converged: return "not_converged";
  }
  return "unknown";
}

bool power_form(const ActivationProblem& problem, Eigen::VectorXd& kappa, double& p,
                double& log_scale) {
  const Eigen::Index n = problem.torque_per_activation.cols();
  switch (problem.cost) {
    case Cost::min_max: return false;
    case Cost::sum_squares:
    case Cost::force_ratio_squared:  // (F/F_max)² = a² by F = a F_max (seed eq. 3.8)
      p = 2.0;
      break;
    case Cost::sum_power:
    case Cost::stress:
      p = problem.exponent;
      break;
  }
  // w a^p = (w^(1/p) a)^p; stress: w (a F_max / PCSA)^n = (w^(1/n) (F_max/PCSA) a)^n
  // (Crowninshield & Brand 1981).
  // (unweighted costs, the frame-loop case, need no pow per muscle)
  const bool unweighted = problem.weights.size() == 0;
  for (Eigen::Index i = 0; i < n; ++i) {
    kappa[i] = unweighted   ? 1.0
             : p == 2.0     ? std::sqrt(weight(problem, i))
                            : std::pow(weight(problem, i), 1.0 / p);
    if (problem.cost == Cost::stress)
      kappa[i] *= problem.max_force.size() ? problem.max_force[i] / problem.pcsa[i] : specific_tension;
  }
  const double largest = kappa.head(n).maxCoeff();
  kappa.head(n) /= largest;
  log_scale = p * std::log(largest);
  return true;
}

double objective(const ActivationProblem& problem, const Eigen::VectorXd& a) {
  double f = 0.0;
  if (problem.cost == Cost::min_max) {
    for (Eigen::Index i = 0; i < a.size(); ++i) f = std::max(f, weight(problem, i) * a[i]);
    return f;
  }
  Eigen::VectorXd kappa(a.size());
  double p = 2.0, log_scale = 0.0;
  power_form(problem, kappa, p, log_scale);
  // exp(log_scale) β^p Σ (κ a / β)^p with β = max κ a: no spurious over- or underflow.
  double beta = 0.0;
  for (Eigen::Index i = 0; i < a.size(); ++i) beta = std::max(beta, kappa[i] * a[i]);
  if (beta <= 0.0) return 0.0;
  for (Eigen::Index i = 0; i < a.size(); ++i) f += std::pow(kappa[i] * std::max(a[i], 0.0) / beta, p);
  return std::exp(log_scale + p * std::log(beta) + std::log(f));
}

std::string validate(const ActivationProblem& problem) {
  const Eigen::MatrixXd& A = problem.torque_per_activation;
  const Eigen::Index m = A.rows(), n = A.cols();
  if (m == 0 || n == 0) return "torque_per_activation: needs at least one axis and one muscle";
  if (!A.allFinite()) return "torque_per_activation: not finite";
  if (problem.torques.size() != m) return "torques: one value per axis expected";
  if (!problem.torques.allFinite()) return "torques: not finite";
  auto per_muscle = [&](const Eigen::VectorXd& x, const char* name, bool positive) -> std::string {
    if (x.size() == 0) return {};
    if (x.size() != n) return std::string(name) + ": one value per muscle expected";
    if (!x.allFinite() || (positive && (x.array() <= 0.0).any()))
      return std::string(name) + ": values must be finite and > 0";
    return {};
  };
  for (auto e : {per_muscle(problem.max_force, "max_force", true), per_muscle(problem.pcsa, "pcsa", true),
                 per_muscle(problem.weights, "weights", true)})
    if (!e.empty()) return e;
  const bool powered = problem.cost == Cost::sum_power || problem.cost == Cost::stress;
  if (powered && !(std::isfinite(problem.exponent) && problem.exponent >= 1.0))
    return "exponent: must be finite and >= 1";
  if (problem.cost == Cost::stress && problem.pcsa.size() == 0)
    return "pcsa: the stress cost needs the PCSA of every muscle";
  const Eigen::MatrixXd& G = problem.inequality_matrix;
  if (G.rows() != 0 && G.cols() != n) return "inequality_matrix: one column per muscle expected";
  if (problem.inequality_bounds.size() != G.rows()) return "inequality_bounds: one value per inequality expected";
  if (!G.allFinite() || !problem.inequality_bounds.allFinite()) return "inequalities: not finite";
  return {};
}

ActivationSolver::ActivationSolver(int axes, int muscles, int inequalities)
    : axes_(axes), muscles_(muscles), newton_(axes, muscles), primal_(axes, muscles), barrier_(axes, muscles),
      linear_lp_(axes + inequalities, muscles + inequalities),
      min_max_lp_(axes + muscles + inequalities, 2 * muscles + 1 + inequalities),
      slack_e_(Eigen::MatrixXd::Zero(axes + inequalities, muscles + inequalities)),
      slack_b_(axes + inequalities), slack_lower_(Eigen::VectorXd::Zero(muscles + inequalities)),
      slack_upper_(muscles + inequalities), linear_c_(Eigen::VectorXd::Zero(muscles + inequalities)),
      linear_duals_(axes + inequalities),
      min_max_e_(Eigen::MatrixXd::Zero(axes + muscles + inequalities, 2 * muscles + 1 + inequalities)),
      scaled_(axes, muscles), min_max_b_(Eigen::VectorXd::Zero(axes + muscles + inequalities)),
      min_max_duals_(axes + muscles + inequalities), min_max_c_(2 * muscles + 1 + inequalities),
      min_max_lower_(Eigen::VectorXd::Zero(2 * muscles + 1 + inequalities)),
      min_max_upper_(2 * muscles + 1 + inequalities), kappa_(muscles), row_(axes), b_(axes), h_(muscles),
      y_(muscles), torque_units_(Eigen::VectorXd::Ones(axes)), mu_(Eigen::VectorXd::Zero(axes)), nu_(Eigen::VectorXd::Zero(axes)), ray_(axes),
      residual_(axes), ones_(Eigen::VectorXd::Ones(muscles)), zeros_(Eigen::VectorXd::Zero(muscles)),
      upper_(Eigen::VectorXd::Ones(muscles)), nearest_a_(muscles), shrunk_b_(axes), shrunk_h_(muscles), barrier_point_(muscles),
      inequalities_(inequalities), stable_newton_(axes + inequalities, muscles),
      stacked_(axes + inequalities, muscles), stacked_scaled_(axes + inequalities, muscles),
      stacked_rhs_(axes + inequalities), stacked_b_(axes + inequalities), stacked_row_(axes + inequalities),
      stacked_units_(axes + inequalities), stacked_mu_(Eigen::VectorXd::Zero(axes + inequalities)),
      stacked_nu_(axes + inequalities), interior_mu_(axes + inequalities), interior_y_(muscles),
      shrunk_stacked_b_(axes + inequalities), rest_nu_(Eigen::VectorXd::Zero(axes)),
      rest_stacked_nu_(Eigen::VectorXd::Zero(axes + inequalities)),
      feasibility_lp_(axes + inequalities, muscles + inequalities),
      feasibility_c_(Eigen::VectorXd::Zero(muscles + inequalities)) {
  block_rows_.resize(axes);
  stable_newton_.set_equality_rows(axes);
  stable_newton_.torque_units = &stacked_units_;
  solution_.inequality_multipliers = Eigen::VectorXd::Zero(inequalities);
  solution_.activations = Eigen::VectorXd::Zero(muscles);
  solution_.torque_residual = Eigen::VectorXd::Zero(axes);
  solution_.axis_multipliers = Eigen::VectorXd::Zero(axes);
  solution_.scaled_multipliers = Eigen::VectorXd::Zero(axes);
  solution_.nearest_torques = Eigen::VectorXd::Zero(axes);
  solution_.failing_axes.reserve(axes);
  solution_.reason.reserve(reason_capacity);
  newton_.torque_units = &torque_units_;
  primal_.torque_units = &torque_units_;
  barrier_.torque_units = &torque_units_;
}

void ActivationSolver::set_reason(const char* format, ...) {
  char text[reason_capacity];
  va_list args;
  va_start(args, format);
  std::vsnprintf(text, sizeof text, format, args);
  va_end(args);
  solution_.reason.assign(text);  // within the reserved capacity: no allocation
}

const ActivationSolution& ActivationSolver::solve(const ActivationProblem& problem) {
  const Eigen::MatrixXd& A = problem.torque_per_activation;
  if (A.rows() != axes_ || A.cols() != muscles_ || problem.torques.size() != axes_)
    throw std::invalid_argument("ActivationSolver::solve: problem size differs from the solver's");
  solution_.failing_axes.clear();
  solution_.reason.clear();
  solution_.check = SolveCheck{};
  solution_.nearest_torques = problem.torques;
  solution_.axis_multipliers.setZero();
  solution_.scaled_multipliers.setZero();
  solution_.cost_log_scale = 0.0;
  solution_.iterations = 0;
  solution_.status = SolveStatus::not_converged;
  solution_.inequalities_unmet = false;
  solution_.inequality_multipliers.setZero();
  const Eigen::Index rows = problem.inequality_matrix.rows();
  if (rows != 0 && (rows != inequalities_ || problem.inequality_matrix.cols() != muscles_ ||
                    problem.inequality_bounds.size() != rows))
    throw std::invalid_argument("ActivationSolver::solve: inequality rows differ from the solver's");
  double p = 2.0, log_scale = 0.0;
  if (!power_form(problem, kappa_, p, log_scale)) solve_min_max(problem);
  else if (p == 1.0) solve_linear(problem, log_scale);
  else if (!solve_at_rest(problem, p, log_scale)) {
    if (rows != 0) solve_with_inequalities(problem, p, log_scale);
    else solve_power(problem, p, log_scale);
  }
  if (solution_.status == SolveStatus::optimal && problem.cost != Cost::min_max) {
    solution_.torque_residual = residual_;  // A a - τ at these activations, from the check
  } else {
    solution_.torque_residual.noalias() = A * solution_.activations;
    solution_.torque_residual -= problem.torques;
  }
  solution_.objective = 0.0;
  solution_.objective_log10 = -std::numeric_limits<double>::infinity();
  if (solution_.status == SolveStatus::optimal) {
    if (problem.cost == Cost::min_max) {
      for (Eigen::Index i = 0; i < muscles_; ++i)
        solution_.objective = std::max(solution_.objective, weight(problem, i) * solution_.activations[i]);
      solution_.objective_log10 = std::log10(solution_.objective);
    } else {
      double beta = 0.0, f = 0.0;
      for (Eigen::Index i = 0; i < muscles_; ++i) beta = std::max(beta, kappa_[i] * solution_.activations[i]);
      if (beta > 0.0) {
        for (Eigen::Index i = 0; i < muscles_; ++i) {
          const double y = kappa_[i] * solution_.activations[i] / beta;
          f += p == 2.0 ? y * y : std::pow(y, p);
        }
        // In log form first: the cost itself may exceed a double (stress, n >= 60).
        const double log_cost = log_scale + p * std::log(beta) + std::log(f);
        solution_.objective_log10 = log_cost / std::log(10.0);
        solution_.objective = std::exp(log_cost);
      }
    }
  }
  return solution_;
}

void ActivationSolver::scale(const ActivationProblem& problem, const Eigen::VectorXd& upper) {
  // Columns by κ (the cost becomes Σ y^p), then rows so that the dual Hessian of Σ y² with every
  // muscle free, M Mᵀ / 2, has a unit diagonal (Jacobi equilibration, by powers of two). When
  // the weights are equal and the rows within row_balance of each other, the problem's own
  // matrix is used as it is (no copy: the common frame-loop case stays as fast as before).
  const Eigen::MatrixXd& A = problem.torque_per_activation;
  const bool unweighted = (kappa_.array() == 1.0).all();
  double smallest = std::numeric_limits<double>::infinity(), largest = 0.0;
  b_.setZero();  // Σ_i (A_ji / κ_i)², column by column (vectorised)
  if (unweighted)
    for (Eigen::Index i = 0; i < muscles_; ++i) b_.noalias() += A.col(i).cwiseAbs2();
  else
    for (Eigen::Index i = 0; i < muscles_; ++i) b_.noalias() += A.col(i).cwiseAbs2() / (kappa_[i] * kappa_[i]);
  for (Eigen::Index j = 0; j < axes_; ++j) {
    row_[j] = inverse_power_of_two(std::sqrt(0.5 * b_[j]));
    smallest = std::min(smallest, row_[j]);
    largest = std::max(largest, row_[j]);
  }
  matrix_ = &A;
  if (unweighted && largest <= row_balance * smallest) {
    row_.setOnes();
    b_ = problem.torques;
  } else {
    for (Eigen::Index i = 0; i < muscles_; ++i) scaled_.col(i) = row_.cwiseProduct(A.col(i)) / kappa_[i];
    b_ = row_.cwiseProduct(problem.torques);
    matrix_ = &scaled_;
  }
  h_ = kappa_.cwiseProduct(upper);
  torque_units_ = row_.cwiseInverse();
}

bool ActivationSolver::check_power(const ActivationProblem& problem, double p, double log_scale,
                                   double beta) {
  // nu_ holds the multipliers ν of Σ (κ a / β)^p in the problem's units.
  const Eigen::MatrixXd& A = problem.torque_per_activation;
  SolveCheck& c = solution_.check;
  c.torque = relative_residual(A, problem.torques, solution_.activations, residual_);
  c.bounds = bound_violation(solution_.activations, zeros_, ones_);
  c.optimality = power_kkt_error(A, kappa_, p, beta, ones_, solution_.activations, nu_);
  const ClaimTolerances& t = settings.tolerances;
  if (!(c.torque <= t.torque && c.bounds <= 0.0 && c.optimality <= t.kkt)) return false;
  solution_.status = SolveStatus::optimal;
  // λ of the cost itself: exp(log_scale) β^p ν; of the cost over its largest term
  // exp(log_scale) β'^p, β' = max κ a: (β / β')^p ν.
  double largest = 0.0;
  for (Eigen::Index i = 0; i < muscles_; ++i) largest = std::max(largest, kappa_[i] * solution_.activations[i]);
  solution_.axis_multipliers = std::exp(log_scale + p * std::log(beta)) * nu_;
  if (largest > 0.0) {
    solution_.cost_log_scale = log_scale + p * std::log(largest);
    solution_.scaled_multipliers = std::exp(p * (std::log(beta) - std::log(largest))) * nu_;
  } else {
    solution_.cost_log_scale = -std::numeric_limits<double>::infinity();
    solution_.scaled_multipliers.setZero();
  }
  return true;
}

bool ActivationSolver::solve_at_rest(const ActivationProblem& problem, double p, double log_scale) {
  // Σ (κ a)^p >= 0 vanishes only at a = 0, so where a = 0 meets the request it is the answer,
  // priced by ν = 0. The dual method would reach it only in the limit from a warm start: its
  // stopping test is relative to the torques in play, which vanish with a, so it stalls at its
  // iteration limit before its cold restart finds μ = 0 (100 steps, 0.4 ms on the default model
  // at rest). The warm start is kept: zero multipliers name no active set, and the last
  // answer's serve the next request (a drag of a load through zero) far better.
  if ((problem.torques.array() != 0.0).any()) return false;
  const Eigen::Index rows = problem.inequality_matrix.rows();
  if (rows != 0 && (problem.inequality_bounds.array() < 0.0).any()) return false;
  solution_.activations.setZero();
  solution_.iterations = 0;
  bool optimal;
  // Without an earlier answer to keep (a cold start, as at the start of a run's block), the
  // zero multipliers become the warm start, as the dual method's cold solve of this request
  // leaves them: a run's frames after it are then those of every earlier build to the bit.
  const bool keep = p <= settings.dual_exponent_limit;
  if (rows == 0) {
    nu_.swap(rest_nu_);
    optimal = check_power(problem, p, log_scale, 1.0);
    nu_.swap(rest_nu_);
    if (optimal && keep && warm_exponent_ == 0.0) nu_.setZero(), warm_exponent_ = p;
  } else {
    stack_rows(problem);  // (the check weighs the stacked rows)
    stacked_nu_.swap(rest_stacked_nu_);
    optimal = check_with_inequalities(problem, p, log_scale);
    stacked_nu_.swap(rest_stacked_nu_);
    if (optimal && keep && stable_warm_exponent_ == 0.0) stacked_nu_.setZero(), stable_warm_exponent_ = p;
  }
  return optimal;
}

void ActivationSolver::solve_power(const ActivationProblem& problem, double p, double log_scale) {
  // The dual for p up to dual_exponent_limit (usually the answer, in a step or two from the
  // warm start); the barrier method beyond it, or when the dual's answer fails its check.
  scale(problem, upper_);
  if (p <= settings.dual_exponent_limit) {
    const bool warm = warm_exponent_ == p;
    if (warm) mu_ = nu_.cwiseQuotient(row_);  // ν = diag(row) μ
    const DualStatus status = newton_.solve(*matrix_, b_, p, h_, warm, mu_, y_);
    solution_.iterations = newton_.iterations();
    solution_.activations = y_.cwiseQuotient(kappa_).cwiseMin(1.0).cwiseMax(0.0);
    nu_ = row_.cwiseProduct(mu_);
    if (status == DualStatus::infeasible) {
      warm_exponent_ = 0.0;
      ray_ = nu_;
      report_unsolved(problem, "the dual Newton method found the request infeasible", &ray_);
      return;
    }
    warm_exponent_ = status == DualStatus::converged ? p : 0.0;
    if (check_power(problem, p, log_scale, 1.0)) return;
    // What the dual cannot represent (a tiny activation behind a huge moment arm): the primal
    // active-set Newton method from the dual's answer, which is nearly right.
    if (solve_primal(problem, p, log_scale)) return;
  }
  solve_barrier(problem, p, log_scale);
}

bool ActivationSolver::solve_primal(const ActivationProblem& problem, double p, double log_scale) {
  // From the dual's answer y_ (in the units of scale()), in units where the largest activation
  // is about 1 so that y^p neither under- nor overflows: y = κ a / β, M y = b / β.
  double beta = y_.maxCoeff();
  if (!(beta > 0.0)) beta = 1.0;
  y_ /= beta;
  shrunk_b_ = b_ / beta;
  shrunk_h_ = h_ / beta;
  last_primal_ = primal_.solve(*matrix_, shrunk_b_, p, shrunk_h_, y_, mu_);
  last_primal_beta_ = beta;
  solution_.iterations += primal_.iterations();
  solution_.activations = (beta * y_).cwiseQuotient(kappa_).cwiseMin(1.0).cwiseMax(0.0);
  nu_ = row_.cwiseProduct(mu_) / beta;  // ν of Σ (κ a / β)^p
  return check_power(problem, p, log_scale, beta);
}


void ActivationSolver::solve_barrier(const ActivationProblem& problem, double p, double log_scale) {
  // A strictly interior start: the Σ y² answer on the box shrunk by δ on both sides,
  // y = δ h + y', M y' = b - δ M h, 0 <= y' <= (1 - 2δ) h.
  DualStatus start = DualStatus::stalled;
  for (double delta : interior_margins) {
    shrunk_b_ = b_;
    shrunk_b_.noalias() -= *matrix_ * (delta * h_);
    shrunk_h_ = (1.0 - 2.0 * delta) * h_;
    start = newton_.solve(*matrix_, shrunk_b_, 2.0, shrunk_h_, false, mu_, y_);
    solution_.iterations += newton_.iterations();
    if (start == DualStatus::converged) {
      y_ += delta * h_;
      break;
    }
  }
  warm_exponent_ = 0.0;  // mu_ is about to hold the barrier method's multipliers
  if (start != DualStatus::converged) {
    // None with a margin (e.g. a 1e15 moment arm that needs an activation of 1e-16): the
    // Σ y² answer on the whole box moved just inside it, off M y = b; the barrier method's
    // first steps restore the torques.
    const DualStatus full = newton_.solve(*matrix_, b_, 2.0, h_, false, mu_, y_);
    solution_.iterations += newton_.iterations();
    if (full == DualStatus::infeasible) {
      solution_.activations = y_.cwiseQuotient(kappa_).cwiseMin(1.0).cwiseMax(0.0);
      ray_ = row_.cwiseProduct(mu_);
      report_unsolved(problem, "the Σ a² Newton method (the barrier method's start) found the request infeasible",
                      &ray_);
      return;
    }
    y_ = (1.0 - interior_margins[0]) * y_ + (0.5 * interior_margins[0]) * h_;
  }
  const BarrierStatus status = barrier_.solve(*matrix_, b_, p, h_, y_, mu_);
  solution_.iterations += barrier_.iterations();
  solution_.activations = y_.cwiseQuotient(kappa_).cwiseMin(1.0).cwiseMax(0.0);
  nu_ = row_.cwiseProduct(mu_);  // ν of Σ (κ a / β)^p
  if (check_power(problem, p, log_scale, barrier_.beta())) return;
  const bool beyond = p > settings.dual_exponent_limit;
  barrier_point_ = y_;
  if (beyond && solve_by_blocks(problem, p, log_scale)) return;
  y_ = barrier_point_;
  // The finish from the barrier's point, and the continuation in p, each with the primal
  // method's curvature floored per muscle by its own scale (beyond the dual's limit: it
  // finishes p = 15 … 25 and 50 on the default model where the face-wide floor alone crawls),
  // then with the face-wide floor alone (which finishes others; docs/optimisation.md, Limits).
  // For large p the barrier stalls far from the answer and its point may name no face the
  // finish can use: the continuation from Σ y² then.
  // Then each again with the torque-restoring part of the primal step taken apart from the
  // line search (PrimalNewton::separate_torque_step), which finishes others (p = 30 … 50 with
  // the seed's axes).
  struct Restore {
    PrimalNewton& primal;
    ~Restore() {
      primal.own_scale_floor = 0.0;
      primal.separate_torque_step = false;
    }
  } restore{primal_};
  struct Variant {
    double floor;
    bool split;
  };
  const Variant finishes[] = {{own_scale_floor, false}, {own_scale_floor, true}, {0.0, false}};
  const Variant continuations[] = {{0.0, false}, {own_scale_floor, false}, {own_scale_floor, true}};
  for (const Variant& v : finishes) {
    if (!beyond && v.floor != 0.0) continue;  // p <= 3 (the dual's answer failed): as it was
    primal_.own_scale_floor = v.floor;
    primal_.separate_torque_step = v.split;
    if (cross_over(problem, p, log_scale)) return;
    y_ = barrier_point_;  // (cross_over keeps the barrier's point there)
  }
  if (settings.exponent_continuation) {
    for (const Variant& v : continuations) {
      if (!beyond && v.floor != 0.0) continue;
      primal_.own_scale_floor = v.floor;
      primal_.separate_torque_step = v.split;
      if (solve_by_continuation(problem, p, log_scale)) return;
    }
  }
  char why[220];
  std::snprintf(why, sizeof why,
                "the barrier method %s after %d Newton steps, then the active-set finish and the continuation "
                "in p left torque residual %.2g and KKT residual %.2g (tolerances %.0e, %.0e)",
                status == BarrierStatus::converged ? "converged" : "stalled", barrier_.iterations(),
                solution_.check.torque, solution_.check.optimality, settings.tolerances.torque,
                settings.tolerances.kkt);
  report_unsolved(problem, why, nullptr);
}

bool ActivationSolver::solve_by_continuation(const ActivationProblem& problem, double p, double log_scale) {
  // Continuation in the exponent: from the exact Σ y² answer, the primal active-set method at
  // p_k = 1.5 p_(k-1) from the answer at p_(k-1), up to p. Each step changes the answer little,
  // so each primal solve starts near its answer; the intermediate answers are not claims (only
  // the last, at p, is checked).
  const DualStatus start = newton_.solve(*matrix_, b_, 2.0, h_, false, mu_, y_);
  solution_.iterations += newton_.iterations();
  warm_exponent_ = 0.0;
  if (start != DualStatus::converged) return false;
  for (double q = std::min(p, 2.0 * continuation_ratio); q < p; q = std::min(p, q * continuation_ratio)) {
    double beta = y_.maxCoeff();
    if (!(beta > 0.0)) beta = 1.0;
    y_ /= beta;
    shrunk_b_ = b_ / beta;
    shrunk_h_ = h_ / beta;
    const PrimalStatus status = primal_.solve(*matrix_, shrunk_b_, q, shrunk_h_, y_, mu_);
    solution_.iterations += primal_.iterations();
    y_ *= beta;
    if (status != PrimalStatus::converged) return false;
  }
  return solve_primal(problem, p, log_scale);
}

bool ActivationSolver::solve_by_blocks(const ActivationProblem& problem, double p, double log_scale) {
  // Muscles acting only about axes whose multipliers are negligible next to the others' (on the
  // default model the shoulder girdle's, about SC and AC, when only the arm is asked for a
  // torque: their terms of stationarity are 1e-15 of the arm's at p = 100, since any activation
  // below the largest costs next to nothing there) form a block that one Newton system cannot
  // resolve at its own scale, while the claim checks every muscle against its own terms. So:
  // a coarse answer, each muscle's stationarity judged against at least block_stationarity of
  // the largest muscle's terms (PrimalNewton::stationarity_floor), which fixes every muscle
  // outside the block to the claim's accuracy; then that block alone,
  // min Σ_B w a^p s.t. A_RB a_B = τ_R − A_RO a_O on its rows R, by a solver of its size (with
  // every method here, so a block within the block is split again; R excludes the row of the
  // largest weight, so each level is smaller); and the joined answer checked as any other. The
  // block's cost is below the others' rounding, so fixing the others changes their answer by
  // less than the claim can see; the check, in the problem's units, says whether it did.
  // Allocates (the block's solver): it runs only where the barrier method has failed. The
  // coarse answer from the barrier's point (as cross_over), then along p (as
  // solve_by_continuation), each with the primal variants of solve_barrier; each coarse answer
  // that converges is split, until one joined answer passes.
  struct Restore {
    PrimalNewton& primal;
    ~Restore() { primal.stationarity_floor = 0.0; }
  } restore{primal_};
  for (int attempt = 0; attempt < 6; ++attempt) {
    primal_.stationarity_floor = block_stationarity;
    primal_.own_scale_floor = attempt % 3 == 2 ? 0.0 : own_scale_floor;
    primal_.separate_torque_step = attempt % 3 == 1;
    last_primal_ = PrimalStatus::stalled;
    last_primal_beta_ = 0.0;  // (set by solve_primal: whether a coarse answer was reached at p)
    if (attempt < 3) {
      y_ = barrier_point_;
      if (cross_over(problem, p, log_scale)) return true;
    } else if (settings.exponent_continuation) {
      if (solve_by_continuation(problem, p, log_scale)) return true;
    }
    // A coarse answer that stalled is split too: what stalls is often the block itself (along
    // examples/arm_raise at p = 100, the anconeus, at 0.47 of the largest activation and so of
    // 1e-33 of its cost, zigzags by 1e-4 each step, a move the line search over the whole cost
    // cannot see, until the iteration limit, and the infraspinatus with it), while the muscles
    // outside it are settled. The joined answer is checked as any other, so a split from an
    // unsettled answer can only fail, never pass wrongly.
    if (!(last_primal_beta_ > 0.0)) continue;
    const Eigen::VectorXd coarse_a = solution_.activations, coarse_nu = nu_;
    for (double weight : block_weights) {
      if (split_block(problem, p, log_scale, weight)) return true;
      solution_.activations = coarse_a;
      nu_ = coarse_nu;
    }
  }
  return false;
}

bool ActivationSolver::split_block(const ActivationProblem& problem, double p, double log_scale, double weight) {
  const Eigen::MatrixXd& A = problem.torque_per_activation;
  const Eigen::Index m = axes_, n = muscles_;
  // ν (nu_) of Σ (κ a / β)^p with β the primal start's; the rows' weights |ν_j| max_i |A_ji| / κ_i
  // (what the row adds to its strongest muscle's stationarity).
  double largest_weight = 0.0;
  for (Eigen::Index j = 0; j < m; ++j) {
    double arm = 0.0;
    for (Eigen::Index i = 0; i < n; ++i) arm = std::max(arm, std::abs(A(j, i)) / kappa_[i]);
    block_rows_[j] = std::abs(nu_[j]) * arm;
    largest_weight = std::max(largest_weight, block_rows_[j]);
  }
  if (!(largest_weight > 0.0)) return false;
  std::vector<Eigen::Index> rows, block, others;
  std::vector<char> in_rows(static_cast<std::size_t>(m));
  for (Eigen::Index j = 0; j < m; ++j)
    if ((in_rows[static_cast<std::size_t>(j)] = block_rows_[j] <= weight * largest_weight)) rows.push_back(j);
  for (Eigen::Index i = 0; i < n; ++i) {
    bool inside = false, outside = false;
    for (Eigen::Index j = 0; j < m; ++j) {
      if (A(j, i) == 0.0) continue;
      (in_rows[static_cast<std::size_t>(j)] ? inside : outside) = true;
    }
    (inside && !outside ? block : others).push_back(i);
  }
  if (rows.empty() || block.empty()) return false;
  const Eigen::Index r = static_cast<Eigen::Index>(rows.size()), b = static_cast<Eigen::Index>(block.size());
  ActivationProblem sub;
  sub.cost = problem.cost;
  sub.exponent = problem.exponent;
  sub.torque_per_activation.resize(r, b);
  sub.torques.resize(r);
  for (Eigen::Index k = 0; k < r; ++k) {
    const Eigen::Index j = rows[static_cast<std::size_t>(k)];
    double rest = problem.torques[j];
    for (Eigen::Index i : others) rest -= A(j, i) * solution_.activations[i];
    sub.torques[k] = rest;
    for (Eigen::Index c = 0; c < b; ++c) sub.torque_per_activation(k, c) = A(j, block[static_cast<std::size_t>(c)]);
  }
  auto pick = [&](const Eigen::VectorXd& x, Eigen::VectorXd& out) {
    if (x.size() == 0) return;
    out.resize(b);
    for (Eigen::Index c = 0; c < b; ++c) out[c] = x[block[static_cast<std::size_t>(c)]];
  };
  pick(problem.weights, sub.weights);
  pick(problem.max_force, sub.max_force);
  pick(problem.pcsa, sub.pcsa);
  ActivationSolver inner(static_cast<int>(r), static_cast<int>(b));
  inner.settings = settings;
  const ActivationSolution& s = inner.solve(sub);
  solution_.iterations += s.iterations;
  if (s.status != SolveStatus::optimal) return false;
  // Joined: the block's activations, the coarse answer's multipliers of the other rows and the
  // block's of its rows, all as ν of the cost over its largest term, Σ (κ a / β')^p.
  for (Eigen::Index c = 0; c < b; ++c) solution_.activations[block[static_cast<std::size_t>(c)]] = s.activations[c];
  double joined = 0.0;
  for (Eigen::Index i = 0; i < n; ++i) joined = std::max(joined, kappa_[i] * solution_.activations[i]);
  if (!(joined > 0.0)) return false;
  const double log_joined = log_scale + p * std::log(joined);  // log max_i w_i a_i^p
  nu_ *= std::exp(p * (std::log(last_primal_beta_) - std::log(joined)));
  for (Eigen::Index k = 0; k < r; ++k)
    nu_[rows[static_cast<std::size_t>(k)]] =
        std::isfinite(s.cost_log_scale) ? s.scaled_multipliers[k] * std::exp(s.cost_log_scale - log_joined) : 0.0;
  y_ = kappa_.cwiseProduct(solution_.activations);
  return check_power(problem, p, log_scale, joined);
}

bool ActivationSolver::cross_over(const ActivationProblem& problem, double p, double log_scale) {
  // A muscle whose optimum is 0 with a vanishing bound multiplier (the shoulder girdle's, whose
  // muscles can only cancel each other about SC when SC is asked for no torque) approaches its
  // bound only as τ^(1/p) on the central path: for p = 6 it stalls at 1e-4 of the largest
  // activation. The barrier's point names the face instead, and the primal active-set method
  // finishes on it: activations below a fraction of the largest start at 0, from the smallest
  // fraction up, each face checked; then the active-set method from the first, free to release
  // bounds.
  const double largest = y_.maxCoeff();
  barrier_point_ = y_;
  primal_.release_bounds = false;
  bool solved = false;
  for (double snap : crossover_snaps) {
    for (Eigen::Index i = 0; i < muscles_; ++i) {
      y_[i] = barrier_point_[i];
      if (y_[i] <= snap * largest) y_[i] = 0.0;
      else if (h_[i] - y_[i] <= snap * h_[i]) y_[i] = h_[i];
    }
    if ((solved = solve_primal(problem, p, log_scale))) break;
  }
  primal_.release_bounds = true;
  if (!solved) {
    for (Eigen::Index i = 0; i < muscles_; ++i)
      y_[i] = barrier_point_[i] <= crossover_snaps[0] * largest ? 0.0 : barrier_point_[i];
    solved = solve_primal(problem, p, log_scale);
  }
  return solved;
}

double ActivationSolver::slack_capacity(const ActivationProblem& problem, Eigen::Index k) {
  return std::abs(problem.inequality_bounds[k]) + problem.inequality_matrix.row(k).cwiseAbs().sum() + 1.0;
}

void ActivationSolver::slack_system(const ActivationProblem& problem) {
  const Eigen::Index m = axes_, n = muscles_, k = inequalities_;
  slack_e_.setZero();
  slack_e_.topLeftCorner(m, n) = problem.torque_per_activation;
  slack_e_.bottomLeftCorner(k, n) = problem.inequality_matrix;
  slack_e_.bottomRightCorner(k, k).setIdentity();
  slack_b_.head(m) = problem.torques;
  slack_b_.tail(k) = problem.inequality_bounds;
  slack_upper_.head(n) = upper_;
  for (Eigen::Index j = 0; j < k; ++j) slack_upper_[n + j] = slack_capacity(problem, j);
}

void ActivationSolver::solve_linear(const ActivationProblem& problem, double log_scale) {
  const Eigen::Index n = muscles_, k = problem.inequality_matrix.rows();
  LpStatus status;
  if (k == 0) {
    status = linear_lp_.solve(problem.torque_per_activation, problem.torques, kappa_, zeros_, upper_);
  } else {
    slack_system(problem);
    linear_c_.head(n) = kappa_;
    status = linear_lp_.solve(slack_e_, slack_b_, linear_c_, slack_lower_, slack_upper_);
  }
  solution_.iterations = linear_lp_.iterations();
  solution_.activations = linear_lp_.x().head(n);
  if (k == 0) {
    linear_lp_.duals(nu_);
    if (status == LpStatus::optimal && check_power(problem, 1.0, log_scale, 1.0)) return;
  } else {
    linear_lp_.duals(linear_duals_);
    stack_rows(problem);
    stacked_nu_ = linear_duals_;
    if (status == LpStatus::optimal && check_with_inequalities(problem, 1.0, log_scale)) return;
  }
  if (status == LpStatus::infeasible && k != 0 && linear_lp_.check().farkas > settings.tolerances.farkas) {
    solution_.check.farkas = linear_lp_.check().farkas;
    rows_infeasible(problem);
    return;
  }
  if (status == LpStatus::infeasible && k == 0) {
    ray_ = nu_;
    report_unsolved(problem, "the simplex method found the request infeasible", &ray_);
    return;
  }
  char why[200];
  const LpCheck& c = linear_lp_.check();
  std::snprintf(why, sizeof why,
                "the simplex method ended %s (row residual %.2g, duality gap %.2g; tolerances %.0e, %.0e)",
                to_string(status), c.residual, c.gap, settings.tolerances.torque, settings.tolerances.gap);
  report_unsolved(problem, why, nullptr);
}

void ActivationSolver::solve_min_max(const ActivationProblem& problem) {
  const Eigen::Index m = axes_, n = muscles_, k = problem.inequality_matrix.rows();
  const Eigen::Index rows = m + n + k, cols = 2 * n + 1 + k;
  // min t  s.t.  A a = τ,  w_i a_i - t + s_i = 0,  G a + r = g,  0 <= a <= 1,  t, s in [0, max w],
  // 0 <= r <= W_k (as solve_linear).
  double t_max = 0.0;
  for (Eigen::Index i = 0; i < n; ++i) t_max = std::max(t_max, weight(problem, i));
  kappa_.setOnes();  // (power_form leaves κ for min_max; the Σ a² steps below use the plain units)
  min_max_e_.topLeftCorner(m, n) = problem.torque_per_activation;
  min_max_b_.head(m) = problem.torques;
  min_max_c_.setZero();
  min_max_c_[n] = 1.0;
  min_max_upper_.head(n).setOnes();
  min_max_upper_.segment(n, n + 1).setConstant(t_max);
  for (Eigen::Index i = 0; i < n; ++i) {
    min_max_e_(m + i, i) = weight(problem, i);
    min_max_e_(m + i, n) = -1.0;
    min_max_e_(m + i, n + 1 + i) = 1.0;
  }
  if (k != 0) {
    const Eigen::MatrixXd& G = problem.inequality_matrix;
    min_max_e_.block(m + n, 0, k, n) = G;
    min_max_e_.block(m + n, 2 * n + 1, k, k).setIdentity();
    min_max_b_.segment(m + n, k) = problem.inequality_bounds;
    for (Eigen::Index j = 0; j < k; ++j) min_max_upper_[2 * n + 1 + j] = slack_capacity(problem, j);
  }
  const LpStatus status = min_max_lp_.solve(min_max_e_.topLeftCorner(rows, cols), min_max_b_.head(rows),
                                            min_max_c_.head(cols), min_max_lower_.head(cols),
                                            min_max_upper_.head(cols));
  solution_.iterations = min_max_lp_.iterations();
  warm_exponent_ = 0.0;  // μ will belong to the tie-break problem
  min_max_lp_.duals(min_max_duals_.head(rows));  // the axis rows come first
  solution_.activations = min_max_lp_.x().head(n);
  if (status != LpStatus::optimal) {
    if (status == LpStatus::infeasible && k != 0 && min_max_lp_.check().farkas > settings.tolerances.farkas) {
      solution_.check.farkas = min_max_lp_.check().farkas;
      rows_infeasible(problem);
      return;
    }
    ray_ = min_max_duals_.head(m);
    char why[200];
    const LpCheck& c = min_max_lp_.check();
    std::snprintf(why, sizeof why,
                  "the min/max simplex ended %s (row residual %.2g, duality gap %.2g; tolerances %.0e, %.0e)",
                  to_string(status), c.residual, c.gap, settings.tolerances.torque, settings.tolerances.gap);
    report_unsolved(problem, why, status == LpStatus::infeasible && k == 0 ? &ray_ : nullptr);
    return;
  }
  // The LP optimum is rarely unique: among activations within t*, take the least Σ a² (with
  // the rows: by the dual method over them, as solve_with_inequalities).
  const double t = min_max_lp_.objective() * (1.0 + min_max_slack);
  const double lower_bound = min_max_lp_.check().dual_bound;  // proven: no activations do better
  for (Eigen::Index i = 0; i < n; ++i) {
    upper_[i] = std::min(1.0, t / weight(problem, i));
    kappa_[i] = 1.0;
  }
  DualStatus tie;
  if (k == 0) {
    scale(problem, upper_);
    tie = newton_.solve(*matrix_, b_, 2.0, h_, false, mu_, y_);
    solution_.iterations += newton_.iterations();
  } else {
    stack_rows(problem);
    tie = stable_newton_.solve(stacked_scaled_, stacked_b_, 2.0, h_, false, stacked_mu_, y_);
    solution_.iterations += stable_newton_.iterations();
    stable_warm_exponent_ = 0.0;
  }
  upper_.setOnes();
  SolveCheck& c = solution_.check;
  solution_.inequality_multipliers.setZero();
  auto claim = [&](const Eigen::Ref<const Eigen::VectorXd>& a) {
    solution_.activations = a.cwiseMin(1.0).cwiseMax(0.0);
    double largest = 0.0;
    for (Eigen::Index i = 0; i < n; ++i) largest = std::max(largest, weight(problem, i) * solution_.activations[i]);
    c.torque = relative_residual(problem.torque_per_activation, problem.torques, solution_.activations, residual_);
    c.bounds = bound_violation(solution_.activations, zeros_, ones_);
    if (k != 0)
      c.inequality = inequality_check(problem.inequality_matrix, problem.inequality_bounds, solution_.activations,
                                      solution_.inequality_multipliers).violation;
    const double excess = std::max(largest - lower_bound, 0.0);
    c.optimality = excess == 0.0 ? 0.0 : excess / std::max(largest, std::abs(lower_bound));
    return c.torque <= settings.tolerances.torque && c.bounds <= 0.0 && c.inequality <= settings.tolerances.torque &&
           c.optimality <= settings.tolerances.gap;
  };
  if ((tie == DualStatus::converged && claim(y_)) || claim(min_max_lp_.x().head(n))) {
    solution_.status = SolveStatus::optimal;
    solution_.axis_multipliers = min_max_duals_.head(m);
    if (k != 0) solution_.inequality_multipliers = (-min_max_duals_.segment(m + n, k)).cwiseMax(0.0);
    return;
  }
  char why[200];
  std::snprintf(why, sizeof why,
                "the min/max answer failed its check: torque residual %.2g, inequality violation %.2g, max w a above "
                "the proven bound by %.2g (tolerances %.0e, %.0e)",
                c.torque, c.inequality, c.optimality, settings.tolerances.torque, settings.tolerances.gap);
  report_unsolved(problem, why, nullptr);
}

void ActivationSolver::report_unsolved(const ActivationProblem& problem, const char* why,
                                       const Eigen::VectorXd* ray) {
  const Eigen::MatrixXd& A = problem.torque_per_activation;
  warm_exponent_ = 0.0;
  solution_.status = SolveStatus::not_converged;
  // The nearest achievable torques, from the failed solve's activations.
  nearest_a_ = solution_.activations;
  newton_.nearest(A, problem.torques, upper_, nearest_a_);
  solution_.nearest_torques.noalias() = A * nearest_a_;
  const double reach = relative_residual(A, problem.torques, nearest_a_, residual_);
  if (reach <= settings.tolerances.torque) {
    set_reason("%s; the request is within reach (the nearest torques meet it to %.2g)", why, reach);
    return;
  }
  // The residual τ - A a of the box least squares is a Farkas ray: at its minimiser
  // (Aᵀr)_i > 0 only where a_i = 1 and < 0 only where a_i = 0, so F(r) = |r|² > 0.
  residual_ = -residual_;
  double margin = farkas_margin(A, problem.torques, zeros_, upper_, residual_);
  if (ray && !(margin > settings.tolerances.farkas))
    margin = std::max(margin, farkas_margin(A, problem.torques, zeros_, upper_, *ray));
  solution_.check.farkas = margin;
  if (!(margin > settings.tolerances.farkas)) {
    set_reason("%s; infeasibility not proven either (Farkas margin %.2g, needs > %.0e)", why, margin,
               settings.tolerances.farkas);
    return;
  }
  solution_.status = SolveStatus::infeasible;
  solution_.activations = nearest_a_;
  double torque_scale = 0.0;
  for (Eigen::Index j = 0; j < axes_; ++j)
    torque_scale = std::max(torque_scale, std::abs(problem.torques[j]) + A.row(j).cwiseAbs().dot(nearest_a_.transpose()));
  const double tolerance = settings.failing_axis_tolerance * torque_scale;
  Eigen::Index worst = 0;
  double worst_miss = -1.0;
  for (Eigen::Index j = 0; j < axes_; ++j) {
    const double miss = std::abs(solution_.nearest_torques[j] - problem.torques[j]);
    if (miss > tolerance) solution_.failing_axes.push_back(static_cast<int>(j));
    if (miss > worst_miss) {
      worst_miss = miss;
      worst = j;
    }
  }
  if (solution_.failing_axes.empty()) solution_.failing_axes.push_back(static_cast<int>(worst));
}

}  // namespace sinew
