#pragma once
// From the evaluated model to the generic activation problem: rows are the constrained
// coordinates (joint axes), columns the action lines; torque per unit activation =
// moment arm × F_max (seed eq. 3.15), in the coordinates' generalised-force convention
// (docs/conventions.md), so sliders, loads and moment arms agree.
#include <string>
#include <vector>

#include "sinew/model/data.hpp"
#include "sinew/model/model.hpp"
#include "sinew/optimisation/problem.hpp"

namespace sinew {

// The seed's constrained axes: SC about x and z, GH about x, y and z, UH, UR (seed ch. 3).
std::vector<int> default_constrained_axes(const Model& model);

// Parses "SC.x,SC.z,UH" into coordinate indices; throws InputError naming the unknown ones.
std::vector<int> parse_axes(const Model& model, const std::string& list);
// The same for names already apart; InputError(file, 0, field, ...) names the input.
std::vector<int> parse_axes(const Model& model, const std::vector<std::string>& names, const std::string& file,
                            const std::string& field);

// Sizes `problem` for the model's lines and `axes` (once; reuse it every frame).
void make_activation_problem(const Model& model, int axes, ActivationProblem& problem);

// Fills torque_per_activation from data.moment_arms, max_force and pcsa from the model, and
// torques from `torques` (indexed by coordinate, N·m) for each constrained axis. Allocates nothing.
void fill_activation_problem(const Model& model, const Data& data, const std::vector<int>& axes,
                             const Eigen::VectorXd& torques, ActivationProblem& problem);

}  // namespace sinew
