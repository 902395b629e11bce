#pragma once
// The window: GLFW + OpenGL 3.3 + Dear ImGui, the main loop, and the headless paths
// (render a screenshot, play a script, measure frame rates) used by tests and pictures.
#include <string>
#include <vector>

namespace sinew::studio {

// Multisampling when none is asked for: 4 samples, or none on Mesa's software rasterisers
// (llvmpipe, softpipe), where 4x multisampling takes most of the frame.
inline constexpr int kAutoSamples = -1;
inline constexpr int kHardwareSamples = 4;
bool is_software_renderer(const char* gl_renderer);

struct AppOptions {
  std::string model_file;                 // empty: the built-in default model
  std::string scenario_file;
  std::vector<std::string> set_coordinates;   // "GH.z=30" (deg)
  std::vector<std::string> set_torques;       // "UH=5" (N·m)
  std::string script_file;
  std::string screenshot_file;            // set: render, write the PNG, exit
  std::string save_scenario_file;         // written before exit
  std::string chart = "moment_arms";      // chart tab shown first
  std::string chart_joint = "GH";
  int width = 1280, height = 720;
  bool panels = true;                     // false: the 3D view only
  int measure_frames = 0;                 // >0: run this many frames, print fps, exit
  std::string measure_change = "posture"; // what each measured frame changes: posture, load, touch
  bool empty_scene = false;               // the 3D view drawn empty (cleared only): the frame's floor
  int samples = kAutoSamples;             // multisampling: 0 off, N samples, or kAutoSamples
  std::string select_line;                // a line selected at start (its name)
  std::string colouring = "activation";   // tube colour: activation, moment_arm, max_torque
  std::string colour_coordinate = "GH.z"; // moment arm / max torque colouring: about this
  std::string motion_file;                // a motion to play (.mot, .sto, .csv)
  std::string result_file;                // a `sinew run` result of that motion
  std::string run_loads_file;             // Run's loads from this table (torques or hand load)
  bool play = false;                      // start playing the motion (measuring: in a loop)
  int start_frame = 0;                    // the motion's frame shown first (0-based)
};

int run_app(const AppOptions& options);

}  // namespace sinew::studio
