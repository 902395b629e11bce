// Wrapping kernels and a converged three-obstacle path, warm-started along a smooth motion.
#include <benchmark/benchmark.h>

#include <array>
#include <cmath>

#include "sinew/wrapping/wrap_path.hpp"

namespace sinew {
namespace {

// The endpoint circles slowly, so every call is a new (wrapping) configuration.
Vec3 moving(const Vec3& base, int k, double amplitude) {
  const double a = 0.001 * (k % 6283);
  return base + amplitude * Vec3(std::cos(a), std::sin(a), 0.5 * std::sin(2 * a));
}

void BM_WrapSphere(benchmark::State& state) {
  int k = 0;
  const Vec3 i(-0.12, 0.005, 0.0);
  for (auto _ : state) {
    const WrapResult w = wrap_sphere(moving(Vec3(0.15, 0.0, 0.0), k++, 0.01), i, 0.1);
    benchmark::DoNotOptimize(w);
  }
}
BENCHMARK(BM_WrapSphere);

void BM_WrapCylinder(benchmark::State& state, double length) {
  int k = 0;
  const Vec3 i(-0.25, 0.0, 0.05);
  for (auto _ : state) {
    const WrapResult w = wrap_cylinder(moving(Vec3(0.25, 0.0, -0.25), k++, 0.01), i, 0.1, length, Vec3(0, 1, 0));
    benchmark::DoNotOptimize(w);
  }
}
// Length 0.25: the contact runs past the lower end part of the time, and the path crosses its
// rim; length 1: the same line stays on the mantle.
BENCHMARK_CAPTURE(BM_WrapCylinder, over_rim, 0.25);
BENCHMARK_CAPTURE(BM_WrapCylinder, mantle, 1.0);

// Ellipsoid of the humeral head's size (semi-axes 2.4, 2.0, 2.8 cm), the line sliding over
// it. Cold: every call starts from the planar guesses; warm: from the previous call's result
// (as along a motion).
void BM_WrapEllipsoid(benchmark::State& state) {
  const bool warm = state.range(0) != 0;
  int k = 0;
  const Vec3 radii(0.024, 0.020, 0.028), i(-0.06, 0.004, 0.01);
  WrapResult w = wrap_ellipsoid(moving(Vec3(0.07, 0.0, 0.0), 0, 0.004), i, radii, Vec3::Zero());
  for (auto _ : state) {
    w = wrap_ellipsoid(moving(Vec3(0.07, 0.0, 0.0), k++, 0.004), i, radii, Vec3::Zero(), warm ? &w : nullptr);
    benchmark::DoNotOptimize(w);
  }
}
BENCHMARK(BM_WrapEllipsoid)->Arg(0)->Arg(1)->ArgName("warm");

// MoBL-ARMS's Delt3 torus (outer 6 cm, inner 4 cm) with the line through its hole.
void BM_WrapTorus(benchmark::State& state) {
  const bool warm = state.range(0) != 0;
  int k = 0;
  const Vec3 i(0.05, 0.005, -0.08);
  WrapResult w = wrap_torus(moving(Vec3(0.0, 0.0, 0.08), 0, 0.005), i, 0.06, 0.04, Vec3::Zero());
  for (auto _ : state) {
    w = wrap_torus(moving(Vec3(0.0, 0.0, 0.08), k++, 0.005), i, 0.06, 0.04, Vec3::Zero(), warm ? &w : nullptr);
    benchmark::DoNotOptimize(w);
  }
}
BENCHMARK(BM_WrapTorus)->Arg(0)->Arg(1)->ArgName("warm");

PlacedObstacle placed(ObstacleShape shape, const Vec3& c, const Mat3& rot, double r, double len, const Vec3& side) {
  return {shape, r, len, side, Transform{rot, c}};
}

// The seed's three-obstacle set (cylinders r 5 / len 25 and r 8 / len 18, sphere r 8, cm),
// converged to kTangentTolerance each call, warm-started from the previous call.
void BM_ThreeObstaclesWarm(benchmark::State& state) {
  const std::array<PlacedObstacle, 3> obs = {
      placed(ObstacleShape::cylinder, Vec3(-0.20, 0.02, 0.0), rotation_x(0.3), 0.05, 0.25, Vec3(0, -1, 0)),
      placed(ObstacleShape::cylinder, Vec3(0.0, -0.07, 0.0), rotation_y(0.4), 0.08, 0.18, Vec3(0, 1, 0)),
      placed(ObstacleShape::sphere, Vec3(0.20, 0.04, 0.02), Mat3::Identity(), 0.08, 0.0, Vec3::Zero())};
  const Vec3 s(-0.35, 0.0, 0.05), e(0.40, 0.0, -0.03);
  std::array<WrapResult, 3> res{};
  SubpathJacobian jacobian;
  solve_subpath(s, e, obs, res, jacobian);
  int k = 0;
  long sweeps = 0, failures = 0;
  for (auto _ : state) {
    const SubpathSolve solve = solve_subpath(moving(s, k++, 0.01), e, obs, res, jacobian);
    sweeps += solve.sweeps;
    failures += solve.status == PathStatus::not_converged;
    benchmark::DoNotOptimize(res);
  }
  state.counters["sweeps"] = benchmark::Counter(static_cast<double>(sweeps), benchmark::Counter::kAvgIterations);
  state.counters["not_converged"] = static_cast<double>(failures);
}
BENCHMARK(BM_ThreeObstaclesWarm);

}  // namespace
}  // namespace sinew
