#pragma once
// Keyword arguments of the Python calls, checked as the command line checks its options
// (cli/load_options.cpp, cli/posture_options.cpp) and refused with the same messages; the
// field names the keyword, and the "file" the call ("solve()").
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "convert.hpp"
#include "sinew/model/data.hpp"
#include "sinew/optimisation/criterion.hpp"
#include "sinew/optimisation/posture_solve.hpp"
#include "sinew/optimisation/problem.hpp"

namespace sinew::python {

// cost=, exponent= (optimisation/criterion.hpp, named as keywords).
Criterion parse_criterion(const std::string& call, const std::string& cost, const std::optional<double>& exponent);

// Constrained axes by name (None: the seed's default axes).
std::vector<int> parse_axes(const std::string& call, const Model& model,
                            const std::optional<std::vector<std::string>>& axes);

// A 3-vector keyword (hand_load, hand_moment) within `bounds`.
Vec3 parse_vector3(const std::string& call, const std::string& field, const py::object& value, double lowest,
                   double highest, const char* unit);

// A posture: the user coordinates (user_coordinates() order) in degrees (or metres) when
// `degrees`, else radians, written into data.q; refused when not finite or, with `strict`,
// beyond the limits.
void set_posture(const std::string& call, const Model& model, const double* q, bool degrees, bool strict, Data& data);

}  // namespace sinew::python
