#pragma once
// Scenarios: a posture, loads, settings and a view, saved to and loaded from YAML so a state
// of the app can be reproduced (and rendered headless). Angles in degrees, torques in N·m,
// forces in N, PCSA in cm², σ_max in kPa, as at the other file edges. Example:
//
//   sinew_scenario: 1
//   posture: {GH.z: 30, UH: 90}          # user coordinates, deg; unnamed ones: default
//   torques: {UH: 5}                     # N·m about each coordinate axis; unnamed: 0
//   hand_load: [0, -20, 0]               # N, world; when present, replaces the torques
//   criterion: sum_squares               # or sum_cubes
//   max_stress: 600                      # kPa, every muscle
//   pcsa: {biceps: 4.5}                  # cm² per muscle
//   unconstrained: [UR]                  # axes whose torque is left free
//   hidden_lines: [], hidden_obstacles: []
//   show_frames: true, show_thorax: true
//   show_lines: false                    # hides every line (as hidden_lines listing them all)
//   show_obstacles: false                # the obstacles (wireframes); hidden_obstacles still apply
//   segment_weights: false               # the arm's weight left out of a hand load (default true)
//   stability: false                     # no glenohumeral stability rows (default: on)
//   view: {target: [0.1, -0.2, 0], distance: 1.2, yaw: 30, pitch: 10}   # m, deg
#include <string>

#include "camera.hpp"
#include "document.hpp"

namespace sinew::studio {

// Applies the scenario in `path` on top of `doc` (whose model it must fit) and, if given and
// the file has a view, to `camera`. Throws InputError naming file, line and field.
void load_scenario(const std::string& path, Document& doc, Camera* camera);
void load_scenario_text(const std::string& text, const std::string& source_name, Document& doc,
                        Camera* camera);
std::string scenario_text(const Document& doc, const Camera* camera);
void save_scenario(const std::string& path, const Document& doc, const Camera* camera);

// Command-line edits: "GH.z=30" (deg) and "UH=5" (N·m). Throw InputError on a bad name.
void apply_coordinate_setting(const std::string& assignment, Document& doc);
void apply_torque_setting(const std::string& assignment, Document& doc);

}  // namespace sinew::studio
