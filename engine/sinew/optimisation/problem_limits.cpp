#include "sinew/optimisation/problem_limits.hpp"

#include <cfloat>
#include <cmath>
#include <cstdio>

namespace sinew {

namespace {
// Muscle stress when only PCSA is known (seed eq. 3.16), as the solver assumes.
constexpr double kDefaultStress = 600e3;  // Pa
}  // namespace

std::string check_magnitudes(const ActivationProblem& p) {
  if (p.cost != Cost::stress || p.pcsa.size() == 0) return {};
  const Eigen::Index n = p.pcsa.size();
  const double lowest = std::log(DBL_MIN), highest = std::log(DBL_MAX);
  for (Eigen::Index i = 0; i < n; ++i) {
    const double stress = p.max_force.size() == n ? p.max_force[i] / p.pcsa[i] : kDefaultStress;
    const double weight = p.weights.size() == n ? p.weights[i] : 1.0;
    const double log_term = std::log(weight) + p.exponent * std::log(stress);
    if (!(log_term > lowest && log_term < highest)) {
      char text[240];
      std::snprintf(text, sizeof text,
                    "the stress cost's weight of muscle %ld, w·(F_max/PCSA)^n = %g·(%g Pa)^%g, is beyond the range "
                    "of a double: lower the exponent n",
                    static_cast<long>(i) + 1, weight, stress, p.exponent);
      return text;
    }
  }
  return {};
}

}  // namespace sinew
