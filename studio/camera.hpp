#pragma once
// An orbiting camera about a target point, and the projection math shared by the renderer,
// picking and the tests (no OpenGL here). World = the thorax frame: x lateral (right),
// y up, z posterior. yaw = 0 looks at the front of the body (camera on the -z side).
#include <vector>

#include <Eigen/Core>

namespace sinew::studio {

// A rectangle of the window in pixels, origin at the top left.
struct Viewport {
  int x = 0, y = 0, width = 1, height = 1;
};

enum class PresetView { front, side, top, back };

struct Camera {
  Eigen::Vector3d target = Eigen::Vector3d::Zero();  // m, world: the centre of rotation
  double distance = 1.0;                              // m, from the target
  double yaw = 0.0;                                   // rad, about world y
  double pitch = 0.0;                                 // rad, elevation above the x-z plane
  double fov_y = 0.6;                                 // rad, vertical field of view

  Eigen::Vector3d eye() const;
  Eigen::Matrix4d view() const;                       // world → camera
  Eigen::Matrix4d projection(double aspect) const;    // camera → clip (OpenGL conventions)
  Eigen::Matrix4d view_projection(const Viewport& vp) const;

  // World point → window pixel (x right, y down) and depth in [0, 1]; false if behind.
  bool project(const Eigen::Vector3d& p, const Viewport& vp, Eigen::Vector3d& pixel_depth) const;
  // Window pixel and depth-buffer value → world point.
  Eigen::Vector3d unproject(double px, double py, double depth, const Viewport& vp) const;

  // Navigation, in screen pixels of drag.
  void rotate(double dx, double dy);
  void zoom(double factor);                           // distance *= factor
  void pan(double dx, double dy, const Viewport& vp);
  // `facing`: the model's facing_yaw (scene.hpp), 0 for sinew's axes.
  void set_preset(PresetView v, double facing = 0.0);
};

// The camera looking as `orientation` does (its yaw, pitch, field of view), placed so that every
// point fits the viewport with `fill` of its width or height to spare on the tighter axis and
// is centred: each of the frustum's four side planes is moved in to touch its outermost point,
// and the eye sits where the left-right pair and the top-bottom pair both hold. It orbits about
// the points' middle depth. Unchanged without points.
Camera framed(const Camera& orientation, const std::vector<Eigen::Vector3d>& points, const Viewport& vp,
              double fill = 0.9);

// The start view: the whole model upright, from the front and a little to the right (the
// arm's side) and above, framed.
inline constexpr double kHomeYaw = 0.45, kHomePitch = 0.15;  // rad
inline Camera home_camera(const std::vector<Eigen::Vector3d>& points, const Viewport& vp, double facing = 0.0) {
  Camera c;
  c.yaw = kHomeYaw - facing;
  c.pitch = kHomePitch;
  return framed(c, points, vp);
}

// Near and far planes as a fraction / multiple of the distance to the target.
inline constexpr double kNearFraction = 0.02;
inline constexpr double kFarMultiple = 20.0;
// Radians of orbit per pixel of drag.
inline constexpr double kRotatePerPixel = 0.01;
// Zoom factor per pixel of Alt + right drag and per wheel notch.
inline constexpr double kZoomPerPixel = 1.005;
inline constexpr double kZoomPerNotch = 1.1;

}  // namespace sinew::studio
