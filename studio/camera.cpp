#include "camera.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>

namespace sinew::studio {

namespace {
// Pitch stays just short of the poles, where the up vector would be undefined.
constexpr double kMaxPitch = 1.55;
constexpr double kPi = 3.14159265358979323846;
}  // namespace

Eigen::Vector3d Camera::eye() const {
  const Eigen::Vector3d dir(std::sin(yaw) * std::cos(pitch), std::sin(pitch),
                            -std::cos(yaw) * std::cos(pitch));
  return target + distance * dir;
}

Eigen::Matrix4d Camera::view() const {
  const Eigen::Vector3d e = eye();
  const Eigen::Vector3d f = (target - e).normalized();
  const Eigen::Vector3d s = f.cross(Eigen::Vector3d::UnitY()).normalized();
  const Eigen::Vector3d u = s.cross(f);
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.block<1, 3>(0, 0) = s.transpose();
  m.block<1, 3>(1, 0) = u.transpose();
  m.block<1, 3>(2, 0) = -f.transpose();
  m(0, 3) = -s.dot(e);
  m(1, 3) = -u.dot(e);
  m(2, 3) = f.dot(e);
  return m;
}

Eigen::Matrix4d Camera::projection(double aspect) const {
  const double n = kNearFraction * distance, f = kFarMultiple * distance;
  const double t = 1.0 / std::tan(fov_y / 2);
  Eigen::Matrix4d p = Eigen::Matrix4d::Zero();
  p(0, 0) = t / aspect;
  p(1, 1) = t;
  p(2, 2) = (f + n) / (n - f);
  p(2, 3) = 2 * f * n / (n - f);
  p(3, 2) = -1;
  return p;
}

Eigen::Matrix4d Camera::view_projection(const Viewport& vp) const {
  return projection(double(vp.width) / std::max(vp.height, 1)) * view();
}

bool Camera::project(const Eigen::Vector3d& p, const Viewport& vp, Eigen::Vector3d& out) const {
  const Eigen::Vector4d c = view_projection(vp) * p.homogeneous();
  if (c.w() <= 0) return false;
  const Eigen::Vector3d ndc = c.head<3>() / c.w();
  out.x() = vp.x + (ndc.x() + 1) / 2 * vp.width;
  out.y() = vp.y + (1 - ndc.y()) / 2 * vp.height;
  out.z() = (ndc.z() + 1) / 2;
  return true;
}

Eigen::Vector3d Camera::unproject(double px, double py, double depth, const Viewport& vp) const {
  const Eigen::Vector4d ndc(2 * (px - vp.x) / vp.width - 1, 1 - 2 * (py - vp.y) / vp.height,
                            2 * depth - 1, 1);
  const Eigen::Vector4d w = view_projection(vp).inverse() * ndc;
  return w.head<3>() / w.w();
}

void Camera::rotate(double dx, double dy) {
  yaw -= dx * kRotatePerPixel;
  pitch = std::clamp(pitch + dy * kRotatePerPixel, -kMaxPitch, kMaxPitch);
}

void Camera::zoom(double factor) { distance = std::clamp(distance * factor, 0.05, 20.0); }

void Camera::pan(double dx, double dy, const Viewport& vp) {
  const Eigen::Matrix4d v = view();
  const Eigen::Vector3d right = v.block<1, 3>(0, 0).transpose();
  const Eigen::Vector3d up = v.block<1, 3>(1, 0).transpose();
  // Metres per pixel at the target's depth, so the target follows the mouse.
  const double m_per_px = 2 * distance * std::tan(fov_y / 2) / std::max(vp.height, 1);
  target += (-dx * right + dy * up) * m_per_px;
}

Camera framed(const Camera& orientation, const std::vector<Eigen::Vector3d>& points, const Viewport& vp, double fill) {
  Camera c = orientation;
  if (points.empty()) return c;
  const Eigen::Matrix4d v = c.view();
  const Eigen::Vector3d s = v.block<1, 3>(0, 0).transpose(), u = v.block<1, 3>(1, 0).transpose(),
                        f = -v.block<1, 3>(2, 0).transpose();  // right, up, forward
  const double ty = fill * std::tan(c.fov_y / 2), tx = ty * double(vp.width) / std::max(vp.height, 1);
  // A point p is inside the right plane when tx (f.(p - e)) - s.(p - e) >= 0, i.e. n.e <= n.p
  // with n = tx f - s; the tight eye meets the smallest n.p of each plane.
  double h[4] = {INFINITY, INFINITY, INFINITY, INFINITY};  // right, left, top, bottom
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& p : points) {
    const double ps = s.dot(p), pu = u.dot(p), pf = f.dot(p);
    h[0] = std::min(h[0], tx * pf - ps);
    h[1] = std::min(h[1], tx * pf + ps);
    h[2] = std::min(h[2], ty * pf - pu);
    h[3] = std::min(h[3], ty * pf + pu);
    centre += p;
  }
  centre /= double(points.size());
  const double es = (h[1] - h[0]) / 2, eu = (h[3] - h[2]) / 2;
  const double ef = std::min((h[0] + h[1]) / (2 * tx), (h[2] + h[3]) / (2 * ty));  // the farther back
  const Eigen::Vector3d eye = es * s + eu * u + ef * f;
  c.distance = std::max(f.dot(centre) - ef, 1e-3);
  c.target = eye + c.distance * f;
  return c;
}

void Camera::set_preset(PresetView v, double facing) {
  // The eye lies along (sin yaw, ·, −cos yaw): yaw −facing is the model's front.
  switch (v) {
    case PresetView::front: yaw = 0; pitch = 0; break;
    case PresetView::side: yaw = kPi / 2; pitch = 0; break;   // the right arm's lateral side
    case PresetView::top: yaw = 0; pitch = kMaxPitch; break;
    case PresetView::back: yaw = kPi; pitch = 0; break;
  }
  yaw -= facing;
}

}  // namespace sinew::studio
