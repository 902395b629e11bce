// `sinew convert MODEL --out FILE.yaml`: any model sinew loads (an OpenSim .osim, a sinew
// .yaml, the built-in default) written as a sinew model file (docs/opensim.md, "Converting").
// The text is read back before it is written, and goes to a temporary file renamed into place.
#include <cstdio>
#include <memory>
#include <stdexcept>

#include "commands.hpp"
#include "output_files.hpp"
#include "sinew/error.hpp"
#include "sinew/io/atomic_file.hpp"
#include "sinew/io/text_file.hpp"
#include "sinew/model/load_model.hpp"
#include "sinew/model/model_writer.hpp"

namespace sinew::cli {

namespace {

bool ends_with(const std::string& s, const std::string& end) {
  return s.size() >= end.size() && s.compare(s.size() - end.size(), end.size(), end) == 0;
}

void convert(const GlobalOptions& global, const std::string& file, const std::string& out) {
  if (!file.empty() && !global.model_file.empty() && file != global.model_file)
    throw InputError("", 0, "--model", "convert is given two models, " + file + " and " + global.model_file +
                                           ": give one, as MODEL or --model");
  const std::string path = file.empty() ? global.model_file : file;
  if (!ends_with(out, ".yaml") && !ends_with(out, ".yml"))
    throw InputError("", 0, "--out", "'" + out + "': a sinew model file is YAML (.yaml or .yml)");
  check_output_file(out, "--out");
  refuse_overwriting_inputs(out, {{"MODEL", path}});
  const Model model = load_model_or_default(path);
  const std::string text = model_yaml(model);
  // What is written must load: a model the writer cannot express is a defect, not an output.
  const Model again = load_model_text(text, out);
  if (again.bodies.size() != model.bodies.size() || again.coordinates.size() != model.coordinates.size() ||
      again.lines.size() != model.lines.size() || again.functions.size() != model.functions.size())
    throw std::logic_error("the converted model reads back with different counts");
  AtomicFile output(out);
  output.write(text);
  output.commit();

  int coupled = 0, locked = 0, translational = 0;
  for (const Coordinate& c : model.coordinates) {
    coupled += c.driver == CoordinateDriver::coupled;
    locked += c.driver == CoordinateDriver::locked;
    translational += c.motion == CoordinateMotion::translational;
  }
  std::printf("%s: written from %s: '%s': %zu bodies, %zu joints, %zu coordinates (%d coupled, %d locked, %d translational), "
              "%zu functions, %zu obstacles, %zu muscles, %zu lines\n",
              out.c_str(), model.source_file.c_str(), model.name.c_str(), model.bodies.size(), model.joints.size(),
              model.coordinates.size(), coupled, locked, translational, model.functions.size(), model.obstacles.size(),
              model.muscles.size(), model.lines.size());
  if (!model.import_notes.empty()) {
    std::printf("not modelled or approximated (%zu, kept in the file as import_notes):\n", model.import_notes.size());
    for (const std::string& n : model.import_notes) std::printf("  %s\n", n.c_str());
  }
}

}  // namespace

void add_convert_command(CLI::App& app, GlobalOptions& global) {
  auto file = std::make_shared<std::string>();
  auto out = std::make_shared<std::string>();
  CLI::App* cmd = app.add_subcommand("convert", "Write a model (an OpenSim .osim, a .yaml, the default) as a sinew model file");
  cmd->add_option("model", *file, "Model to convert (.osim or .yaml; default: the built-in model)");
  cmd->add_option("--out", *out, "The sinew model file to write (.yaml)")->required();
  cmd->callback([&global, file, out] { convert(global, *file, *out); });
}

}  // namespace sinew::cli
