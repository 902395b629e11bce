// General inequalities G a <= g beside the torques and the bounds: random problems where some
// inequalities bind at the answer, checked with the test's own KKT conditions (inequality
// multipliers included) and against IPOPT; warm starts along a sequence; a request that only
// the inequalities make infeasible.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstdio>
#include <random>
#include <string>

#include "reference_solvers.hpp"
#include "sinew/optimisation/activation_solver.hpp"

namespace sinew {
namespace {

constexpr int axes = 7, muscles = 35, rows = 17;  // as the default model with a 16-sided cone
constexpr double kkt_tolerance = 1e-9;
constexpr double ipopt_tolerance = 1e-6;

struct Instance {
  ActivationProblem problem;
};

// Torques from an interior activation a0; inequalities through a0 (some exactly tight, the
// others with slack), so the problem is feasible and the unconstrained answer breaks some.
Instance random_instance(std::mt19937& rng, double p) {
  std::normal_distribution<double> arm(0.0, 5.0), normal(0.0, 1.0);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  Instance x;
  Eigen::MatrixXd A(axes, muscles), G(rows, muscles);
  for (int i = 0; i < muscles; ++i)
    for (int j = 0; j < axes; ++j) A(j, i) = arm(rng);
  for (int i = 0; i < muscles; ++i)
    for (int k = 0; k < rows; ++k) G(k, i) = 100.0 * normal(rng);  // N per unit activation
  Eigen::VectorXd a0(muscles);
  for (int i = 0; i < muscles; ++i) a0[i] = 0.05 + 0.9 * unit(rng);
  Eigen::VectorXd g = G * a0;
  for (int k = 0; k < rows; ++k)
    if (unit(rng) < 0.6) g[k] += 200.0 * unit(rng);
  x.problem = test::make_problem(A, A * a0);
  x.problem.inequality_matrix = G;
  x.problem.inequality_bounds = g;
  if (p != 2.0) {
    x.problem.cost = Cost::sum_power;
    x.problem.exponent = p;
  }
  return x;
}

struct Errors {
  double torque = 0.0, kkt = 0.0, violation = 0.0, complementarity = 0.0;
  int binding = 0;
};

// The test's own check of min Σ a^p s.t. A a = τ, G a <= g, 0 <= a <= 1 at (a, ν, λ):
// stationarity defines the bound multipliers z = ∇f - Aᵀν + Gᵀλ; their complementarity, λ >= 0,
// feasibility of G a <= g and λ_k (g_k - G_k a) = 0, each relative to the sizes of its terms.
Errors errors(const ActivationProblem& problem, double p, const ActivationSolution& s) {
  const Eigen::MatrixXd& A = problem.torque_per_activation;
  const Eigen::MatrixXd& G = problem.inequality_matrix;
  const Eigen::VectorXd& a = s.activations;
  const Eigen::VectorXd& nu = s.axis_multipliers;
  const Eigen::VectorXd& lambda = s.inequality_multipliers;
  Errors e;
  const double scale = (problem.torques.cwiseAbs() + A.cwiseAbs() * a).maxCoeff();
  e.torque = (A * a - problem.torques).lpNorm<Eigen::Infinity>() / scale;
  for (Eigen::Index i = 0; i < muscles; ++i) {
    const double grad = p * std::pow(a[i], p - 1.0);
    const double s_scale = grad + A.col(i).cwiseAbs().dot(nu.cwiseAbs()) + G.col(i).cwiseAbs().dot(lambda.cwiseAbs());
    const double z = grad - A.col(i).dot(nu) + G.col(i).dot(lambda);
    const double product = z > 0.0 ? z * a[i] : -z * (1.0 - a[i]);
    e.kkt = std::max(e.kkt, product / s_scale);
  }
  for (Eigen::Index k = 0; k < G.rows(); ++k) {
    EXPECT_GE(lambda[k], 0.0);
    const double row = G.row(k).dot(a), slack = problem.inequality_bounds[k] - row;
    const double row_scale = std::abs(problem.inequality_bounds[k]) + G.row(k).cwiseAbs().dot(a.transpose());
    e.violation = std::max(e.violation, std::max(-slack, 0.0) / row_scale);
    if (lambda[k] > 0.0) {
      e.complementarity = std::max(e.complementarity, std::abs(slack) / row_scale);
      ++e.binding;
    }
  }
  return e;
}

// errors(), each required below kkt_tolerance; `what` names the problem in a failure.
Errors expect_kkt(const ActivationProblem& problem, double p, const ActivationSolution& s, const std::string& what) {
  const Errors e = errors(problem, p, s);
  EXPECT_LT(e.torque, kkt_tolerance) << what;
  EXPECT_LT(e.kkt, kkt_tolerance) << what;
  EXPECT_LT(e.violation, kkt_tolerance) << what;
  EXPECT_LT(e.complementarity, kkt_tolerance) << what;
  return e;
}

// IPOPT's answer to the same problem (unit weights and strengths); false when it fails.
bool ipopt_reference(const ActivationProblem& problem, double p, Eigen::VectorXd& reference) {
  return test::ipopt_power_cost(problem.torque_per_activation, problem.torques, problem.inequality_matrix,
                                problem.inequality_bounds, Eigen::VectorXd::Ones(muscles), p,
                                Eigen::VectorXd::Ones(muscles), reference);
}

// Problems per exponent: 100, or SINEW_INEQUALITY_PROBLEMS (e.g. 3334 for 10 000 in all; IPOPT
// is compared on the first 20 of each).
int problems_per_exponent() {
  const char* v = std::getenv("SINEW_INEQUALITY_PROBLEMS");
  return v ? std::max(1, std::atoi(v)) : 100;
}

TEST(Inequalities, KktAndIpoptOverRandomProblems) {
  ActivationSolver solver(axes, muscles, rows);
  int solved = 0, compared = 0, binding = 0, ipopt_failed = 0;
  double worst_kkt = 0.0, worst_difference = 0.0;
  const int count = problems_per_exponent();
  for (double p : {2.0, 1.5, 3.0}) {
    std::mt19937 rng(static_cast<unsigned>(11 * p));
    for (int n = 0; n < count; ++n) {
      const Instance x = random_instance(rng, p);
      const ActivationSolution& s = solver.solve(x.problem);
      ASSERT_EQ(s.status, SolveStatus::optimal) << "p " << p << " #" << n << ": " << s.reason;
      const Errors e = expect_kkt(x.problem, p, s, "p " + std::to_string(p) + " #" + std::to_string(n));
      worst_kkt = std::max({worst_kkt, e.kkt, e.complementarity});
      binding += e.binding;
      ++solved;
      if (n >= 20) continue;
      Eigen::VectorXd reference;
      if (!ipopt_reference(x.problem, p, reference)) {
        ++ipopt_failed;
        continue;
      }
      const double difference = (s.activations - reference).lpNorm<Eigen::Infinity>();
      EXPECT_LT(difference, ipopt_tolerance) << "p " << p << " #" << n;
      worst_difference = std::max(worst_difference, difference);
      ++compared;
    }
  }
  std::printf("%d optimal with %d binding inequalities in all; worst KKT %.2g; %d against IPOPT "
              "(failed on %d), worst |a - a_IPOPT| %.2g\n",
              solved, binding, worst_kkt, compared, ipopt_failed, worst_difference);
  EXPECT_GT(binding, solved);  // the inequalities do bind: the test is not the plain problem's
  EXPECT_GE(compared, 50);
}

TEST(Inequalities, WarmStartsAlongASequence) {
  std::mt19937 rng(3);
  Instance x = random_instance(rng, 2.0);
  const Eigen::VectorXd tau = x.problem.torques;
  ActivationSolver solver(axes, muscles, rows);
  int steps = 0;
  for (int f = 0; f < 60; ++f) {
    x.problem.torques = tau * (1.0 + 0.002 * f);
    const ActivationSolution& s = solver.solve(x.problem);
    ASSERT_EQ(s.status, SolveStatus::optimal) << f << ": " << s.reason;
    EXPECT_LT(errors(x.problem, 2.0, s).kkt, kkt_tolerance);
    if (f > 0) steps += s.iterations;
  }
  EXPECT_LE(steps, 3 * 59);  // warm: a step or two per frame
}

TEST(Inequalities, InfeasibleOnlyThroughTheInequalities) {
  std::mt19937 rng(4);
  Instance x = random_instance(rng, 2.0);
  // Σ a >= muscles + 1 (a row G = -1, g = -(n + 1)): impossible in the box, whatever the torques.
  x.problem.inequality_matrix.row(0).setConstant(-1.0);
  x.problem.inequality_bounds[0] = -(muscles + 1.0);
  ActivationSolver solver(axes, muscles, rows);
  const ActivationSolution& s = solver.solve(x.problem);
  ASSERT_EQ(s.status, SolveStatus::infeasible) << s.reason;
  EXPECT_TRUE(s.inequalities_unmet);
  EXPECT_TRUE(s.failing_axes.empty());
  // The torques are reachable, and the activations reported reach them.
  const Eigen::MatrixXd& A = x.problem.torque_per_activation;
  EXPECT_LT((A * s.activations - x.problem.torques).lpNorm<Eigen::Infinity>(), 1e-9 * x.problem.torques.cwiseAbs().maxCoeff() + 1e-9);
  EXPECT_GT(s.check.farkas, 0.0);
}

TEST(Inequalities, TorquesOutOfReachStillSayWhichAxes) {
  std::mt19937 rng(5);
  Instance x = random_instance(rng, 2.0);
  x.problem.torques *= 50.0;
  ActivationSolver solver(axes, muscles, rows);
  const ActivationSolution& s = solver.solve(x.problem);
  ASSERT_EQ(s.status, SolveStatus::infeasible) << s.reason;
  EXPECT_FALSE(s.inequalities_unmet);
  EXPECT_FALSE(s.failing_axes.empty());
}

}  // namespace
}  // namespace sinew

namespace sinew {
namespace {

// Exponents beyond the dual's limit with the rows (the Σ a² answer's binding rows, then the
// working set over the rows with the equality-only solver): the test's own KKT check and IPOPT.
TEST(Inequalities, HigherExponentsOverRandomProblems) {
  ActivationSolver solver(axes, muscles, rows);
  int solved = 0, binding = 0, compared = 0;
  for (double p : {4.0, 6.0, 10.0}) {
    std::mt19937 rng(static_cast<unsigned>(13 * p));
    for (int n = 0; n < 20; ++n) {
      const Instance x = random_instance(rng, p);
      const ActivationSolution& s = solver.solve(x.problem);
      ASSERT_EQ(s.status, SolveStatus::optimal) << "p " << p << " #" << n << ": " << s.reason;
      const Errors e = expect_kkt(x.problem, p, s, "p " + std::to_string(p) + " #" + std::to_string(n));
      binding += e.binding;
      ++solved;
      if (n >= 5) continue;
      Eigen::VectorXd reference;
      if (!ipopt_reference(x.problem, p, reference)) continue;
      EXPECT_LT((s.activations - reference).lpNorm<Eigen::Infinity>(), ipopt_tolerance) << "p " << p << " #" << n;
      ++compared;
    }
  }
  EXPECT_GT(binding, solved);
  EXPECT_GE(compared, 10);
}

// As random_instance, shaped as the default model's girdle (exponents_test.cpp,
// BlocksOfNegligibleMultipliersOverRandomProblems): the first 3 rows asked for no torque, muscles
// 0-7 acting about them alone, 8-11 about them and the other rows, the rest about the other rows
// only; the inequalities over muscles 8-34 (as the glenoid cone over the muscles crossing GH).
Instance girdle_shaped_instance(std::mt19937& rng, double p) {
  constexpr int block_rows = 3, block_muscles = 8, coupling = 4;
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  Instance x = random_instance(rng, p);
  Eigen::MatrixXd& A = x.problem.torque_per_activation;
  Eigen::MatrixXd& G = x.problem.inequality_matrix;
  A.block(block_rows, 0, axes - block_rows, block_muscles).setZero();
  A.block(0, block_muscles + coupling, block_rows, muscles - block_muscles - coupling).setZero();
  G.leftCols(block_muscles).setZero();
  Eigen::VectorXd a0 = Eigen::VectorXd::Zero(muscles);
  for (int i = block_muscles + coupling; i < muscles; ++i) a0[i] = 0.05 + 0.4 * unit(rng);
  x.problem.torques = A * a0;
  x.problem.inequality_bounds = G * a0;
  for (int k = 0; k < rows; ++k)
    if (unit(rng) < 0.6) x.problem.inequality_bounds[k] += 200.0 * unit(rng);
  return x;
}

// High exponents with the rows: p = 20, 50, 100, where every activation below the largest
// costs next to nothing and the multipliers span many orders of magnitude; every other problem
// girdle-shaped (girdle_shaped_instance). The test's own KKT
// check, and IPOPT on the cost in units where the answer's largest activation is 1 (any
// positive multiple of the cost has the same minimiser; in its own units Σ a^100 is ~1e-30,
// below IPOPT's absolute tolerances).
TEST(Inequalities, HighExponentsOverRandomProblems) {
  ActivationSolver solver(axes, muscles, rows);
  int solved = 0, binding = 0, compared = 0;
  for (double p : {20.0, 50.0, 100.0}) {
    std::mt19937 rng(static_cast<unsigned>(17 * p));
    for (int n = 0; n < 8; ++n) {
      const Instance x = n % 2 ? girdle_shaped_instance(rng, p) : random_instance(rng, p);
      const std::string what = "p " + std::to_string(p) + " #" + std::to_string(n);
      const ActivationSolution& s = solver.solve(x.problem);
      ASSERT_EQ(s.status, SolveStatus::optimal) << what << ": " << s.reason;
      binding += expect_kkt(x.problem, p, s, what).binding;
      ++solved;
      if (n >= 4) continue;
      const Eigen::VectorXd v = Eigen::VectorXd::Constant(muscles, std::pow(1.0 / s.activations.maxCoeff(), p));
      Eigen::VectorXd reference;
      if (!test::ipopt_power_cost(x.problem.torque_per_activation, x.problem.torques, x.problem.inequality_matrix,
                                  x.problem.inequality_bounds, v, p, Eigen::VectorXd::Ones(muscles), reference))
        continue;
      // On the girdle-shaped problems the block's own cost is below IPOPT's tolerances: there
      // the activations outside it, and the cost, which no answer may undercut.
      const Eigen::Index from = n % 2 ? 8 : 0;
      EXPECT_LT((s.activations - reference).tail(muscles - from).lpNorm<Eigen::Infinity>(), ipopt_tolerance) << what;
      double f = 0.0, f_reference = 0.0;
      for (Eigen::Index i = 0; i < muscles; ++i) {
        f += v[i] * std::pow(s.activations[i], p);
        f_reference += v[i] * std::pow(std::max(reference[i], 0.0), p);
      }
      EXPECT_LE(f, f_reference * (1.0 + 1e-10 * p)) << what;
      ++compared;
    }
  }
  std::printf("%d problems at p = 20, 50, 100 optimal, %d binding rows, %d against IPOPT\n", solved, binding,
              compared);
  EXPECT_GT(binding, solved);
  EXPECT_GE(compared, 6);
}

// The LP criteria with the rows, against CLP on the same LP: Σ a (sum_power, p = 1) and
// min max a; the objective to 1e-9 (relative), the rows and the torques met.
TEST(Inequalities, LinearAndMinMaxCriteriaAgainstClp) {
  ActivationSolver solver(axes, muscles, rows);
  std::mt19937 rng(29);
  int solved = 0;
  for (int n = 0; n < 40; ++n) {
    Instance x = random_instance(rng, 2.0);
    const bool min_max = n % 2 == 1;
    x.problem.cost = min_max ? Cost::min_max : Cost::sum_power;
    x.problem.exponent = 1.0;
    const ActivationSolution& s = solver.solve(x.problem);
    ASSERT_EQ(s.status, SolveStatus::optimal) << (min_max ? "min_max" : "linear") << " #" << n << ": " << s.reason;
    const Eigen::MatrixXd& A = x.problem.torque_per_activation;
    const Eigen::MatrixXd& G = x.problem.inequality_matrix;
    const Errors e = errors(x.problem, 2.0, s);  // (its torque and row parts only)
    EXPECT_LT(e.torque, kkt_tolerance);
    EXPECT_LT(e.violation, kkt_tolerance);
    // CLP: columns a (and t), rows A a = τ, G a <= g (and a_i - t <= 0).
    const Eigen::Index cols = muscles + (min_max ? 1 : 0), lp_rows = axes + rows + (min_max ? muscles : 0);
    Eigen::MatrixXd E = Eigen::MatrixXd::Zero(lp_rows, cols);
    Eigen::VectorXd lower(lp_rows), upper(lp_rows), c(cols), col_lower = Eigen::VectorXd::Zero(cols),
        col_upper = Eigen::VectorXd::Ones(cols), reference;
    E.topLeftCorner(axes, muscles) = A;
    E.block(axes, 0, rows, muscles) = G;
    lower << x.problem.torques, Eigen::VectorXd::Constant(lp_rows - axes, -1e30);
    upper.head(axes) = x.problem.torques;
    upper.segment(axes, rows) = x.problem.inequality_bounds;
    if (min_max) {
      for (Eigen::Index i = 0; i < muscles; ++i) {
        E(axes + rows + i, i) = 1.0;
        E(axes + rows + i, muscles) = -1.0;
      }
      upper.tail(muscles).setZero();
      c.setZero();
      c[muscles] = 1.0;
    } else {
      c.setOnes();
    }
    double objective = 0.0;
    ASSERT_EQ(test::clp_solve(E, lower, upper, c, col_lower, col_upper, reference, objective),
              test::ClpResult::optimal);
    const double ours = min_max ? s.activations.maxCoeff() : s.activations.sum();
    EXPECT_NEAR(ours, objective, 1e-9 * std::abs(objective)) << (min_max ? "min_max" : "linear") << " #" << n;
    ++solved;
  }
  EXPECT_EQ(solved, 40);
}

}  // namespace
}  // namespace sinew
