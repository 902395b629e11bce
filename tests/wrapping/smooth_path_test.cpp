// Ellipsoids and tori inside multi-obstacle sub-paths with spheres and cylinders: converged
// cold and along a warm-started motion, C¹ at every contact, and the length's gradient equal
// to the unit-tension forces at the ends and on each obstacle's body.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <vector>

#include "sinew/wrapping/surface_geodesic.hpp"
#include "sinew/wrapping/wrap_path.hpp"
#include "test_support.hpp"

namespace sinew {
namespace {

using test::unit_or_zero;

PlacedObstacle sphere(const Vec3& c, double r) {
  PlacedObstacle o;
  o.shape = ObstacleShape::sphere;
  o.radius = r;
  o.world_T_obstacle.translation = c;
  return o;
}

PlacedObstacle cylinder(const Vec3& c, const Mat3& rot, double r, double len, const Vec3& side) {
  PlacedObstacle o;
  o.shape = ObstacleShape::cylinder;
  o.radius = r;
  o.length = len;
  o.side = side;
  o.world_T_obstacle = {rot, c};
  return o;
}

PlacedObstacle ellipsoid(const Vec3& c, const Mat3& rot, const Vec3& radii) {
  PlacedObstacle o;
  o.shape = ObstacleShape::ellipsoid;
  o.radii = radii;
  o.world_T_obstacle = {rot, c};
  return o;
}

PlacedObstacle torus(const Vec3& c, const Mat3& rot, double ring, double tube) {
  PlacedObstacle o;
  o.shape = ObstacleShape::torus;
  o.ring_radius = ring;
  o.radius = tube;
  o.world_T_obstacle = {rot, c};
  return o;
}

struct Course {
  std::array<PlacedObstacle, 2> obs;
  Vec3 s, e;
};

// A string over an ellipsoid then a sphere, both bending it towards +y; and a string
// through a torus's hole (axis along x) then over a cylinder.
std::array<Course, 2> setups() {
  return {Course{{ellipsoid(Vec3(-0.1, 0.03, 0.0), rotation_z(0.4), Vec3(0.05, 0.035, 0.07)), sphere(Vec3(0.1, 0.03, 0.01), 0.04)},
                Vec3(-0.3, 0.0, 0.0), Vec3(0.3, 0.0, 0.02)},
          Course{{torus(Vec3(-0.1, 0.0, 0.0), rotation_y(1.5707963267948966), 0.05, 0.03),
                 cylinder(Vec3(0.1, 0.04, 0.0), rotation_x(0.3), 0.03, 0.3, Vec3(0, 1, 0))},
                Vec3(-0.3, 0.05, 0.01), Vec3(0.3, 0.0, 0.02)}};
}

double length_with(std::array<PlacedObstacle, 2> obs, std::array<WrapResult, 2> warm, const Vec3& s, const Vec3& e,
                   int moved, const Vec3& omega, const Vec3& v, double eps) {
  Transform& t = obs[moved].world_T_obstacle;
  const Mat3 r = Eigen::AngleAxisd(eps * omega.norm(), unit_or_zero(omega)).toRotationMatrix();
  t = {r * t.rotation, r * t.translation + eps * v};
  EXPECT_EQ(solve_subpath(s, e, obs, warm).status, PathStatus::converged);
  return subpath_length(s, e, obs, warm);
}

TEST(WrapSmoothPath, ConvergesWithSpheresAndCylinders) {
  for (const Course& su : setups()) {
    std::array<WrapResult, 2> res{};
    const SubpathSolve solve = solve_subpath(su.s, su.e, su.obs, res);
    ASSERT_EQ(solve.status, PathStatus::converged);
    for (const WrapResult& r : res) ASSERT_TRUE(r.wrapped());
    // C¹: each free segment arrives along the surface path's direction and leaves along it.
    std::vector<Vec3> p{su.s};
    for (int k = 0; k < 2; ++k) {
      std::vector<Vec3> pts;
      sample_wrap(su.obs[k], res[k], 2001, pts);
      for (Vec3& q : pts) q = su.obs[k].world_T_obstacle * q;
      p.insert(p.end(), {pts.front(), pts[1], pts[pts.size() - 2], pts.back()});
    }
    p.push_back(su.e);
    for (int k = 0; k < 2; ++k) {
      const Vec3 before = p[4 * k], entry = p[4 * k + 1], next = p[4 * k + 2], prev = p[4 * k + 3], exit = p[4 * k + 4];
      const Vec3 after = p[4 * k + 5];
      EXPECT_LT((unit_or_zero(entry - before) - unit_or_zero(next - entry)).norm(), 1e-3) << k;
      EXPECT_LT((unit_or_zero(after - exit) - unit_or_zero(exit - prev)).norm(), 1e-3) << k;
    }
    // Warm from the solution: one pass. Along a motion, warm agrees with cold.
    std::array<WrapResult, 2> warm = res;
    EXPECT_EQ(solve_subpath(su.s, su.e, su.obs, warm).sweeps, 1);
    SubpathJacobian jac;
    for (int step = 1; step <= 40; ++step) {
      const Vec3 s2 = su.s + Vec3(0.0, 0.02 * std::sin(0.05 * step), 0.01 * step / 40.0);
      const SubpathSolve w = solve_subpath(s2, su.e, su.obs, warm, jac);
      std::array<WrapResult, 2> fresh{};
      ASSERT_EQ(w.status, PathStatus::converged) << step;
      ASSERT_EQ(solve_subpath(s2, su.e, su.obs, fresh).status, PathStatus::converged) << step;
      EXPECT_NEAR(subpath_length(s2, su.e, su.obs, warm), subpath_length(s2, su.e, su.obs, fresh), 1e-11);
    }
  }
}

TEST(WrapSmoothPath, GradientEqualsUnitTensionForces) {
  for (const Course& su : setups()) {
    std::array<WrapResult, 2> res{};
    ASSERT_EQ(solve_subpath(su.s, su.e, su.obs, res).status, PathStatus::converged);
    std::vector<Vec3> p{su.s};
    for (int k = 0; k < 2; ++k)
      p.insert(p.end(), {su.obs[k].world_T_obstacle * res[k].entry, su.obs[k].world_T_obstacle * res[k].exit});
    p.push_back(su.e);
    constexpr double h = 1e-6;
    const Vec3 z = Vec3::Zero();
    for (int k = 0; k < 3; ++k) {
      const Vec3 d = Vec3::Unit(k) * h;
      const double gs = (length_with(su.obs, res, su.s + d, su.e, 0, z, z, 0) -
                         length_with(su.obs, res, su.s - d, su.e, 0, z, z, 0)) / (2 * h);
      const double ge = (length_with(su.obs, res, su.s, su.e + d, 0, z, z, 0) -
                         length_with(su.obs, res, su.s, su.e - d, 0, z, z, 0)) / (2 * h);
      EXPECT_NEAR(gs, -unit_or_zero(p[1] - su.s)[k], 1e-6);
      EXPECT_NEAR(ge, -unit_or_zero(p[4] - su.e)[k], 1e-6);
    }
    test::Rng rng;
    for (int m = 0; m < 2; ++m)
      for (int trial = 0; trial < 4; ++trial) {
        const Vec3 omega = rng.unit(), v = rng.unit();
        const double fd = (length_with(su.obs, res, su.s, su.e, m, omega, v, h) -
                           length_with(su.obs, res, su.s, su.e, m, omega, v, -h)) / (2 * h);
        const Vec3 entry = p[1 + 2 * m], exit = p[2 + 2 * m];
        const Vec3 f_entry = unit_or_zero(p[2 * m] - entry), f_exit = unit_or_zero(p[3 + 2 * m] - exit);
        const double power = f_entry.dot(v + omega.cross(entry)) + f_exit.dot(v + omega.cross(exit));
        EXPECT_NEAR(fd, -power, 1e-6) << m;
      }
  }
}

}  // namespace
}  // namespace sinew
