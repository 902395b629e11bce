// Every status is a checked claim: badly scaled problems (moment arms over many decades)
// are solved, never called infeasible when they are not and never called optimal when they
// are not; the checks here are the test's own, in the problem's units.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "reference_solvers.hpp"
#include "sinew/optimisation/activation_solver.hpp"

namespace sinew {
namespace {

constexpr int axes = 7, muscles = 35;
constexpr double claim_tolerance = 1e-9;  // docs/optimisation.md: torque and KKT tolerances

// |A a - τ|_inf / max_j (|τ_j| + Σ_i |A_ji| a_i), written independently of certificates.cpp.
double torque_error(const Eigen::MatrixXd& A, const Eigen::VectorXd& tau, const Eigen::VectorXd& a) {
  const double scale = (tau.cwiseAbs() + A.cwiseAbs() * a.cwiseAbs()).maxCoeff();
  return (A * a - tau).lpNorm<Eigen::Infinity>() / scale;
}

// Relative complementarity of min Σ w a^p (p > 1) at (a, λ): bound multipliers from
// z = ∇f - Aᵀλ, each product relative to |∇f_i| + Σ_j |A_ji λ_j|.
double kkt_error(const Eigen::MatrixXd& A, const Eigen::VectorXd& w, double p, const Eigen::VectorXd& a,
                 const Eigen::VectorXd& lambda) {
  double worst = 0.0;
  for (Eigen::Index i = 0; i < A.cols(); ++i) {
    const double g = p * w[i] * std::pow(a[i], p - 1.0);
    const double s = A.col(i).dot(lambda);
    const double scale = std::abs(g) + A.col(i).cwiseAbs().dot(lambda.cwiseAbs());
    const double z = g - s;
    const double product = z > 0.0 ? z * a[i] : -z * (1.0 - a[i]);
    if (scale > 0.0) worst = std::max(worst, product / scale);
  }
  return worst;
}

TEST(Claims, OneHugeMomentArmOnTheSeedExample) {
  // The seed's 10-muscle example (seed eqs. 3.18-3.19) with the brachialis' elbow moment arm
  // (0 about UR) raised to 1e6 ... 1e15 N·m: the brachialis makes the whole UH torque at a
  // negligible activation, so the others solve Σ a² with the UR row alone, as long as their
  // UH stays below 10 N·m: a_k = τ_UR max(A_UR,k, 0) / Σ max(A_UR, 0)² (pronator teres,
  // the only negative arm, at 0).
  Eigen::MatrixXd A(2, 10);
  A << 0, 0.002, 1.281, 1.112, 0, 0, 0, -0.724, 0.025, 0,
       14.149, 8.670, 4.833, 4.228, -2.640, -2.617, -2.636, 1.230, 4.012, 0.0112;
  const Eigen::Vector2d tau(1.0, 10.0);
  const Eigen::VectorXd positive_ur = A.row(0).transpose().cwiseMax(0.0);
  const Eigen::VectorXd others = tau[0] * positive_ur / positive_ur.squaredNorm();
  ASSERT_LT(A.row(1).dot(others), tau[1]);  // the brachialis' activation stays positive
  for (double arm : {1e6, 1e8, 1e10, 1e12, 1e15}) {
    A(1, 0) = arm;
    ActivationSolver solver(2, 10);
    const ActivationSolution& s = solver.solve(test::make_problem(A, tau));
    ASSERT_EQ(s.status, SolveStatus::optimal) << arm << ": " << s.reason;
    EXPECT_LT(torque_error(A, tau, s.activations), claim_tolerance) << arm;
    EXPECT_NEAR(s.activations[0], (tau[1] - A.row(1).dot(others)) / arm, 1e-6 / arm) << arm;
    EXPECT_LT((s.activations.tail(9) - others.tail(9)).lpNorm<Eigen::Infinity>(), 1e-9) << arm;
  }
}

TEST(Claims, HugeMomentArmAboutAnAxisNeedsAPrimalStep) {
  // The same example with the brachialis' UR arm at 1e15 instead (a brachialis activation of
  // 2.4e-16 then carries a quarter of the UR torque): feasible, solved, ranges correct.
  Eigen::MatrixXd A(2, 10);
  A << 1e15, 0.002, 1.281, 1.112, 0, 0, 0, -0.724, 0.025, 0,
       14.149, 8.670, 4.833, 4.228, -2.640, -2.617, -2.636, 1.230, 4.012, 0.0112;
  const Eigen::Vector2d tau(1.0, 10.0);
  ActivationSolver solver(2, 10);
  const ActivationSolution& s = solver.solve(test::make_problem(A, tau));
  ASSERT_EQ(s.status, SolveStatus::optimal) << s.reason;
  EXPECT_LT(torque_error(A, tau, s.activations), claim_tolerance);
  EXPECT_GT(s.activations[0], 0.0);
  EXPECT_LT(kkt_error(A, Eigen::VectorXd::Ones(10), 2.0, s.activations, s.axis_multipliers), claim_tolerance);
}

TEST(Claims, RowScalingChangesNothing) {
  // Scaling an axis's row and torque by any positive factor is the same request.
  std::mt19937 rng(21);
  std::uniform_real_distribution<double> decades(-12.0, 12.0);
  ActivationSolver plain(axes, muscles), scaled(axes, muscles);
  for (int k = 0; k < 200; ++k) {
    const test::RandomProblem r = test::random_feasible(rng, axes, muscles);
    ActivationProblem p = test::make_problem(r.A, r.tau), q = p;
    for (int j = 0; j < axes; ++j) {
      const double f = std::pow(10.0, decades(rng));
      q.torque_per_activation.row(j) *= f;
      q.torques[j] *= f;
    }
    for (ActivationProblem* x : {&p, &q}) {
      x->cost = k % 3 == 0 ? Cost::sum_squares : Cost::sum_power;
      x->exponent = k % 3 == 1 ? 1.5 : 3.0;
    }
    const ActivationSolution& a = plain.solve(p);
    ASSERT_EQ(a.status, SolveStatus::optimal) << k << ": " << a.reason;
    const Eigen::VectorXd expected = a.activations;
    const ActivationSolution& b = scaled.solve(q);
    ASSERT_EQ(b.status, SolveStatus::optimal) << k << ": " << b.reason;
    EXPECT_LT((b.activations - expected).lpNorm<Eigen::Infinity>(), 1e-8) << k;
  }
}

TEST(Claims, BadlyScaledProblemsAreSolvedOrHonestlyReported) {
  // Muscle strengths over 12 decades and axes over 12 decades, requests built from a random
  // box activation (feasible) or stretched beyond it (CLP decides): optimal claims pass the
  // test's own checks, feasible requests are never called infeasible, CLP-infeasible ones
  // never optimal.
  std::mt19937 rng(22);
  std::uniform_real_distribution<double> decades(-6.0, 6.0), stretch(1.0, 3.0);
  ActivationSolver solver(axes, muscles);
  int feasible = 0, solved = 0;
  for (int k = 0; k < 400; ++k) {
    test::RandomProblem r = test::random_feasible(rng, axes, muscles);
    for (int i = 0; i < muscles; ++i) r.A.col(i) *= std::pow(10.0, decades(rng));
    for (int j = 0; j < axes; ++j) r.A.row(j) *= std::pow(10.0, decades(rng));
    Eigen::VectorXd a0 = Eigen::VectorXd::Zero(muscles);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    for (int i = 0; i < muscles; ++i) a0[i] = unit(rng);
    const bool by_construction = k % 2 == 0;
    r.tau = r.A * a0 * (by_construction ? 1.0 : stretch(rng));
    ActivationProblem p = test::make_problem(r.A, r.tau);
    const ActivationSolution& s = solver.solve(p);
    if (s.status == SolveStatus::optimal) {
      EXPECT_LT(torque_error(r.A, r.tau, s.activations), claim_tolerance) << k;
      EXPECT_GE(s.activations.minCoeff(), 0.0) << k;
      EXPECT_LE(s.activations.maxCoeff(), 1.0) << k;
      EXPECT_LT(kkt_error(r.A, Eigen::VectorXd::Ones(muscles), 2.0, s.activations, s.axis_multipliers),
                claim_tolerance) << k;
    } else {
      EXPECT_FALSE(s.reason.empty() && s.status == SolveStatus::not_converged) << k;
    }
    if (by_construction) {
      ++feasible;
      solved += s.status == SolveStatus::optimal;
      EXPECT_NE(s.status, SolveStatus::infeasible) << k;
    } else if (s.status == SolveStatus::optimal) {
      Eigen::VectorXd x;
      double f = 0.0;
      const Eigen::VectorXd zero = Eigen::VectorXd::Zero(muscles);
      EXPECT_NE(test::clp_solve(r.A, r.tau, r.tau, zero, zero, Eigen::VectorXd::Ones(muscles), x, f),
                test::ClpResult::infeasible) << k;
    }
  }
  RecordProperty("feasible_solved", std::to_string(solved) + "/" + std::to_string(feasible));
  EXPECT_EQ(solved, feasible);
}

TEST(Claims, NotConvergedCarriesAReason) {
  std::mt19937 rng(23);
  const test::RandomProblem r = test::random_feasible(rng, axes, muscles);
  ActivationSolver solver(axes, muscles);
  solver.newton_settings().max_iterations = 0;  // no Newton step at all
  solver.barrier_method().max_iterations = 0;
  solver.primal_method().max_iterations = 0;
  solver.settings.exponent_continuation = false;
  ActivationProblem p = test::make_problem(r.A, r.tau);
  p.cost = Cost::sum_power;
  p.exponent = 1.5;
  const ActivationSolution& s = solver.solve(p);
  EXPECT_EQ(s.status, SolveStatus::not_converged);
  EXPECT_NE(s.reason.find("barrier method stalled"), std::string::npos) << s.reason;
}

}  // namespace
}  // namespace sinew
