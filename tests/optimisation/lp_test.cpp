// Feasible ranges (strength envelope) and the min/max criterion against CLP.
#include <gtest/gtest.h>

#include <random>

#include "reference_solvers.hpp"
#include "sinew/optimisation/activation_solver.hpp"
#include "sinew/optimisation/feasible_range.hpp"

namespace sinew {
namespace {

constexpr int axes = 7, muscles = 35;
constexpr double clp_tolerance = 1e-6;  // relative to 1 + |value|, N·m

TEST(FeasibleRanges, SingleAxisIsTheSumOfEachSign) {
  Eigen::MatrixXd A(1, 4);
  A << 2, -1, 3, -0.5;
  FeasibleRanges ranges(1, 4);
  const auto& r = ranges.compute(A, Eigen::VectorXd::Zero(1));
  ASSERT_EQ(r[0].status, RangeStatus::ok);
  EXPECT_NEAR(r[0].max, 5.0, 1e-12);
  EXPECT_NEAR(r[0].min, -1.5, 1e-12);
}

TEST(FeasibleRanges, AgreeWithClp) {
  std::mt19937 rng(7);
  FeasibleRanges ranges(axes, muscles);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(muscles), one = Eigen::VectorXd::Ones(muscles);
  for (int k = 0; k < 30; ++k) {
    const test::RandomProblem p = test::random_feasible(rng, axes, muscles);
    const auto& r = ranges.compute(p.A, p.tau);
    for (int j = 0; j < axes; ++j) {
      ASSERT_EQ(r[j].status, RangeStatus::ok);
      Eigen::VectorXd lo = p.tau, hi = p.tau, x;
      lo[j] = -1e30;
      hi[j] = 1e30;
      double f_max = 0.0, f_min = 0.0;
      ASSERT_EQ(test::clp_solve(p.A, lo, hi, -p.A.row(j).transpose(), zero, one, x, f_max),
                test::ClpResult::optimal);
      ASSERT_EQ(test::clp_solve(p.A, lo, hi, p.A.row(j).transpose(), zero, one, x, f_min),
                test::ClpResult::optimal);
      EXPECT_NEAR(r[j].max, -f_max, clp_tolerance * (1.0 + std::abs(f_max))) << k << " " << j;
      EXPECT_NEAR(r[j].min, f_min, clp_tolerance * (1.0 + std::abs(f_min))) << k << " " << j;
      EXPECT_LE(r[j].min, p.tau[j] + 1e-9);  // the request itself is feasible
      EXPECT_GE(r[j].max, p.tau[j] - 1e-9);
    }
  }
}

TEST(FeasibleRanges, WithInequalitiesAgreeWithClp) {
  // G a <= g rows that the request's own activations meet (so the request stays feasible), and
  // that cut the box: the ranges shrink, and equal CLP's with the rows as row bounds.
  std::mt19937 rng(9);
  constexpr int rows = 4;
  std::normal_distribution<double> n(0.0, 1.0);
  FeasibleRanges ranges(axes, muscles, rows), plain(axes, muscles);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(muscles), one = Eigen::VectorXd::Ones(muscles);
  int narrower = 0;
  for (int k = 0; k < 20; ++k) {
    const test::RandomProblem p = test::random_feasible(rng, axes, muscles);
    // The request's activations: the least-squares ones in the box, by IPOPT.
    Eigen::VectorXd a0;
    ASSERT_TRUE(test::ipopt_least_squares(p.A, p.tau, one, a0));
    ActivationProblem problem = test::make_problem(p.A, p.tau);
    problem.inequality_matrix.resize(rows, muscles);
    problem.inequality_bounds.resize(rows);
    for (int r = 0; r < rows; ++r) {
      for (int i = 0; i < muscles; ++i) problem.inequality_matrix(r, i) = n(rng);
      problem.inequality_bounds[r] = problem.inequality_matrix.row(r).dot(a0) + 0.1;  // a0 inside by 0.1
    }
    const auto& r = ranges.compute(problem);
    const auto& q = plain.compute(p.A, p.tau);
    Eigen::MatrixXd E(axes + rows, muscles);
    E << p.A, problem.inequality_matrix;
    for (int j = 0; j < axes; ++j) {
      ASSERT_EQ(r[j].status, RangeStatus::ok) << k << " " << j;
      Eigen::VectorXd lo(axes + rows), hi(axes + rows), x;
      lo << p.tau, Eigen::VectorXd::Constant(rows, -1e30);
      hi << p.tau, problem.inequality_bounds;
      lo[j] = -1e30;
      hi[j] = 1e30;
      double f_max = 0.0, f_min = 0.0;
      ASSERT_EQ(test::clp_solve(E, lo, hi, -p.A.row(j).transpose(), zero, one, x, f_max), test::ClpResult::optimal);
      ASSERT_EQ(test::clp_solve(E, lo, hi, p.A.row(j).transpose(), zero, one, x, f_min), test::ClpResult::optimal);
      EXPECT_NEAR(r[j].max, -f_max, clp_tolerance * (1.0 + std::abs(f_max))) << k << " " << j;
      EXPECT_NEAR(r[j].min, f_min, clp_tolerance * (1.0 + std::abs(f_min))) << k << " " << j;
      EXPECT_LE(r[j].max, q[j].max + 1e-9);  // the rows only take away
      EXPECT_GE(r[j].min, q[j].min - 1e-9);
      narrower += r[j].max < q[j].max - 1e-6 || r[j].min > q[j].min + 1e-6;
    }
  }
  EXPECT_GT(narrower, 10);  // the rows bind on these draws
}

TEST(FeasibleRanges, ReportOtherAxesInfeasible) {
  std::mt19937 rng(8);
  const test::RandomProblem p = test::random_feasible(rng, 3, 10);
  Eigen::VectorXd tau = p.tau;
  tau[0] = 1e3;  // far beyond any muscle: every other axis's range is undefined
  FeasibleRanges ranges(3, 10);
  const auto& r = ranges.compute(p.A, tau);
  EXPECT_EQ(r[0].status, RangeStatus::ok);  // axes 1 and 2 alone are still met
  EXPECT_EQ(r[1].status, RangeStatus::others_infeasible);
  EXPECT_EQ(r[2].status, RangeStatus::others_infeasible);
}

TEST(MinMax, EqualSharesOnOneAxis) {
  // a1 + 2 a2 + 3 a3 = 3 with the largest a least: all equal, 6 t = 3.
  Eigen::MatrixXd A(1, 3);
  A << 1, 2, 3;
  ActivationProblem p = test::make_problem(A, Eigen::VectorXd::Constant(1, 3.0));
  p.cost = Cost::min_max;
  ActivationSolver solver(1, 3);
  const ActivationSolution& s = solver.solve(p);
  ASSERT_EQ(s.status, SolveStatus::optimal);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(s.activations[i], 0.5, 1e-8);
  EXPECT_NEAR(s.objective, 0.5, 1e-8);
}

TEST(MinMax, AgreesWithClp) {
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> weight(0.5, 2.0);
  ActivationSolver solver(axes, muscles);
  const int n = muscles;
  for (int k = 0; k < 30; ++k) {
    const test::RandomProblem r = test::random_feasible(rng, axes, muscles);
    ActivationProblem p = test::make_problem(r.A, r.tau);
    p.cost = Cost::min_max;
    if (k % 2) {
      p.weights.resize(n);
      for (int i = 0; i < n; ++i) p.weights[i] = weight(rng);
    }
    const ActivationSolution& s = solver.solve(p);
    ASSERT_EQ(s.status, SolveStatus::optimal) << k;
    // CLP: min t s.t. A a = τ, w_i a_i - t <= 0; columns a, t.
    Eigen::MatrixXd E = Eigen::MatrixXd::Zero(axes + n, n + 1);
    E.topLeftCorner(axes, n) = r.A;
    Eigen::VectorXd lo(axes + n), hi(axes + n), c = Eigen::VectorXd::Zero(n + 1);
    lo << r.tau, Eigen::VectorXd::Constant(n, -1e30);
    hi << r.tau, Eigen::VectorXd::Zero(n);
    for (int i = 0; i < n; ++i) {
      E(axes + i, i) = p.weights.size() ? p.weights[i] : 1.0;
      E(axes + i, n) = -1.0;
    }
    c[n] = 1.0;
    Eigen::VectorXd x;
    double t = 0.0;
    Eigen::VectorXd col_upper = Eigen::VectorXd::Ones(n + 1);
    col_upper[n] = 2.0;  // t <= max w
    ASSERT_EQ(test::clp_solve(E, lo, hi, c, Eigen::VectorXd::Zero(n + 1), col_upper, x, t),
              test::ClpResult::optimal);
    EXPECT_NEAR(s.objective, t, clp_tolerance) << k;
    EXPECT_LT((r.A * s.activations - r.tau).lpNorm<Eigen::Infinity>(), 1e-9);
    EXPECT_GE(s.activations.minCoeff(), 0.0);
  }
}

}  // namespace
}  // namespace sinew
