#include "sinew/optimisation/feasible_range.hpp"

#include <algorithm>
#include <stdexcept>

namespace sinew {

FeasibleRanges::FeasibleRanges(int axes, int muscles)
    : lp_(std::max(axes - 1, 0), muscles), others_(std::max(axes - 1, 0), muscles),
      others_tau_(std::max(axes - 1, 0)), cost_(muscles), start_(muscles), lower_(Eigen::VectorXd::Zero(muscles)),
      upper_(Eigen::VectorXd::Ones(muscles)), ranges_(axes) {}

const std::vector<AxisRange>& FeasibleRanges::compute(const Eigen::MatrixXd& A,
                                                      const Eigen::VectorXd& tau) {
  const Eigen::Index m = A.rows();
  if (m != static_cast<Eigen::Index>(ranges_.size()) || A.cols() != cost_.size())
    throw std::invalid_argument("FeasibleRanges::compute: problem size differs from the workspace's");
  iterations_ = 0;
  for (Eigen::Index k = 0; k < m; ++k) {
    // The other axes' rows, in order.
    for (Eigen::Index j = 0, r = 0; j < m; ++j) {
      if (j == k) continue;
      others_.row(r) = A.row(j);
      others_tau_[r] = tau[j];
      ++r;
    }
    AxisRange& range = ranges_[k];
    // Each LP starts with every muscle at the bound its objective favours: at the optimum all
    // but a few (one per other axis) stay there, so few pivots remain.
    cost_ = -A.row(k).transpose();  // maximise (A a)_k
    for (Eigen::Index i = 0; i < cost_.size(); ++i) start_[i] = cost_[i] < 0.0 ? 1.0 : 0.0;
    LpStatus status = lp_.solve(others_, others_tau_, cost_, lower_, upper_, &start_);
    iterations_ += lp_.iterations();
    if (status != LpStatus::optimal) {
      range = {status == LpStatus::infeasible ? RangeStatus::others_infeasible
                                              : RangeStatus::not_converged, 0.0, 0.0};
      continue;
    }
    range.max = A.row(k).dot(lp_.x());
    cost_ = -cost_;  // minimise
    start_ = upper_ - start_;
    lp_.keep_scaling = true;  // the same rows and |cost|
    status = lp_.solve(others_, others_tau_, cost_, lower_, upper_, &start_);
    iterations_ += lp_.iterations();
    range.min = A.row(k).dot(lp_.x());
    range.status = status == LpStatus::optimal ? RangeStatus::ok : RangeStatus::not_converged;
  }
  return ranges_;
}

}  // namespace sinew
