#pragma once
// What the values of a static-optimisation problem give together. Each value is checked
// against its own bounds where it is read (input_limits.hpp); this checks the quantities the
// solver derives from several of them, so that a problem whose derived numbers would overflow
// or vanish is refused up front instead of being solved into inf or NaN.
#include <string>

#include "sinew/optimisation/problem.hpp"

namespace sinew {

// "" when fine, else what is wrong, naming the fields. Checks the stress cost's scales
// w_i^(1/n) · F_max,i / PCSA_i (Crowninshield & Brand 1981) in the normalised form the solver
// uses (power_form in activation_solver.hpp): each over the largest must be a positive normal
// double. The weights w_i (F_max,i / PCSA_i)^n themselves need not be (1 MPa^60 = 1e360).
std::string check_magnitudes(const ActivationProblem& problem);

}  // namespace sinew
