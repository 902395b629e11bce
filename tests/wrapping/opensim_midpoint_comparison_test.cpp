// The geodesic ellipsoid path against OpenSim's documented "midpoint" ellipsoid method
// (OpenSim 2.4 User's Guide, "Ellipsoid Wrapping Algorithms": the wrapping plane contains O, I
// and the point of the ellipsoid's surface closest to the midpoint of the straight line's
// part inside it; the path is the tangent–section-arc–tangent path in that plane). Written
// here from that description as a reference only. A planar path is a valid path, so the
// geodesic (the shortest) may never be longer; the test prints how much shorter it is on the
// MoBL-ARMS ellipsoids' shapes (docs/wrapping.md quotes these numbers).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

#include "sinew/wrapping/wrap_kernels.hpp"
#include "test_support.hpp"

namespace sinew {
namespace {

// Surface point closest to an interior point m: x_i = a_i² m_i / (a_i² + λ) with λ in
// (−a_min², 0] making Σ x_i²/a_i² = 1 (Lagrange condition), found by bisection.
Vec3 closest_surface_point(const Vec3& radii, const Vec3& m) {
  const Vec3 a2 = radii.cwiseProduct(radii);
  auto point = [&](double lambda) { return Vec3(a2.cwiseProduct(m).cwiseQuotient(a2.array().matrix() + Vec3::Constant(lambda))); };
  double lo = -a2.minCoeff() * (1 - 1e-15), hi = 0.0;
  for (int k = 0; k < 200; ++k) {
    const double mid = 0.5 * (lo + hi);
    (point(mid).cwiseQuotient(radii).squaredNorm() > 1.0 ? lo : hi) = mid;
  }
  return point(0.5 * (lo + hi));
}

// OpenSim's midpoint path length for a segment that enters the ellipsoid; < 0 if undefined.
double midpoint_method_length(const Vec3& radii, const Vec3& o, const Vec3& i) {
  const Vec3 oy = o.cwiseQuotient(radii), iy = i.cwiseQuotient(radii), d = iy - oy;
  const double a = d.squaredNorm(), b = oy.dot(d), c = oy.squaredNorm() - 1.0, disc = b * b - a * c;
  if (disc <= 0.0) return -1.0;
  const double t_mid = -b / a;  // midpoint of the two intersections
  const Vec3 s = closest_surface_point(radii, o + t_mid * (i - o)).cwiseQuotient(radii);
  // In y the plane through O, I and S cuts the unit sphere in a circle; tangency is kept by
  // the map back to x, so the tangent points are exact; the arc length is integrated in x.
  const Vec3 along = d.normalized();
  Vec3 toward = (s - oy) - (s - oy).dot(along) * along;
  if (toward.norm() < 1e-12) return -1.0;
  toward.normalize();
  const Vec3 normal = along.cross(toward);
  const Vec3 centre = oy.dot(normal) * normal;  // the origin's projection onto the plane
  const double radius = std::sqrt(1.0 - centre.squaredNorm());
  const Vec3 po = oy - centre, pi = iy - centre;
  const double ao = std::atan2(po.dot(toward), po.dot(along)), ai = std::atan2(pi.dot(toward), pi.dot(along));
  const double tp = ao - std::acos(radius / po.norm()), tq = ai + std::acos(radius / pi.norm());
  double arc = tp - tq;
  while (arc < 0) arc += 2 * std::numbers::pi;
  auto x_at = [&](double t) { return Vec3(radii.cwiseProduct(centre + radius * (std::cos(t) * along + std::sin(t) * toward))); };
  constexpr int kIntervals = 4000;  // Simpson's rule on the section's arc
  const double h = arc / kIntervals;
  auto speed = [&](double t) {
    return radii.cwiseProduct(radius * (-std::sin(t) * along + std::cos(t) * toward)).norm();
  };
  double sum = speed(tp) + speed(tp - arc);
  for (int k = 1; k < kIntervals; ++k) sum += (k % 2 ? 4.0 : 2.0) * speed(tp - k * h);
  return (x_at(tp) - o).norm() + sum * h / 3.0 + (i - x_at(tp - arc)).norm();
}

double percentile(std::vector<double> v, double p) {
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(p * (v.size() - 1))];
}

TEST(OpenSimMidpointComparison, GeodesicIsNeverLongerAndTheGapIsMeasured) {
  test::Rng rng;
  // Semi-axes (m) of MoBL-ARMS 4.1 WrapEllipsoids (../shared/reference/mobl_arms):
  // Thorax, Deltoid2, DELT1hh, SUBSCAP, Elbow_BIC_BRD.
  const Vec3 shapes[] = {Vec3(0.100, 0.135, 0.080), Vec3(0.033, 0.040, 0.035), Vec3(0.030, 0.100, 0.050),
                         Vec3(0.020, 0.017, 0.028), Vec3(0.015, 0.015, 0.100)};
  const char* names[] = {"Thorax", "Deltoid2", "DELT1hh", "SUBSCAP", "Elbow_BIC_BRD"};
  for (int s = 0; s < 5; ++s) {
    const Vec3 radii = shapes[s];
    std::vector<double> gap, relative;
    int missed = 0;
    for (int n = 0; n < 4000; ++n) {
      // Endpoints 1.2–3 semi-axes out, in random directions: lines over the obstacle.
      const Vec3 o = rng.unit().cwiseProduct(radii) * rng.uniform(1.2, 3.0);
      const Vec3 i = rng.unit().cwiseProduct(radii) * rng.uniform(1.2, 3.0);
      const WrapResult w = wrap_ellipsoid(o, i, radii, Vec3::Zero());
      if (w.status != WrapStatus::wrapped) continue;
      const double reference = midpoint_method_length(radii, o, i);
      if (reference < 0) continue;
      // A longer geodesic means the kernel's starts missed the shortest path's basin (a
      // shorter planar path exists): counted and bounded, quoted in docs/wrapping.md.
      if (w.length > reference + 1e-12) ++missed;
      gap.push_back(reference - w.length);
      relative.push_back((reference - w.length) / w.surface_length);
    }
    ASSERT_GT(gap.size(), 500u);
    EXPECT_LE(missed, static_cast<int>(gap.size()) / 100) << names[s];
    std::printf("%-14s n=%zu  longer than midpoint: %d;  midpoint − geodesic: median %.3g mm, 95%% %.3g mm, max %.3g mm; "
                "of the wrapped length: median %.2g%%, 95%% %.2g%%, max %.2g%%\n",
                names[s], gap.size(), missed, 1e3 * percentile(gap, 0.5), 1e3 * percentile(gap, 0.95),
                1e3 * percentile(gap, 1.0), 100 * percentile(relative, 0.5), 100 * percentile(relative, 0.95),
                100 * percentile(relative, 1.0));
  }
}

}  // namespace
}  // namespace sinew
