// Ellipsoid and torus kernels against cases solved independently: equal radii (the sphere's
// closed form), a path in the equatorial plane of an ellipsoid stretched along z (tangents to
// an ellipse and its arc length by quadrature), and a torus path in a meridional plane (a
// circle wrap round the tube's cross-section), plus the side and activation rules.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "sinew/wrapping/wrap_kernels.hpp"
#include "test_support.hpp"

namespace sinew {
namespace {

constexpr double kPi = std::numbers::pi;

TEST(WrapEllipsoid, EqualRadiiAgreeWithTheSphere) {
  test::Rng rng;
  int compared = 0;
  for (int n = 0; n < 3000; ++n) {
    const double r = rng.uniform(0.3, 1.5);
    Vec3 o, i;
    do o = rng.in_box(3.0); while (o.norm() < 1.01 * r);
    do i = rng.in_box(3.0); while (i.norm() < 1.01 * r);
    const WrapResult s = wrap_sphere(o, i, r), e = wrap_ellipsoid(o, i, Vec3(r, r, r), Vec3::Zero());
    ASSERT_EQ(s.wrapped(), e.wrapped()) << n;
    if (!s.wrapped()) {
      EXPECT_DOUBLE_EQ(e.length, (i - o).norm());
      continue;
    }
    ++compared;
    EXPECT_NEAR(e.length, s.length, 1e-9 * r) << n;
    EXPECT_NEAR(e.surface_length, s.surface_length, 1e-9 * r) << n;
    EXPECT_LT((e.entry - s.entry).norm(), 1e-7 * r) << n;
    EXPECT_LT((e.exit - s.exit).norm(), 1e-7 * r) << n;
  }
  EXPECT_GT(compared, 300);
}

// Tangent point from (px, py) to the ellipse x²/a² + y²/b² = 1 on its lower half (y < 0):
// the polar line px·x/a² + py·y/b² = 1 meets the ellipse at (a cos t, b sin t) with
// A cos t + B sin t = 1, A = px/a, B = py/b.
double lower_tangent_parameter(double px, double py, double a, double b) {
  const double big_a = px / a, big_b = py / b;
  const double base = std::atan2(big_b, big_a), spread = std::acos(1.0 / std::hypot(big_a, big_b));
  const double t1 = base + spread, t2 = base - spread;
  return std::sin(t1) < std::sin(t2) ? t1 : t2;
}

// Arc length of the ellipse between parameters t0 < t1, composite Simpson's rule.
double ellipse_arc(double a, double b, double t0, double t1) {
  constexpr int kIntervals = 20000;
  const double h = (t1 - t0) / kIntervals;
  auto speed = [&](double t) { return std::hypot(a * std::sin(t), b * std::cos(t)); };
  double sum = speed(t0) + speed(t1);
  for (int k = 1; k < kIntervals; ++k) sum += (k % 2 ? 4.0 : 2.0) * speed(t0 + k * h);
  return sum * h / 3.0;
}

TEST(WrapEllipsoid, EquatorialPathOfAStretchedEllipsoid) {
  // Semi-axes 1 (x), 0.6 (y), 2.5 (z): the plane z = 0 is a plane of symmetry and every other
  // section through O and I is longer round, so the path is the ellipse wrap in it.
  const double a = 1.0, b = 0.6, c = 2.5;
  for (const auto& [o, i] : {std::pair{Vec3(-3.0, -0.3, 0.0), Vec3(3.0, -0.5, 0.0)},
                             std::pair{Vec3(-1.5, -1.2, 0.0), Vec3(2.0, 0.1, 0.0)}}) {
    const WrapResult w = wrap_ellipsoid(o, i, Vec3(a, b, c), Vec3::Zero());
    ASSERT_EQ(w.status, WrapStatus::wrapped);
    EXPECT_NEAR(w.entry.z(), 0.0, 1e-10);
    EXPECT_NEAR(w.exit.z(), 0.0, 1e-10);
    const double tp = lower_tangent_parameter(o.x(), o.y(), a, b);
    double tq = lower_tangent_parameter(i.x(), i.y(), a, b);
    const Vec3 p(a * std::cos(tp), b * std::sin(tp), 0.0);
    const Vec3 q(a * std::cos(tq), b * std::sin(tq), 0.0);
    while (tq < tp) tq += 2.0 * kPi;  // counter-clockwise from the entry, under the centre
    const double expected = (p - o).norm() + ellipse_arc(a, b, tp, tq) + (i - q).norm();
    EXPECT_LT((w.entry - p).norm(), 1e-8);
    EXPECT_LT((w.exit - q).norm(), 1e-8);
    EXPECT_NEAR(w.surface_length, ellipse_arc(a, b, tp, tq), 1e-9);
    EXPECT_NEAR(w.length, expected, 1e-9);
  }
}

// Circle wrap in a plane (written with acos, as the sphere's closed-form test): turned angle
// `theta` between the two points seen from the centre, minus each point's tangent angle.
double circle_wrap(double d_o, double d_i, double theta, double r) {
  return std::sqrt(d_o * d_o - r * r) + std::sqrt(d_i * d_i - r * r) +
         r * (theta - std::acos(r / d_o) - std::acos(r / d_i));
}

TEST(WrapTorus, MeridionalPathIsACircleWrapThroughTheHole) {
  // Ring radius 1, tube 0.4, both points in the plane y = 0 (a plane of symmetry): the path
  // is the wrap round the tube's circle (centre (1, 0), radius 0.4) on the side of the hole.
  const double ring = 1.0, tube = 0.4;
  const Vec3 o(0.5, 0.0, 1.0), i(0.8, 0.0, -1.0);  // crosses z = 0 at x = 0.65: cuts the tube
  const WrapResult w = wrap_torus(o, i, ring, tube, Vec3::Zero());
  ASSERT_EQ(w.status, WrapStatus::wrapped);
  EXPECT_NEAR(w.entry.y(), 0.0, 1e-10);
  EXPECT_NEAR(w.exit.y(), 0.0, 1e-10);
  EXPECT_LT(w.entry.x(), ring);  // the inner side
  EXPECT_LT(w.exit.x(), ring);
  // Seen from the tube's centre, O is at atan2(1, -0.5), I at atan2(-1, -0.2): turned
  // counter-clockwise in (x, z) through the inner side (180°).
  const double ao = std::atan2(1.0, -0.5), ai = std::atan2(-1.0, -0.2) + 2.0 * kPi;
  const double expected = circle_wrap(std::hypot(-0.5, 1.0), std::hypot(-0.2, -1.0), ai - ao, tube);
  EXPECT_NEAR(w.length, expected, 1e-9);
  EXPECT_NEAR(w.surface_length, tube * (ai - ao - std::acos(tube / std::hypot(-0.5, 1.0)) -
                                        std::acos(tube / std::hypot(-0.2, -1.0))),
              1e-9);
}

TEST(WrapTorus, LineOutsideTheRingIsHeldThroughTheHole) {
  // Both points beyond the ring (x = 2 > R + r): the line misses the torus but must pass
  // through the hole, over the top of the tube and back under it: 270° less the tangents.
  const double ring = 1.0, tube = 0.4;
  const Vec3 o(2.0, 0.0, 1.0), i(2.0, 0.0, -1.0);
  const WrapResult w = wrap_torus(o, i, ring, tube, Vec3::Zero());
  ASSERT_EQ(w.status, WrapStatus::wrapped);
  const double d = std::hypot(1.0, 1.0);
  EXPECT_NEAR(w.length, circle_wrap(d, d, 1.5 * kPi, tube), 1e-9);
  EXPECT_GT(w.length, (i - o).norm());
}

TEST(WrapTorus, LineThreadedDiagonallyThroughAFatRingTouchesBothSides) {
  // In the x-z plane the tube's sections are circles of radius r about (±R, 0). From under the
  // left one to over the right one the string bears on the inner side of both: tangent from
  // O, arc, the internal common tangent through the centre (2√(R² − r²)), arc, tangent to I;
  // by the symmetry y → −y the path stays in the plane. Each arc turns
  // π/2 − acos(r/H) − acos(r/R), from the tangent from O (straight below the centre at H) to
  // the tangent through the origin.
  const double ring = 1.0, tube = 0.8, h = 1.0;
  const Vec3 o(-ring, 0.0, -h), i(ring, 0.0, h);
  const WrapResult w = wrap_torus(o, i, ring, tube, Vec3::Zero());
  ASSERT_TRUE(w.wrapped());                // `degenerate`: the line crosses the axis
  ASSERT_GT(w.first_surface_length, 0.0);  // two contacts
  const double arc = kPi / 2 - std::acos(tube / h) - std::acos(tube / ring);
  const double expected = 2.0 * (std::sqrt(h * h - tube * tube) + tube * arc + std::sqrt(ring * ring - tube * tube));
  EXPECT_NEAR(w.length, expected, 1e-9);
  EXPECT_NEAR(w.first_surface_length, tube * arc, 1e-9);
  EXPECT_NEAR(w.second_surface_length, tube * arc, 1e-9);
  EXPECT_NEAR((w.second_entry - w.first_exit).norm(), 2.0 * std::sqrt(ring * ring - tube * tube), 1e-9);
  EXPECT_NEAR(w.entry.y(), 0.0, 1e-9);
  EXPECT_NEAR(w.exit.y(), 0.0, 1e-9);
}

TEST(WrapTorus, ActsOnlyOnLinesThroughItsPlane) {
  const double ring = 1.0, tube = 0.4;
  // Both above the ring's plane: straight, clear of the tube or cutting it (beyond_ends).
  EXPECT_EQ(wrap_torus(Vec3(-2, 0, 1), Vec3(2, 0, 1), ring, tube, Vec3::Zero()).status, WrapStatus::straight);
  EXPECT_EQ(wrap_torus(Vec3(-2, 0, 0.2), Vec3(2, 0.1, 0.2), ring, tube, Vec3::Zero()).status, WrapStatus::beyond_ends);
  // Through the middle of the hole, clear of the tube: straight.
  const WrapResult s = wrap_torus(Vec3(0.1, 0, 1), Vec3(-0.1, 0.1, -1), ring, tube, Vec3::Zero());
  EXPECT_EQ(s.status, WrapStatus::straight);
  // A line cutting the tube on +x wraps there; with only the −x half permitted the torus
  // does not act on it (it is reported as cutting the tube).
  const Vec3 o(0.5, 0.0, 1.0), i(0.8, 0.0, -1.0);
  EXPECT_EQ(wrap_torus(o, i, ring, tube, Vec3(1, 0, 0)).status, WrapStatus::wrapped);
  EXPECT_EQ(wrap_torus(o, i, ring, tube, Vec3(0, 1, 0)).status, WrapStatus::wrapped);
  EXPECT_EQ(wrap_torus(o, i, ring, tube, Vec3(-1, 0, 0)).status, WrapStatus::beyond_ends);
  EXPECT_EQ(wrap_torus(Vec3(0.1, 0, 1), Vec3(0.1, 0, -1), ring, tube, Vec3(-1, 0, 0)).status, WrapStatus::straight);
  // Endpoint in the tube: no tangent, straight, finite.
  const WrapResult in = wrap_torus(Vec3(1.0, 0.0, 0.1), Vec3(0, 0, -2), ring, tube, Vec3::Zero());
  EXPECT_EQ(in.status, WrapStatus::endpoint_inside);
  EXPECT_TRUE(std::isfinite(in.length));
}

TEST(WrapEllipsoid, SideChoosesTheWayRoundOfALineThatEntersIt) {
  const Vec3 radii(1.0, 0.8, 1.5);
  // A line clear of the ellipsoid is straight whatever the side (OpenSim's WrapEllipsoid acts
  // only on a segment that meets it).
  const Vec3 o(-3, -2, 0), i(3, -2, 0);  // passes below (−y)
  for (const Vec3& side : {Vec3(0, 0, 0), Vec3(0, -1, 0), Vec3(0, 1, 0)})
    EXPECT_EQ(wrap_ellipsoid(o, i, radii, side).status, WrapStatus::straight);
  // A line through the ellipsoid wraps round the permitted side even if the other is shorter;
  // z = 0 is a plane of symmetry of the line and the ellipsoid.
  const WrapResult near = wrap_ellipsoid(Vec3(-3, -0.3, 0), Vec3(3, -0.3, 0), radii, Vec3::Zero());
  const WrapResult far = wrap_ellipsoid(Vec3(-3, -0.3, 0), Vec3(3, -0.3, 0), radii, Vec3(0, 1, 0));
  ASSERT_TRUE(near.wrapped() && far.wrapped());
  EXPECT_LT(near.entry.y(), 0.0);
  EXPECT_GT(far.entry.y(), 0.0);
  EXPECT_GT(far.entry.y() + far.exit.y(), 0.0);
  EXPECT_NEAR(far.entry.z(), 0.0, 1e-9);
  EXPECT_GT(far.length, near.length);
}

TEST(WrapEllipsoid, ThroughTheCentreIsDegenerateButFinite) {
  const WrapResult w = wrap_ellipsoid(Vec3(-3, 0, 0), Vec3(3, 0, 0), Vec3(1.0, 0.7, 1.3), Vec3::Zero());
  EXPECT_EQ(w.status, WrapStatus::degenerate);
  EXPECT_TRUE(std::isfinite(w.length) && test::finite(w.entry) && test::finite(w.exit));
  EXPECT_GT(w.length, 6.0);
  const WrapResult in = wrap_ellipsoid(Vec3(0.1, 0, 0), Vec3(3, 0, 0), Vec3(1.0, 0.7, 1.3), Vec3::Zero());
  EXPECT_EQ(in.status, WrapStatus::endpoint_inside);
  EXPECT_DOUBLE_EQ(in.length, 2.9);
}

TEST(WrapEllipsoid, LongEllipsoidIsPassedRoundItsWaist) {
  // A line through the middle of a cigar along z, just off centre towards +z: round the
  // waist (radius 0.5, about ±y) is far shorter than over the end (2.5 away).
  const Vec3 radii(0.5, 0.5, 2.5);
  const WrapResult w = wrap_ellipsoid(Vec3(-3, 0, 0.01), Vec3(3, 0, 0.01), radii, Vec3::Zero());
  ASSERT_TRUE(w.wrapped());
  EXPECT_LT(std::abs(w.entry.z()), 0.1);
  EXPECT_LT(w.length, 6.0 + 0.5 * (kPi - 2.0) + 0.1);
}

}  // namespace
}  // namespace sinew
