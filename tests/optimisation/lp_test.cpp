// Feasible ranges (strength envelope) and the min/max criterion against CLP.
#include <gtest/gtest.h>

#include <random>

#include "reference_solvers.hpp"
#include "sinew/evaluate.hpp"
#include "sinew/model/load_model.hpp"
#include "sinew/optimisation/posture_solve.hpp"
#include "sinew/optimisation/activation_solver.hpp"
#include "sinew/optimisation/dense_lp.hpp"
#include "sinew/optimisation/feasible_range.hpp"

namespace sinew {
namespace {

constexpr int axes = 7, muscles = 35;
constexpr double clp_tolerance = 1e-6;  // relative to 1 + |value|, N·m

// CLP's range of axis j: max and min of (A a)_j with the other axes held at τ, G a <= g and
// 0 <= a <= 1, with E = [A; G] and the rows as row bounds.
struct ClpRange {
  double max = 0.0, min = 0.0;
};
ClpRange clp_range(const Eigen::MatrixXd& E, const Eigen::VectorXd& tau, const Eigen::VectorXd& g, Eigen::Index j) {
  const Eigen::Index m = tau.size(), k = g.size(), n = E.cols();
  Eigen::VectorXd lo(m + k), hi(m + k), x;
  lo << tau, Eigen::VectorXd::Constant(k, -1e30);
  hi << tau, g;
  lo[j] = -1e30;
  hi[j] = 1e30;
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(n), one = Eigen::VectorXd::Ones(n);
  const Eigen::VectorXd row = E.row(j).transpose();
  double f_max = 0.0, f_min = 0.0;
  EXPECT_EQ(test::clp_solve(E, lo, hi, -row, zero, one, x, f_max), test::ClpResult::optimal);
  EXPECT_EQ(test::clp_solve(E, lo, hi, row, zero, one, x, f_min), test::ClpResult::optimal);
  return {-f_max, f_min};
}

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
  for (int k = 0; k < 30; ++k) {
    const test::RandomProblem p = test::random_feasible(rng, axes, muscles);
    const auto& r = ranges.compute(p.A, p.tau);
    for (int j = 0; j < axes; ++j) {
      ASSERT_EQ(r[j].status, RangeStatus::ok);
      const ClpRange clp = clp_range(p.A, p.tau, Eigen::VectorXd(), j);
      EXPECT_NEAR(r[j].max, clp.max, clp_tolerance * (1.0 + std::abs(clp.max))) << k << " " << j;
      EXPECT_NEAR(r[j].min, clp.min, clp_tolerance * (1.0 + std::abs(clp.min))) << k << " " << j;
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
  const Eigen::VectorXd one = Eigen::VectorXd::Ones(muscles);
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
      const ClpRange clp = clp_range(E, p.tau, problem.inequality_bounds, j);
      EXPECT_NEAR(r[j].max, clp.max, clp_tolerance * (1.0 + std::abs(clp.max))) << k << " " << j;
      EXPECT_NEAR(r[j].min, clp.min, clp_tolerance * (1.0 + std::abs(clp.min))) << k << " " << j;
      EXPECT_LE(r[j].max, q[j].max + 1e-9);  // the rows only take away
      EXPECT_GE(r[j].min, q[j].min - 1e-9);
      narrower += r[j].max < q[j].max - 1e-6 || r[j].min > q[j].min + 1e-6;
    }
  }
  EXPECT_GT(narrower, 10);  // the rows bind on these draws
}

TEST(FeasibleRanges, OnTheDefaultModelWithTheGirdleAndTheConeAgreeWithClp) {
  // The ranges `sinew pose` prints: the default model's girdle rows, contact and cone rows at
  // random postures and elbow torques, each LP started cold (a fresh workspace per posture).
  // Before, 66 of the 3200 ended not_converged (E x = b missed by 1e-3 and more, or cycling
  // to the limit) and 11 claimed ranges 1-100 N·m narrower than CLP's, certified by a duality
  // gap measured against multipliers of 1e15; then, with the tableau's restarts, 8 ended
  // not_converged (degenerate cycling, drift, a phase 1 ending unverified), which CLP as the
  // last resort settles, its answers certified as the tableau's.
  const Model model = load_default_model();
  Data data = make_data(model);
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> torque(-5.0, 5.0);
  int ranges = 0, unsettled = 0, compared = 0;
  for (int t = 0; t < 400; ++t) {
    for (int c = 0; c < static_cast<int>(model.coordinates.size()); ++c) {
      const Coordinate& co = model.coordinates[c];
      if (co.driver == CoordinateDriver::user) data.q[c] = std::uniform_real_distribution<double>(co.lower, co.upper)(rng);
    }
    evaluate(model, data);
    if (data.scapulothoracic.status != ScapulothoracicStatus::converged) continue;
    PostureSolver solver(model, data, PostureSolveOptions{});
    PostureLoads loads;
    loads.torques.emplace_back(model.coordinate_index("UH"), torque(rng));
    if (!solver.solve(model, data, loads, false)) continue;
    const ActivationProblem& p = solver.problem();
    const Eigen::Index m = p.torque_per_activation.rows(), n = p.torque_per_activation.cols(),
                       k = p.inequality_matrix.rows();
    FeasibleRanges cold(static_cast<int>(m), static_cast<int>(n), static_cast<int>(k));
    const auto& r = cold.compute(p);
    Eigen::MatrixXd E(m + k, n);
    E << p.torque_per_activation, p.inequality_matrix;
    for (Eigen::Index j = 0; j < m; ++j) {
      ++ranges;
      if (r[j].status == RangeStatus::not_converged) {
        ++unsettled;
        continue;
      }
      ASSERT_EQ(r[j].status, RangeStatus::ok) << t << " " << j;  // the request itself is met
      const ClpRange clp = clp_range(E, p.torques, p.inequality_bounds, j);
      EXPECT_NEAR(r[j].max, clp.max, clp_tolerance * (1.0 + std::abs(clp.max))) << t << " " << j;
      EXPECT_NEAR(r[j].min, clp.min, clp_tolerance * (1.0 + std::abs(clp.min))) << t << " " << j;
      ++compared;
    }
  }
  std::printf("%d ranges at the default model's random postures: %d not_converged, %d equal to CLP's\n", ranges,
              unsettled, compared);
  EXPECT_GT(ranges, 3000);
  EXPECT_EQ(unsettled, 0);
}

// The last resort of a cold solve whose tableau and restarts all stay unverified: with one
// simplex pivot allowed, every solve of the tableau ends at the iteration limit, so each answer
// below is CLP's, claimed only through the tableau's own certificate (E x = b, bounds, duality
// gap; or a Farkas ray). Random feasible LPs: optimal, gap within the tolerance, and the optimum
// of the test's own CLP call; made infeasible by a row no box point meets: infeasible.
TEST(DenseLp, WhereEveryRestartStaysUnverifiedClpAnswersAndIsCertified) {
  std::mt19937 rng(12);
  std::normal_distribution<double> cost(0.0, 1.0);
  DenseLp lp(axes, muscles);
  lp.max_iterations = 1;
  const Eigen::VectorXd lower = Eigen::VectorXd::Zero(muscles), upper = Eigen::VectorXd::Ones(muscles);
  for (int k = 0; k < 20; ++k) {
    const test::RandomProblem r = test::random_feasible(rng, axes, muscles);
    Eigen::VectorXd c(muscles);
    for (int i = 0; i < muscles; ++i) c[i] = cost(rng);
    ASSERT_EQ(lp.solve(r.A, r.tau, c, lower, upper), LpStatus::optimal) << k;
    EXPECT_LE(lp.check().gap, lp.tolerances.gap) << k;
    EXPECT_LE(lp.check().residual, lp.tolerances.torque) << k;
    Eigen::VectorXd x;
    double reference = 0.0;
    ASSERT_EQ(test::clp_solve(r.A, r.tau, r.tau, c, lower, upper, x, reference), test::ClpResult::optimal);
    EXPECT_NEAR(lp.objective(), reference, 1e-8 * (1.0 + std::abs(reference))) << k;
    LpBasis basis;
    basis.basic.resize(axes);
    basis.at_upper.resize(muscles);
    lp.basis(basis);
    EXPECT_FALSE(basis.valid);  // no tableau basis to warm-start from
    Eigen::VectorXd tau = r.tau;
    tau[0] = r.A.row(0).cwiseAbs().sum() + 1.0;  // beyond every box point
    EXPECT_EQ(lp.solve(r.A, tau, c, lower, upper), LpStatus::infeasible) << k;
    EXPECT_GT(lp.check().farkas, lp.tolerances.farkas) << k;
  }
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
