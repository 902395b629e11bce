#pragma once
// The criterion of a static optimisation as a user names it: a cost by name and, for the costs
// that have one, an exponent (p of sum_power, required; n of stress, 3 by default as in
// Crowninshield & Brand 1981). The one place that decides which combinations are valid, for
// the command line's --cost/--exponent and the Python binding's cost=/exponent=.
#include <optional>
#include <string>

#include "sinew/optimisation/problem.hpp"

namespace sinew {

struct Criterion {
  Cost cost = Cost::sum_squares;
  double exponent = 2.0;
};

// How the caller names the two inputs in messages: InputError(file, 0, ...) with the cost's
// field `cost_field + name` (e.g. "--cost " or "cost="), the exponent's `exponent_field`.
struct CriterionFields {
  std::string file;            // "" for the command line
  std::string cost_field;      // prefix of the cost's field, followed by the name given
  std::string exponent_field;  // "--exponent" or "exponent"
};

// Throws InputError for an unknown cost, an exponent given to a cost without one, a sum_power
// without one, and an exponent outside limits::kExponent.
Criterion parse_criterion(const std::string& cost, const std::optional<double>& exponent, const CriterionFields& fields);

}  // namespace sinew
