// Single-obstacle kernels over many random configurations: finite, non-penetrating, no
// shorter than the straight line, locally shortest, Lipschitz in the endpoints, and with
// gradient equal to minus the unit-tension force (central finite differences).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "sinew/wrapping/wrap_kernels.hpp"
#include "test_support.hpp"

namespace sinew {
namespace {

using test::Rng;
using test::unit_or_zero;

constexpr double kPenetration = 1e-9;  // m, allowed entry into an obstacle
constexpr double kStep = 1e-6;         // m, finite-difference step
constexpr double kGradientTolerance = 1e-6;

struct Case {
  bool cylinder = false;
  double min_len = 1.0, max_len = 6.0;  // cylinder lengths drawn (short ones: more end contacts)
  double r = 1.0, len = 0.0;
  Vec3 side = Vec3::Zero();
  WrapResult eval(const Vec3& o, const Vec3& i) const {
    return cylinder ? wrap_cylinder(o, i, r, len, side) : wrap_sphere(o, i, r);
  }
  bool outside(const Vec3& p) const {
    return cylinder ? std::hypot(p.x(), p.y()) > r * 1.001 || std::abs(p.z()) > 0.5 * len : p.norm() > r * 1.001;
  }
  double clearance(const Vec3& a, const Vec3& b) const {  // >= r when a–b stays outside
    return cylinder ? test::segment_axis_distance_within(a, b, 0.5 * len) : test::segment_distance_to_origin(a, b);
  }
  // +1 / −1 for a point on the top / bottom rim, else 0.
  double on_rim(const Vec3& p) const {
    if (!cylinder || std::abs(std::hypot(p.x(), p.y()) - r) > 1e-12) return 0.0;
    return std::abs(std::abs(p.z()) - 0.5 * len) <= 1e-12 ? (p.z() > 0 ? 1.0 : -1.0) : 0.0;
  }
  // Length of O → p → surface geodesic → q → I for surface points p, q (the path's shape with
  // moved contacts); for the cylinder the geodesic turns `turned` in the result's sense.
  double path_through(const Vec3& o, const Vec3& p, const Vec3& q, const Vec3& i, double turned) const {
    const double surface = cylinder ? std::hypot(r * turned, q.z() - p.z())
                                    : r * std::atan2(p.cross(q).norm(), p.dot(q));
    return (p - o).norm() + surface + (i - q).norm();
  }
};

// Is the status pair across a small move one where the rules allow a jump? (cylinder ends,
// a flip of the permitted sense, or an endpoint on the surface)
bool allowed_jump(const WrapResult& a, const WrapResult& b) {
  if (a.status == WrapStatus::beyond_ends || b.status == WrapStatus::beyond_ends) return true;
  if (a.wrapped() && b.wrapped() && a.axis.dot(b.axis) < 0.5) return true;
  if (a.wrapped() != b.wrapped()) return std::abs(a.length - b.length) > 1e-9;  // checked below
  return false;
}

std::string describe(const Case& c, const Vec3& o, const Vec3& i) {
  char text[300];
  std::snprintf(text, sizeof text, ": O (%.17g, %.17g, %.17g) I (%.17g, %.17g, %.17g) r %.17g len %.17g side (%.17g, %.17g)",
                o.x(), o.y(), o.z(), i.x(), i.y(), i.z(), c.r, c.len, c.side.x(), c.side.y());
  return text;
}

struct Counts {
  int wrapped = 0, over_rim = 0, kink_only = 0, past_end = 0, beyond_ends = 0;
};

void run_properties(Case c, Rng& rng, int cases, Counts& counts) {
  int wrapped = 0, gradient_checked = 0, skipped_jumps = 0;
  for (int n = 0; n < cases; ++n) {
    c.r = rng.uniform(0.3, 1.5);
    if (c.cylinder) {
      c.len = rng.uniform(c.min_len, c.max_len);
      const double a = rng.uniform(-3.2, 3.2);
      c.side = rng.uniform(0, 1) < 0.5 ? Vec3::Zero() : Vec3(std::cos(a), std::sin(a), 0);
    }
    Vec3 o, i;
    do o = rng.in_box(3.0); while (!c.outside(o));
    do i = rng.in_box(3.0); while (!c.outside(i));
    const WrapResult w = c.eval(o, i);
    ASSERT_TRUE(std::isfinite(w.length) && test::finite(w.entry) && test::finite(w.exit) &&
                test::finite(w.axis) && std::isfinite(w.arc_angle)) << n;
    ASSERT_GE(w.length, (i - o).norm() - 1e-12) << n;
    ASSERT_NE(w.status, WrapStatus::endpoint_inside) << n;
    if (w.status == WrapStatus::straight) {
      ASSERT_GE(c.clearance(o, i), c.r - kPenetration) << n;
      ASSERT_DOUBLE_EQ(w.length, (i - o).norm());
    }
    if (w.status == WrapStatus::beyond_ends) ++counts.beyond_ends;
    if (w.wrapped()) {
      ++wrapped;
      if (c.on_rim(w.entry) != 0.0 || c.on_rim(w.exit) != 0.0) ++counts.over_rim;
      if (c.cylinder && std::max(std::abs(w.entry.z()), std::abs(w.exit.z())) > 0.5 * c.len + 1e-12) ++counts.past_end;
      if (c.on_rim(w.entry) != 0.0 && w.entry == w.exit) ++counts.kink_only;
      ASSERT_GE(c.clearance(o, w.entry), c.r - kPenetration) << n;
      ASSERT_GE(c.clearance(w.exit, i), c.r - kPenetration) << n;
      // Independent length: free segments plus the surface geodesic between the contacts.
      ASSERT_NEAR(w.length, c.path_through(o, w.entry, w.exit, i, w.arc_angle), 1e-10 * (1 + w.length)) << n;
      // Locally shortest: contacts moved along the surface never shorten it.
      constexpr double eps = 1e-4;
      if (w.arc_angle > 4 * eps) {
        for (int k = 0; k < 4; ++k) {
          Vec3 p = w.entry, q = w.exit;
          double turned = w.arc_angle;
          if (c.cylinder) {
            const double da = rng.uniform(-eps, eps);
            Vec3& moved = (k % 2 == 0) ? p : q;
            // A contact on a rim moves along it or off the end, never into the body.
            const double rim = c.on_rim(moved);
            const double dz = rim != 0.0 ? rim * rng.uniform(0.0, eps) : rng.uniform(-eps, eps);
            moved = rotation_z(da) * moved + Vec3(0, 0, dz);
            turned += ((k % 2 == 0) ? -da : da) * w.axis.z();
          } else {
            Vec3& moved = (k % 2 == 0) ? p : q;
            const Vec3 t = unit_or_zero(moved.cross(rng.unit()));
            moved = Eigen::AngleAxisd(eps, t).toRotationMatrix() * moved;
          }
          ASSERT_GE(c.path_through(o, p, q, i, turned), w.length - 1e-12) << n << " k " << k;
        }
      }
    }
    // Lipschitz in each endpoint (a shortest path's length moves no more than the endpoint).
    const Vec3 d = rng.unit() * kStep;
    const WrapResult wo = c.eval(o + d, i), wi = c.eval(o, i + d);
    for (const WrapResult* m : {&wo, &wi}) {
      if (std::abs(m->length - w.length) > kStep * (1 + 1e-6) + 1e-13) {
        ASSERT_TRUE(c.cylinder && allowed_jump(w, *m)) << n << " " << w.length << " " << m->length << describe(c, o, i);
        ++skipped_jumps;
      }
    }
    // Gradient = -(unit-tension force): at O it pulls towards the entry, at I towards the exit.
    const Vec3 f_o = unit_or_zero((w.wrapped() ? w.entry : i) - o);
    const Vec3 f_i = unit_or_zero((w.wrapped() ? w.exit : o) - i);
    bool same = true;
    Vec3 g_o, g_i;
    for (int k = 0; k < 3; ++k) {
      const Vec3 e = Vec3::Unit(k) * kStep;
      const WrapResult a = c.eval(o + e, i), b = c.eval(o - e, i), a2 = c.eval(o, i + e), b2 = c.eval(o, i - e);
      for (const WrapResult* m : {&a, &b, &a2, &b2})
        same = same && m->status == w.status && m->axis.dot(w.axis) > 0.5;
      g_o[k] = (a.length - b.length) / (2 * kStep);
      g_i[k] = (a2.length - b2.length) / (2 * kStep);
    }
    if (same) {
      ++gradient_checked;
      ASSERT_LT((g_o + f_o).norm(), kGradientTolerance) << n << describe(c, o, i);
      ASSERT_LT((g_i + f_i).norm(), kGradientTolerance) << n << describe(c, o, i);
    }
  }
  EXPECT_GT(wrapped, cases / 10);            // the random set exercises wrapping
  EXPECT_GT(gradient_checked, cases * 9 / 10);
  EXPECT_LT(skipped_jumps, cases / 100);     // jumps are the rare documented ones
  counts.wrapped = wrapped;
}

void print_counts(const char* what, const Counts& n, int cases) {
  std::printf("%s, %d configurations: %d wrapped, %d of them over a rim (%d a kink at the rim only), %d with the "
              "helix continued past an end; %d beyond_ends\n",
              what, cases, n.wrapped, n.over_rim, n.kink_only, n.past_end, n.beyond_ends);
}

TEST(WrapSphereProperties, RandomConfigurations) {
  Rng rng;
  Counts n;
  run_properties(Case{false}, rng, test::kRandomCases, n);
}

TEST(WrapCylinderProperties, RandomConfigurations) {
  Rng rng;
  Counts n;
  run_properties(Case{true}, rng, test::kRandomCases, n);
  print_counts("cylinders of length 1-6", n, test::kRandomCases);
  EXPECT_GT(n.over_rim, test::kRandomCases / 100);  // the rims are exercised
  EXPECT_LT(n.beyond_ends, test::kRandomCases / 200);
}

TEST(WrapCylinderProperties, ShortCylinders) {
  // Lengths 0.2-1.5 in a box of ±3: most contacts reach an end.
  Rng rng;
  Counts n;
  run_properties(Case{true, 0.2, 1.5}, rng, test::kRandomCases, n);
  print_counts("cylinders of length 0.2-1.5", n, test::kRandomCases);
  EXPECT_GT(n.over_rim, n.wrapped / 4);
}

TEST(WrapProperties, EndpointsInsideNeverProduceNaN) {
  Rng rng;
  for (int n = 0; n < test::kRandomCases / 10; ++n) {
    const double r = rng.uniform(0.3, 1.5);
    const Vec3 inside = rng.unit() * rng.uniform(0.0, 0.99 * r), out = rng.in_box(3.0);
    for (const WrapResult& w : {wrap_sphere(inside, out, r), wrap_sphere(out, inside, r),
                                wrap_cylinder(inside, out, r, 2 * r, Vec3(1, 0, 0)),
                                wrap_cylinder(out, inside, r, 2 * r, Vec3::Zero())}) {
      ASSERT_EQ(w.status, WrapStatus::endpoint_inside);
      ASSERT_TRUE(std::isfinite(w.length));
      ASSERT_NEAR(w.length, (out - inside).norm(), 1e-14);
    }
  }
}

}  // namespace
}  // namespace sinew
