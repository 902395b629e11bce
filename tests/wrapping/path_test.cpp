// Several obstacles in order: converged in one call (cold and warm), first-order optimal
// (C¹ path, geodesic on each surface), gradient = unit-tension forces, including the forces
// on an obstacle's body under its rigid motions.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <vector>

#include "sinew/wrapping/wrap_path.hpp"
#include "test_support.hpp"

namespace sinew {
namespace {

using test::unit_or_zero;

PlacedObstacle sphere(const Vec3& centre, double r) {
  PlacedObstacle o;
  o.shape = ObstacleShape::sphere;
  o.radius = r;
  o.world_T_obstacle.translation = centre;
  return o;
}

PlacedObstacle cylinder(const Vec3& centre, const Mat3& rot, double r, double len, const Vec3& side = Vec3::Zero()) {
  PlacedObstacle o;
  o.shape = ObstacleShape::cylinder;
  o.radius = r;
  o.length = len;
  o.side = side;
  o.world_T_obstacle = {rot, centre};
  return o;
}

// The seed's three-obstacle set (§5.4): cylinders of radius 5 (length 25) and 8 (length 18)
// and a sphere of radius 8, in cm; placed here (in m) so the line wraps all three. Cylinders
// carry a side, as in a model: with none, a path over several of them can have two
// stationary solutions (round either side) and the iteration may hop between them.
std::array<PlacedObstacle, 3> seed_three() {
  return {cylinder(Vec3(-0.20, 0.02, 0.0), rotation_x(0.3), 0.05, 0.25, Vec3(0, -1, 0)),
          cylinder(Vec3(0.0, -0.07, 0.0), rotation_y(0.4), 0.08, 0.18, Vec3(0, 1, 0)),
          sphere(Vec3(0.20, 0.04, 0.02), 0.08)};
}

std::array<PlacedObstacle, 3> sphere_cylinder_sphere() {
  // A string over three pegs: all bend it the same way (+y), so the path is unique.
  return {sphere(Vec3(-0.15, 0.02, 0.0), 0.04), cylinder(Vec3(0.0, 0.04, 0.0), rotation_x(0.5), 0.05, 0.3, Vec3(0, 1, 0)),
          sphere(Vec3(0.15, 0.02, 0.01), 0.04)};
}

// World points of the solved path in order (start, entry/exit of each wrapped obstacle, end).
std::vector<Vec3> path_points(const Vec3& s, const Vec3& e, std::span<const PlacedObstacle> obs,
                              std::span<const WrapResult> res) {
  std::vector<Vec3> p{s};
  for (std::size_t k = 0; k < obs.size(); ++k)
    if (res[k].wrapped()) {
      p.push_back(obs[k].world_T_obstacle * res[k].entry);
      p.push_back(obs[k].world_T_obstacle * res[k].exit);
    }
  p.push_back(e);
  return p;
}

// Is p (obstacle frame) on a cylinder's rim? Then its unit tangent (world), else zero.
Vec3 rim_tangent(const PlacedObstacle& ob, const Vec3& p) {
  if (ob.shape != ObstacleShape::cylinder || std::abs(std::hypot(p.x(), p.y()) - ob.radius) > 1e-12 ||
      std::abs(std::abs(p.z()) - 0.5 * ob.length) > 1e-12)
    return Vec3::Zero();
  return ob.world_T_obstacle.rotation * Vec3(-p.y(), p.x(), 0).normalized();
}

// First-order optimality of a frictionless string: each free segment arrives along the
// surface geodesic's direction at the entry and leaves along it at the exit; at a contact on a
// cylinder's rim the path may kink over the edge, with equal components along the rim's
// tangent on both sides (docs/wrapping.md, End rule).
void expect_c1(const Vec3& s, const Vec3& e, std::span<const PlacedObstacle> obs, std::span<const WrapResult> res) {
  Vec3 before = s;
  for (std::size_t k = 0; k < obs.size(); ++k) {
    if (!res[k].wrapped()) continue;
    const Mat3& rot = obs[k].world_T_obstacle.rotation;
    const Vec3 entry = obs[k].world_T_obstacle * res[k].entry, exit = obs[k].world_T_obstacle * res[k].exit;
    constexpr double dt = 1e-7;
    const Vec3 t0 = unit_or_zero(rot * (wrap_point_at(res[k], dt) - wrap_point_at(res[k], 0.0)));
    const Vec3 t1 = unit_or_zero(rot * (wrap_point_at(res[k], 1.0) - wrap_point_at(res[k], 1.0 - dt)));
    const Vec3 after = [&] {
      for (std::size_t j = k + 1; j < obs.size(); ++j)
        if (res[j].wrapped()) return Vec3(obs[j].world_T_obstacle * res[j].entry);
      return e;
    }();
    const Vec3 in = unit_or_zero(entry - before), out = unit_or_zero(after - exit);
    const bool surface = res[k].surface_length > 0.0;
    const Vec3 rim_in = rim_tangent(obs[k], res[k].entry), rim_out = rim_tangent(obs[k], res[k].exit);
    if (rim_in.squaredNorm() > 0.0) EXPECT_LT(std::abs((in - (surface ? t0 : out)).dot(rim_in)), 1e-5) << k;
    else EXPECT_LT((in - t0).norm(), 1e-5) << k;
    if (rim_out.squaredNorm() > 0.0) EXPECT_LT(std::abs(((surface ? t1 : in) - out).dot(rim_out)), 1e-5) << k;
    else EXPECT_LT((out - t1).norm(), 1e-5) << k;
    before = exit;
  }
}

void check_set(std::span<const PlacedObstacle> obs, const Vec3& s, const Vec3& e) {
  std::array<WrapResult, 3> cold{};
  const SubpathSolve solve = solve_subpath(s, e, obs, cold);
  ASSERT_EQ(solve.status, PathStatus::converged);
  for (const WrapResult& r : cold) ASSERT_TRUE(r.wrapped());
  expect_c1(s, e, obs, cold);
  const double length = subpath_length(s, e, obs, cold);
  EXPECT_GT(length, (e - s).norm());
  // Warm from the solution: converged in one sweep, same path.
  std::array<WrapResult, 3> warm = cold;
  const SubpathSolve again = solve_subpath(s, e, obs, warm);
  EXPECT_EQ(again.sweeps, 1);
  EXPECT_NEAR(subpath_length(s, e, obs, warm), length, 1e-14);
  // Along a smooth motion, warm-started each step, agree with a cold solve each step.
  for (int step = 1; step <= 50; ++step) {
    const Vec3 s2 = s + Vec3(0.0, 0.02 * std::sin(0.05 * step), 0.01 * step / 50.0);
    const SubpathSolve w = solve_subpath(s2, e, obs, warm);
    std::array<WrapResult, 3> fresh{};
    const SubpathSolve c = solve_subpath(s2, e, obs, fresh);
    ASSERT_EQ(w.status, PathStatus::converged);
    ASSERT_EQ(c.status, PathStatus::converged);
    EXPECT_LE(w.sweeps, c.sweeps);
    EXPECT_NEAR(subpath_length(s2, e, obs, warm), subpath_length(s2, e, obs, fresh), 1e-12);
    for (int k = 0; k < 3; ++k) EXPECT_LT((warm[k].entry - fresh[k].entry).norm(), 1e-8);
  }
}

TEST(WrapPath, SphereCylinderSphereConverges) {
  check_set(sphere_cylinder_sphere(), Vec3(-0.3, 0.0, 0.0), Vec3(0.3, 0.0, 0.02));
}

TEST(WrapPath, SeedThreeObstaclesConverge) {
  check_set(seed_three(), Vec3(-0.35, 0.0, 0.05), Vec3(0.40, 0.0, -0.03));
}

// L as a function of the start, the end, and a rigid motion (ω, v)·ε of obstacle `moved`.
double length_with(std::array<PlacedObstacle, 3> obs, std::array<WrapResult, 3> warm, const Vec3& s, const Vec3& e,
                   int moved, const Vec3& omega, const Vec3& v, double eps) {
  Transform& t = obs[moved].world_T_obstacle;
  const Mat3 r = Eigen::AngleAxisd(eps * omega.norm(), unit_or_zero(omega)).toRotationMatrix();
  t = {r * t.rotation, r * t.translation + eps * v};  // rotation about the world origin, then shift
  EXPECT_EQ(solve_subpath(s, e, obs, warm).status, PathStatus::converged);
  return subpath_length(s, e, obs, warm);
}

TEST(WrapPath, GradientEqualsUnitTensionForces) {
  for (const auto& [obs, s, e] : {std::tuple{sphere_cylinder_sphere(), Vec3(-0.3, 0.0, 0.0), Vec3(0.3, 0.0, 0.02)},
                                  std::tuple{seed_three(), Vec3(-0.35, 0.0, 0.05), Vec3(0.40, 0.0, -0.03)}}) {
    std::array<WrapResult, 3> res{};
    ASSERT_EQ(solve_subpath(s, e, obs, res).status, PathStatus::converged);
    const std::vector<Vec3> p = path_points(s, e, obs, res);
    ASSERT_EQ(p.size(), 8u);
    constexpr double h = 1e-6;
    for (int k = 0; k < 3; ++k) {
      const Vec3 d = Vec3::Unit(k) * h;
      const Vec3 z = Vec3::Zero();
      const double gs = (length_with(obs, res, s + d, e, 0, z, z, 0) - length_with(obs, res, s - d, e, 0, z, z, 0)) / (2 * h);
      const double ge = (length_with(obs, res, s, e + d, 0, z, z, 0) - length_with(obs, res, s, e - d, 0, z, z, 0)) / (2 * h);
      EXPECT_NEAR(gs, -unit_or_zero(p[1] - s)[k], 1e-7);  // the origin is pulled to the first contact
      EXPECT_NEAR(ge, -unit_or_zero(p[6] - e)[k], 1e-7);
    }
    // Each obstacle's body gets the tension at its entry (towards the previous point) and exit
    // (towards the next): minus their virtual power under a rigid motion is dL/dε.
    test::Rng rng;
    for (int m = 0; m < 3; ++m)
      for (int trial = 0; trial < 4; ++trial) {
        const Vec3 omega = rng.unit(), v = rng.unit();
        const double fd = (length_with(obs, res, s, e, m, omega, v, h) - length_with(obs, res, s, e, m, omega, v, -h)) / (2 * h);
        const Vec3 entry = p[1 + 2 * m], exit = p[2 + 2 * m];
        const Vec3 f_entry = unit_or_zero(p[2 * m] - entry), f_exit = unit_or_zero(p[3 + 2 * m] - exit);
        const double power = f_entry.dot(v + omega.cross(entry)) + f_exit.dot(v + omega.cross(exit));
        EXPECT_NEAR(fd, -power, 1e-7) << m;
      }
  }
}

TEST(WrapPath, RandomThreeObstaclePathsConverge) {
  test::Rng rng;
  int wrapped_all = 0, not_converged = 0, relaxed = 0, relaxed_gradients = 0;
  const int cases = test::kRandomCases / 50;
  for (int n = 0; n < cases; ++n) {
    std::array<PlacedObstacle, 3> obs;
    for (int k = 0; k < 3; ++k) {
      const Vec3 c(-0.2 + 0.2 * k, rng.uniform(-0.05, 0.05), rng.uniform(-0.03, 0.03));
      const double r = rng.uniform(0.02, 0.06);
      const Mat3 rot = Eigen::AngleAxisd(rng.uniform(0, 3.2), rng.unit()).toRotationMatrix();
      const double a = rng.uniform(-3.2, 3.2);
      obs[k] = rng.uniform(0, 1) < 0.5 ? sphere(c, r)
                                       : cylinder(c, rot, r, rng.uniform(0.1, 0.4), Vec3(std::cos(a), std::sin(a), 0));
    }
    const Vec3 s(-0.4, rng.uniform(-0.1, 0.1), rng.uniform(-0.1, 0.1));
    const Vec3 e(0.4, rng.uniform(-0.1, 0.1), rng.uniform(-0.1, 0.1));
    std::array<WrapResult, 3> res{};
    const SubpathSolve solve = solve_subpath(s, e, obs, res);
    if (solve.status == PathStatus::not_converged) { ++not_converged; continue; }
    // A path with side rules set aside is held to the same checks: finite, continuously
    // turning where its contacts are clean, and no free segment entering an obstacle.
    relaxed += solve.status == PathStatus::side_rules_relaxed;
    if (solve.status == PathStatus::side_rules_relaxed) {
      // Still the shortest path over its touched set: the length's gradient by the start
      // point is the unit pull of the first free segment, by central differences where the
      // perturbed solves keep the status and the touched set.
      Vec3 first = e;
      for (int k = 0; k < 3; ++k)
        if (res[k].wrapped()) {
          first = obs[k].world_T_obstacle * res[k].entry;
          break;
        }
      const Vec3 pull = unit_or_zero(s - first);
      constexpr double h = 1e-6;
      for (int i = 0; i < 3; ++i) {
        std::array<WrapResult, 3> plus{}, minus{};
        const Vec3 dh = Vec3::Unit(i) * h;
        if (solve_subpath(s + dh, e, obs, plus).status != solve.status ||
            solve_subpath(s - dh, e, obs, minus).status != solve.status)
          continue;
        bool same = true;
        for (int k = 0; k < 3; ++k) same = same && plus[k].wrapped() == res[k].wrapped() && minus[k].wrapped() == res[k].wrapped();
        if (!same) continue;
        const double fd = (subpath_length(s + dh, e, obs, plus) - subpath_length(s - dh, e, obs, minus)) / (2 * h);
        EXPECT_NEAR(fd, pull[i], 1e-6) << n << " " << i;
        ++relaxed_gradients;
      }
    }
    bool all = true, clean = true;
    for (const WrapResult& r : res) {
      all = all && r.wrapped();
      clean = clean && (r.status == WrapStatus::wrapped || r.status == WrapStatus::straight);
    }
    wrapped_all += all;
    const double length = subpath_length(s, e, obs, res);
    ASSERT_TRUE(std::isfinite(length));
    ASSERT_GE(length, (e - s).norm() - 1e-12);
    if (clean) expect_c1(s, e, obs, res);
    // No free segment enters an obstacle it passes (those between its two ends in order).
    std::vector<Vec3> p{s};
    std::vector<int> owner{-1};
    for (int k = 0; k < 3; ++k)
      if (res[k].wrapped()) {
        p.insert(p.end(), {obs[k].world_T_obstacle * res[k].entry, obs[k].world_T_obstacle * res[k].exit});
        owner.insert(owner.end(), {k, k});
      }
    p.push_back(e);
    owner.push_back(3);
    for (std::size_t j = 0; j + 1 < p.size(); j += 2)  // free segments: start→entry, exit→entry, exit→end
      for (int k = owner[j] + 1; k <= std::min(owner[j + 1], 2); ++k) {
        if (!clean) continue;
        const Transform back = obs[k].world_T_obstacle.inverse();
        const Vec3 a = back * p[j], b = back * p[j + 1];
        const double clearance = obs[k].shape == ObstacleShape::sphere
                                     ? test::segment_distance_to_origin(a, b)
                                     : test::segment_axis_distance_within(a, b, 0.5 * obs[k].length);
        ASSERT_GE(clearance, obs[k].radius - 1e-9) << n << " " << k;
      }
  }
  // Random sides force wraps against the natural side; in some of those combinations no
  // touched set is consistent under the side and end rules: 91 of the 2000 cases here (4.6%;
  // 67 before cylinder contacts could cross a rim, whose paths switch between stationary
  // paths over it). Of those, the set search now returns the shortest set that holds with
  // the rules of obstacles passed on their wrong side set aside (side_rules_relaxed) in RELAXED
  // cases, leaving NOT_CONVERGED (printed below) reported, never returned as converged.
  std::printf("%d cases: %d side_rules_relaxed (%d gradients checked), %d not_converged\n", cases, relaxed,
              relaxed_gradients, not_converged);
  EXPECT_GT(relaxed, 0);
  EXPECT_GT(relaxed_gradients, relaxed);
  EXPECT_LE(not_converged, cases / 20);
  EXPECT_GT(wrapped_all, cases / 20);
}

}  // namespace
}  // namespace sinew
