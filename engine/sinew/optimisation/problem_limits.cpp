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
  // The solver never forms w_i (F_max,i/PCSA_i)^n itself (1 MPa^60 is 1e360): it minimises
  // Σ (κ_i a_i)^n with κ_i = w_i^(1/n) σ_i / max_k w_k^(1/n) σ_k, the same minimiser, and keeps
  // n log max_k(...) apart (power_form). What must be representable is log κ_i (finite) and the
  // ratio κ_i itself (a normal double), here in log form.
  const Eigen::Index n = p.pcsa.size();
  auto log_kappa = [&](Eigen::Index i) {
    const double stress = p.max_force.size() == n ? p.max_force[i] / p.pcsa[i] : kDefaultStress;
    const double weight = p.weights.size() == n ? p.weights[i] : 1.0;
    return std::log(weight) / p.exponent + std::log(stress);
  };
  double largest = -INFINITY;
  for (Eigen::Index i = 0; i < n; ++i) largest = std::fmax(largest, log_kappa(i));
  for (Eigen::Index i = 0; i < n; ++i) {
    const double ratio = log_kappa(i) - largest;
    if (!(std::isfinite(largest) && ratio > std::log(DBL_MIN))) {
      char text[300];
      std::snprintf(text, sizeof text,
                    "the stress cost's scale of muscle %ld, w^(1/n)·F_max/PCSA relative to the largest muscle's, "
                    "is beyond the range of a double even in normalised form (log ratio %g): check its weight, "
                    "max_force and pcsa",
                    static_cast<long>(i) + 1, ratio);
      return text;
    }
  }
  return {};
}

}  // namespace sinew
