#include "sinew/optimisation/row_working_set.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "sinew/optimisation/dual_newton.hpp"
#include "sinew/optimisation/primal_newton.hpp"

namespace sinew {

namespace {
// A slack row is violated, and a held row's multiplier of the wrong sign, beyond these
// (relative to the row's terms, and to the largest multiplier's weight): far inside the claim
// check's 1e-9 (certificates.hpp), a few roundings above the inner methods' 1e-13.
constexpr double row_violation = 1e-12;
constexpr double wrong_sign = 1e-12;
// Slack (relative) at or below which a row of the start is taken as binding.
constexpr double start_binding = 1e-9;
}  // namespace

RowWorkingSetResult solve_on_row_working_set(const Eigen::MatrixXd& M, const Eigen::VectorXd& b,
                                             Eigen::Index equalities, double p, const Eigen::VectorXd& h,
                                             double dual_limit, const Eigen::VectorXd* torque_units,
                                             Eigen::VectorXd& y, Eigen::VectorXd& mu) {
  const Eigen::Index rows = M.rows(), n = M.cols();
  RowWorkingSetResult result;
  std::vector<char> held(static_cast<std::size_t>(rows), 0);
  auto slack = [&](Eigen::Index j, const Eigen::VectorXd& at) {
    const double extent = std::abs(b[j]) + M.row(j).cwiseAbs().dot(at.cwiseAbs());
    return extent > 0.0 ? (b[j] - M.row(j).dot(at)) / extent : 0.0;
  };
  // The start's binding rows: those whose slack is below their multiplier's weight (both
  // relative; the strict-complementarity indicator of El-Bakry, Tapia & Zhang 1994, J Optim
  // Theory Appl 81:163, which reads an interior point's active set), or met to within rounding.
  double weight_scale = 0.0;
  for (Eigen::Index j = 0; j < rows; ++j)
    weight_scale = std::max(weight_scale, std::abs(mu[j]) * M.row(j).cwiseAbs().maxCoeff());
  for (Eigen::Index j = 0; j < rows; ++j) {
    const double weight = weight_scale > 0.0 ? -std::min(mu[j], 0.0) * M.row(j).cwiseAbs().maxCoeff() / weight_scale : 0.0;
    const double s = slack(j, y);
    held[static_cast<std::size_t>(j)] = j < equalities || s <= start_binding || s <= weight;
  }
  const Eigen::VectorXd start = y.cwiseMax(0.0).cwiseMin(h);
  // Each working set gets at most one pass; a set seen again means cycling.
  const int max_passes = 2 * static_cast<int>(rows - equalities) + 2;
  for (result.passes = 1; result.passes <= max_passes; ++result.passes) {
    std::vector<Eigen::Index> index;
    for (Eigen::Index j = 0; j < rows; ++j)
      if (held[static_cast<std::size_t>(j)]) index.push_back(j);
    const Eigen::Index w = static_cast<Eigen::Index>(index.size());
    Eigen::MatrixXd face(w, n);
    Eigen::VectorXd rhs(w), face_mu(w), units(w);
    for (Eigen::Index r = 0; r < w; ++r) {
      face.row(r) = M.row(index[r]);
      rhs[r] = b[index[r]];
      face_mu[r] = mu[index[r]];
      units[r] = torque_units ? (*torque_units)[index[r]] : 1.0;
    }
    bool solved = false;
    double beta = 1.0;
    if (p <= dual_limit) {
      DualNewton dual(static_cast<int>(w), static_cast<int>(n));
      dual.torque_units = &units;
      solved = dual.solve(face, rhs, p, h, true, face_mu, y) == DualStatus::converged;
      result.iterations += dual.iterations();
    } else {
      // In units where the largest activation is 1, so that y^p neither under- nor overflows.
      y = start;
      beta = y.maxCoeff();
      if (!(beta > 0.0)) beta = 1.0;
      y /= beta;
      const Eigen::VectorXd shrunk_b = rhs / beta, shrunk_h = h / beta;
      PrimalNewton primal(static_cast<int>(w), static_cast<int>(n));
      primal.torque_units = &units;
      solved = primal.solve(face, shrunk_b, p, shrunk_h, y, face_mu) == PrimalStatus::converged;
      result.iterations += primal.iterations();
      y *= beta;
    }
    result.beta = beta;
    mu.setZero();
    for (Eigen::Index r = 0; r < w; ++r) mu[index[r]] = face_mu[r];
    if (!solved) return result;
    // The most violated slack row joins; else the held row of the most wrong sign leaves.
    Eigen::Index join = -1, leave = -1;
    double worst_violation = row_violation, worst_sign = 0.0;
    double mu_scale = 0.0;
    for (Eigen::Index j = 0; j < rows; ++j) mu_scale = std::max(mu_scale, std::abs(mu[j]) * M.row(j).cwiseAbs().maxCoeff());
    for (Eigen::Index j = equalities; j < rows; ++j) {
      if (!held[static_cast<std::size_t>(j)]) {
        const double violation = -slack(j, y);
        if (violation > worst_violation) {
          worst_violation = violation;
          join = j;
        }
      } else if (mu_scale > 0.0) {
        const double wrong = mu[j] * M.row(j).cwiseAbs().maxCoeff() / mu_scale;
        if (wrong > std::max(worst_sign, wrong_sign)) {
          worst_sign = wrong;
          leave = j;
        }
      }
    }
    if (join < 0 && leave < 0) {
      result.converged = true;
      return result;
    }
    if (join >= 0) held[static_cast<std::size_t>(join)] = 1;
    else held[static_cast<std::size_t>(leave)] = 0;
  }
  return result;
}

}  // namespace sinew
