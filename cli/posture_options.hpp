#pragma once
// Posture on the command line: `--set GH.z=30 --set UH=90` (degrees), `--strict`,
// `--scapular-rotation`. Values beyond a coordinate's limits are clamped (and reported by the
// command), or refused with --strict: apply() and within_limits() are the one place that decides.
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "sinew/model/data.hpp"
#include "sinew/model/model.hpp"

namespace sinew::cli {

struct PostureOptions {
  std::vector<std::string> assignments;  // "NAME=DEGREES"
  bool strict = false;                   // refuse values outside the limits instead of clamping
  double scapular_rotation_deg = 0.0;    // overrides the rhythm: AC.z held at this value, when given
  const CLI::Option* scapular_rotation_option = nullptr;
  bool rhythm = false;                   // de Groot & Brand's rhythm, driving the clavicle too
  const CLI::Option* rhythm_option = nullptr;

  void add_to(CLI::App& command);
  // Applies model-level overrides (the scapular rotation, the rhythm) to a copy of the model.
  void adjust_model(Model& model) const;
  // Writes the assignments into data.q; throws InputError for unknown names, malformed or
  // repeated values, AC coordinates (solved, not set) and, with --strict, values beyond the
  // limits. Returns the coordinates set.
  std::vector<int> apply(const Model& model, Data& data) const;
  // With --strict, throws InputError naming `field` when `radians` lies beyond the limits of
  // coordinate `c`; `shown` is the value as the user wrote it (degrees).
  void within_limits(const Model& model, int c, double radians, double shown, const std::string& field) const;
  // For the posture placed in `data` (after the kinematics): with --strict, throws InputError
  // naming `field` and the humerothoracic limit exceeded (kinematics/humerothoracic.hpp);
  // otherwise returns that limit's description ("" when within), for a note or a label.
  std::string within_humerothoracic_limits(const Model& model, const Data& data, const std::string& field) const;
};

// `--rhythm`: switches the model to de Groot & Brand's rhythm driving the clavicle
// (kinematics/rhythm.hpp, default_regression_rhythm); throws InputError when it cannot.
void add_rhythm_flag(CLI::App& command, bool& rhythm, const CLI::Option** option);
void use_regression_rhythm(Model& model);

// "SC.z, SC.y, ..." for messages.
std::string coordinate_names(const Model& model, bool user_only);

}  // namespace sinew::cli
