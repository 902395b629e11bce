// Single-obstacle kernels against closed-form lengths and the seed's §5.4 set-ups.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "sinew/wrapping/wrap_kernels.hpp"
#include "test_support.hpp"

namespace sinew {
namespace {

constexpr double kPi = std::numbers::pi;

// Closed form in the plane of O, I and the centre, written with acos (the kernel uses atan2):
// two tangent lengths plus the arc left between the tangent points.
double planar_wrap_length(double ro, double ri, double angle_oi, double r) {
  const double arc = angle_oi - std::acos(r / ro) - std::acos(r / ri);
  return std::sqrt(ro * ro - r * r) + std::sqrt(ri * ri - r * r) + r * arc;
}

double angle_between(const Vec3& a, const Vec3& b) { return std::acos(a.normalized().dot(b.normalized())); }

TEST(WrapSphere, SeedSetUpOnlyTouchesWhenSegmentMeetsSphere) {
  // Seed §5.4, sphere radius 10 at [8,0,0], O [15,15,0], I [-12,0,0] (drawn straight in the
  // seed). In the sphere's frame the segment passes 300/√954 = 9.713 from the centre, so it
  // does meet the sphere and must wrap, by a little.
  const Vec3 c(8, 0, 0);
  const WrapResult w = wrap_sphere(Vec3(15, 15, 0) - c, Vec3(-12, 0, 0) - c, 10.0);
  EXPECT_EQ(w.status, WrapStatus::wrapped);
  const Vec3 o(7, 15, 0), i(-20, 0, 0);
  EXPECT_NEAR(w.length, planar_wrap_length(o.norm(), i.norm(), angle_between(o, i), 10.0), 1e-12);
  EXPECT_GT(w.length, (i - o).norm());
  // Moved radius 9.7 instead: the segment misses, the path is straight.
  const WrapResult s = wrap_sphere(o, i, 9.7);
  EXPECT_EQ(s.status, WrapStatus::straight);
  EXPECT_DOUBLE_EQ(s.length, (i - o).norm());
}

TEST(WrapSphere, SeedSetUpsAtOrigin) {
  const double r = 10.0;
  for (const auto& [o, i] : {std::pair{Vec3(15, 15, -5), Vec3(-12, 0, 0)},
                             std::pair{Vec3(15, 0, 0), Vec3(-12, 0.5, 0)},
                             std::pair{Vec3(15, 0, 0), Vec3(-12, 0.5, -0.75)}}) {
    const WrapResult w = wrap_sphere(o, i, r);
    ASSERT_EQ(w.status, WrapStatus::wrapped);
    EXPECT_NEAR(w.length, planar_wrap_length(o.norm(), i.norm(), angle_between(o, i), r), 1e-12);
    EXPECT_NEAR(w.entry.norm(), r, 1e-12);
    EXPECT_NEAR(w.exit.norm(), r, 1e-12);
    EXPECT_NEAR((w.entry - o).dot(w.entry), 0.0, 1e-10);  // tangent: segment ⟂ radius
    EXPECT_NEAR((w.exit - i).dot(w.exit), 0.0, 1e-10);
    EXPECT_NEAR(w.axis.dot(o), 0.0, 1e-12);  // the plane of O, I and the centre
    EXPECT_NEAR(w.axis.dot(i), 0.0, 1e-12);
  }
}

TEST(WrapSphere, ArcBeyondNinetyDegreesUsesAtan2) {
  // O and I close to the sphere on opposite sides: the arc is ~150°, where asin would fold.
  const double r = 1.0, d = 1.05;
  const Vec3 o(d, 0, 0), i(-d * std::cos(0.3), d * std::sin(0.3), 0);
  const WrapResult w = wrap_sphere(o, i, r);
  const double expected_arc = (kPi - 0.3) - 2.0 * std::acos(r / d);
  EXPECT_GT(expected_arc, kPi / 2);
  EXPECT_NEAR(w.arc_angle, expected_arc, 1e-12);
  EXPECT_NEAR(w.surface_length, r * expected_arc, 1e-12);
}

TEST(WrapSphere, SymmetricCaseHasMirroredTangentPoints) {
  const double r = 2.0;
  const Vec3 o(-5, -1, 0), i(5, -1, 0);  // the segment y = -1 cuts the sphere
  const WrapResult w = wrap_sphere(o, i, r);
  ASSERT_EQ(w.status, WrapStatus::wrapped);
  EXPECT_NEAR(w.entry.x(), -w.exit.x(), 1e-12);
  EXPECT_NEAR(w.entry.y(), w.exit.y(), 1e-12);
  EXPECT_NEAR(w.length, planar_wrap_length(o.norm(), i.norm(), angle_between(o, i), r), 1e-12);
  // The centre lies above the segment, so the path bends round below it.
  EXPECT_LT(w.entry.y(), 0.0);
}

TEST(WrapSphere, CollinearIsDegenerateButFinite) {
  const double r = 1.0, a = 3.0;
  const WrapResult w = wrap_sphere(Vec3(a, 0, 0), Vec3(-2 * a, 0, 0), r);
  EXPECT_EQ(w.status, WrapStatus::degenerate);
  EXPECT_TRUE(w.entry.allFinite() && w.exit.allFinite());
  // Any plane through the line gives the same length: half a turn less the two tangent angles.
  EXPECT_NEAR(w.length, planar_wrap_length(a, 2 * a, kPi, r), 1e-12);
  // Documented plane: contains the obstacle's z axis, so the normal is Ô × ẑ = -y.
  EXPECT_NEAR(std::abs(w.axis.y()), 1.0, 1e-12);
  // O on the z axis: the plane contains the x axis instead.
  const WrapResult z = wrap_sphere(Vec3(0, 0, a), Vec3(0, 0, -a), r);
  EXPECT_EQ(z.status, WrapStatus::degenerate);
  EXPECT_NEAR(z.axis.x(), 0.0, 1e-12);
  EXPECT_NEAR(std::abs(z.axis.y()), 1.0, 1e-12);
}

TEST(WrapSphere, EndpointInsideIsStraightAndFlagged) {
  const WrapResult w = wrap_sphere(Vec3(0.5, 0, 0), Vec3(-3, 0.1, 0), 1.0);
  EXPECT_EQ(w.status, WrapStatus::endpoint_inside);
  EXPECT_NEAR(w.length, (Vec3(-3, 0.1, 0) - Vec3(0.5, 0, 0)).norm(), 1e-15);
  EXPECT_FALSE(w.wrapped());
}

// Cylinder closed form: unroll the tangent–arc–tangent cross-section path, add the rise.
double cylinder_length(const Vec3& o, const Vec3& i, double r, double turned) {
  const double ro = std::hypot(o.x(), o.y()), ri = std::hypot(i.x(), i.y());
  const double flat = planar_wrap_length(ro, ri, turned, r);
  return std::hypot(flat, i.z() - o.z());
}

TEST(WrapCylinder, SeedNoWrapSetUp) {
  const Vec3 o(25, 0, -25), i(-25, 23, 5);  // seed §5.4: passes 10.45 from the axis
  for (const Vec3& side : {Vec3(0, 0, 0), Vec3(1, 0, 0)}) {
    const WrapResult w = wrap_cylinder(o, i, 10.0, 25.0, side);
    EXPECT_EQ(w.status, WrapStatus::straight);
    EXPECT_DOUBLE_EQ(w.length, (i - o).norm());
  }
}

TEST(WrapCylinder, SeedWrapSetUp) {
  // Seed §5.4: O [25,0,-25], I [-25,0,5]; the cross-section line goes through the axis.
  const Vec3 o(25, 0, -25), i(-25, 0, 5);
  const double r = 10.0, len = 25.0;
  const double expected = cylinder_length(o, i, r, kPi);
  const WrapResult plus_y = wrap_cylinder(o, i, r, len, Vec3(0, 1, 0));
  const WrapResult minus_y = wrap_cylinder(o, i, r, len, Vec3(0, -1, 0));
  const WrapResult free = wrap_cylinder(o, i, r, len, Vec3::Zero());
  EXPECT_EQ(plus_y.status, WrapStatus::wrapped);
  EXPECT_EQ(free.status, WrapStatus::degenerate);  // both ways equally short
  for (const WrapResult* w : {&plus_y, &minus_y, &free}) EXPECT_NEAR(w->length, expected, 1e-12);
  EXPECT_GT(plus_y.entry.y(), 0.0);  // passes on +y
  EXPECT_GT(plus_y.exit.y(), 0.0);
  EXPECT_LT(minus_y.entry.y(), 0.0);
  EXPECT_NEAR(std::hypot(plus_y.entry.x(), plus_y.entry.y()), r, 1e-12);
  // Contacts at the heights where the unrolled straight line meets them (seed eqs. 5.17–5.20).
  const double lo = std::sqrt(625.0 - 100.0), phi = kPi - 2 * std::acos(0.4);
  const double s = 2 * lo + r * phi;
  EXPECT_NEAR(plus_y.entry.z(), -25.0 + 30.0 * lo / s, 1e-12);
  EXPECT_NEAR(plus_y.exit.z(), -25.0 + 30.0 * (lo + r * phi) / s, 1e-12);
}

TEST(WrapCylinder, SeedMovedAndTwistedSetUps) {
  // Cylinder moved to [0,30,0] (so the points move by -30 in y in its frame), then twisted
  // about its axis by 30°: both are the same problem rotated, with the same length.
  const double r = 10.0, len = 25.0;
  const Vec3 o = Vec3(25, 0, -25) - Vec3(0, 30, 0), i = Vec3(-25, 0, 5) - Vec3(0, 30, 0);
  const WrapResult moved = wrap_cylinder(o, i, r, len, Vec3::Zero());
  EXPECT_EQ(moved.status, WrapStatus::straight);  // y = -30 line misses the radius-10 circle
  const Mat3 twist = rotation_z(kPi / 6);
  const Vec3 o2(25, 0, -25), i2(-25, 1, 5);
  const WrapResult a = wrap_cylinder(o2, i2, r, len, Vec3::Zero());
  const WrapResult b = wrap_cylinder(twist * o2, twist * i2, r, len, Vec3::Zero());
  EXPECT_EQ(a.status, WrapStatus::wrapped);
  EXPECT_NEAR(a.length, b.length, 1e-12);
  EXPECT_NEAR((twist * a.entry - b.entry).norm(), 0.0, 1e-10);
}

TEST(WrapCylinder, HelixIsStraightWhenUnrolled) {
  const double r = 1.0;
  const Vec3 o(3, -0.5, -2), i(-2, 0.8, 3);
  const WrapResult w = wrap_cylinder(o, i, r, 100.0, Vec3::Zero());
  ASSERT_EQ(w.status, WrapStatus::wrapped);
  // Same slope dz / (horizontal length) on both free segments and on the helix.
  auto slope = [](const Vec3& a, const Vec3& b) { return (b.z() - a.z()) / std::hypot(b.x() - a.x(), b.y() - a.y()); };
  const double pitch = (w.exit.z() - w.entry.z()) / (r * w.arc_angle);
  EXPECT_NEAR(slope(o, w.entry), pitch, 1e-12);
  EXPECT_NEAR(slope(w.exit, i), pitch, 1e-12);
  // Sampled points climb linearly with the turned angle (constant helix pitch).
  for (int k = 0; k <= 10; ++k) {
    const Vec3 p = wrap_point_at(w, k / 10.0);
    EXPECT_NEAR(std::hypot(p.x(), p.y()), r, 1e-12);
    EXPECT_NEAR(p.z() - w.entry.z(), pitch * r * w.arc_angle * k / 10.0, 1e-12);
  }
  EXPECT_NEAR((wrap_point_at(w, 1.0) - w.exit).norm(), 0.0, 1e-12);
  const double turned = std::atan2(o.x() * i.y() - o.y() * i.x(), o.x() * i.x() + o.y() * i.y());
  EXPECT_NEAR(w.length, cylinder_length(o, i, r, std::abs(turned)), 1e-12);
}

TEST(WrapCylinder, SideRule) {
  const double r = 1.0, len = 10.0;
  const Vec3 side(1, 0, 0);
  // Travelling +y past the axis on +x, clear of the circle: straight either way.
  EXPECT_EQ(wrap_cylinder(Vec3(1.5, -3, 0), Vec3(1.5, 3, 0), r, len, side).status, WrapStatus::straight);
  // Same line on -x, clear of the circle: straight with no side, but with side +x it must
  // go round the +x side (the long way, more than half a turn).
  const Vec3 o(-1.5, -3, 0), i(-1.5, 3, 0);
  EXPECT_EQ(wrap_cylinder(o, i, r, len, Vec3::Zero()).status, WrapStatus::straight);
  const WrapResult w = wrap_cylinder(o, i, r, len, side);
  ASSERT_EQ(w.status, WrapStatus::wrapped);
  EXPECT_GT(wrap_point_at(w, 0.5).x(), 0.99 * r);  // the middle of the contact is on +x
  const double turned = 2 * kPi - 2 * std::atan2(3.0, 1.5);  // o→i the long way round
  EXPECT_GT(turned, kPi);
  EXPECT_NEAR(w.length, cylinder_length(o, i, r, turned), 1e-12);
  // Entering the circle on the permitted side: the short way round, over +x.
  const WrapResult e = wrap_cylinder(Vec3(0.5, -3, 0), Vec3(0.5, 3, 0), r, len, side);
  ASSERT_EQ(e.status, WrapStatus::wrapped);
  EXPECT_LT(e.arc_angle, kPi);
  EXPECT_GT(wrap_point_at(e, 0.5).x(), 0.99 * r);
  // With no side the short way is over +x too: the same path.
  const WrapResult f = wrap_cylinder(Vec3(0.5, -3, 0), Vec3(0.5, 3, 0), r, len, Vec3::Zero());
  EXPECT_NEAR(f.length, e.length, 1e-14);
  // Entering on the wrong side of the axis (x = -0.5): no side goes over -x, side +x long way.
  const WrapResult g = wrap_cylinder(Vec3(-0.5, -3, 0), Vec3(-0.5, 3, 0), r, len, Vec3::Zero());
  const WrapResult h = wrap_cylinder(Vec3(-0.5, -3, 0), Vec3(-0.5, 3, 0), r, len, side);
  EXPECT_LT(wrap_point_at(g, 0.5).x(), -0.99 * r);
  EXPECT_GT(wrap_point_at(h, 0.5).x(), 0.99 * r);
  EXPECT_GT(h.length, g.length);
}

TEST(WrapCylinder, EndRule) {
  const double r = 1.0, len = 2.0;  // ends at z = ±1
  // Segment well above the top end: its projection crosses the circle, no contact.
  EXPECT_EQ(wrap_cylinder(Vec3(3, 0.2, 2), Vec3(-3, 0.2, 2), r, len, Vec3::Zero()).status,
            WrapStatus::straight);
  // Wrong side well above the end: the helix would lie beyond the end: straight.
  EXPECT_EQ(wrap_cylinder(Vec3(-3, -3, 2), Vec3(-3, 3, 2), r, len, Vec3(1, 0, 0)).status,
            WrapStatus::straight);
  // An end above the top cap, within the radius, the segment clear of the cylinder: straight.
  EXPECT_EQ(wrap_cylinder(Vec3(0, 0, 3), Vec3(3, 0, 0), r, len, Vec3::Zero()).status, WrapStatus::straight);
  EXPECT_EQ(wrap_cylinder(Vec3(0.2, 0, 0.5), Vec3(3, 0, 0), r, len, Vec3::Zero()).status,
            WrapStatus::endpoint_inside);
  // Above one cap and below the other, through the whole length: over both ends, not modelled.
  EXPECT_EQ(wrap_cylinder(Vec3(0.1, 0, 3), Vec3(-0.1, 0.1, -3), r, len, Vec3::Zero()).status,
            WrapStatus::beyond_ends);
}

// Rotation by `angle` about the unit axis `u` through the point `at`.
Vec3 rotated_about(const Vec3& p, const Vec3& at, const Vec3& u, double angle) {
  return at + Eigen::AngleAxisd(angle, u).toRotationMatrix() * (p - at);
}

TEST(WrapCylinderRim, KinkOverTheEdgeUnfoldsToAStraightLine) {
  // A shortest path crossing an edge unfolds to a straight line (rotating one side about the
  // edge's tangent line into the other's plane). Built backwards: the straight line from O
  // through the rim point P, its part beyond P turned down about P's tangent by ψ, gives I;
  // the path must then be O → P → I with length |OP| + |PI'| and nothing on the mantle.
  const double r = 1.0, len = 2.0;
  for (double az : {0.0, 0.7, -2.0}) {
    for (double psi : {0.3, 0.6, 1.0}) {
      const Mat3 turn = rotation_z(az);
      const Vec3 p = turn * Vec3(r, 0, 1), t = turn * Vec3(0, 1, 0);
      const Vec3 a = turn * Vec3(0.8, 0.4, -0.3).normalized();  // descending onto the rim
      const Vec3 o = p - 1.5 * a, i = rotated_about(p + 2.0 * a, p, t, psi);
      ASSERT_GT(o.z(), 1.0);  // above the cap (within the radius: no tangent from O)
      const WrapResult w = wrap_cylinder(o, i, r, len, Vec3::Zero());
      ASSERT_EQ(w.status, WrapStatus::wrapped) << az << " " << psi;
      EXPECT_NEAR((w.entry - p).norm(), 0.0, 1e-10);
      EXPECT_NEAR((w.exit - p).norm(), 0.0, 1e-10);
      EXPECT_NEAR(w.surface_length, 0.0, 1e-10);
      EXPECT_NEAR(w.length, 3.5, 1e-12);
    }
  }
}

TEST(WrapCylinderRim, FromAboveTheCapsCentre) {
  // O on the axis above the cap: every rim point is equally far from it, so P is the rim point
  // nearest I, on I's azimuth, and the path is a kink in the plane of the axis and I.
  const double r = 0.5, len = 1.0, height = 0.4;
  for (double az : {0.0, 1.0, -2.5}) {
    const Vec3 o(0, 0, 0.5 + height), i = rotation_z(az) * Vec3(0.9, 0, -0.2);
    const WrapResult w = wrap_cylinder(o, i, r, len, Vec3::Zero());
    ASSERT_EQ(w.status, WrapStatus::wrapped);
    const Vec3 p = rotation_z(az) * Vec3(r, 0, 0.5);
    EXPECT_NEAR((w.entry - p).norm(), 0.0, 1e-10);
    EXPECT_NEAR((w.exit - p).norm(), 0.0, 1e-10);
    EXPECT_NEAR(w.length, std::hypot(r, height) + std::hypot(0.4, 0.7), 1e-12);
  }
}

TEST(WrapCylinderRim, OverTheRimThenDownTheMantle) {
  // Built backwards: from the rim point P = (r, 0, 1) the path descends the mantle turning +z
  // by φ at pitch angle γ (a helix, straight when unrolled: drop rφ·tanγ), leaves along the
  // helix's tangent for L to I; it arrives at P from O along a with a·t = b·t (the edge
  // condition, t = ŷ the rim's tangent, b the helix's direction at P) and pressing on the edge
  // (a − b has non-negative components along the cap's and the mantle's normals, ẑ and x̂).
  const double r = 1.0, len = 2.0, gamma = 0.5, phi = 0.8, L = 0.8, D = 0.7;
  const Vec3 p(r, 0, 1), b(0, std::cos(gamma), -std::sin(gamma));
  const Vec3 exit(r * std::cos(phi), r * std::sin(phi), 1 - r * phi * std::tan(gamma));
  const Vec3 i = exit + L * Vec3(-std::sin(phi) * std::cos(gamma), std::cos(phi) * std::cos(gamma), -std::sin(gamma));
  // k: a's share of the normal plane going outwards. O is above the cap and sees P only across
  // it (P lies outside the arc O sees in the cross-section), so the contact cannot slide down
  // the mantle; O is close to the rim (D), so reaching I's side of the rim across the cap would
  // cost more than the helix (checked below against every rim point).
  for (double k : {0.1, 0.3, 0.5, 0.8}) {
    const double n = std::sin(gamma);   // |a − (a·t)t| = |b − (b·t)t|
    const Vec3 a(n * k, std::cos(gamma), -n * std::sqrt(1 - k * k));
    const Vec3 o = p - D * a;
    ASSERT_GT(a.x() - b.x(), 0.0);
    ASSERT_GE(a.z() - b.z(), 0.0);
    const WrapResult w = wrap_cylinder(o, i, r, len, Vec3::Zero());
    ASSERT_EQ(w.status, WrapStatus::wrapped) << k;
    EXPECT_NEAR((w.entry - p).norm(), 0.0, 1e-10) << k;
    EXPECT_NEAR((w.exit - exit).norm(), 0.0, 1e-10) << k;
    EXPECT_NEAR(w.arc_angle, phi, 1e-10);
    EXPECT_NEAR(w.surface_length, r * phi / std::cos(gamma), 1e-10);
    EXPECT_NEAR(w.length, D + r * phi / std::cos(gamma) + L, 1e-12);
    EXPECT_DOUBLE_EQ(w.axis.z(), 1.0);
    EXPECT_LE(w.length, test::sampled_over_rim(o, i, r, 0.5 * len, 1.0, 1.0, 20000) + 1e-12);
    // Mirrored through z = 0 and travelled backwards: the same path over the bottom rim.
    const Vec3 flip(1, 1, -1);
    const WrapResult m = wrap_cylinder(i.cwiseProduct(flip), o.cwiseProduct(flip), r, len, Vec3::Zero());
    ASSERT_EQ(m.status, WrapStatus::wrapped);
    EXPECT_NEAR((m.exit - p.cwiseProduct(flip)).norm(), 0.0, 1e-10);
    EXPECT_NEAR(m.length, w.length, 1e-12);
  }
}

TEST(WrapCylinderRim, LengthIsContinuousWhereTheContactReachesTheRim) {
  // O rises past the height where its mantle contact reaches the top rim: mantle-only below,
  // over the rim above; the length follows without a jump.
  const double r = 1.0, len = 2.0;
  const Vec3 i(-1.5, 1.5, -0.2);
  double previous = 0.0;
  bool saw_mantle = false, saw_rim = false;
  for (int k = 0; k <= 800; ++k) {
    const Vec3 o(2.0, -0.3, 0.8 + 0.002 * k);
    const WrapResult w = wrap_cylinder(o, i, r, len, Vec3::Zero());
    ASSERT_TRUE(w.wrapped()) << k;
    const bool rim = std::abs(w.entry.z() - 1.0) < 1e-12 && std::abs(w.entry.head<2>().norm() - r) < 1e-12;
    (rim ? saw_rim : saw_mantle) = true;
    if (k > 0) {
      // A shortest path's length is 1-Lipschitz in its end point.
      EXPECT_LE(std::abs(w.length - previous), 0.002 + 1e-12) << k;
    }
    previous = w.length;
  }
  EXPECT_TRUE(saw_mantle);
  EXPECT_TRUE(saw_rim);
}

}  // namespace
}  // namespace sinew
