// `sinew validate`: the model's moment arms against published ones (SPEC §8), printed as
// tables (or JSON) and, with --plots, drawn into PNGs (docs/validation.md). The published data
// are built in (sinew/validation/published_moment_arms.hpp): nothing is read but the model.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>

#include "checked_options.hpp"
#include "commands.hpp"
#include "json_writer.hpp"
#include "report.hpp"
#include "sinew/error.hpp"
#include "sinew/evaluate.hpp"
#include "sinew/io/text_file.hpp"
#include "sinew/model/load_model.hpp"
#include "validate.hpp"

namespace sinew::cli {

namespace {
using namespace validation;

struct ValidateOptions {
  double humerus_length = 0.0;  // m, when given: scales model moment arms by this / model humerus length
  const CLI::Option* humerus_length_option = nullptr;
  bool json = false;
  std::string plots;            // folder for the PNGs, when given
};

// An adult humerus is some 0.3 m long; outside these bounds the length is in the wrong unit.
constexpr limits::Bounds kHumerusLength{0.05, 1.0, "m"};

const char* plane_name(Plane p) { return p == Plane::coronal_abduction ? "abduction" : "flexion"; }

std::string lines_text(const Model& model, const std::vector<int>& lines) {
  std::string out;
  for (const int l : lines) out += (out.empty() ? "" : " + ") + model.lines[l].name;
  return out;
}

void print_elbow(const Model& model, const std::vector<ElbowComparison>& elbow) {
  std::printf("\nElbow flexion moment arms (mm, + = flexion), 0-%g deg every %g deg\n", kElbowRangeDeg, kElbowStepDeg);
  for (const ElbowComparison& c : elbow) {
    std::printf("\n%s: model %s vs", to_string(c.muscle), lines_text(model, c.lines).c_str());
    for (const Source s : c.sources) std::printf(" %s", to_string(s));
    std::printf("%s\n  %5s %8s", c.has_spread ? "" : " (one source: no spread)", "deg", "model");
    for (const Source s : c.sources) std::printf(" %12s", to_string(s));
    std::printf(c.has_spread ? " %8s %8s %8s\n" : "\n", "low", "high", "outside");
    for (size_t k = 0; k < c.deg.size(); ++k) {
      std::printf("  %5.0f %8.2f", c.deg[k], c.model[k]);
      for (const auto& p : c.published) std::printf(" %12.2f", p[k]);
      if (c.has_spread)
        std::printf(" %8.2f %8.2f %8.2f", c.low[k], c.high[k], std::max({c.low[k] - c.model[k], c.model[k] - c.high[k], 0.0}));
      std::printf("\n");
    }
    std::printf("  RMS difference:");
    for (size_t s = 0; s < c.sources.size(); ++s) std::printf(" %s %.2f mm;", to_string(c.sources[s]), c.rms[s]);
    if (c.has_spread)
      std::printf(" inside the spread at %d of %zu angles; largest distance outside %.2f mm (%g deg)", c.inside,
                  c.deg.size(), c.worst_outside, c.worst_outside_deg);
    std::printf("\n");
  }
}

void print_shoulder(const Model& model, const ShoulderResults& s) {
  std::printf("\nShoulder flexion moment arms (mm, + = flexion) against Pigeon 1996's constants: model at the\n"
              "side (GH = 0) and its largest magnitude over GH.x %g..%g deg\n", kPigeonFromDeg, kPigeonToDeg);
  std::printf("  %-30s %-44s %8s %8s %14s\n", "muscle", "model lines", "Pigeon", "at side", "largest (deg)");
  for (const ConstantComparison& c : s.pigeon)
    std::printf("  %-30s %-44s %8.2f %8.2f %7.2f (%4.0f)\n", to_string(c.muscle), lines_text(model, c.lines).c_str(),
                c.published, c.at_side, c.largest, c.largest_deg);

  std::printf("\nAxial-rotation moment arms about the humerus's long axis (mm), grid: elevation 0..%g deg every %g\n"
              "x axial rotation -%g..%g deg every %g (+ = internal), in coronal abduction and sagittal flexion.\n"
              "Ackland 2011's peaks are of the muscle's largest sub-region; the model's lines are whole muscles.\n"
              "(GH.z's lower limit is opened here: a flexed humerus turned about its shaft has GH.z < 0.)\n",
              kGridElevationToDeg, kGridElevationStepDeg, kGridRotationDeg, kGridRotationDeg, kGridRotationStepDeg);
  std::printf("  %-15s %-9s %-10s %8s %8s %-18s %8s\n", "muscle", "direction", "plane", "Ackland", "model", "at (elev, rot)", "diff");
  for (const PeakComparison& c : s.ackland)
    for (int plane = 0; plane < 2; ++plane) {
      const double published = 1e3 * (plane == 0 ? c.published->in_abduction : c.published->in_flexion);
      std::printf("  %-15s %-9s %-10s %8.1f %8.1f (%3.0f, %+4.0f)       %8.1f\n", to_string(c.published->muscle),
                  c.published->direction == Rotation::internal ? "internal" : "external", plane_name(static_cast<Plane>(plane)),
                  published, c.model[plane], c.at_elevation[plane], c.at_rotation[plane], c.model[plane] - published);
    }

  std::printf("\nPublished statements (peaks over the grid; elevation arms at neutral rotation):\n");
  for (const StatementResult& r : s.statements)
    std::printf("  %s  %s: %s\n      %s\n", r.pass ? "PASS" : "FAIL", r.statement->source, r.statement->claim,
                r.evidence.c_str());
}

void print_summary(const std::vector<ElbowComparison>& elbow, const ShoulderResults& s) {
  std::printf("\nsummary\n  %-18s %12s %12s %8s %14s\n", "elbow muscle", "RMS Pigeon", "RMS Ramsay", "inside", "worst outside");
  for (const ElbowComparison& c : elbow) {
    std::printf("  %-18s", to_string(c.muscle));
    for (const Source want : {Source::pigeon_1996, Source::ramsay_2009}) {
      bool found = false;
      for (size_t i = 0; i < c.sources.size(); ++i)
        if (c.sources[i] == want) { std::printf(" %12.2f", c.rms[i]); found = true; }
      if (!found) std::printf(" %12s", "-");
    }
    if (c.has_spread) std::printf(" %7.0f%% %14.2f\n", 100.0 * c.inside / c.deg.size(), c.worst_outside);
    else std::printf(" %8s %14s\n", "-", "-");
  }
  int passed = 0;
  for (const StatementResult& r : s.statements) passed += r.pass;
  std::printf("  shoulder statements: %d of %zu pass\n", passed, s.statements.size());
}

void write_json(const Model& model, double humerus, double scale, const std::vector<ElbowComparison>& elbow,
                const ShoulderResults& s, const std::vector<std::string>& plots) {
  JsonWriter json;
  json.begin_object().key("model").value(model.name).key("units").begin_object().key("angle").value("deg");
  json.key("moment_arm").value("mm").end_object().key("humerus_length_m").value(humerus).key("scale").value(scale);
  json.key("ramsay_forearm_angle_deg").value(kRamsayNeutralForearm * 180.0 / M_PI);
  json.key("elbow").begin_array();
  for (const ElbowComparison& c : elbow) {
    json.begin_object().key("muscle").value(to_string(c.muscle)).key("lines").begin_array();
    for (const int l : c.lines) json.value(model.lines[l].name);
    json.end_array().key("deg").vector(c.deg).key("model").vector(c.model).key("sources").begin_array();
    for (size_t i = 0; i < c.sources.size(); ++i)
      json.begin_object().key("source").value(to_string(c.sources[i])).key("moment_arm").vector(c.published[i])
          .key("rms").value(c.rms[i]).end_object();
    json.end_array().key("has_spread").value(c.has_spread);
    if (c.has_spread)
      json.key("low").vector(c.low).key("high").vector(c.high).key("inside").value(c.inside)
          .key("worst_outside").value(c.worst_outside).key("worst_outside_deg").value(c.worst_outside_deg);
    json.end_object();
  }
  json.end_array().key("shoulder_flexion_pigeon").begin_array();
  for (const ConstantComparison& c : s.pigeon) {
    json.begin_object().key("muscle").value(to_string(c.muscle)).key("lines").begin_array();
    for (const int l : c.lines) json.value(model.lines[l].name);
    json.end_array().key("published").value(c.published).key("at_side").value(c.at_side).key("largest").value(c.largest)
        .key("largest_deg").value(c.largest_deg).key("deg").vector(c.deg).key("model").vector(c.model).end_object();
  }
  json.end_array().key("axial_rotation_ackland").begin_array();
  for (const PeakComparison& c : s.ackland)
    for (int plane = 0; plane < 2; ++plane)
      json.begin_object().key("muscle").value(to_string(c.published->muscle)).key("region").value(c.published->region)
          .key("direction").value(c.published->direction == Rotation::internal ? "internal" : "external")
          .key("plane").value(plane_name(static_cast<Plane>(plane)))
          .key("published").value(1e3 * (plane == 0 ? c.published->in_abduction : c.published->in_flexion))
          .key("model").value(c.model[plane]).key("at_elevation_deg").value(c.at_elevation[plane])
          .key("at_rotation_deg").value(c.at_rotation[plane]).end_object();
  json.end_array().key("statements").begin_array();
  for (const StatementResult& r : s.statements)
    json.begin_object().key("source").value(r.statement->source).key("claim").value(r.statement->claim)
        .key("plane").value(plane_name(r.statement->plane)).key("pass").value(r.pass).key("evidence").value(r.evidence)
        .end_object();
  json.end_array().key("plots").begin_array();
  for (const std::string& p : plots) json.value(p);
  json.end_array().end_object();
  std::printf("%s\n", json.str().c_str());
}

void run_validate(const GlobalOptions& global, const ValidateOptions& o) {
  if (!o.plots.empty()) check_output_folder(o.plots, "--plots");
  const Model model = load_model_or_default(global.model_file);
  // Humerus length: GH centre to elbow centre, at the default posture.
  Data data = make_data(model);
  evaluate(model, data);
  require_scapula_solved(data);
  const int gh = model.joint_index("GH"), uh = model.joint_index("UH");
  if (gh < 0 || uh < 0) throw InputError(model.source_file, 0, "joints", "validation needs joints GH and UH");
  const double humerus = (data.world_T_reference[uh].translation - data.world_T_reference[gh].translation).norm();
  const double scale = given(o.humerus_length_option) ? o.humerus_length / humerus : 1.0;

  const std::vector<ElbowComparison> elbow = compare_elbow(model, scale);
  const ShoulderResults shoulder = compare_shoulder(model, scale);
  const std::vector<std::string> plots =
      o.plots.empty() ? std::vector<std::string>{} : write_validation_plots(o.plots, model, elbow, shoulder, scale, global.model_file);

  if (o.json) return write_json(model, humerus, scale, elbow, shoulder, plots);
  std::printf("sinew validate: %s against published moment arms (docs/validation.md)\n", model.name.c_str());
  std::printf("humerus %.1f mm%s; elbow: forearm neutral (UR = 0; Ramsay's p = 90 deg, inferred), arm at the side\n",
              1e3 * humerus, scale != 1.0 ? (", moment arms scaled by " + std::to_string(scale)).c_str() : "");
  print_elbow(model, elbow);
  print_shoulder(model, shoulder);
  print_summary(elbow, shoulder);
  for (const std::string& p : plots) std::printf("wrote %s\n", p.c_str());
}
}  // namespace

void add_validate_command(CLI::App& app, GlobalOptions& global) {
  auto o = std::make_shared<ValidateOptions>();
  CLI::App* cmd = app.add_subcommand("validate", "Compare the model's moment arms with published data (docs/validation.md)");
  o->humerus_length_option =
      add_number(*cmd, "--humerus-length", o->humerus_length,
                 "Scale the model's moment arms to this humerus length, m (the seed used 0.303 for Murray 1995)",
                 kHumerusLength);
  cmd->add_option("--plots", o->plots, "Write the comparison plots (PNG) into this folder (docs/img for the docs)");
  cmd->add_flag("--json", o->json, "JSON instead of tables");
  cmd->callback([&global, o] { run_validate(global, *o); });
}

}  // namespace sinew::cli
