// `sinew check-model FILE`: load and validate a model file, then check its geometry at the
// default posture (model_checks.hpp). Warnings are printed and leave the status 0; any error
// makes it 1 (exit_codes.hpp).
#include <cstdio>
#include <memory>
#include <stdexcept>

#include "commands.hpp"
#include "exit_codes.hpp"
#include "report.hpp"
#include "sinew/error.hpp"
#include "sinew/evaluate.hpp"
#include "sinew/model/load_model.hpp"
#include "sinew/model_checks.hpp"

namespace sinew::cli {

void add_check_model_command(CLI::App& app, GlobalOptions& global) {
  auto file = std::make_shared<std::string>();
  CLI::App* cmd = app.add_subcommand("check-model", "Validate a model file (default: the built-in model)");
  cmd->add_option("file", *file, "Model file to check");
  cmd->callback([&global, file] {
    if (!file->empty() && !global.model_file.empty() && *file != global.model_file)
      throw InputError("", 0, "--model", "check-model is given two models, " + *file + " and " + global.model_file +
                                             ": give one, as FILE or --model");
    const std::string path = file->empty() ? global.model_file : *file;
    const Model model = load_model_or_default(path);
    Data data = make_data(model);
    evaluate(model, data);
    if (data.scapulothoracic.status != ScapulothoracicStatus::converged &&
        data.scapulothoracic.status != ScapulothoracicStatus::disabled)
      throw std::runtime_error(model.source_file + ": the default posture has no scapulothoracic contact solution (" +
                               to_string(data.scapulothoracic.status) + ")");
    int errors = 0, warnings = 0;
    for (const ModelFinding& f : check_model_geometry(model, data)) {
      const bool error = f.severity == FindingSeverity::error;
      (error ? errors : warnings) += 1;
      std::printf("%s: %s: field '%s': %s\n", model.source_file.c_str(), error ? "error" : "warning", f.field.c_str(),
                  f.message.c_str());
    }
    if (errors > 0) {
      std::printf("%s: %d error%s, %d warning%s\n", model.source_file.c_str(), errors, errors > 1 ? "s" : "", warnings,
                  warnings == 1 ? "" : "s");
      std::fflush(stdout);
      throw CLI::RuntimeError(kExitInputError);
    }
    std::printf("%s: ok%s: '%s': %zu bodies, %zu joints, %zu coordinates, %zu obstacles, %zu muscles, %zu lines\n",
                model.source_file.c_str(),
                warnings ? (" with " + std::to_string(warnings) + " warning" + (warnings > 1 ? "s" : "")).c_str() : "",
                model.name.c_str(), model.bodies.size(), model.joints.size(), model.coordinates.size(),
                model.obstacles.size(), model.muscles.size(), model.lines.size());
  });
}

}  // namespace sinew::cli
