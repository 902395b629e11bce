// sinew-studio: the interactive 3D app (SPEC §5). See docs/studio.md.
#include <cstdio>
#include <exception>

#include <CLI/CLI.hpp>

#include "app.hpp"

int main(int argc, char** argv) {
  sinew::studio::AppOptions o;
  CLI::App cli{"sinew-studio: the interactive shoulder and arm model"};
  cli.add_option("--model", o.model_file, "Model file (default: the built-in default model)");
  cli.add_option("--scenario", o.scenario_file, "Scenario (posture, loads, settings, view) to start from");
  cli.add_option("--set", o.set_coordinates, "Set a coordinate in degrees, e.g. GH.z=30 (repeatable)");
  cli.add_option("--torque", o.set_torques, "Request a torque in N·m, e.g. UH=5 (repeatable)");
  cli.add_option("--script", o.script_file, "Play input events from a file (docs/studio.md), then exit");
  cli.add_option("--screenshot", o.screenshot_file, "Render one frame to this PNG and exit");
  cli.add_option("--save-scenario", o.save_scenario_file, "Write the final state as a scenario on exit");
  cli.add_option("--chart", o.chart, "Chart tab shown: moment_arms, max_torque, activations")
      ->check(CLI::IsMember({"moment_arms", "max_torque", "activations"}));
  cli.add_option("--chart-joint", o.chart_joint, "Joint whose chart is shown (SC, GH, UH, UR)");
  cli.add_option("--width", o.width, "Window width, px")->check(CLI::Range(320, 8192));
  cli.add_option("--height", o.height, "Window height, px")->check(CLI::Range(240, 8192));
  cli.add_option("--samples", o.samples,
                 "Multisample anti-aliasing samples (0 = off; default 4, or 0 on Mesa's software renderer)")
      ->check(CLI::Range(0, 16));
  cli.add_option("--select", o.select_line, "Select this action line at start (its name)");
  cli.add_option("--colour", o.colouring, "Tube colour: activation, moment_arm, max_torque")
      ->check(CLI::IsMember({"activation", "moment_arm", "max_torque"}));
  cli.add_option("--colour-about", o.colour_coordinate, "Coordinate of the moment arm / max torque colouring (e.g. GH.z)");
  cli.add_option("--motion", o.motion_file, "A motion to play (.mot, .sto or .csv, as `sinew run --motion`; CSV in degrees)");
  cli.add_option("--result", o.result_file, "A `sinew run` result of that motion (its activations over time)");
  cli.add_option("--run-loads", o.run_loads_file,
                 "Run's loads from this table: as `sinew run --hand-load` when it has force.x/y/z columns, "
                 "else as `sinew run --torques`");
  cli.add_flag("--play", o.play, "Start playing the motion");
  cli.add_option("--frame", o.start_frame, "The motion's frame shown first (0-based; beyond the last: the last)")
      ->check(CLI::NonNegativeNumber);
  bool no_panels = false;
  cli.add_flag("--no-panels", no_panels, "The 3D view only, without controls and charts");
  cli.add_option("--measure-frames", o.measure_frames,
                 "Run this many frames, each re-evaluating the model, print fps and engine time, exit");
  cli.add_option("--measure-change", o.measure_change,
                 "What each measured frame changes: posture (a drag of GH.z by 0.2 deg), load (a torque or the "
                 "hand load by a step), touch (nothing: the engine runs on an unchanged document), view (an orbit of the "
                 "camera by 0.5 deg; the document unchanged)")
      ->check(CLI::IsMember({"posture", "load", "touch", "view"}));
  cli.add_flag("--empty-scene", o.empty_scene,
               "Draw nothing in the 3D view (it is only cleared; the model is still evaluated): with "
               "--measure-frames, the frame rate's limit on this renderer");
  CLI11_PARSE(cli, argc, argv);
  o.panels = !no_panels;
  try {
    return sinew::studio::run_app(o);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "sinew-studio: error: %s\n", e.what());
    return 1;
  }
}
