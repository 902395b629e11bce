#include "posture_options.hpp"

#include <cmath>

#include "checked_options.hpp"
#include "sinew/error.hpp"
#include "sinew/kinematics/humerothoracic.hpp"
#include "sinew/kinematics/rhythm.hpp"
#include "sinew/kinematics/scapulothoracic.hpp"

namespace sinew::cli {

namespace {
constexpr double kDegree = 3.14159265358979323846 / 180.0;
// A held scapular rotation beyond a half turn is the same rotation as one within it.
constexpr limits::Bounds kScapularRotation{-180.0, 180.0, "deg"};
}  // namespace

void PostureOptions::add_to(CLI::App& command) {
  command.add_option("--set", assignments, "Set a coordinate, in degrees: NAME=VALUE (e.g. GH.z=30, UH=90)");
  command.add_flag("--strict", strict, "Refuse coordinates outside their limits instead of clamping them");
  scapular_rotation_option =
      add_number(command, "--scapular-rotation", scapular_rotation_deg,
                 "Hold the scapula's upward rotation (AC.z) at this angle, degrees, instead of the rhythm", kScapularRotation);
  add_rhythm_flag(command, rhythm, &rhythm_option);
}

void add_rhythm_flag(CLI::App& command, bool& rhythm, const CLI::Option** option) {
  *option = command.add_flag("--rhythm", rhythm,
                             "Drive the clavicle and scapula by de Groot & Brand's scapulohumeral rhythm (SC and AC "
                             "solved; slopes from the paper, offsets at the model's default posture)");
}

void use_regression_rhythm(Model& model) {
  const std::string problem = clavicle_rhythm_problem(model);
  if (!problem.empty()) throw InputError("", 0, "--rhythm", "the model " + model.source_file + ": " + problem);
  set_scapular_rhythm(model, default_regression_rhythm(model));
}

void PostureOptions::adjust_model(Model& model) const {
  if (given(rhythm_option) && given(scapular_rotation_option))
    throw InputError("", 0, "--rhythm", "--rhythm and --scapular-rotation set the scapula two ways: give one");
  if (given(rhythm_option)) use_regression_rhythm(model);
  if (!given(scapular_rotation_option)) return;
  if (!model.scapulothoracic.enabled)
    throw InputError("", 0, "--scapular-rotation", "the model " + model.source_file + " has no scapulothoracic contact");
  ScapularRhythm fixed;  // the fixed form: AC.z held; SC the user's again
  fixed.offset = scapular_rotation_deg * kDegree;
  set_scapular_rhythm(model, fixed);
}

std::string coordinate_names(const Model& model, bool user_only) {
  std::string s;
  for (const auto& c : model.coordinates)
    if (!user_only || c.driver == CoordinateDriver::user) s += (s.empty() ? "" : ", ") + c.name;
  return s;
}

void PostureOptions::within_limits(const Model& model, int c, double radians, double shown,
                                   const std::string& field) const {
  const Coordinate& coordinate = model.coordinates[c];
  if (!strict || (radians >= coordinate.lower && radians <= coordinate.upper)) return;
  char range[128];
  std::snprintf(range, sizeof range, "%.6g is outside the limits of %s, [%.6g, %.6g] %s (--strict)", shown,
                coordinate.name.c_str(), coordinate.lower * display_scale(coordinate),
                coordinate.upper * display_scale(coordinate), display_unit(coordinate));
  throw InputError("", 0, field, range);
}

std::string PostureOptions::within_humerothoracic_limits(const Model& model, const Data& data,
                                                         const std::string& field) const {
  const std::string outside = describe(check_humerothoracic(model, data));
  if (strict && !outside.empty()) throw InputError("", 0, field, outside + " (--strict)");
  return outside;
}

std::vector<int> PostureOptions::apply(const Model& model, Data& data) const {
  std::vector<int> set;
  // Degrees, or metres for a translational coordinate (display_scale).
  for (const CoordinateValue& v : parse_coordinate_values(model, assignments, "--set", "degrees", kAnyFinite, true)) {
    const double value = v.value / display_scale(model.coordinates[v.coordinate]);
    within_limits(model, v.coordinate, value, v.value, "--set " + v.text);
    data.q[v.coordinate] = value;
    set.push_back(v.coordinate);
  }
  return set;
}

}  // namespace sinew::cli
