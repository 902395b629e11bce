#include "sinew/optimisation/criterion.hpp"

#include "sinew/error.hpp"
#include "sinew/input_limits.hpp"
#include "sinew/model/near_names.hpp"
#include "sinew/optimisation/problem_file.hpp"  // cost_from_string

namespace sinew {

Criterion parse_criterion(const std::string& cost, const std::optional<double>& exponent, const CriterionFields& fields) {
  Criterion c;
  if (!cost_from_string(cost, c.cost))
    throw InputError(fields.file, 0, fields.cost_field + cost,
                     "unknown criterion" + suggest(cost, {"sum_squares", "sum_power", "stress", "force_ratio_squared", "min_max"}));
  const bool powered = c.cost == Cost::sum_power || c.cost == Cost::stress;
  c.exponent = c.cost == Cost::stress ? 3.0 : 2.0;
  if (exponent) {
    if (!powered)
      throw InputError(fields.file, 0, fields.exponent_field,
                       "criterion " + cost + " has no exponent (only sum_power and stress have one)");
    const std::string problem = limits::check(*exponent, limits::kExponent);
    if (!problem.empty()) throw InputError(fields.file, 0, fields.exponent_field, problem);
    c.exponent = *exponent;
  }
  if (c.cost == Cost::sum_power && !exponent)
    throw InputError(fields.file, 0, fields.cost_field + "sum_power", "needs " + fields.exponent_field + " p (p >= 1)");
  return c;
}

}  // namespace sinew
