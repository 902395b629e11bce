#include "output_files.hpp"

#include <filesystem>

#include "sinew/error.hpp"

namespace sinew::cli {

void refuse_overwriting_inputs(const std::string& out, const std::vector<std::pair<std::string, std::string>>& inputs) {
  namespace fs = std::filesystem;
  std::error_code e;
  const fs::path target = fs::weakly_canonical(out, e);
  for (const auto& [option, path] : inputs) {
    if (path.empty()) continue;
    std::error_code e1, e2;
    const bool same = fs::exists(out, e1) ? fs::equivalent(out, path, e2) : fs::weakly_canonical(path, e2) == target;
    if (same) throw InputError(out, 0, "--out", "is the same file as " + option + " " + path + ": refusing to overwrite an input");
  }
}

}  // namespace sinew::cli
