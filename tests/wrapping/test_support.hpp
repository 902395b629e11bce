#pragma once
// Shared helpers for the wrapping tests: random numbers and independent geometry checks.
#include <algorithm>
#include <cmath>
#include <random>

#include "sinew/math/spatial.hpp"

namespace sinew::test {

#ifdef __SANITIZE_ADDRESS__
inline constexpr int kRandomCases = 10000;  // ~10x slower under ASan
#else
inline constexpr int kRandomCases = 100000;
#endif

struct Rng {
  std::mt19937_64 engine{20240611};
  double uniform(double a, double b) { return std::uniform_real_distribution<double>(a, b)(engine); }
  Vec3 in_box(double half) { return Vec3(uniform(-half, half), uniform(-half, half), uniform(-half, half)); }
  Vec3 unit() {
    Vec3 v;
    do v = in_box(1.0); while (v.squaredNorm() > 1.0 || v.squaredNorm() < 1e-4);
    return v.normalized();
  }
};

inline bool finite(const Vec3& v) { return v.allFinite(); }

// Smallest distance from the centre of any point of segment a–b (sphere penetration check).
inline double segment_distance_to_origin(const Vec3& a, const Vec3& b) {
  const Vec3 d = b - a;
  const double dd = d.squaredNorm();
  const double t = dd > 0.0 ? std::clamp(-a.dot(d) / dd, 0.0, 1.0) : 0.0;
  return (a + t * d).norm();
}

// Smallest distance from the z axis of the part of segment a–b with |z| <= half; +inf when
// no part of it lies between the ends (finite-cylinder penetration check).
inline double segment_axis_distance_within(const Vec3& a, const Vec3& b, double half) {
  const Vec3 d = b - a;
  double lo = 0.0, hi = 1.0;
  if (std::abs(d.z()) > 0.0) {
    double t1 = (-half - a.z()) / d.z(), t2 = (half - a.z()) / d.z();
    if (t1 > t2) std::swap(t1, t2);
    lo = std::max(lo, t1);
    hi = std::min(hi, t2);
  } else if (std::abs(a.z()) > half) {
    return INFINITY;
  }
  if (lo > hi) return INFINITY;
  const double dd = d.x() * d.x() + d.y() * d.y();
  double t = dd > 0.0 ? -(a.x() * d.x() + a.y() * d.y()) / dd : lo;
  t = std::clamp(t, lo, hi);
  return std::hypot(a.x() + t * d.x(), a.y() + t * d.y());
}

// Shortest O → P → I with P on the rim of radius r at height e·half, P sampled at `samples`
// azimuths; the path turns about z in `sense` by the angle from O's azimuth to I's taken that
// way, [0, 2π). Each side is straight where its end is beyond the rim's plane or sees P across
// the circle's outside, else the tangent from the end and a helix to P, straight when unrolled
// (only if the tangent point lies within the length: the path over one rim).
// Built from points and vectors, independently of the kernel's angle formulas.
inline double sampled_over_rim(const Vec3& o, const Vec3& i, double r, double half, double e, double sense, int samples) {
  constexpr double kTurn = 6.283185307179586;
  auto wrapped_angle = [&](double a) { return a - kTurn * std::floor(a / kTurn); };
  const double az_o = std::atan2(o.y(), o.x());
  const double turn = wrapped_angle(sense * (std::atan2(i.y(), i.x()) - az_o));
  // Angle from the end's azimuth to its tangent point, in the sense it meets the circle.
  auto beta = [&](const Vec3& x) { return std::acos(r / std::hypot(x.x(), x.y())); };
  // One side: from end x to P, having turned `angle` (>= 0 past the end's own azimuth).
  auto side = [&](const Vec3& x, const Vec3& p, double angle) {
    const Eigen::Vector2d xy(x.x(), x.y()), pxy(p.x(), p.y());
    if (e * x.z() >= half || (pxy - xy).dot(pxy) <= 0.0) return (p - x).norm();
    const double b = beta(x), tangent = std::sqrt(xy.squaredNorm() - r * r);
    // A helix from a tangent point beyond the other end would need that end's rim too.
    if (std::abs(x.z() + (p.z() - x.z()) * tangent / (tangent + r * (angle - b))) > half) return double(INFINITY);
    return std::hypot(tangent + r * (angle - b), p.z() - x.z());
  };
  double best = INFINITY;
  for (int k = 0; k < samples; ++k) {
    const double u = -kTurn / 2 + 2 * kTurn * k / samples;  // angle turned from O's azimuth
    const bool o_near = e * o.z() < half, i_near = e * i.z() < half;
    if (o_near && (u < -beta(o) || u >= kTurn - beta(o))) continue;
    if (i_near && (turn - u < -beta(i) || turn - u >= kTurn - beta(i))) continue;
    if (!o_near && !i_near) continue;
    const double az = az_o + sense * u;
    const Vec3 p(r * std::cos(az), r * std::sin(az), e * half);
    best = std::min(best, side(o, p, u) + side(i, p, turn - u));
  }
  return best;
}

inline Vec3 unit_or_zero(const Vec3& v) {
  const double n = v.norm();
  return n > 0.0 ? Vec3(v / n) : Vec3::Zero();
}

}  // namespace sinew::test
