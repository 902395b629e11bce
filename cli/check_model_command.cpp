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
#include "sinew/math/angles.hpp"
#include "sinew/evaluate.hpp"
#include "sinew/model/load_model.hpp"
#include "sinew/model_checks.hpp"

namespace sinew::cli {

namespace {

// The girdle's contact, the glenoid's cone and the humerothoracic range, where the model has
// them: the constraints every posture and solve is held to.
void print_constraints(const Model& model) {
  const Scapulothoracic& st = model.scapulothoracic;
  if (st.enabled) {
    const Ellipsoid& e = st.thorax;
    std::printf("\nscapulothoracic contact: joint %s solved so that the %s's guide points TS and AI lie on the thorax "
                "ellipsoid (semi-axes %.4g, %.4g, %.4g m)%s\n",
                model.joints[st.joint].name.c_str(), model.bodies[st.scapula].name.c_str(), e.radii.x(), e.radii.y(),
                e.radii.z(),
                st.rhythm.clavicle     ? "; the scapulohumeral rhythm sets its lateral rotation and drives the clavicle (SC solved too)"
                : st.rhythm.regression ? "; the scapulohumeral rhythm sets its lateral rotation"
                                       : "");
  }
  if (model.glenoid.enabled)
    std::printf("\nglenohumeral stability: the %s reaction inside a cone of half-angles %.2f deg (superior-inferior) "
                "x %.2f deg (anterior-posterior) about the glenoid normal\n",
                model.joints[model.glenoid.joint].name.c_str(), model.glenoid.half_angle_y * kDegPerRad,
                model.glenoid.half_angle_z * kDegPerRad);
  const HumerothoracicLimits& h = model.limits.humerothoracic;
  if (!h.enabled) return;
  std::printf("\nhumerothoracic range of motion (%s relative to the thorax; docs/model_file.md):\n",
              model.bodies[h.humerus].name.c_str());
  std::printf("  largest elevation, deg, by plane of elevation (0 abduction, 90 flexion):");
  for (size_t i = 0; i < h.planes.size(); ++i)
    std::printf("%s %g: %g", i ? "," : "", h.planes[i] * kDegPerRad, h.max_elevations[i] * kDegPerRad);
  std::printf("\n  axial rotation, deg (internal / external), by elevation:");
  for (size_t i = 0; i < h.rotation_elevations.size(); ++i)
    std::printf("%s %g: %g / %g", i ? "," : "", h.rotation_elevations[i] * kDegPerRad, h.max_internal[i] * kDegPerRad,
                h.max_external[i] * kDegPerRad);
  std::printf("\n%s", h.clear_of_thorax ? "  the humerus kept clear of the thorax ellipsoid\n" : "");
}

// What the model holds, one section per kind: what a user checks an imported model by.
void print_contents(const Model& model) {
  std::printf("\nbodies (%zu):", model.bodies.size());
  for (const Body& b : model.bodies) std::printf(" %s", b.name.c_str());
  std::printf("\n\ncoordinates (%zu):\n", model.coordinates.size());
  for (const Coordinate& c : model.coordinates) {
    const double s = display_scale(c);
    std::printf("  %-24s %-7s joint %-16s range [%g, %g] %s, default %g%s%s\n", c.name.c_str(), to_string(c.driver),
                model.joints[c.joint].name.c_str(), c.lower * s, c.upper * s, display_unit(c), c.default_value * s,
                c.clamped ? "" : ", not clamped", "");
  }
  if (!model.couplers.empty()) {
    std::printf("\ncouplings (%zu):\n", model.couplers.size());
    for (const CoordinateCoupler& k : model.couplers)
      std::printf("  %s = f(%s)\n", model.coordinates[k.dependent].name.c_str(), model.coordinates[k.independent].name.c_str());
  }
  std::printf("\nmuscles (%zu), F_max N:\n", model.muscles.size());
  for (const Muscle& m : model.muscles)
    std::printf("  %-24s %8.1f  %zu line%s\n", m.name.c_str(), m.pcsa * m.max_stress, m.lines.size(), m.lines.size() == 1 ? "" : "s");
  std::printf("\nwrap obstacles (%zu):\n", model.obstacles.size());
  for (const Obstacle& o : model.obstacles)
    std::printf("  %-24s %-9s on %s\n", o.name.c_str(), to_string(o.shape),
                model.bodies[o.body].name.c_str());
  print_constraints(model);
  if (!model.import_notes.empty()) {
    std::printf("\nnot modelled or approximated (%zu):\n", model.import_notes.size());
    for (const std::string& n : model.import_notes) std::printf("  %s\n", n.c_str());
  }
}

}  // namespace

void add_check_model_command(CLI::App& app, GlobalOptions& global) {
  auto file = std::make_shared<std::string>();
  CLI::App* cmd = app.add_subcommand("check-model", "Validate a model file (default: the built-in model)");
  cmd->add_option("file", *file, "Model file to check (.yaml, or an OpenSim .osim)");
  auto list = std::make_shared<bool>(false);
  cmd->add_flag("--list", *list, "Also list the bodies, coordinates, couplings, muscles, obstacles and what was left out");
  cmd->callback([&global, file, list] {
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
    if (!model.couplers.empty() || !model.import_notes.empty())
      std::printf("  %zu couplings; %zu components not modelled or approximated (--list shows them)\n",
                  model.couplers.size(), model.import_notes.size());
    if (*list) print_contents(model);
  });
}

}  // namespace sinew::cli
