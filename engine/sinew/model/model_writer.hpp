#pragma once
// Any Model as a sinew model file (docs/model_file.md): the default model, an imported OpenSim
// model, one loaded from YAML. Loading the text gives the same Model: every number is written
// in SI units with the shortest digits that read back to the same double (std::to_chars), and
// functions, couplings, moving and conditional path points, obstacle frames and the import
// notes are all written out. `sinew convert` is its command.
#include <iosfwd>
#include <string>

#include "sinew/model/model.hpp"

namespace sinew {

void write_model_yaml(const Model& model, std::ostream& out);

// The same, as a string.
std::string model_yaml(const Model& model);

}  // namespace sinew
