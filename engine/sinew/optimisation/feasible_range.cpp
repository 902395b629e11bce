#include "sinew/optimisation/feasible_range.hpp"

#include <algorithm>
#include <stdexcept>

namespace sinew {

FeasibleRanges::FeasibleRanges(int axes, int muscles, int inequalities)
    : lp_(std::max(axes - 1, 0) + inequalities, muscles + inequalities),
      muscles_(muscles),
      inequalities_(inequalities),
      others_(Eigen::MatrixXd::Zero(std::max(axes - 1, 0) + inequalities, muscles + inequalities)),
      others_tau_(std::max(axes - 1, 0) + inequalities),
      cost_(Eigen::VectorXd::Zero(muscles + inequalities)),
      start_(Eigen::VectorXd::Zero(muscles + inequalities)),
      lower_(Eigen::VectorXd::Zero(muscles + inequalities)),
      upper_(Eigen::VectorXd::Ones(muscles + inequalities)),
      ranges_(axes),
      bases_(2 * static_cast<std::size_t>(axes)) {
  for (LpBasis& basis : bases_) {
    basis.basic.assign(std::max(axes - 1, 0) + inequalities, -1);
    basis.at_upper.assign(muscles + inequalities, 0);
  }
}

const std::vector<AxisRange>& FeasibleRanges::compute(const Eigen::MatrixXd& A, const Eigen::VectorXd& tau) {
  return compute(A, tau, nullptr, nullptr);
}

const std::vector<AxisRange>& FeasibleRanges::compute(const ActivationProblem& problem) {
  const bool rows = problem.inequality_matrix.rows() != 0;
  return compute(problem.torque_per_activation, problem.torques, rows ? &problem.inequality_matrix : nullptr,
                 rows ? &problem.inequality_bounds : nullptr);
}

const std::vector<AxisRange>& FeasibleRanges::compute(const Eigen::MatrixXd& A, const Eigen::VectorXd& tau,
                                                      const Eigen::MatrixXd* G, const Eigen::VectorXd* g) {
  const Eigen::Index m = A.rows(), n = muscles_, k_rows = G ? G->rows() : 0;
  if (m != static_cast<Eigen::Index>(ranges_.size()) || A.cols() != n || (G && (k_rows != inequalities_ || G->cols() != n)))
    throw std::invalid_argument("FeasibleRanges::compute: problem size differs from the workspace's");
  // Without the rows the LPs are over the activations alone; with them, over [a; s].
  const Eigen::Index rows = std::max<Eigen::Index>(m - 1, 0) + k_rows, cols = n + k_rows;
  if (G) {
    others_.bottomLeftCorner(k_rows, n) = *G;
    others_.bottomRightCorner(k_rows, k_rows).setIdentity();
    others_tau_.tail(k_rows) = *g;
    for (Eigen::Index r = 0; r < k_rows; ++r)  // the most slack a box activation leaves
      upper_[n + r] = std::max(0.0, (*g)[r] + (-G->row(r)).cwiseMax(0.0).sum());
  }
  iterations_ = 0;
  warm_starts_ = 0;
  // The bases are of the full shape (with the inequality rows where the workspace has them).
  const bool full = rows == static_cast<Eigen::Index>(bases_.empty() ? 0 : bases_[0].basic.size());
  const auto warm = [&](const LpBasis& basis) { return warm_start && full && basis.valid ? &basis : nullptr; };
  const auto keep = [&](LpBasis& basis) {
    warm_starts_ += lp_.warm_started();
    if (full) lp_.basis(basis);
  };
  for (Eigen::Index k = 0; k < m; ++k) {
    // The other axes' rows, in order.
    for (Eigen::Index j = 0, r = 0; j < m; ++j) {
      if (j == k) continue;
      others_.row(r).head(n) = A.row(j);
      others_tau_[r] = tau[j];
      ++r;
    }
    AxisRange& range = ranges_[k];
    // Each LP starts with every muscle at the bound its objective favours: at the optimum all
    // but a few (one per other axis) stay there, so few pivots remain. Slacks start at 0.
    cost_.head(n) = -A.row(k).transpose();  // maximise (A a)_k
    for (Eigen::Index i = 0; i < n; ++i) start_[i] = cost_[i] < 0.0 ? 1.0 : 0.0;
    const auto E = others_.topLeftCorner(rows, cols);
    const auto b = others_tau_.head(rows);
    const auto c = cost_.head(cols);
    const auto l = lower_.head(cols);
    const auto u = upper_.head(cols);
    start_view_ = start_.head(cols);
    LpBasis& max_basis = bases_[2 * static_cast<std::size_t>(k)];
    LpBasis& min_basis = bases_[2 * static_cast<std::size_t>(k) + 1];
    LpStatus status = lp_.solve(E, b, c, l, u, &start_view_, warm(max_basis));
    iterations_ += lp_.iterations();
    keep(max_basis);
    if (status != LpStatus::optimal) {
      range = {status == LpStatus::infeasible ? RangeStatus::others_infeasible
                                              : RangeStatus::not_converged, 0.0, 0.0};
      continue;
    }
    range.max = A.row(k).dot(lp_.x().head(n));
    cost_ = -cost_;  // minimise
    for (Eigen::Index i = 0; i < n; ++i) start_view_[i] = 1.0 - start_view_[i];
    lp_.keep_scaling = true;  // the same rows and |cost|
    status = lp_.solve(E, b, cost_.head(cols), l, u, &start_view_, warm(min_basis));
    iterations_ += lp_.iterations();
    keep(min_basis);
    range.min = A.row(k).dot(lp_.x().head(n));
    range.status = status == LpStatus::optimal ? RangeStatus::ok : RangeStatus::not_converged;
  }
  return ranges_;
}

void shift_to_requested(std::vector<AxisRange>& ranges, const Eigen::VectorXd& offsets) {
  const std::size_t n = std::min(ranges.size(), static_cast<std::size_t>(offsets.size()));
  for (std::size_t k = 0; k < n; ++k) {
    ranges[k].min += offsets[static_cast<Eigen::Index>(k)];
    ranges[k].max += offsets[static_cast<Eigen::Index>(k)];
  }
}

}  // namespace sinew
