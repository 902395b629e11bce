#include "sinew/optimisation/scaling.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>

namespace sinew {

double inverse_power_of_two(double x) {
  if (!(x > 0.0) || !std::isfinite(x)) return 1.0;
  // From the bits of the IEEE 754 double (no frexp/ldexp calls: this runs per row and column of
  // every solve): x = m 2^e, m in [1, 2); 2^-e, or 2^-(e+1) when m >= √2 (nearer the upper power).
  const auto bits = std::bit_cast<std::uint64_t>(x);
  int exponent = static_cast<int>((bits >> 52) & 0x7ff);
  if (exponent == 0) {  // subnormal: the slow route
    int e = 0;
    const double mantissa = std::frexp(x, &e);  // x = mantissa 2^e, mantissa in [0.5, 1)
    if (mantissa < M_SQRT1_2) --e;
    return std::ldexp(1.0, -e);
  }
  exponent -= 1023;
  constexpr std::uint64_t sqrt2_mantissa = 0x6a09e667f3bcdULL;  // the fraction bits of √2
  if ((bits & 0xfffffffffffffULL) >= sqrt2_mantissa) ++exponent;
  if (-exponent < -1022 || -exponent > 1023) return std::ldexp(1.0, -exponent);
  return std::bit_cast<double>(static_cast<std::uint64_t>(1023 - exponent) << 52);
}

void ruiz_equilibrate(const Eigen::Ref<const Eigen::MatrixXd>& E, int sweeps,
                      Eigen::Ref<Eigen::VectorXd> row, Eigen::Ref<Eigen::VectorXd> col,
                      const Eigen::VectorXd* cost_row, double* cost) {
  row.setOnes();
  col.setOnes();
  double c_factor = 1.0;
  // Each sweep divides row j of diag(row) E diag(col) by the square root of its largest entry,
  // then each column likewise; all-zero rows and columns keep their factor.
  for (int sweep = 0; sweep < sweeps; ++sweep) {
    for (Eigen::Index j = 0; j < E.rows(); ++j) {
      double largest = 0.0;
      for (Eigen::Index k = 0; k < E.cols(); ++k) largest = std::max(largest, std::abs(E(j, k)) * col[k]);
      row[j] *= inverse_power_of_two(std::sqrt(largest * row[j]));
    }
    if (cost_row) {
      double largest = 0.0;
      for (Eigen::Index k = 0; k < E.cols(); ++k) largest = std::max(largest, std::abs((*cost_row)[k]) * col[k]);
      c_factor *= inverse_power_of_two(std::sqrt(largest * c_factor));
    }
    for (Eigen::Index k = 0; k < E.cols(); ++k) {
      double largest = cost_row ? std::abs((*cost_row)[k]) * c_factor : 0.0;
      for (Eigen::Index j = 0; j < E.rows(); ++j) largest = std::max(largest, std::abs(E(j, k)) * row[j]);
      col[k] *= inverse_power_of_two(std::sqrt(largest * col[k]));
    }
  }
  if (cost) *cost = c_factor;
}

}  // namespace sinew
