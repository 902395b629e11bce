#include "sinew/kinematics/rhythm.hpp"

#include <algorithm>
#include <cmath>

#include "sinew/kinematics/forward_kinematics.hpp"
#include "sinew/math/angles.hpp"

namespace sinew {

namespace {

constexpr double kApex = 1e-7;  // sin(Hz) below which the elevation has no direction (the GH reference rotation is given to 9 digits)

// Hy counted from -90 deg to 180 deg, the arc behind the back (Hy in (-180, -90) deg, i.e. 180 to
// 270 deg) going linearly back from 180 to -90 deg: continuous all round. Slope in *slope.
double plane_on_data_range(double hy, double* slope) {
  if (hy >= -0.5 * kPi) {
    *slope = 1.0;
    return hy;
  }
  *slope = -3.0;
  return kPi - 3.0 * (hy + kPi);
}

// Smoothstep fade-in of the plane term over the first kPlaneFadeElevation of elevation.
double plane_weight(double hz, double* slope) {
  const double t = hz / kPlaneFadeElevation;
  if (t >= 1.0) {
    *slope = 0.0;
    return 1.0;
  }
  *slope = 6.0 * t * (1.0 - t) / kPlaneFadeElevation;
  return t * t * (3.0 - 2.0 * t);
}

// Hz rounded off at the hanging arm, where it is a cone apex (|rotation|): a parabola over the
// first kElevationRounding, then Hz - kElevationRounding / 2 (value and slope continuous). Without
// it the rhythm has no derivative at the rest posture and Newton settles anywhere along the
// cone's edge near it (1e-5 rad off the rest); the price is 0.5 kElevationRounding less elevation
// everywhere above it. Slope in *slope.
double rounded_elevation(double hz, double* slope) {
  if (hz >= kElevationRounding) {
    *slope = 1.0;
    return hz - 0.5 * kElevationRounding;
  }
  *slope = hz / kElevationRounding;
  return 0.5 * hz * hz / kElevationRounding;
}

}  // namespace

HumerusAngles humerus_angles(const Vec3& y) {
  HumerusAngles h;
  h.elevation = std::acos(std::clamp(y.y(), -1.0, 1.0));
  // R = Ry(Hy) Rz(Hz) Ry(Hyy): its y column is (-cos Hy sin Hz, cos Hz, sin Hy sin Hz).
  h.plane = std::hypot(y.x(), y.z()) > kApex ? std::atan2(y.z(), -y.x()) : 0.0;
  return h;
}

Vec3 angles_yzx(const Mat3& r) {
  // Ry(a) Rz(b) Rx(c): r(1,0) = sin b, r(1,1) = cos b cos c, r(1,2) = -cos b sin c,
  // r(0,0) = cos a cos b, r(2,0) = -sin a cos b.
  return {std::atan2(-r(2, 0), r(0, 0)), std::asin(std::clamp(r(1, 0), -1.0, 1.0)), std::atan2(-r(1, 2), r(1, 1))};
}

double rhythm_target(const RhythmTerms& t, const HumerusAngles& h) {
  double s_plane = 0.0, s_weight = 0.0, s_elevation = 0.0;
  return t.offset + t.elevation * rounded_elevation(h.elevation, &s_elevation) +
         t.plane * plane_weight(h.elevation, &s_weight) * plane_on_data_range(h.plane, &s_plane);
}

double rhythm_lateral_rotation(const ScapularRhythm& rhythm, const HumerusAngles& h) {
  return rhythm_target({rhythm.offset, rhythm.elevation, rhythm.plane}, h);
}

RhythmResidual regression_residual(const RhythmTerms& terms, YzxAngle angle, const Mat3& thorax_R_body,
                                   const Mat3& thorax_R_humerus) {
  RhythmResidual g;
  const Vec3 ey = Vec3::UnitY();
  // Body: with dx = w x x, d(x . e) = w . (x x e) for any fixed e.
  const Vec3 x = thorax_R_body.col(0);
  double a = 0.0;
  if (angle == YzxAngle::z) {
    a = std::asin(std::clamp(x.y(), -1.0, 1.0));  // Z = asin(x_y)
    g.d_scapula = x.cross(ey) / std::cos(a);
  } else {
    // Y = atan2(v, u), u = x_x, v = -x_z: dY = (u dv - v du) / (u² + v²).
    a = std::atan2(-x.z(), x.x());
    g.d_scapula = (-x.x() * x.cross(Vec3::UnitZ()) + x.z() * x.cross(Vec3::UnitX())) / (x.x() * x.x() + x.z() * x.z());
  }
  // Humerus: Hz = acos(y_y), Hy = atan2(y_z, -y_x), with dy = w x y.
  const Vec3 y = thorax_R_humerus.col(1);
  const HumerusAngles h = humerus_angles(y);
  double s_plane = 0.0, s_weight = 0.0;
  const double m = plane_on_data_range(h.plane, &s_plane);
  const double w = plane_weight(h.elevation, &s_weight);
  double s_elevation = 0.0;
  const double e = rounded_elevation(h.elevation, &s_elevation);
  g.value = a - (terms.offset + terms.elevation * e + terms.plane * w * m);
  const double sin_hz = std::hypot(y.x(), y.z());
  if (sin_hz > kApex) {
    const Vec3 d_hz = -y.cross(ey) / sin_hz;  // dHz = -(w x y) . ey / sin Hz
    // Hy = atan2(v, u), u = -y_x, v = y_z: dHy = (u dv - v du) / (u² + v²),
    // dv = w . (y x ez), du = -w . (y x ex).
    const Vec3 dv = y.cross(Vec3::UnitZ());
    const Vec3 du = -y.cross(Vec3::UnitX());
    const Vec3 d_hy = (-y.x() * dv - y.z() * du) / (sin_hz * sin_hz);
    g.d_humerus = -(terms.elevation * s_elevation * d_hz + terms.plane * (s_weight * m * d_hz + w * s_plane * d_hy));
  }
  return g;
}

RhythmResidual rhythm_residual(const ScapularRhythm& rhythm, const Mat3& thorax_R_scapula, const Mat3& thorax_R_humerus) {
  return regression_residual({rhythm.offset, rhythm.elevation, rhythm.plane}, YzxAngle::z, thorax_R_scapula,
                             thorax_R_humerus);
}

ScapularRhythm default_regression_rhythm(const Model& model) {
  const Scapulothoracic& st = model.scapulothoracic;
  Data data = make_data(model);
  forward_kinematics(model, data);  // the default posture, as the model file gives it
  const Mat3 thorax_R_world = data.world_T_body[st.thorax.body].rotation.transpose();
  const int clavicle = model.joints[st.joint].parent;
  const Vec3 c = angles_yzx(thorax_R_world * data.world_T_body[clavicle].rotation);
  const Vec3 s = angles_yzx(thorax_R_world * data.world_T_body[st.scapula].rotation);
  const HumerusAngles h = humerus_angles(thorax_R_world * data.world_T_body[st.humerus].rotation.col(1));
  // Offsets so that the default posture satisfies each line: angle - (target with offset 0).
  auto line = [&](const RhythmTerms& slopes, double angle) {
    RhythmTerms t = slopes;
    t.offset = angle - rhythm_target(slopes, h);
    return t;
  };
  ScapularRhythm r;
  r.regression = true;
  r.clavicle = true;
  const RhythmTerms lateral = line(kLateralRotationSlopes, s[1]);
  r.offset = lateral.offset;
  r.elevation = lateral.elevation;
  r.plane = lateral.plane;
  r.clavicle_protraction = line(kClavicleProtractionSlopes, c[0]);
  r.clavicle_elevation = line(kClavicleElevationSlopes, c[1]);
  r.scapula_protraction = line(kScapulaProtractionSlopes, s[0]);
  return r;
}

}  // namespace sinew
