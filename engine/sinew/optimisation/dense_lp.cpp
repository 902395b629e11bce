#include "sinew/optimisation/dense_lp.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <vector>

#include <coin/ClpSimplex.hpp>

#include "sinew/optimisation/scaling.hpp"

namespace sinew {

namespace {
constexpr double kUnbounded = std::numeric_limits<double>::infinity();
// Reduced costs below this fraction of the sizes of their terms count as optimal.
constexpr double optimality_tolerance = 1e-11;
// Tableau entries (O(1) after equilibration) below this are rounding noise: they neither limit
// the ratio test nor are pivoted on. Any larger entry limits the step, however small: with a
// huge moment arm in the row, ignoring it lets a basic activation cross its bound by an amount
// that costs whole N·m once clamped.
constexpr double pivot_tolerance = 1e-12;
// Phase 1 ends feasible when the artificials sum below this, relative to the rhs scale.
constexpr double feasibility_tolerance = 1e-10;
// After this many pivots without progress, Bland's rule (smallest index) prevents cycling.
constexpr int degenerate_limit = 30;
// Ruiz sweeps: each halves the log-spread of row and column sizes; a few suffice.
constexpr int equilibration_sweeps = 4;
// A warm basis column is pivoted in only on an entry above this (O(1) after equilibration):
// smaller, the basis is taken as singular for this E and the solve starts cold.
constexpr double warm_pivot_tolerance = 1e-9;
// A warm basis is primal feasible when its basic values are within their bounds to this
// (relative) rounding; phase 2's ratio test holds them there from then on.
constexpr double warm_feasibility_tolerance = 1e-11;
// A warm basis is dual feasible (its reduced costs optimal) to this fraction of their terms.
constexpr double warm_dual_tolerance = 1e-9;
}  // namespace

DenseLp::DenseLp(int max_rows, int max_cols)
    : tableau_(max_rows, max_cols + max_rows), e_(max_rows, max_cols), b_(max_rows),
      sign_(max_rows), residual_(max_rows), x_(max_cols + max_rows), lower_(max_cols + max_rows),
      upper_(max_cols + max_rows), cost_(max_cols + max_rows), reduced_(max_cols + max_rows),
      reduced_scale_(max_cols + max_rows),
      row_scale_(max_rows), col_scale_(max_cols), solution_(max_cols), duals_(max_rows),
      check_residual_(max_rows), cost_in_(max_cols), basis_(max_rows), is_basic_(max_cols + max_rows) {
  rescue_.basic.reserve(static_cast<std::size_t>(max_rows));
  rescue_.at_upper.reserve(static_cast<std::size_t>(max_cols));
}

void DenseLp::price() {
  const int total = cols_ + rows_;
  for (int j = 0; j < total; ++j) {
    double d = cost_[j], scale = std::abs(cost_[j]);
    for (int i = 0; i < rows_; ++i) {
      const double t = cost_[basis_[i]] * tableau_(i, j);
      d -= t;
      scale += std::abs(t);
    }
    reduced_[j] = is_basic_[j] ? 0.0 : d;
    reduced_scale_[j] = scale;
  }
}

LpStatus DenseLp::run() {
  const int total = cols_ + rows_;
  price();
  int degenerate = 0;
  bool fresh = true;  // reduced costs just recomputed (not updated pivot by pivot)
  for (;;) {
    if (iterations_ >= max_iterations) return LpStatus::iteration_limit;
    // Entering column: Dantzig's largest improving reduced cost, Bland's rule when stalling.
    // A reduced cost counts when it exceeds the rounding of its own terms, not the largest
    // cost's: columns whose costs differ by 1e15 (a huge moment arm) still price correctly.
    int enter = -1;
    double best = 0.0;
    for (int j = 0; j < total; ++j) {
      if (is_basic_[j] || upper_[j] <= lower_[j]) continue;
      const bool at_upper = x_[j] >= upper_[j];
      const double gain = at_upper ? reduced_[j] : -reduced_[j];
      if (gain > optimality_tolerance * reduced_scale_[j] && gain > best) {
        enter = j;
        best = gain;
        if (degenerate > degenerate_limit) break;
      }
    }
    if (enter < 0) {
      if (fresh) break;
      price();  // confirm optimality with exact reduced costs
      fresh = true;
      continue;
    }
    fresh = false;
    const double sigma = x_[enter] >= upper_[enter] ? -1.0 : 1.0;
    // Ratio test (bounded variables): basic variables hit a bound, or the entering one flips.
    // How far the entering variable can move before basic variable i reaches a bound.
    auto row_limit = [&](int i, double alpha) {
      const int bi = basis_[i];
      if (alpha > pivot_tolerance) return (x_[bi] - lower_[bi]) / alpha;
      if (alpha < -pivot_tolerance) return (upper_[bi] - x_[bi]) / -alpha;
      return kUnbounded;
    };
    double theta = upper_[enter] - lower_[enter];
    for (int i = 0; i < rows_; ++i) {
      const double limit = row_limit(i, sigma * tableau_(i, enter));
      if (limit < theta) theta = std::max(limit, 0.0);
    }
    if (theta == kUnbounded) return LpStatus::iteration_limit;  // cannot happen: bounds finite
    // Among the rows that tie with the shortest step, pivot on the largest entry.
    int leave = -1;
    double largest = 0.0;
    for (int i = 0; i < rows_; ++i) {
      const double alpha = sigma * tableau_(i, enter);
      if (row_limit(i, alpha) <= theta + 1e-12 && std::abs(alpha) > largest) {
        leave = i;
        largest = std::abs(alpha);
      }
    }
    ++iterations_;
    degenerate = theta <= 1e-14 ? degenerate + 1 : 0;
    for (int i = 0; i < rows_; ++i) x_[basis_[i]] -= sigma * theta * tableau_(i, enter);
    if (leave < 0) {  // bound flip, no basis change
      x_[enter] = sigma > 0 ? upper_[enter] : lower_[enter];
      continue;
    }
    x_[enter] += sigma * theta;
    const int out = basis_[leave];
    x_[out] = sigma * tableau_(leave, enter) > 0 ? lower_[out] : upper_[out];
    pivot(leave, enter);
    const double f = reduced_[enter];
    reduced_.head(total) -= f * tableau_.row(leave).head(total).transpose();
    reduced_[enter] = 0.0;
  }
  refine();
  return LpStatus::optimal;
}

void DenseLp::pivot(int leave, int enter) {
  const int total = cols_ + rows_;
  const double p = tableau_(leave, enter);
  tableau_.row(leave).head(total) /= p;
  for (int i = 0; i < rows_; ++i) {
    if (i == leave) continue;
    const double f = tableau_(i, enter);
    if (f != 0.0) tableau_.row(i).head(total) -= f * tableau_.row(leave).head(total);
  }
  is_basic_[basis_[leave]] = 0;
  basis_[leave] = enter;
  is_basic_[enter] = 1;
}

template <class High>
double DenseLp::start_phase_one(const Eigen::Ref<const Eigen::VectorXd>& lower,
                                const Eigen::Ref<const Eigen::VectorXd>& upper, High high) {
  for (int j = 0; j < cols_; ++j) {
    lower_[j] = lower[j] / col_scale_[j];
    upper_[j] = upper[j] / col_scale_[j];
    x_[j] = high(j) ? upper_[j] : lower_[j];
    is_basic_[j] = 0;
    cost_[j] = 0.0;
  }
  // One artificial per row carries the initial residual.
  double scale = 1.0;
  for (int i = 0; i < rows_; ++i) {
    const double r = b_[i] - e_.row(i).head(cols_).dot(x_.head(cols_).transpose());
    scale += std::abs(b_[i]) + e_.row(i).head(cols_).cwiseAbs().dot(upper_.head(cols_).cwiseAbs().transpose());
    sign_[i] = r >= 0.0 ? 1.0 : -1.0;
    tableau_.row(i).head(cols_) = sign_[i] * e_.row(i).head(cols_);
    tableau_.row(i).segment(cols_, rows_).setZero();
    tableau_(i, cols_ + i) = 1.0;
    const int k = cols_ + i;
    x_[k] = std::abs(r);
    lower_[k] = 0.0;
    upper_[k] = kUnbounded;
    cost_[k] = 1.0;
    basis_[i] = k;
    is_basic_[k] = 1;
  }
  return scale;
}

bool DenseLp::pivot_in(const LpBasis& warm) {
  // Gaussian elimination with partial pivoting: each warm column replaces the artificial of the
  // row where its entry is largest. Columns with a single nonzero (slacks of inequality rows)
  // go first: while their row is untouched, pivoting on them eliminates nothing.
  for (int r = 0; r < rows_; ++r) {
    const int j = warm.basic[r];
    if (j < 0 || j >= cols_ || is_basic_[j]) return false;
  }
  for (int pass = 0; pass < 2; ++pass) {
    for (int r = 0; r < rows_; ++r) {
      const int j = warm.basic[r];
      if (is_basic_[j]) continue;
      int leave = -1, nonzeros = 0;
      double largest = warm_pivot_tolerance;
      for (int i = 0; i < rows_; ++i) {
        const double a = std::abs(tableau_(i, j));
        nonzeros += a != 0.0;
        if (basis_[i] >= cols_ && a > largest) leave = i, largest = a;
      }
      if (pass == 0 && nonzeros != 1) continue;
      if (leave < 0) return false;  // singular for this E
      pivot(leave, j);
    }
  }
  // x_B = B⁻¹ (b − N x_N): refinement from x_B = 0, every artificial nonbasic at zero.
  for (int i = 0; i < rows_; ++i) x_[basis_[i]] = 0.0, x_[cols_ + i] = 0.0;
  refine();
  return true;
}

int DenseLp::infeasible_row(double& target) const {
  int row = -1;
  double worst = 0.0;
  for (int i = 0; i < rows_; ++i) {
    const int bi = basis_[i];
    const double slack = warm_feasibility_tolerance * (1.0 + std::abs(x_[bi]));
    const double below = lower_[bi] - x_[bi], above = x_[bi] - upper_[bi];
    if (below > slack && below > worst) row = i, worst = below, target = lower_[bi];
    if (above > slack && above > worst) row = i, worst = above, target = upper_[bi];
  }
  return row;
}

bool DenseLp::dual_repair() {
  // The bounded dual simplex (e.g. Koberstein 2005, ch. 3): from a basis whose reduced costs
  // are optimal but whose basic values break a bound, the most violated basic variable leaves
  // at that bound, and the entering column is the one whose reduced cost reaches zero first
  // (the least ratio |d_j| / |T_rj|), which keeps every reduced cost of the optimal sign.
  const int total = cols_ + rows_;
  price();
  for (int j = 0; j < total; ++j) {
    if (is_basic_[j] || upper_[j] <= lower_[j]) continue;
    const double gain = x_[j] >= upper_[j] ? reduced_[j] : -reduced_[j];
    if (gain > warm_dual_tolerance * reduced_scale_[j]) return false;  // not dual feasible: start cold
  }
  for (int pivots = 0; pivots < 2 * rows_ + 10; ++pivots) {
    double target = 0.0;
    const int r = infeasible_row(target);
    if (r < 0) return true;
    const int out = basis_[r];
    const bool raise = target == lower_[out] && x_[out] < target;
    int q = -1;
    double best = kUnbounded, largest = 0.0;
    for (int j = 0; j < total; ++j) {
      if (is_basic_[j] || upper_[j] <= lower_[j]) continue;
      const double t = tableau_(r, j);
      if (std::abs(t) <= pivot_tolerance) continue;
      // x_out changes by −t Δx_j; x_j can only rise from its lower bound or fall from its upper.
      const double direction = x_[j] >= upper_[j] ? -1.0 : 1.0;
      if (raise ? t * direction >= 0.0 : t * direction <= 0.0) continue;
      const double ratio = std::abs(reduced_[j]) / std::abs(t);
      if (ratio < best || (ratio == best && std::abs(t) > largest)) q = j, best = ratio, largest = std::abs(t);
    }
    if (q < 0) return false;  // nothing moves x_out back: b is out of reach (a cold solve says so)
    const double step = (x_[out] - target) / tableau_(r, q);
    for (int i = 0; i < rows_; ++i) x_[basis_[i]] -= tableau_(i, q) * step;
    x_[q] += step;
    x_[out] = target;
    pivot(r, q);
    const double f = reduced_[q];
    reduced_.head(total) -= f * tableau_.row(r).head(total).transpose();
    reduced_[q] = 0.0;
    ++iterations_;
  }
  return false;
}

void DenseLp::phase_two(const Eigen::Ref<const Eigen::VectorXd>& c) {
  for (int k = cols_; k < cols_ + rows_; ++k) {  // artificials fixed at zero
    upper_[k] = 0.0;
    x_[k] = 0.0;
    cost_[k] = 0.0;
  }
  for (int j = 0; j < cols_; ++j) cost_[j] = c[j] * col_scale_[j] / cost_scale_;
}

void DenseLp::basis(LpBasis& out) const {
  out.valid = false;
  if (!optimal_ || by_clp_) return;  // (CLP's answer leaves no tableau basis)
  for (int i = 0; i < rows_; ++i) {
    if (basis_[i] >= cols_) return;  // an artificial left basic (at zero): no warm start from it
    out.basic[i] = basis_[i];
  }
  for (int j = 0; j < cols_; ++j) out.at_upper[j] = !is_basic_[j] && x_[j] >= upper_[j];
  out.valid = true;
}

void DenseLp::refine() {
  // One step of iterative refinement of the basic values: x_B += B⁻¹ (b - [E S] x), where
  // B⁻¹ = T_art S⁻¹ (the artificial block of the tableau).
  for (int i = 0; i < rows_; ++i) {
    double r = b_[i] - e_.row(i).head(cols_).dot(x_.head(cols_)) - sign_[i] * x_[cols_ + i];
    residual_(i) = r * sign_[i];
  }
  for (int i = 0; i < rows_; ++i) {
    const int bi = basis_[i];
    x_[bi] += tableau_.row(i).segment(cols_, rows_).dot(residual_.head(rows_).transpose());
  }
}

const char* to_string(LpStatus status) {
  switch (status) {
    case LpStatus::optimal: return "optimal";
    case LpStatus::infeasible: return "infeasible";
    case LpStatus::iteration_limit: return "iteration_limit";
    case LpStatus::not_verified: return "not_verified";
  }
  return "unknown";
}

LpStatus DenseLp::solve(const Eigen::Ref<const Eigen::MatrixXd>& E,
                        const Eigen::Ref<const Eigen::VectorXd>& b,
                        const Eigen::Ref<const Eigen::VectorXd>& c,
                        const Eigen::Ref<const Eigen::VectorXd>& lower,
                        const Eigen::Ref<const Eigen::VectorXd>& upper,
                        const Eigen::VectorXd* start, const LpBasis* warm) {
  rows_ = static_cast<int>(E.rows());
  cols_ = static_cast<int>(E.cols());
  iterations_ = 0;
  by_clp_ = false;
  check_ = LpCheck{};
  // Scaled units: Ê = diag(row) E diag(col), b̂ = row b, x = col x̂, ĉ = col c · cost factor.
  if (!keep_scaling) {
    cost_in_.head(cols_) = c;
    ruiz_equilibrate(E, equilibration_sweeps, row_scale_.head(rows_), col_scale_.head(cols_), &cost_in_,
                     &cost_factor_);
  }
  keep_scaling = false;
  const double cost_factor = cost_factor_;
  for (int j = 0; j < cols_; ++j)
    e_.col(j).head(rows_) = row_scale_.head(rows_).cwiseProduct(E.col(j)) * col_scale_[j];
  b_.head(rows_) = row_scale_.head(rows_).cwiseProduct(b);
  double largest_cost = 0.0;
  for (int j = 0; j < cols_; ++j) largest_cost = std::max(largest_cost, std::abs(c[j]) * col_scale_[j] * cost_factor);
  cost_scale_ = 1.0 / (cost_factor * inverse_power_of_two(largest_cost));  // ĉ = col c / cost_scale_
  optimal_ = false;
  warm_started_ = false;
  if (warm && warm->valid && static_cast<int>(warm->basic.size()) == rows_ &&
      static_cast<int>(warm->at_upper.size()) == cols_) {
    start_phase_one(lower, upper, [&](int j) { return warm->at_upper[j] != 0; });
    if (pivot_in(*warm)) {
      phase_two(c);
      double target = 0.0;
      // Primal feasible: phase 2 from there. Else (a change of b, mostly) still optimal for c:
      // the dual simplex restores the bounds.
      warm_started_ = infeasible_row(target) < 0 || dual_repair();
    }
  }
  LpStatus phase_one = LpStatus::optimal;  // (warm: phase 1 skipped)
  if (!warm_started_) {
    const double scale = start_phase_one(lower, upper, [&](int j) {
      return start && (*start)[j] - lower[j] > upper[j] - (*start)[j];
    });
    phase_one = run();
    if (phase_one != LpStatus::optimal) {
      phase_one = certify(phase_one, E, b, c, lower, upper);
    } else if (x_.segment(cols_, rows_).sum() > feasibility_tolerance * scale) {
      scaled_duals(duals_.head(rows_), true);
      phase_one = certify(LpStatus::infeasible, E, b, c, lower, upper);
    } else {
      phase_two(c);
    }
  }
  // (a phase 1 that ends unverified, by cycling or an unproven ray, is rescued as phase 2 is)
  LpStatus status = phase_one;
  if (phase_one == LpStatus::optimal) {
    status = run();
    if (status == LpStatus::optimal) scaled_duals(duals_.head(rows_), false);
    status = certify(status, E, b, c, lower, upper);
  }
  if (warm_started_ && status != LpStatus::optimal) {
    // What a warm start did not settle, a cold one decides (the same scaling: same E and |c|).
    const int warm_iterations = iterations_;
    keep_scaling = true;
    status = solve(E, b, c, lower, upper, start, nullptr);
    iterations_ += warm_iterations;
  } else if (!warm_started_ && !rescuing_ && (status == LpStatus::not_verified || status == LpStatus::iteration_limit)) {
    status = rescue_solve(status, E, b, c, lower, upper, start);
  }
  optimal_ = status == LpStatus::optimal;
  return status;
}

LpStatus DenseLp::rescue_solve(LpStatus status, const Eigen::Ref<const Eigen::MatrixXd>& E,
                               const Eigen::Ref<const Eigen::VectorXd>& b, const Eigen::Ref<const Eigen::VectorXd>& c,
                               const Eigen::Ref<const Eigen::VectorXd>& lower,
                               const Eigen::Ref<const Eigen::VectorXd>& upper, const Eigen::VectorXd* start) {
  // The tableau is updated pivot by pivot, never refactored, and after long degenerate runs it
  // can drift or end on a near-singular basis: over 400 random postures of the default model
  // with the girdle and the cone, 70 of the 3200 feasible-range LPs ended unverified (E x = b
  // missed by 1e-3 or more, multipliers of 1e15, or cycling to the iteration limit); with
  // these restarts 8 ranges still did (lp_test.cpp). First the final basis, refactored from E
  // (as a warm start, which then finishes by the primal or the dual simplex); then the plain
  // bounds; then CLP (solve_by_clp), which settles the rest (10 LPs there without the conoid
  // ligament, 1 with it; every answer verified).
  const int spent = iterations_;
  rescuing_ = true;
  rescue_.basic.resize(static_cast<std::size_t>(rows_));
  rescue_.at_upper.resize(static_cast<std::size_t>(cols_));
  rescue_.valid = true;
  for (int i = 0; i < rows_ && rescue_.valid; ++i) {
    rescue_.valid = basis_[i] < cols_;  // an artificial still basic: no basis of E to refactor
    rescue_.basic[static_cast<std::size_t>(i)] = basis_[i];
  }
  for (int j = 0; j < cols_; ++j) rescue_.at_upper[static_cast<std::size_t>(j)] = !is_basic_[j] && x_[j] >= upper_[j];
  int rescued = 0;
  if (rescue_.valid) {
    keep_scaling = true;
    status = solve(E, b, c, lower, upper, start, &rescue_);
    rescued += iterations_;
  }
  if (start && status != LpStatus::optimal && status != LpStatus::infeasible) {
    keep_scaling = true;
    status = solve(E, b, c, lower, upper, nullptr, nullptr);
    rescued += iterations_;
  }
  rescuing_ = false;
  iterations_ = spent + rescued;
  if (status != LpStatus::optimal && status != LpStatus::infeasible) status = solve_by_clp(E, b, c, lower, upper);
  return status;
}

LpStatus DenseLp::solve_by_clp(const Eigen::Ref<const Eigen::MatrixXd>& E, const Eigen::Ref<const Eigen::VectorXd>& b,
                               const Eigen::Ref<const Eigen::VectorXd>& c, const Eigen::Ref<const Eigen::VectorXd>& lower,
                               const Eigen::Ref<const Eigen::VectorXd>& upper) {
  // Where every restart of the tableau stays unverified: COIN-OR CLP's dual simplex, whose
  // factorised basis does not drift, on the caller's own numbers; its answer (x, y) goes
  // through the same certificate as the tableau's. Allocates (CLP's model): only here.
  std::vector<CoinBigIndex> start(static_cast<std::size_t>(cols_) + 1);
  std::vector<int> index;
  std::vector<double> value;
  for (int j = 0; j < cols_; ++j) {
    start[static_cast<std::size_t>(j)] = static_cast<CoinBigIndex>(index.size());
    for (int i = 0; i < rows_; ++i)
      if (E(i, j) != 0.0) index.push_back(i), value.push_back(E(i, j));
  }
  start[static_cast<std::size_t>(cols_)] = static_cast<CoinBigIndex>(index.size());
  const std::vector<double> col_lower(lower.data(), lower.data() + cols_), col_upper(upper.data(), upper.data() + cols_),
      cost(c.data(), c.data() + cols_), rhs(b.data(), b.data() + rows_);
  ClpSimplex clp;
  clp.setLogLevel(0);
  clp.loadProblem(cols_, rows_, start.data(), index.data(), value.data(), col_lower.data(), col_upper.data(),
                  cost.data(), rhs.data(), rhs.data());
  clp.setPrimalTolerance(1e-10);
  clp.setDualTolerance(1e-10);
  clp.dual();
  iterations_ += clp.numberIterations();
  by_clp_ = true;
  if (clp.isProvenOptimal()) {
    // CLP's row duals y have reduced costs c - Eᵀy, the convention of duals().
    for (int j = 0; j < cols_; ++j) solution_[j] = std::clamp(clp.getColSolution()[j], lower[j], upper[j]);
    for (int i = 0; i < rows_; ++i) duals_[i] = clp.getRowPrice()[i];
    objective_ = c.dot(solution_.head(cols_));
    return verify(E, b, c, lower, upper);
  }
  if (clp.isProvenPrimalInfeasible()) {
    // The ray's sign convention aside, the Farkas margin decides (either sign may be the proof).
    const std::unique_ptr<double[]> ray(clp.infeasibilityRay());
    if (ray) {
      for (int i = 0; i < rows_; ++i) duals_[i] = ray[static_cast<std::size_t>(i)];
      check_.farkas = farkas_margin(E, b, lower, upper, duals_.head(rows_));
      if (!(check_.farkas > tolerances.farkas)) {
        duals_.head(rows_) = -duals_.head(rows_);
        check_.farkas = farkas_margin(E, b, lower, upper, duals_.head(rows_));
      }
      if (check_.farkas > tolerances.farkas) return LpStatus::infeasible;
    }
  }
  return LpStatus::not_verified;
}

void DenseLp::scaled_duals(Eigen::Ref<Eigen::VectorXd> y, bool phase_one) const {
  // An artificial's reduced cost is c_k - yᵀ(sign_k e_k), with c_k = 1 in phase 1, 0 after.
  const double c_art = phase_one ? 1.0 : 0.0;
  for (int k = 0; k < rows_; ++k)
    y[k] = is_basic_[cols_ + k] ? c_art * sign_[k] : (c_art - reduced_[cols_ + k]) * sign_[k];
}

LpStatus DenseLp::certify(LpStatus status, const Eigen::Ref<const Eigen::MatrixXd>& E,
                          const Eigen::Ref<const Eigen::VectorXd>& b,
                          const Eigen::Ref<const Eigen::VectorXd>& c,
                          const Eigen::Ref<const Eigen::VectorXd>& lower,
                          const Eigen::Ref<const Eigen::VectorXd>& upper) {
  // Back to the caller's units: x = col x̂ (clamped into the bounds it may leave by rounding),
  // y = row ŷ · cost_scale (phase 1's cost is not scaled).
  for (int j = 0; j < cols_; ++j) solution_[j] = std::clamp(col_scale_[j] * x_[j], lower[j], upper[j]);
  const double y_scale = status == LpStatus::infeasible ? 1.0 : cost_scale_;
  for (int k = 0; k < rows_; ++k) duals_[k] *= row_scale_[k] * y_scale;
  objective_ = c.dot(solution_.head(cols_));
  if (status == LpStatus::infeasible) {
    check_.farkas = farkas_margin(E, b, lower, upper, duals_.head(rows_));
    return check_.farkas > tolerances.farkas ? LpStatus::infeasible : LpStatus::not_verified;
  }
  if (status != LpStatus::optimal) return status;
  return verify(E, b, c, lower, upper);
}

LpStatus DenseLp::verify(const Eigen::Ref<const Eigen::MatrixXd>& E, const Eigen::Ref<const Eigen::VectorXd>& b,
                         const Eigen::Ref<const Eigen::VectorXd>& c, const Eigen::Ref<const Eigen::VectorXd>& lower,
                         const Eigen::Ref<const Eigen::VectorXd>& upper) {
  check_.residual = relative_residual(E, b, solution_.head(cols_), check_residual_.head(rows_));
  check_.bounds = bound_violation(solution_.head(cols_), lower, upper);
  const LpGap gap = lp_gap(E, b, c, lower, upper, solution_.head(cols_), duals_.head(rows_));
  check_.gap = gap.relative;
  check_.dual_bound = gap.dual_bound;
  const bool verified = check_.residual <= tolerances.torque && check_.bounds <= 0.0 &&
                        check_.gap <= tolerances.gap;
  return verified ? LpStatus::optimal : LpStatus::not_verified;
}

}  // namespace sinew
