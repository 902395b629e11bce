#include "sinew/optimisation/certificates.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace sinew {

namespace {
double ratio(double value, double scale) {
  if (value == 0.0) return 0.0;
  return scale > 0.0 ? value / scale : std::numeric_limits<double>::infinity();
}
}  // namespace

double relative_residual(const Eigen::Ref<const Eigen::MatrixXd>& E,
                         const Eigen::Ref<const Eigen::VectorXd>& b,
                         const Eigen::Ref<const Eigen::VectorXd>& x,
                         Eigen::Ref<Eigen::VectorXd> residual) {
  // Column by column (vectorised): residual = E x - b, activity = |b| + |E| |x|.
  residual = -b;
  double activity_max = 0.0;
  Eigen::Index rows = E.rows();
  if (rows == 0) return 0.0;
  double* r = residual.data();
  // activity accumulated in a small stack buffer (rows is the number of axes or LP rows)
  constexpr Eigen::Index stack_rows = 128;
  double stack[stack_rows];
  Eigen::Map<Eigen::VectorXd> activity(stack, std::min(rows, stack_rows));
  if (rows <= stack_rows) {
    activity = b.cwiseAbs();
    for (Eigen::Index k = 0; k < E.cols(); ++k) {
      if (x[k] == 0.0) continue;
      residual.noalias() += x[k] * E.col(k);
      activity.noalias() += std::abs(x[k]) * E.col(k).cwiseAbs();
    }
    activity_max = activity.maxCoeff();
  } else {
    for (Eigen::Index j = 0; j < rows; ++j) {
      double a = std::abs(b[j]);
      for (Eigen::Index k = 0; k < E.cols(); ++k) {
        r[j] += E(j, k) * x[k];
        a += std::abs(E(j, k) * x[k]);
      }
      activity_max = std::max(activity_max, a);
    }
  }
  return ratio(residual.lpNorm<Eigen::Infinity>(), activity_max);
}

double bound_violation(const Eigen::Ref<const Eigen::VectorXd>& x,
                       const Eigen::Ref<const Eigen::VectorXd>& lower,
                       const Eigen::Ref<const Eigen::VectorXd>& upper) {
  double worst = 0.0;
  for (Eigen::Index k = 0; k < x.size(); ++k) {
    if (!std::isfinite(x[k])) return std::numeric_limits<double>::infinity();
    worst = std::max({worst, (lower[k] - x[k]) / std::max(1.0, std::abs(lower[k])),
                      (x[k] - upper[k]) / std::max(1.0, std::abs(upper[k]))});
  }
  return worst;
}

double power_kkt_error(const Eigen::MatrixXd& A, const Eigen::VectorXd& kappa, double p,
                       double beta, const Eigen::VectorXd& upper, const Eigen::VectorXd& a,
                       const Eigen::VectorXd& nu) {
  double worst = 0.0;
  constexpr Eigen::Index stack_rows = 128;
  double stack[stack_rows];
  const Eigen::Index rows = std::min(A.rows(), stack_rows);
  Eigen::Map<Eigen::VectorXd> nu_abs(stack, rows);
  nu_abs = nu.head(rows).cwiseAbs();
  for (Eigen::Index i = 0; i < A.cols(); ++i) {
    const double s = A.col(i).dot(nu);
    const double s_scale = A.rows() <= stack_rows ? A.col(i).cwiseAbs().dot(nu_abs)
                                                   : A.col(i).cwiseAbs().dot(nu.cwiseAbs());
    // ∇f_i of Σ (κ a / β)^p: (p κ_i / β) (κ_i a_i / β)^(p-1).
    const double y = kappa[i] * std::max(a[i], 0.0) / beta;
    const double gradient = p == 1.0 ? kappa[i] / beta
                          : p == 2.0 ? 2.0 * kappa[i] / beta * y
                                     : p * kappa[i] / beta * std::pow(y, p - 1.0);
    const double z = gradient - s;
    const double complementarity = z > 0.0 ? z * a[i] : -z * (upper[i] - a[i]);
    if (upper[i] > 0.0)
      worst = std::max(worst, ratio(std::abs(complementarity), (std::abs(gradient) + s_scale) * upper[i]));
  }
  return worst;
}

InequalityCheck inequality_check(const Eigen::Ref<const Eigen::MatrixXd>& G,
                                 const Eigen::Ref<const Eigen::VectorXd>& g,
                                 const Eigen::Ref<const Eigen::VectorXd>& a,
                                 const Eigen::Ref<const Eigen::VectorXd>& lambda) {
  InequalityCheck out;
  const double largest = a.size() ? std::max(a.maxCoeff(), 0.0) : 0.0;
  for (Eigen::Index k = 0; k < G.rows(); ++k) {
    double row = 0.0, scale = std::abs(g[k]), strongest = 0.0;
    for (Eigen::Index i = 0; i < G.cols(); ++i) {
      row += G(k, i) * a[i];
      scale += std::abs(G(k, i) * a[i]);
      strongest = std::max(strongest, std::abs(G(k, i)));
    }
    scale = std::max(scale, strongest * largest);
    const double slack = g[k] - row;
    out.violation = std::max(out.violation, ratio(std::max(-slack, 0.0), scale));
    if (lambda[k] < 0.0 || !std::isfinite(lambda[k])) out.complementarity = std::numeric_limits<double>::infinity();
    else if (lambda[k] > 0.0) out.complementarity = std::max(out.complementarity, ratio(std::abs(slack), scale));
  }
  return out;
}

double farkas_margin(const Eigen::Ref<const Eigen::MatrixXd>& E,
                     const Eigen::Ref<const Eigen::VectorXd>& b,
                     const Eigen::Ref<const Eigen::VectorXd>& lower,
                     const Eigen::Ref<const Eigen::VectorXd>& upper,
                     const Eigen::Ref<const Eigen::VectorXd>& y) {
  if (!y.allFinite()) return 0.0;
  double margin = 0.0, scale = 0.0;
  for (Eigen::Index j = 0; j < E.rows(); ++j) {
    margin += y[j] * b[j];
    scale += std::abs(y[j] * b[j]);
  }
  for (Eigen::Index k = 0; k < E.cols(); ++k) {
    double e = 0.0, e_scale = 0.0;
    for (Eigen::Index j = 0; j < E.rows(); ++j) {
      e += E(j, k) * y[j];
      e_scale += std::abs(E(j, k) * y[j]);
    }
    const double bound = lower[k] * e > upper[k] * e ? lower[k] : upper[k];  // the maximiser
    margin -= bound * e;
    scale += std::abs(bound) * e_scale;
  }
  return margin > 0.0 && scale > 0.0 ? margin / scale : 0.0;
}

LpGap lp_gap(const Eigen::Ref<const Eigen::MatrixXd>& E, const Eigen::Ref<const Eigen::VectorXd>& b,
             const Eigen::Ref<const Eigen::VectorXd>& c, const Eigen::Ref<const Eigen::VectorXd>& lower,
             const Eigen::Ref<const Eigen::VectorXd>& upper, const Eigen::Ref<const Eigen::VectorXd>& x,
             const Eigen::Ref<const Eigen::VectorXd>& y) {
  LpGap gap;
  double primal = 0.0, spread = 0.0;
  for (Eigen::Index j = 0; j < E.rows(); ++j) gap.dual_bound += b[j] * y[j];
  for (Eigen::Index k = 0; k < E.cols(); ++k) {
    double d = c[k];
    for (Eigen::Index j = 0; j < E.rows(); ++j) d -= E(j, k) * y[j];
    const double bound = lower[k] * d < upper[k] * d ? lower[k] : upper[k];  // the minimiser
    gap.dual_bound += bound * d;
    primal += c[k] * x[k];
    spread += std::abs(c[k]) * (upper[k] - lower[k]);
  }
  // Relative to how far the objective can move over the box, not to the sizes of the bound's
  // own terms: near-singular bases give multipliers of 1e15 whose terms cancel to a bound
  // thousands below the optimum while the gap stays 1e-13 of those terms (the default model's
  // feasible-range LPs did, claiming ranges that CLP shows 1-100 N·m too narrow).
  const double difference = primal - gap.dual_bound;
  gap.relative = !std::isfinite(difference) ? std::numeric_limits<double>::infinity()
                                            : ratio(std::max(difference, 0.0), spread);
  return gap;
}

}  // namespace sinew
