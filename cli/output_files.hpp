#pragma once
// What every command that writes a file checks first.
#include <string>
#include <utility>
#include <vector>

namespace sinew::cli {

// Refuses an output that is one of the inputs (it would be replaced by the results): the same
// file by identity when it exists, else by its canonical path. `inputs`: (option, path); an
// empty path is skipped.
void refuse_overwriting_inputs(const std::string& out, const std::vector<std::pair<std::string, std::string>>& inputs);

}  // namespace sinew::cli
