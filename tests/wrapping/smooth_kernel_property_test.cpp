// Ellipsoid and torus kernels over many random configurations, every check on every case:
// finite, rarely the failure status, non-penetrating (the sampled path stays outside the
// solid), tangent and C¹ at the contacts, a geodesic (re-integrated here by an independent
// integrator), locally shortest (valid nearby paths are never shorter), Lipschitz in the
// endpoints away from the documented jumps, and with gradient equal to minus the
// unit-tension force (central finite differences).
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "sinew/wrapping/pass_cycle.hpp"
#include "sinew/wrapping/straight_wrap.hpp"
#include "sinew/wrapping/surface_geodesic.hpp"
#include "sinew/wrapping/wrap_path.hpp"
#include "test_support.hpp"

namespace sinew {
namespace {

using test::Rng;
using test::unit_or_zero;

constexpr double kPenetration = 1e-9;  // m (scale ~1), allowed entry into the solid
constexpr double kStep = 1e-6;         // finite-difference step
constexpr double kGradientTolerance = 1e-6;

// The shapes' solids written out independently of the kernels: > 0 outside.
double ellipsoid_clearance(const Vec3& radii, const Vec3& p) { return p.cwiseQuotient(radii).norm() - 1.0; }
double torus_clearance(double ring, double tube, const Vec3& p) {
  return std::hypot(std::hypot(p.x(), p.y()) - ring, p.z()) - tube;
}

struct Case {
  PlacedObstacle ob;
  double clearance(const Vec3& p) const {
    return ob.shape == ObstacleShape::ellipsoid ? ellipsoid_clearance(ob.radii, p)
                                                : torus_clearance(ob.ring_radius, ob.radius, p);
  }
  // Smallest clearance over a densely sampled segment.
  double segment_clearance(const Vec3& a, const Vec3& b) const {
    double m = INFINITY;
    for (int k = 0; k <= 400; ++k) m = std::min(m, clearance(a + (b - a) * (k / 400.0)));
    return m;
  }
  WrapResult eval(const Vec3& o, const Vec3& i, const WrapResult* warm = nullptr) const {
    return wrap_placed(ob, o, i, warm);
  }
  SmoothSurface surface() const {
    return ob.shape == ObstacleShape::ellipsoid ? SmoothSurface::ellipsoid(ob.radii)
                                                : SmoothSurface::torus(ob.ring_radius, ob.radius);
  }
};

Case random_case(bool torus, Rng& rng) {
  Case c;
  if (torus) {
    c.ob.shape = ObstacleShape::torus;
    c.ob.ring_radius = rng.uniform(0.6, 1.5);
    c.ob.radius = rng.uniform(0.15, 0.8) * c.ob.ring_radius;
    const double a = rng.uniform(-3.2, 3.2);
    c.ob.side = rng.uniform(0, 1) < 0.5 ? Vec3::Zero() : Vec3(std::cos(a), std::sin(a), 0);
  } else {
    c.ob.shape = ObstacleShape::ellipsoid;
    c.ob.radii = Vec3(rng.uniform(0.3, 1.5), rng.uniform(0.3, 1.5), rng.uniform(0.3, 1.5));
    c.ob.side = rng.uniform(0, 1) < 0.7 ? Vec3::Zero() : rng.unit();
  }
  return c;
}

// The geodesic from x along unit v for `length`, by classical Runge–Kutta (Hairer et al.
// 1993, §II.1) on x'' = −(vᵀ∇²F v)∇F/|∇F|² with the surface's gradient and Hessian written
// out here, steps of 1/100 of the curvature radius, Richardson-extrapolated from steps h
// and 2h (RK4's error ∝ h⁴): independent of the kernels' extrapolation integrator.
struct Field {
  const Case& c;
  Vec3 gradient(const Vec3& x) const {
    if (c.ob.shape == ObstacleShape::ellipsoid) return 2.0 * x.cwiseQuotient(c.ob.radii.cwiseProduct(c.ob.radii));
    const double rho = std::hypot(x.x(), x.y()), k = 2.0 * (1.0 - c.ob.ring_radius / rho);
    return Vec3(k * x.x(), k * x.y(), 2.0 * x.z());
  }
  double hessian_form(const Vec3& x, const Vec3& v) const {
    if (c.ob.shape == ObstacleShape::ellipsoid) return 2.0 * v.cwiseQuotient(c.ob.radii).squaredNorm();
    const double rho = std::hypot(x.x(), x.y()), radial = x.x() * v.x() + x.y() * v.y();
    return 2.0 * (1.0 - c.ob.ring_radius / rho) * (v.x() * v.x() + v.y() * v.y()) +
           2.0 * c.ob.ring_radius * radial * radial / (rho * rho * rho) + 2.0 * v.z() * v.z();
  }
  Eigen::Matrix<double, 6, 1> rate(const Eigen::Matrix<double, 6, 1>& y) const {
    const Vec3 x = y.head<3>(), v = y.tail<3>(), g = gradient(x);
    Eigen::Matrix<double, 6, 1> d;
    d << v, -(hessian_form(x, v) / g.squaredNorm()) * g;
    return d;
  }
  Eigen::Matrix<double, 6, 1> run(const Vec3& x, const Vec3& v, double length, int steps) const {
    Eigen::Matrix<double, 6, 1> y;
    y << x, v;
    const double h = length / steps;
    for (int k = 0; k < steps; ++k) {
      const auto k1 = rate(y), k2 = rate(y + 0.5 * h * k1), k3 = rate(y + 0.5 * h * k2), k4 = rate(y + h * k3);
      y += h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
    }
    return y;
  }
};

GeodesicState reference_geodesic(const Case& c, const Vec3& x, const Vec3& v, double length) {
  const double curvature = c.surface().max_curvature();
  const int steps = 2 * std::max(8, static_cast<int>(std::ceil(100.0 * length * curvature / 2.0)));
  const Field f{c};
  const auto fine = f.run(x, v, length, steps), coarse = f.run(x, v, length, steps / 2);
  const auto y = (16.0 * fine - coarse) / 15.0;
  return {y.head<3>(), y.tail<3>().normalized()};
}

// The surface point near `x` on O's horizon (where O→point is tangent): x is moved along the
// surface in the direction O→x until ∇F·(x − O) = 0 (secant iterations).
Vec3 on_horizon(const SmoothSurface& s, const Vec3& o, Vec3 x) {
  x = s.project(x);
  const Vec3 u = unit_or_zero(x - o);
  auto h = [&](double lambda) {
    const Vec3 p = s.project(x + lambda * u);
    return s.unit_normal(p).dot(unit_or_zero(p - o));
  };
  double l0 = 0.0, l1 = 1e-4 * s.size(), h0 = h(l0), h1 = h(l1);
  for (int k = 0; k < 20 && std::abs(h1) > 1e-15 && h1 != h0; ++k) {
    const double l2 = l1 - h1 * (l1 - l0) / (h1 - h0);
    l0 = l1, h0 = h1, l1 = l2, h1 = h(l1);
  }
  return s.project(x + l1 * u);
}

// Length of O → samples → I.
double polyline(const Vec3& o, const std::vector<Vec3>& p, const Vec3& i) {
  double l = (p.front() - o).norm() + (i - p.back()).norm();
  for (std::size_t k = 0; k + 1 < p.size(); ++k) l += (p[k + 1] - p[k]).norm();
  return l;
}

// The angle a sampled path turns round the tube of a torus, θ = atan2(z, ρ − R): a path
// through the hole turns less than a full turn.
double turn_round_tube(double ring, const std::vector<Vec3>& p) {
  double turned = 0.0;
  for (std::size_t k = 0; k + 1 < p.size(); ++k) {
    const double a = std::atan2(p[k].z(), std::hypot(p[k].x(), p[k].y()) - ring);
    const double b = std::atan2(p[k + 1].z(), std::hypot(p[k + 1].x(), p[k + 1].y()) - ring);
    turned += std::remainder(b - a, 2.0 * 3.14159265358979);
  }
  return std::abs(turned);
}

struct Counts {
  int wrapped = 0, gradient_checked = 0, jumps = 0, minimality_checked = 0, two_contacts = 0;
  double least_second_difference = INFINITY;  // over the checked perturbations, / ε²
};

// The integration error the kernels are built to (surface_geodesic.cpp): ~2e-10 of the
// smallest radius; the checks against the independent integrator allow 1e-9.
constexpr double kGeodesicTolerance = 1e-9;
// Second differences of the length at perturbation ε: a local minimum has them ≥ 0 up to
// O(ε⁴) and the polyline's discretisation (the sampled geodesic is not the discrete
// polyline's own minimum); allowed below zero by this, times ε² (a saddle gives ~ −ε²/r).
constexpr double kSecondDifferenceTolerance = 1e-3;

// Whether the case's path is required to be a local minimum: no side, or a side the line
// already passes on (its natural path; a line held round its wrong side by the rule is
// stationary only).
bool minimum_required(const Case& c, const Vec3& o, const Vec3& i, const WrapResult& w) {
  if (c.ob.side.squaredNorm() == 0.0) return true;
  PlacedObstacle free = c.ob;
  free.side = Vec3::Zero();
  const WrapResult natural = wrap_placed(free, o, i);
  return natural.wrapped() && (natural.entry - w.entry).norm() < 1e-8 * obstacle_scale(c.ob);
}

void check_wrapped(const Case& c, const Vec3& o, const Vec3& i, const WrapResult& w, Rng& rng, Counts& counts, int n) {
  const SmoothSurface s = c.surface();
  const double scale = obstacle_scale(c.ob);
  // The path's parts add up, the contacts are on the surface and tangent to the segments.
  ASSERT_NEAR(w.length, (w.entry - o).norm() + w.surface_length + (i - w.exit).norm(), 1e-12 * (1 + w.length)) << n;
  ASSERT_GT(w.surface_length, 0.0) << n;
  ASSERT_NEAR(c.clearance(w.entry), 0.0, 1e-10) << n;
  ASSERT_NEAR(c.clearance(w.exit), 0.0, 1e-10) << n;
  ASSERT_NEAR(s.unit_normal(w.entry).dot(unit_or_zero(w.entry - o)), 0.0, 1e-10) << n;
  ASSERT_NEAR(s.unit_normal(w.exit).dot(unit_or_zero(i - w.exit)), 0.0, 1e-10) << n;
  // C¹ and a geodesic: it leaves along O→entry and, re-integrated independently, arrives at
  // the exit along exit→I. A torus path with two contacts: each geodesic so, the straight
  // crossing of the hole between them tangent at both ends.
  ASSERT_LT((w.tangent - unit_or_zero(w.entry - o)).norm(), 1e-10) << n;
  struct Piece {
    Vec3 start, direction, end, next;  // the geodesic from start along direction to end, then towards next
    double length;
  };
  std::vector<Piece> pieces;
  if (w.first_surface_length > 0.0) {
    const Vec3 across = w.second_entry - w.first_exit;
    ASSERT_NEAR(w.surface_length, w.first_surface_length + across.norm() + w.second_surface_length, 1e-12) << n;
    ASSERT_NEAR(c.clearance(w.first_exit), 0.0, 1e-10) << n;
    ASSERT_NEAR(c.clearance(w.second_entry), 0.0, 1e-10) << n;
    ASSERT_NEAR(s.unit_normal(w.first_exit).dot(unit_or_zero(across)), 0.0, 1e-10) << n;
    ASSERT_NEAR(s.unit_normal(w.second_entry).dot(unit_or_zero(across)), 0.0, 1e-10) << n;
    ASSERT_LT((w.second_tangent - unit_or_zero(across)).norm(), 1e-10) << n;
    ASSERT_GE(c.segment_clearance(w.first_exit, w.second_entry), -kPenetration) << n;
    pieces.push_back({w.entry, w.tangent, w.first_exit, w.second_entry, w.first_surface_length});
    pieces.push_back({w.second_entry, w.second_tangent, w.exit, i, w.second_surface_length});
    ++counts.two_contacts;
  } else {
    pieces.push_back({w.entry, w.tangent, w.exit, i, w.surface_length});
  }
  GeodesicState end;
  for (const Piece& piece : pieces) {
    end = reference_geodesic(c, piece.start, piece.direction, piece.length);
    // The error grows with the turning the integration resolves (the curvature bound times
    // the length): the tolerance is per 5 rad of it.
    const double resolved = std::max(1.0, piece.length * s.max_curvature() / 5.0);
    ASSERT_LT((end.point - piece.end).norm(), kGeodesicTolerance * scale * resolved) << n;
    ASSERT_LT((end.tangent - unit_or_zero(piece.next - piece.end)).norm(), 10 * kGeodesicTolerance * resolved) << n;
  }
  // Not inside the solid anywhere: segments sampled densely, the geodesic at 64 points.
  std::vector<Vec3> pts;
  sample_wrap(c.ob, w, 257, pts);
  ASSERT_GE(c.segment_clearance(o, w.entry), -kPenetration) << n;
  ASSERT_GE(c.segment_clearance(w.exit, i), -kPenetration) << n;
  for (const Vec3& p : pts) ASSERT_NEAR(c.clearance(p), 0.0, kPenetration) << n;
  // A torus path passes through the hole once: it does not wind round the tube.
  if (c.ob.shape == ObstacleShape::torus) ASSERT_LT(turn_round_tube(c.ob.ring_radius, pts), 2.0 * 3.14159265358979) << n;
  // Locally shortest: move the contacts along the horizons of O and I (the segments stay
  // tangent, so the path stays valid) and bend the surface part sideways by a smooth bump;
  // the same discretisation of the unperturbed path is never longer.
  if (w.status != WrapStatus::wrapped || !minimum_required(c, o, i, w)) return;
  ++counts.minimality_checked;
  const double base = polyline(o, pts, i);
  const int m = static_cast<int>(pts.size()) - 1;
  // Second differences L(+ε) + L(−ε) − 2L(0) cancel the discretisation's first-order term:
  // a local minimum has them >= 0 for every direction of perturbation.
  for (int trial = 0; trial < 3; ++trial) {
    const double eps = 1e-3 * scale;
    const double ea = rng.uniform(-eps, eps), eb = rng.uniform(-eps, eps), bump = rng.uniform(-eps, eps);
    double sum = 0.0;
    for (double sign : {1.0, -1.0}) {
      const Vec3 entry = on_horizon(s, o, w.entry + sign * ea * s.unit_normal(w.entry).cross(w.tangent));
      const Vec3 exit = on_horizon(s, i, w.exit + sign * eb * s.unit_normal(w.exit).cross(end.tangent));
      std::vector<Vec3> moved(pts.size());
      for (int k = 0; k <= m; ++k) {
        const double f = static_cast<double>(k) / m;
        const Vec3 t = unit_or_zero(pts[std::min(k + 1, m)] - pts[std::max(k - 1, 0)]);
        const Vec3 b = s.unit_normal(pts[k]).cross(t);
        moved[k] = s.project(pts[k] + (1 - f) * (entry - w.entry) + f * (exit - w.exit) +
                             sign * bump * std::sin(3.14159265358979 * f) * b);
      }
      moved.front() = entry;
      moved.back() = exit;
      sum += polyline(o, moved, i);
    }
    const double second = (sum - 2.0 * base) / (eps * eps) * scale;  // dimensionless
    counts.least_second_difference = std::min(counts.least_second_difference, second);
    ASSERT_GE(second, -kSecondDifferenceTolerance) << n << " trial " << trial;
  }
}

// Gradient = −(unit-tension force) by central differences of the length in both end points,
// each perturbed call warm-started from w as along a motion; every perturbed call must wrap
// with an entry near w's (the same path).
void expect_gradient_is_unit_tension(const Case& c, const Vec3& o, const Vec3& i, const WrapResult& w,
                                     const std::string& what) {
  Vec3 g_o, g_i;
  for (int k = 0; k < 3; ++k) {
    const Vec3 d = Vec3::Unit(k) * kStep;
    const WrapResult a = c.eval(o + d, i, &w), b = c.eval(o - d, i, &w), a2 = c.eval(o, i + d, &w),
                     b2 = c.eval(o, i - d, &w);
    for (const WrapResult* r : {&a, &b, &a2, &b2}) {
      ASSERT_EQ(r->status, WrapStatus::wrapped) << what;
      ASSERT_LT((r->entry - w.entry).norm(), 1e-3) << what;
    }
    g_o[k] = (a.length - b.length) / (2 * kStep);
    g_i[k] = (a2.length - b2.length) / (2 * kStep);
  }
  EXPECT_LT((g_o + unit_or_zero(w.entry - o)).norm(), kGradientTolerance) << what;
  EXPECT_LT((g_i + unit_or_zero(w.exit - i)).norm(), kGradientTolerance) << what;
}


void run_properties(bool torus, int cases) {
  Rng rng;
  Counts counts;
  int not_converged = 0;
  for (int n = 0; n < cases; ++n) {
    const Case c = random_case(torus, rng);
    Vec3 o, i;
    do o = rng.in_box(3.0); while (c.clearance(o) < 0.01);
    do i = rng.in_box(3.0); while (c.clearance(i) < 0.01);
    if (torus && rng.uniform(0, 1) < 0.8 && o.z() * i.z() > 0) i.z() = -i.z();  // mostly through the plane
    if (c.clearance(i) < 0.01) continue;
    const WrapResult w = c.eval(o, i);
    ASSERT_TRUE(std::isfinite(w.length) && test::finite(w.entry) && test::finite(w.exit) && test::finite(w.axis)) << n;
    ASSERT_GE(w.length, (i - o).norm() - 1e-12) << n;
    ASSERT_NE(w.status, WrapStatus::endpoint_inside) << n;
    not_converged += w.status == WrapStatus::not_converged;
    if (w.status == WrapStatus::straight) {
      ASSERT_GE(c.segment_clearance(o, i), -kPenetration) << n;
    }
    if (w.wrapped()) {
      ++counts.wrapped;
      check_wrapped(c, o, i, w, rng, counts, n);
      if (::testing::Test::HasFatalFailure()) return;
    }
    // Lipschitz in each endpoint (warm-started, as along a motion): a shortest path's length
    // moves no more than the endpoint, except where the rules switch the contact (a status
    // change, or the contact jumping to another side).
    const Vec3 d = rng.unit() * kStep;
    for (const WrapResult& m : {c.eval(o + d, i, &w), c.eval(o, i + d, &w)}) {
      if (std::abs(m.length - w.length) <= kStep * (1 + 1e-6) + 1e-12) continue;
      const bool switched = m.status != w.status || (m.wrapped() && (m.entry - w.entry).norm() > 1e-3);
      EXPECT_TRUE(switched) << n << " " << w.length << " " << m.length;
      ++counts.jumps;
    }
    // Gradient = −(unit-tension force) where all 12 evaluations keep the same contact.
    const Vec3 f_o = unit_or_zero((w.wrapped() ? w.entry : i) - o);
    const Vec3 f_i = unit_or_zero((w.wrapped() ? w.exit : o) - i);
    bool same = true;
    Vec3 g_o, g_i;
    for (int k = 0; k < 3; ++k) {
      const Vec3 e = Vec3::Unit(k) * kStep;
      const WrapResult a = c.eval(o + e, i, &w), b = c.eval(o - e, i, &w), a2 = c.eval(o, i + e, &w),
                       b2 = c.eval(o, i - e, &w);
      for (const WrapResult* r : {&a, &b, &a2, &b2})
        same = same && r->status == w.status && (!w.wrapped() || (r->entry - w.entry).norm() < 1e-3);
      g_o[k] = (a.length - b.length) / (2 * kStep);
      g_i[k] = (a2.length - b2.length) / (2 * kStep);
    }
    if (same) {
      ++counts.gradient_checked;
      ASSERT_LT((g_o + f_o).norm(), kGradientTolerance) << n;
      ASSERT_LT((g_i + f_i).norm(), kGradientTolerance) << n;
    }
  }
  // not_converged: none on an ellipsoid (a line on its wrong side goes round the far side); a
  // torus path whose tangent segment would cut another part of the tube even with two
  // contacts, or which Newton's method does not find from the meridional and helical starts,
  // or which is not a minimum (1.3% measured over these random lines, most of which cross the
  // ring's plane at random; 5.1% before the helical starts; docs/wrapping.md): bounded.
  EXPECT_LT(not_converged, torus ? cases * 2 / 100 : 1);
  EXPECT_GT(counts.wrapped, cases / 10);
  EXPECT_GT(counts.minimality_checked, counts.wrapped / 3);
  EXPECT_GT(counts.gradient_checked, cases * 9 / 10);
  EXPECT_LT(counts.jumps, cases / 50);
  std::printf("%s: %d cases, %d wrapped (%d with two contacts), %d not_converged; %d minimality checks (least second "
              "difference %.3g ε²/r), %d gradients, %d jumps\n",
              torus ? "torus" : "ellipsoid", cases, counts.wrapped, counts.two_contacts, not_converged, counts.minimality_checked,
              counts.least_second_difference, counts.gradient_checked, counts.jumps);
}

// Fewer cases than the closed-form kernels' test::kRandomCases: every case runs ~20 kernel
// calls of 5–25 µs (cold, warm) plus the independent integration and the perturbations;
// 20 000 ellipsoid and 10 000 torus cases take ~15 s each on the development machine
// (100 000 took 66 s and 150 s of CPU).
constexpr int kEllipsoidCases = test::kRandomCases / 5;
constexpr int kTorusCases = test::kRandomCases / 10;

TEST(WrapEllipsoidProperties, RandomConfigurations) { run_properties(false, kEllipsoidCases); }

TEST(WrapTorusProperties, RandomConfigurations) { run_properties(true, kTorusCases); }

// MoBL-ARMS 4.1's EDCR torus (WrapTorus outer_radius 0.011 m, inner_radius 0.0105 m: a hole of
// 0.5 mm) with the line's neighbours at two postures of the peer benchmark's motion
// (bench/mujoco_peer.cpp, frames 380 and 858), in the torus's frame, scaled by 100 to the
// property cases' size. Both cross the ring's plane through the tube, so the line must pass
// through the hole. At the first the one-contact geodesic through the hole is stationary but
// the tube stops bearing on it near the hole's narrowest circle (normal curvature −0.8 /m
// against 95 /m along the meridian, unscaled): the string lifts off there. At the second the
// one-contact minimum's segment to I cuts the upper lip of the tube by 20–40 µm. The shortest
// path has two contacts, one below the ring's plane and one above, joined by a straight segment; before
// the kernel sought them both were not_converged (every start of the search failed).
struct ThroughTheHole {
  Vec3 o, i;
};
constexpr double kEdcrScale = 100.0;
const ThroughTheHole kEdcrPostures[] = {
    {{-0x1.109066b819518p-9, -0x1.0810c1411c6b4p-7, -0x1.c290040503e88p-6},
     {-0x1.0bbb4bbac6d6ep-8, 0x1.ca4d8e886cb3fp-7, 0x1.d0fcd47185306p-5}},
    {{-0x1.87fabf31d02cp-9, -0x1.bbd0152e221dcp-7, -0x1.efe1720fd7a6fp-6},
     {-0x1.8488788ffde1p-10, 0x1.dba792ca6d161p-7, 0x1.d197d42c3c76cp-5}},
};

TEST(WrapTorusProperties, FatTorusThroughTheHoleTakesTwoContacts) {
  Case c;
  c.ob.shape = ObstacleShape::torus;
  c.ob.ring_radius = 0.011 * kEdcrScale;
  c.ob.radius = 0.0105 * kEdcrScale;
  Rng rng;
  Counts counts;
  int n = 0;
  for (const ThroughTheHole& posture : kEdcrPostures) {
    const Vec3 o = kEdcrScale * posture.o, i = kEdcrScale * posture.i;
    const WrapResult w = c.eval(o, i);
    ASSERT_EQ(w.status, WrapStatus::wrapped) << n;
    ASSERT_GT(w.first_surface_length, 0.0) << n;
    EXPECT_LT(w.first_exit.z() * w.second_entry.z(), 0.0) << n;  // one contact below the ring's plane, one above
    // Contacts, tangency, the geodesics against the independent integrator, no penetration,
    // locally shortest under perturbations.
    check_wrapped(c, o, i, w, rng, counts, n);
    if (::testing::Test::HasFatalFailure()) return;
    expect_gradient_is_unit_tension(c, o, i, w, std::to_string(n));
    if (::testing::Test::HasFatalFailure()) return;
    ++n;
  }
  EXPECT_EQ(counts.minimality_checked, 2);
}

// The finger extensors' tori of DAS4 (EDCL, EDCM, EDCR: tube 8–9 mm on a 11–12 mm ring) and
// MoBL-ARMS 4.1 (ECRB, EDCL, EDCR), with the line's neighbours at random postures of the
// models' census (tests/opensim, seed 7), in the torus's frame, scaled by 100 to the property
// cases' size. The ends lie at azimuths 1.5–3 rad apart, so the path through the hole turns
// about the axis along its throat: a helix on the saddle, one contact, or two when that helix
// lifts off or its segment cuts the tube. Every one was not_converged before the kernel tried
// helical starts (the meridional ones end at the wrong azimuth).
struct ExtensorCase {
  const char* name;
  double ring, tube;  // m
  Vec3 o, i;          // m, torus frame
};
const ExtensorCase kExtensorCases[] = {
    {"DAS4 EDCL", 0x1.89374bc6a7efap-7, 0x1.0624dd2f1a9fcp-7, {0x1.da65b0167ff79p-6, -0x1.4d05d9f347b76p-7, -0x1.0317269f7174ep-6}, {-0x1.152a5571b8665p-6, 0x1.1da72e0adcbdcp-5, 0x1.cd33d5f61dbfp-7}},
    {"DAS4 EDCR", 0x1.6872b020c49bap-7, 0x1.26e978d4fdf3bp-7, {0x1.40bfa97b3146ap-6, -0x1.5b90ab613262p-6, -0x1.69a7031735241p-6}, {0x1.4f62b1ca83272p-6, 0x1.23de675be0993p-5, 0x1.c1a9de034f32ep-6}},
    {"DAS4 EDCM", 0x1.89374bc6a7efap-7, 0x1.26e978d4fdf3bp-7, {0x1.b00bd6a3b0169p-7, -0x1.6a494fd175c7p-6, -0x1.33cb4363c560fp-6}, {0x1.2dcd26ef7b874p-6, 0x1.1d411d45b7538p-5, 0x1.8e779a6f994bep-6}},
    {"DAS4 EDCL", 0x1.89374bc6a7efap-7, 0x1.0624dd2f1a9fcp-7, {0x1.1063f148ae8bbp-5, -0x1.31b600308c9bcp-6, -0x1.b066a2fec44afp-7}, {-0x1.5420d9607415fp-6, 0x1.90987030fcc38p-6, 0x1.13d994ea99ea4p-5}},
    {"DAS4 EDCM", 0x1.89374bc6a7efap-7, 0x1.26e978d4fdf3bp-7, {0x1.a9211a1f8aa6dp-7, -0x1.81f1fd22dac02p-6, -0x1.35a00f21cc218p-6}, {0x1.11b26f8192cb2p-6, 0x1.17e7e4e24570ep-5, 0x1.d3385293b668p-6}},
    {"DAS4 EDCL", 0x1.89374bc6a7efap-7, 0x1.0624dd2f1a9fcp-7, {0x1.dd996ae0dd2fcp-6, -0x1.37729a18a77ap-7, -0x1.fb7b9f573f8dap-7}, {-0x1.b2463c9605236p-7, 0x1.30d41d4ebb9d2p-5, 0x1.a9b4457ad8d14p-8}},
    {"DAS4 EDCM", 0x1.89374bc6a7efap-7, 0x1.26e978d4fdf3bp-7, {0x1.89694a6aa3747p-7, -0x1.5a226adde279ap-6, -0x1.4a85b7df25353p-6}, {0x1.077b783025648p-7, 0x1.090d1f8786f9p-5, 0x1.37771106957a4p-5}},
    {"MoBL EDCR", 0x1.6872b020c49bap-7, 0x1.5810624dd2f1bp-7, {-0x1.2a346a7f218f4p-9, -0x1.154c6e03dc28ep-7, -0x1.c6c3f14e1689ep-6}, {0x1.4bebd00601ef4p-8, 0x1.7a77f97edfb03p-6, 0x1.9d4de4b1eaac3p-5}},
    {"MoBL ECRB", 0x1.47ae147ae147bp-7, 0x1.0624dd2f1a9fcp-7, {-0x1.32da46316faaep-9, 0x1.f0560afd07ec9p-8, -0x1.83669f1611d9fp-7}, {-0x1.71bf860a0e747p-9, -0x1.3861dc547dfa4p-7, 0x1.cf114a9521b4ep-7}},
    {"MoBL EDCL", 0x1.89374bc6a7efap-7, 0x1.0624dd2f1a9fcp-7, {0x1.bbb31ee410b92p-7, -0x1.3b18dc8349bap-6, -0x1.3bed78777e00cp-6}, {-0x1.308e3d73b2568p-6, 0x1.044cddce867a8p-5, 0x1.872a729b9c426p-6}},
    {"MoBL EDCR", 0x1.6872b020c49bap-7, 0x1.5810624dd2f1bp-7, {-0x1.2f1ea0fa08b94p-9, -0x1.2dfb857b02e58p-7, -0x1.ce5ae4b947c32p-6}, {0x1.9cf1c81534768p-7, 0x1.d3d577b8e9abcp-6, 0x1.65644889dc5c4p-5}},
};
constexpr double kExtensorScale = 100.0;

TEST(WrapTorusProperties, FingerExtensorsTurningThroughTheHole) {
  Rng rng;
  Counts counts;
  int n = 0, one_contact = 0;
  for (const ExtensorCase& e : kExtensorCases) {
    Case c;
    c.ob.shape = ObstacleShape::torus;
    c.ob.ring_radius = kExtensorScale * e.ring;
    c.ob.radius = kExtensorScale * e.tube;
    const Vec3 o = kExtensorScale * e.o, i = kExtensorScale * e.i;
    const WrapResult w = c.eval(o, i);
    ASSERT_EQ(w.status, WrapStatus::wrapped) << e.name << " " << n;
    one_contact += w.first_surface_length == 0.0;
    // Contacts, tangency, the geodesics against the independent integrator, no penetration,
    // locally shortest under perturbations.
    check_wrapped(c, o, i, w, rng, counts, n);
    if (::testing::Test::HasFatalFailure()) return;
    expect_gradient_is_unit_tension(c, o, i, w, std::string(e.name) + " " + std::to_string(n));
    if (::testing::Test::HasFatalFailure()) return;
    ++n;
  }
  // Both kinds among them: one contact along the throat, and two.
  EXPECT_GT(one_contact, 0);
  EXPECT_LT(one_contact, n);
  EXPECT_EQ(counts.minimality_checked, n);
}

// A geodesic that winds round the tube before leaving the hole is also a local minimum of
// length (of paths wound so), a full turn of the tube longer than the line's own. Given one as
// the warm start, as a line's previous evaluation can (a sub-path solve that moved its
// neighbours far), the kernel must not keep it. The wound minimum is found here by Newton's
// method from long starts; before the kernel checked the winding it returned it unchanged.
TEST(WrapTorusProperties, WoundWarmStartIsNotKept) {
  Rng rng;
  int tried = 0;
  for (const ExtensorCase& e : kExtensorCases) {
    Case c;
    c.ob.shape = ObstacleShape::torus;
    c.ob.ring_radius = kExtensorScale * e.ring;
    c.ob.radius = kExtensorScale * e.tube;
    const Vec3 o = kExtensorScale * e.o, i = kExtensorScale * e.i;
    const SmoothSurface s = c.surface();
    const double ring = c.ob.ring_radius, tube = c.ob.radius;
    WrapResult wound;
    std::vector<Vec3> pts;
    for (int k = 0; k < 400; ++k) {
      const double phi = rng.uniform(-3.2, 3.2), theta = rng.uniform(-3.2, 3.2);
      const Vec3 start((ring + tube * std::cos(theta)) * std::cos(phi), (ring + tube * std::cos(theta)) * std::sin(phi), tube * std::sin(theta));
      WrapResult r;
      Vec3 middle;
      if (!solve_surface_wrap(s, o, i, start, tube * rng.uniform(6.0, 20.0), r, true, &middle)) continue;
      r.status = WrapStatus::wrapped;
      pts.clear();
      sample_wrap(c.ob, r, 257, pts);
      if (turn_round_tube(ring, pts) < 2.0 * 3.14159265358979 || c.segment_clearance(o, r.entry) < 0.0 || c.segment_clearance(r.exit, i) < 0.0) continue;
      wound = r;
      break;
    }
    if (!wound.wrapped()) continue;
    ++tried;
    const WrapResult w = c.eval(o, i, &wound);
    ASSERT_EQ(w.status, WrapStatus::wrapped) << e.name;
    pts.clear();
    sample_wrap(c.ob, w, 257, pts);
    EXPECT_LT(turn_round_tube(ring, pts), 2.0 * 3.14159265358979) << e.name;
    EXPECT_LT(w.length, wound.length - tube) << e.name;  // at least a tube's radius shorter
  }
  EXPECT_GE(tried, 3);
  std::printf("%d wound warm starts given\n", tried);
}

// The same line over frames 851–859 of that motion, where its path changes from one contact to
// two: from frame 854 the one-contact minimum's segment to I cuts the tube's lip (at 854 by
// 1.3e-3 of the tube radius), and the second contact starts short (~0.003 of the radius). Before
// the second contact was started where that segment cuts deepest, frames 853–857 were
// not_converged. Every frame wraps, cold and warm-started from the frame before, with the
// checks of check_wrapped, and the length moves no more than the end points (a shortest path
// is 1-Lipschitz in them), so the change of contacts is continuous.
const ThroughTheHole kEdcrChange[] = {
    {{-0x1.a4c0bc17eda28p-9, -0x1.e21be9ee67a65p-7, -0x1.f65a3450cd034p-6}, {-0x1.a4b3f740a65p-11, 0x1.e4dcddaa87f68p-7, 0x1.d0c7dd9120221p-5}},
    {{-0x1.a0a4f25e93edp-9, -0x1.dcb88a0d0b95ep-7, -0x1.f580b44eb17f8p-6}, {-0x1.d528e947a42ap-11, 0x1.e3aa31cbede39p-7, 0x1.d0e33efc46d9p-5}},
    {{-0x1.9c887527ff49p-9, -0x1.d74d69828142p-7, -0x1.f4a0e157aec26p-6}, {-0x1.0342909a849dp-10, 0x1.e26c68326367p-7, 0x1.d0ff956652c4fp-5}},
    {{-0x1.986b96855571cp-9, -0x1.d1daf21ab90edp-7, -0x1.f3baafa9d368ep-6}, {-0x1.1c5db416534fp-10, 0x1.e124270902decp-7, 0x1.d11cc4bc9a4f6p-5}},
    {{-0x1.944ea8c721b54p-9, -0x1.cc618ea0c32b7p-7, -0x1.f2ce149f45cedp-6}, {-0x1.35df43349dc9p-10, 0x1.dfd2157890775p-7, 0x1.d13ab131e2e0bp-5}},
    {{-0x1.9031fe767aae8p-9, -0x1.c6e1aaccfab86p-7, -0x1.f1db06b54d2fcp-6}, {-0x1.4fc0a32456fbp-10, 0x1.de76db8f239f8p-7, 0x1.d1593f489962fp-5}},
    {{-0x1.8c15ea4ddfcap-9, -0x1.c15bb332d05e8p-7, -0x1.f0e17d930946cp-6}, {-0x1.69fb3ba79eb5p-10, 0x1.dd132226af016p-7, 0x1.d17853dc90571p-5}},
    {{-0x1.87fabf31d02cp-9, -0x1.bbd0152e221dcp-7, -0x1.efe1720fd7a6fp-6}, {-0x1.8488788ffde1p-10, 0x1.dba792ca6d161p-7, 0x1.d197d42c3c76cp-5}},
    {{-0x1.83e0d028c354p-9, -0x1.b63f3ed04a0a9p-7, -0x1.eedade396be9cp-6}, {-0x1.9f61cb34214bp-10, 0x1.da34d79b2c405p-7, 0x1.d1b7a5e163cc2p-5}},
};

TEST(WrapTorusProperties, FatTorusChangesFromOneContactToTwoContinuously) {
  Case c;
  c.ob.shape = ObstacleShape::torus;
  c.ob.ring_radius = 0.011 * kEdcrScale;
  c.ob.radius = 0.0105 * kEdcrScale;
  Rng rng;
  Counts counts;
  int one = 0, two = 0;
  WrapResult previous;
  Vec3 previous_o, previous_i;
  for (int n = 0; n < static_cast<int>(std::size(kEdcrChange)); ++n) {
    const Vec3 o = kEdcrScale * kEdcrChange[n].o, i = kEdcrScale * kEdcrChange[n].i;
    const WrapResult cold = c.eval(o, i);
    ASSERT_EQ(cold.status, WrapStatus::wrapped) << n;
    check_wrapped(c, o, i, cold, rng, counts, n);
    if (::testing::Test::HasFatalFailure()) return;
    ++(cold.first_surface_length > 0.0 ? two : one);
    if (n > 0) {
      const WrapResult warm = c.eval(o, i, &previous);
      ASSERT_EQ(warm.status, WrapStatus::wrapped) << n;
      EXPECT_NEAR(warm.length, cold.length, kGeodesicTolerance * c.ob.radius) << n;
      EXPECT_LE(std::abs(cold.length - previous.length), (o - previous_o).norm() + (i - previous_i).norm() + 1e-12) << n;
    }
    previous = cold;
    previous_o = o;
    previous_i = i;
  }
  EXPECT_GT(one, 0);
  EXPECT_GT(two, 0);
}

// Where a line enters an ellipsoid on the wrong side of its side, the permitted side is the
// far one: the path goes round past the centre, opposite the line's own side (the closest
// point of the line to the centre, in coordinates scaling the ellipsoid to the unit sphere).
// Written out here from that definition: the middle of the sampled surface part, against the
// line's closest point, along the line's own side.
bool round_the_far_side(const Case& c, const Vec3& o, const Vec3& i, const WrapResult& w) {
  const Vec3 r = c.ob.radii, oy = o.cwiseQuotient(r), d = i.cwiseQuotient(r) - oy;
  const Vec3 closest = oy - (oy.dot(d) / d.squaredNorm()) * d;
  std::vector<Vec3> pts;
  sample_wrap(c.ob, w, 65, pts);
  if (pts.size() != 65) return false;
  return (pts[32].cwiseQuotient(r) - closest).dot(closest) < 0.0;
}

// Lines entering an ellipsoid on the wrong side of a side nearly square to the line's own
// side (random configurations of the property cases, rounded). The geodesic round the far
// side drifts sideways, so that its middle falls on the other side of the straight line by
// the side's component across it; before the far side was recognised as the permitted one
// by the line's own side, each returned not_converged (the search found no path it accepted).
struct WrongSide {
  Vec3 radii, side, o, i;
};
const WrongSide kWrongSide[] = {
    {{1.054, 0.725, 1.389}, {-0.563, -0.561, -0.607}, {-2.993, -0.180, -1.000}, {1.070, 0.441, -0.634}},
    {{1.069, 1.013, 1.430}, {0.982, 0.074, 0.175}, {-1.196, -0.187, 1.363}, {1.391, 1.241, -1.397}},
    {{0.994, 1.260, 1.296}, {0.236, -0.897, -0.373}, {1.276, 1.326, -2.389}, {-1.669, -0.755, 0.484}},
    {{1.237, 0.433, 1.076}, {-0.290, -0.586, -0.756}, {-1.194, -2.153, -0.792}, {-0.786, 1.052, 1.253}},
};

TEST(WrapEllipsoidProperties, LineOnTheWrongSideGoesRoundTheFarSide) {
  Rng rng;
  Counts counts;
  int n = 0;
  for (const WrongSide& k : kWrongSide) {
    Case c;
    c.ob.shape = ObstacleShape::ellipsoid;
    c.ob.radii = k.radii;
    c.ob.side = k.side.normalized();
    const WrapResult w = c.eval(k.o, k.i);
    ASSERT_EQ(w.status, WrapStatus::wrapped) << n;
    EXPECT_TRUE(round_the_far_side(c, k.o, k.i, w)) << n;
    // Contacts on the surface and tangent, the geodesic against the independent integrator,
    // no penetration (stationary, not a minimum: held on its side by the rule).
    check_wrapped(c, k.o, k.i, w, rng, counts, n);
    if (::testing::Test::HasFatalFailure()) return;
    // Gradient = −(unit-tension force): the path is stationary, warm-started as along a motion.
    Vec3 g_o, g_i;
    for (int a = 0; a < 3; ++a) {
      const Vec3 e = Vec3::Unit(a) * kStep;
      const WrapResult p = c.eval(k.o + e, k.i, &w), m = c.eval(k.o - e, k.i, &w), p2 = c.eval(k.o, k.i + e, &w),
                       m2 = c.eval(k.o, k.i - e, &w);
      for (const WrapResult* r : {&p, &m, &p2, &m2}) {
        ASSERT_EQ(r->status, WrapStatus::wrapped) << n;
        ASSERT_LT((r->entry - w.entry).norm(), 1e-3) << n;
      }
      g_o[a] = (p.length - m.length) / (2 * kStep);
      g_i[a] = (p2.length - m2.length) / (2 * kStep);
    }
    EXPECT_LT((g_o + unit_or_zero(w.entry - k.o)).norm(), kGradientTolerance) << n;
    EXPECT_LT((g_i + unit_or_zero(w.exit - k.i)).norm(), kGradientTolerance) << n;
    // The shortest such path: no stationary path round the far side from 400 random starts on
    // the permitted half is shorter.
    const SmoothSurface s = c.surface();
    int far_paths = 0;
    for (int t = 0; t < 400; ++t) {
      Vec3 start = rng.unit();
      if (start.dot(c.ob.side) < 0.0) start = -start;
      WrapResult r;
      if (!solve_surface_wrap(s, k.o, k.i, start.cwiseProduct(k.radii), rng.uniform(0.1, 6.0) * k.radii.minCoeff(), r,
                              false))
        continue;
      r.status = WrapStatus::wrapped;
      if (!round_the_far_side(c, k.o, k.i, r)) continue;
      ++far_paths;
      EXPECT_GE(r.length, w.length - 1e-9) << n << " start " << t;
    }
    EXPECT_GT(far_paths, 10) << n;
    ++n;
  }
}

TEST(WrapSmoothProperties, WarmStartAgreesWithColdStart) {
  Rng rng;
  for (bool torus : {false, true})
    for (int n = 0; n < test::kRandomCases / 100; ++n) {
      const Case c = random_case(torus, rng);
      Vec3 o, i;
      do o = rng.in_box(3.0); while (c.clearance(o) < 0.01);
      do i = rng.in_box(3.0); while (c.clearance(i) < 0.01 || (torus && i.z() * o.z() > 0));
      const WrapResult cold = c.eval(o, i);
      if (!cold.wrapped()) continue;
      const Vec3 d = rng.unit() * 1e-3;
      const WrapResult warm = c.eval(o + d, i, &cold), fresh = c.eval(o + d, i);
      if (warm.status != fresh.status || (warm.entry - fresh.entry).norm() > 1e-2) continue;  // another branch
      // Both converged; they may integrate with different step counts (kGeodesicTolerance).
      ASSERT_NEAR(warm.length, fresh.length, kGeodesicTolerance) << n;
      ASSERT_LT((warm.entry - fresh.entry).norm(), 1e-7) << n;
    }
}

// Along a smooth motion each solve starts from the last one's geodesic extended to first
// order, less the extension's second-order error carried over from the solve before
// (surface_geodesic.cpp): a chain of warm starts must keep finding the path a cold start
// finds, frame after frame.
TEST(WrapSmoothProperties, WarmStartsAlongAMotionAgreeWithColdStarts) {
  Rng rng;
  int compared = 0;
  for (bool torus : {false, true})
    for (int n = 0; n < test::kRandomCases / 1000; ++n) {
      const Case c = random_case(torus, rng);
      Vec3 o, i;
      do o = rng.in_box(3.0); while (c.clearance(o) < 0.05);
      do i = rng.in_box(3.0); while (c.clearance(i) < 0.01 || (torus && i.z() * o.z() > 0));
      // O on a circle of radius 0.05 through its start, 2 mrad of it per frame, speeding up.
      const Vec3 u = rng.unit(), v = u.unitOrthogonal();
      WrapResult warm = c.eval(o, i);
      for (int f = 1; f <= 60 && warm.wrapped(); ++f) {
        const double a = 2e-3 * f * (1.0 + 0.01 * f);
        const Vec3 of = o + 0.05 * (std::sin(a) * u + (1.0 - std::cos(a)) * v);
        if (c.clearance(of) < 0.01) break;
        const WrapResult next = c.eval(of, i, &warm), fresh = c.eval(of, i);
        if (next.status != fresh.status || (next.entry - fresh.entry).norm() > 1e-2) break;  // another branch
        ASSERT_NEAR(next.length, fresh.length, kGeodesicTolerance) << n << " frame " << f;
        ASSERT_LT((next.entry - fresh.entry).norm(), 1e-7) << n << " frame " << f;
        warm = next;
        ++compared;
      }
    }
  EXPECT_GT(compared, test::kRandomCases / 100);
  std::printf("%d warm solves along motions compared with cold ones\n", compared);
}

// The sub-path solver remembers the ellipsoid calls that fail within a solve and answers a
// repeated call from memory when its warm start is one the kernel does not use or the same
// one (wrap_path.cpp, call_kernel). That rests on the kernel being a pure function whose
// cold search does not depend on the warm start: a call that fails with a warm start fails
// without it, and every failing call returns the same result. Checked on random lines that
// enter on the wrong side of an ellipsoid with a side, where the kernel used to fail (one in
// 300, before the far side was recognised as the permitted one) and now must not: every such
// line wraps round its side or round the far side, cold and from nearby paths.
TEST(WrapSmoothProperties, WrongSideEllipsoidCallsConvergeWhateverTheWarmStart) {
  Rng rng;
  int failed_cold = 0, failed_warm = 0, wrong_side = 0, far_side = 0;
  for (int n = 0; n < 20000; ++n) {
    Case c;
    c.ob.shape = ObstacleShape::ellipsoid;
    c.ob.radii = Vec3(rng.uniform(0.3, 1.5), rng.uniform(0.3, 1.5), rng.uniform(0.3, 1.5));
    c.ob.side = rng.unit();
    const Vec3& radii = c.ob.radii;
    const Vec3& side = c.ob.side;
    Vec3 o, i;
    do o = rng.in_box(3.0); while (ellipsoid_clearance(radii, o) < 0.01);
    do i = rng.in_box(3.0); while (ellipsoid_clearance(radii, i) < 0.01);
    const WrapResult cold = wrap_ellipsoid(o, i, radii, side);
    if (cold.status == WrapStatus::not_converged) {
      ++failed_cold;
      ASSERT_TRUE(same_result(wrap_ellipsoid(o, i, radii, side), cold)) << n;  // deterministic
      const WrapResult unused = straight_wrap(o, i, WrapStatus::straight);  // a warm start it does not use
      ASSERT_TRUE(same_result(wrap_ellipsoid(o, i, radii, side, &unused), cold)) << n;
    }
    // The line's own side (written out here): the closest point of the line to the centre in
    // coordinates scaling the ellipsoid to the unit sphere, against the side there.
    const Vec3 oy = o.cwiseQuotient(radii), d = i.cwiseQuotient(radii) - oy;
    const Vec3 closest = oy - (oy.dot(d) / d.squaredNorm()) * d;
    if (cold.wrapped() && closest.dot(side.cwiseQuotient(radii)) < 0.0) {
      ++wrong_side;
      far_side += round_the_far_side(c, o, i, cold);
    }
    // Warm starts it does use: the wrapped paths of nearby lines. Where the call fails from
    // one, the cold call fails too, with the same result.
    for (int k = 0; k < 4; ++k) {
      const Vec3 dn = rng.unit() * rng.uniform(0.01, 0.5);
      const WrapResult nearby = wrap_ellipsoid(o + dn, i, radii, side);
      if (!nearby.wrapped()) continue;
      const WrapResult warm = wrap_ellipsoid(o, i, radii, side, &nearby);
      if (warm.status != WrapStatus::not_converged) continue;
      ++failed_warm;
      ASSERT_TRUE(same_result(warm, cold)) << n << " " << k;
    }
  }
  EXPECT_EQ(failed_cold, 0);
  EXPECT_EQ(failed_warm, 0);
  EXPECT_GT(far_side, 50);
  std::printf("%d wrapped lines on the wrong side, %d of them round the far side; %d failing cold calls, %d failing "
              "from a warm start they use\n",
              wrong_side, far_side, failed_cold, failed_warm);
}

TEST(WrapSmoothProperties, EndpointsInsideNeverProduceNaN) {
  Rng rng;
  for (int n = 0; n < test::kRandomCases / 10; ++n) {
    const Vec3 radii(rng.uniform(0.3, 1.5), rng.uniform(0.3, 1.5), rng.uniform(0.3, 1.5));
    const Vec3 inside = rng.unit().cwiseProduct(radii) * rng.uniform(0.0, 0.99), out = rng.in_box(3.0);
    const double a = rng.uniform(-3.2, 3.2);
    const Vec3 in_tube = Vec3(std::cos(a), std::sin(a), 0) * 1.0 + rng.unit() * rng.uniform(0.0, 0.29);
    for (const auto& [w, from, to] :
         {std::tuple{wrap_ellipsoid(inside, out, radii, Vec3::Zero()), inside, out},
          std::tuple{wrap_ellipsoid(out, inside, radii, rng.unit()), out, inside},
          std::tuple{wrap_torus(in_tube, out, 1.0, 0.3, Vec3::Zero()), in_tube, out},
          std::tuple{wrap_torus(out, in_tube, 1.0, 0.3, Vec3(1, 0, 0)), out, in_tube}}) {
      ASSERT_EQ(w.status, WrapStatus::endpoint_inside);
      ASSERT_NEAR(w.length, (to - from).norm(), 1e-14);
    }
  }
}

}  // namespace
}  // namespace sinew
