#pragma once
// The ImGui panels: controls (view, posture, loads, settings) on the left, charts on the
// right. They read the document and change it only through Editor actions.
#include <string>

#include "camera.hpp"
#include "editor.hpp"
#include "scene.hpp"
#include "ui_charts.hpp"

namespace sinew::studio {

struct PanelState {
  ChartKind chart = ChartKind::moment_arms;
  bool select_chart = true;   // make `chart` the open tab on the next frame
  int chart_joint = 0;
  double fps = 0;
  double engine_seconds_smoothed = 0;
  double fps_shown = 0, engine_seconds_shown = 0;  // the values on screen, updated a few times a second
  bool reset_view = false;    // set by the panel, handled by the app
  int preset = -1;            // PresetView, or -1
  LineColouring colouring = LineColouring::activation;
  int colour_coordinate = 0;  // moment arm / max torque colouring: about this coordinate
  int selected_line = -1;     // picked in the view or a chart; -1: none
  int hovered_line = -1;      // under the mouse in the 3D view
  ShownActivations shown;     // the activation chart: the solve's, or a result's frame
  // Motion: the path fields, and what the app is asked to open (it clears the flags).
  char motion_path[512] = "";
  char result_path[512] = "";
  char run_loads_path[512] = "";  // Run's loads from this table (empty: the loads as set)
  bool open_motion = false, open_result = false, close_motion = false;
  bool motion_loaded = false;
  std::string motion_message;   // what was opened, or why it could not be
  bool motion_error = false;
  bool show_motion_section = false;  // open the Motion section (a new message)
  bool ranges_shown = false;  // the last frame drew the torque sliders, which show the feasible ranges
};

void draw_controls(Editor& editor, PanelState& state, int window_height);
void draw_charts(const Editor& editor, PanelState& state, int window_width, int window_height);
// The line colours' key, in the bottom-left corner of the 3D view.
void draw_view_legend(const Document& doc, const Scene& scene, const PanelState& state, const Viewport& view);
// The selected line's numbers, in the top-left corner of the 3D view (a close button).
void draw_selection(const Document& doc, PanelState& state, const Viewport& view);
// The hovered line's name and value, beside the mouse.
void draw_hover(const Document& doc, const Scene& scene, const PanelState& state);
// Which way is up, lateral and anterior, in the bottom-right corner of the 3D view.
void draw_orientation(const Camera& camera, const Viewport& view, double facing = 0.0);  // facing_yaw

}  // namespace sinew::studio
