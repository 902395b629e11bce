#pragma once
// What the values of a static-optimisation problem give together. Each value is checked
// against its own bounds where it is read (input_limits.hpp); this checks the quantities the
// solver derives from several of them, so that a problem whose derived numbers would overflow
// or vanish is refused up front instead of being solved into inf or NaN.
#include <string>

#include "sinew/optimisation/problem.hpp"

namespace sinew {

// "" when fine, else what is wrong, naming the fields. Checks the stress cost's weights
// w_i · (F_max,i / PCSA_i)^n (Crowninshield & Brand 1981, as activation_solver.cpp forms them):
// each must be a positive normal double.
std::string check_magnitudes(const ActivationProblem& problem);

}  // namespace sinew
