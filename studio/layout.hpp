#pragma once
// Where things go in the window: controls on the left, charts on the right, the 3D view
// between them (the whole window without the panels), and, while a motion is loaded, the
// timeline under the 3D view: its buttons above, the activations over time below.
#include <algorithm>

#include "camera.hpp"

namespace sinew::studio {

inline constexpr int kControlsWidth = 330;  // px
inline constexpr int kChartsWidth = 440;    // px: labels of 35 lines and bars beside them
inline constexpr int kTimelineHeight = 210;          // px
inline constexpr int kTimelineControlsHeight = 66;   // px: two rows of buttons and the scrub slider
inline constexpr int kTimelinePad = 8;               // px around the plot
inline constexpr int kTimelineAxisHeight = 16;       // px under the plot: the time labels

// The plot's marker of the current frame: white, unlike every activation colour; and the
// colour of a frame without activations (not solved yet, or no solution there).
inline constexpr unsigned char kFrameMarkerRgb[3] = {255, 255, 255};
inline constexpr unsigned char kUnknownCellRgb[3] = {58, 60, 68};

// Between the panels (the whole window without them, or when it is too narrow for them).
inline Viewport centre_area(int window_width, int window_height, bool with_panels) {
  if (!with_panels || window_width < kControlsWidth + kChartsWidth + 200) return {0, 0, window_width, window_height};
  return {kControlsWidth, 0, window_width - kControlsWidth - kChartsWidth, window_height};
}

inline Viewport scene_viewport(int window_width, int window_height, bool with_panels, bool timeline = false) {
  Viewport v = centre_area(window_width, window_height, with_panels);
  if (with_panels && timeline) v.height = std::max(v.height - kTimelineHeight, 1);
  return v;
}

inline Viewport timeline_area(int window_width, int window_height) {
  const Viewport c = centre_area(window_width, window_height, true);
  return {c.x, c.y + c.height - kTimelineHeight, c.width, kTimelineHeight};
}

// The panels' windows (controls, charts and, with a motion, the timeline), as their ImGui
// windows are placed; returns how many of `out` are set.
inline int panel_areas(int window_width, int window_height, bool timeline, Viewport out[3]) {
  out[0] = {0, 0, kControlsWidth, window_height};
  out[1] = {window_width - kChartsWidth, 0, kChartsWidth, window_height};
  if (!timeline) return 2;
  out[2] = timeline_area(window_width, window_height);
  return 3;
}

// The activations-over-time plot: one row per line, one column per frame.
inline Viewport timeline_plot(int window_width, int window_height) {
  const Viewport a = timeline_area(window_width, window_height);
  return {a.x + kTimelinePad, a.y + kTimelineControlsHeight, std::max(a.width - 2 * kTimelinePad, 1),
          std::max(kTimelineHeight - kTimelineControlsHeight - kTimelinePad - kTimelineAxisHeight, 1)};
}

// The x of frame f's column [x(f), x(f + 1)) of n frames in the plot; its marker is at the middle.
inline double timeline_frame_x(const Viewport& plot, double f, int frames) {
  return plot.x + plot.width * f / std::max(frames, 1);
}
inline double timeline_marker_x(const Viewport& plot, int f, int frames) {
  return timeline_frame_x(plot, f + 0.5, frames);
}

}  // namespace sinew::studio
