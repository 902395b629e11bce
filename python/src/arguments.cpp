#include "arguments.hpp"

#include <cmath>
#include <cstdio>

#include "sinew/input_limits.hpp"
#include "sinew/optimisation/model_problem.hpp"  // default_constrained_axes

namespace sinew::python {

Criterion parse_criterion(const std::string& call, const std::string& cost, const std::optional<double>& exponent) {
  return sinew::parse_criterion(cost, exponent, CriterionFields{call, "cost=", "exponent"});
}

std::vector<int> parse_axes(const std::string& call, const Model& model,
                            const std::optional<std::vector<std::string>>& axes) {
  return axes ? sinew::parse_axes(model, *axes, call, "axes") : default_constrained_axes(model);
}

Vec3 parse_vector3(const std::string& call, const std::string& field, const py::object& value, double lowest,
                   double highest, const char* unit) {
  const Array a = Array::ensure(value);
  if (!a || a.ndim() != 1 || a.size() != 3) throw InputError(call, 0, field, "needs 3 numbers (x, y, z)");
  Vec3 v;
  for (int k = 0; k < 3; ++k) {
    const std::string problem = limits::check(a.data()[k], limits::Bounds{lowest, highest, unit});
    if (!problem.empty()) throw InputError(call, 0, field, problem);
    v[k] = a.data()[k];
  }
  return v;
}

void set_posture(const std::string& call, const Model& model, const double* q, bool degrees, bool strict, Data& data) {
  const std::vector<int> user = user_coordinates(model);
  for (size_t k = 0; k < user.size(); ++k) {
    const Coordinate& c = model.coordinates[user[k]];
    const double scale = degrees ? display_scale(c) : 1.0;
    if (!std::isfinite(q[k])) throw InputError(call, 0, "q[" + c.name + "]", "must be a finite number");
    const double value = q[k] / scale;
    if (strict && (value < c.lower || value > c.upper)) {
      char range[160];
      std::snprintf(range, sizeof range, "%.6g is outside the limits of %s, [%.6g, %.6g] %s (strict)", q[k],
                    c.name.c_str(), c.lower * scale, c.upper * scale, degrees ? display_unit(c) : "rad or m");
      throw InputError(call, 0, "q[" + c.name + "]", range);
    }
    data.q[user[k]] = value;
  }
}

}  // namespace sinew::python
