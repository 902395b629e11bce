// inverse_power_of_two (read from the bits of the double) against its definition by frexp and
// ldexp, over random magnitudes across the whole double range, either side of each power of
// two and of √2 times one (where it switches to the next power), and the special values.
#include <gtest/gtest.h>

#include <cmath>
#include <initializer_list>
#include <limits>
#include <random>

#include "sinew/optimisation/scaling.hpp"

namespace sinew {
namespace {

// 2^k nearest to 1/x by the definition: x = m 2^e, m in [0.5, 1); nearer the lower power below
// m = 1/√2.
double by_definition(double x) {
  if (!(x > 0.0) || !std::isfinite(x)) return 1.0;
  int e = 0;
  const double m = std::frexp(x, &e);
  if (m < M_SQRT1_2) --e;
  return std::ldexp(1.0, -e);
}

TEST(Scaling, InversePowerOfTwoMatchesItsDefinition) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> exponent(-1074.0, 1023.0);
  for (int k = 0; k < 200000; ++k) {
    const double x = std::exp2(exponent(rng));
    for (double y : {x, std::nextafter(x, 0.0), M_SQRT2 * x, std::nextafter(M_SQRT2 * x, 0.0)})
      ASSERT_EQ(inverse_power_of_two(y), by_definition(y)) << std::hexfloat << y;
  }
  for (double y : {0.0, -1.0, std::numeric_limits<double>::infinity(), std::numeric_limits<double>::quiet_NaN(),
                   std::numeric_limits<double>::denorm_min(), std::numeric_limits<double>::min(),
                   std::numeric_limits<double>::max(), 1.0, M_SQRT2, std::nextafter(M_SQRT2, 0.0)})
    EXPECT_EQ(inverse_power_of_two(y), by_definition(y)) << std::hexfloat << y;
}

}  // namespace
}  // namespace sinew
