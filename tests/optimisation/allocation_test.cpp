// The hot path allocates nothing after construction: Σ a² solves (warm and cold), an
// infeasible request, and the feasible ranges. Eigen allocates with malloc, not operator new,
// so malloc itself is interposed (glibc exports __libc_malloc for exactly this).
#include <gtest/gtest.h>

#include <cstddef>
#include <random>

#include "reference_solvers.hpp"
#include "sinew/optimisation/activation_solver.hpp"
#include "sinew/evaluate.hpp"
#include "sinew/model/load_model.hpp"
#include "sinew/optimisation/feasible_range.hpp"
#include "sinew/optimisation/static_optimisation.hpp"

#ifndef __SANITIZE_ADDRESS__
namespace {
bool counting = false;
long allocations = 0;
}  // namespace
extern "C" {
void* __libc_malloc(std::size_t);
void* __libc_calloc(std::size_t, std::size_t);
void* __libc_realloc(void*, std::size_t);
void* malloc(std::size_t size) {
  if (counting) ++allocations;
  return __libc_malloc(size);
}
void* calloc(std::size_t n, std::size_t size) {
  if (counting) ++allocations;
  return __libc_calloc(n, size);
}
void* realloc(void* p, std::size_t size) {
  if (counting) ++allocations;
  return __libc_realloc(p, size);
}
}
#endif

namespace sinew {
namespace {

void benchmark_guard(const ActivationSolution& s) { EXPECT_EQ(s.status, SolveStatus::optimal); }

TEST(Allocation, HotPathAllocatesNothing) {
#ifdef __SANITIZE_ADDRESS__
  GTEST_SKIP() << "ASan owns malloc; the count is taken in the plain build";
#else
  constexpr int axes = 7, muscles = 35;
  std::mt19937 rng(11);
  const test::RandomProblem r = test::random_feasible(rng, axes, muscles);
  std::vector<ActivationProblem> frames;
  for (int f = 0; f < 50; ++f) frames.push_back(test::make_problem(r.A, r.tau * (0.9 + 0.002 * f)));
  ActivationProblem infeasible = test::make_problem(r.A, 40.0 * r.tau);
  ActivationProblem power = frames[0];
  power.cost = Cost::sum_power;
  power.exponent = 3.0;
  ActivationSolver solver(axes, muscles);
  FeasibleRanges ranges(axes, muscles);
  solver.solve(frames[0]);
  ranges.compute(r.A, r.tau);

  counting = true;
  allocations = 0;
  for (const ActivationProblem& p : frames) {
    const ActivationSolution& s = solver.solve(p);
    ranges.compute(p.torque_per_activation, p.torques);
    benchmark_guard(s);
  }
  const long warm = allocations;
  solver.reset_warm_start();
  solver.solve(frames[3]);
  const long cold = allocations - warm;
  const SolveStatus infeasible_status = solver.solve(infeasible).status;
  const long after_infeasible = allocations - warm - cold;
  solver.solve(power);
  const long after_power = allocations - warm - cold - after_infeasible;
  counting = false;

  EXPECT_EQ(warm, 0) << "warm solves + feasible ranges";
  EXPECT_EQ(cold, 0) << "cold solve";
  EXPECT_EQ(infeasible_status, SolveStatus::infeasible);
  EXPECT_EQ(after_infeasible, 0) << "infeasible request";
  EXPECT_EQ(after_power, 0) << "Σ a³";
  // The counter must be able to fail: an Eigen temporary is counted.
  counting = true;
  allocations = 0;
  const Eigen::VectorXd temporary = r.A.transpose() * r.tau;
  counting = false;
  EXPECT_GT(allocations, 0);
#endif
}

TEST(Allocation, GirdleSolveAllocatesNothing) {
  // The whole static optimisation of a hand load with the girdle in equilibrium, the conoid
  // ligament held and stability on: filling the rows, the eliminated supports, the solve and the
  // support forces, warm, at a second posture.
#ifdef __SANITIZE_ADDRESS__
  GTEST_SKIP() << "ASan owns malloc; the count is taken in the plain build";
#else
  const Model model = load_default_model();
  Data data = make_data(model);
  evaluate(model, data);
  StaticOptimisationSettings settings;
  settings.conoid = true;
  StaticOptimisation so = make_static_optimisation(model, data, settings);
  ASSERT_TRUE(so.girdle && so.girdle_equilibrium->conoid);
  HandLoad hand;
  hand.force = Vec3(0.0, -23.5, 0.0);
  Eigen::VectorXd tau(static_cast<Eigen::Index>(model.coordinates.size()));
  static_torques(model, data, hand, true, tau);
  ASSERT_EQ(solve_static_optimisation(model, data, tau, hand, true, so).status, SolveStatus::optimal);
  data.q[model.coordinate_index("GH.z")] = 0.3;
  evaluate(model, data);
  static_torques(model, data, hand, true, tau);
  counting = true;
  allocations = 0;
  const ActivationSolution& s = solve_static_optimisation(model, data, tau, hand, true, so);
  const ThoraxContact* contact = thorax_contact(so, s);
  counting = false;
  EXPECT_EQ(s.status, SolveStatus::optimal);
  EXPECT_NE(contact, nullptr);
  EXPECT_EQ(allocations, 0);
#endif
}

}  // namespace
}  // namespace sinew
