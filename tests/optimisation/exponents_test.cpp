// Power costs over the exponents p in (1, 100]: random problems (random moment arms, weights,
// requests from a random activation) all optimal, to a 1e-9 relative torque and KKT residual
// (the test's own check) and agreeing with IPOPT on the activations and the cost.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <iterator>
#include <limits>
#include <random>

#include "reference_solvers.hpp"
#include "sinew/batch/run_motion.hpp"
#include "sinew/io/read_table.hpp"
#include "sinew/evaluate.hpp"
#include "sinew/model/load_model.hpp"
#include "sinew/optimisation/model_problem.hpp"
#include "sinew/optimisation/activation_solver.hpp"
#include "sinew/optimisation/primal_newton.hpp"
#include "sinew/optimisation/problem_limits.hpp"
#include "sinew/optimisation/static_optimisation.hpp"
#include "sinew/loads/static_torques.hpp"

namespace sinew {
namespace {

constexpr int axes = 7, muscles = 35;
// Random problems per exponent; a fifth under the sanitizers, which run some 10x slower.
#ifdef __SANITIZE_ADDRESS__
constexpr int kProblemsPerExponent = 8;
#else
constexpr int kProblemsPerExponent = 40;
#endif
constexpr double kkt_tolerance = 1e-9;
constexpr double ipopt_tolerance = 1e-6;

// Relative complementarity of min Σ w a^p at (a, λ), as claims_test.cpp (independent of the
// solver's own check).
double kkt_error(const Eigen::MatrixXd& A, const Eigen::VectorXd& w, double p, const Eigen::VectorXd& a,
                 const Eigen::VectorXd& lambda) {
  double worst = 0.0;
  for (Eigen::Index i = 0; i < A.cols(); ++i) {
    const double g = p * w[i] * std::pow(a[i], p - 1.0);
    const double scale = std::abs(g) + A.col(i).cwiseAbs().dot(lambda.cwiseAbs());
    const double z = g - A.col(i).dot(lambda);
    const double product = z > 0.0 ? z * a[i] : -z * (1.0 - a[i]);
    // A muscle whose every term is below the smallest normal double cannot be judged in these
    // units: at p = 25 the multipliers of rows the load does not reach (the SC rows under an
    // elbow torque) are 1e-319 of the largest cost term, and its gradient p a^(p-1) underflows.
    if (scale >= std::numeric_limits<double>::min()) worst = std::max(worst, product / scale);
  }
  return worst;
}

struct Instance {
  ActivationProblem problem;
  Eigen::VectorXd weights;  // of Σ w a^p
};

Instance random_instance(std::mt19937& rng, double p) {
  std::normal_distribution<double> arm(0.0, 5.0);
  std::uniform_real_distribution<double> unit(0.0, 1.0), weight(0.5, 2.0), strength(0.2, 5.0);
  Instance x;
  Eigen::MatrixXd A(axes, muscles);
  for (int i = 0; i < muscles; ++i) {
    const double s = strength(rng);  // random maxima
    for (int j = 0; j < axes; ++j) A(j, i) = s * arm(rng);
  }
  Eigen::VectorXd a0(muscles), w(muscles);
  for (int i = 0; i < muscles; ++i) {
    a0[i] = 0.05 + 0.9 * unit(rng);  // interior
    w[i] = weight(rng);
  }
  x.problem = test::make_problem(A, A * a0);
  x.problem.cost = Cost::sum_power;
  x.problem.exponent = p;
  x.problem.weights = w;
  x.weights = w;
  return x;
}

// The exponents of the brief: p in (1, 100], both sides of the dual's limit.
constexpr double exponents[] = {1.01, 1.1, 1.5, 2.0, 2.5, 3.0, 4.0, 5.5, 6.0, 10.0, 50.0, 100.0};

// |A a - τ|_inf / max_j (|τ_j| + Σ_i |A_ji| a_i), as claims_test.cpp.
double torque_error(const Eigen::MatrixXd& A, const Eigen::VectorXd& tau, const Eigen::VectorXd& a) {
  const double scale = (tau.cwiseAbs() + A.cwiseAbs() * a.cwiseAbs()).maxCoeff();
  return (A * a - tau).lpNorm<Eigen::Infinity>() / scale;
}

// The least max_i κ_i a_i over the feasible activations, by CLP (min t s.t. A a = τ,
// κ_i a_i - t <= 0): t*^p <= min Σ (κ a)^p <= n t*^p, so it scales the cost to O(1) for IPOPT,
// whose tolerances are absolute (Σ a^100 at a = 0.5 is 1e-30).
double min_max_level(const Eigen::MatrixXd& A, const Eigen::VectorXd& tau, const Eigen::VectorXd& kappa) {
  const Eigen::Index m = A.rows(), n = A.cols();
  Eigen::MatrixXd E = Eigen::MatrixXd::Zero(m + n, n + 1);
  E.topLeftCorner(m, n) = A;
  for (Eigen::Index i = 0; i < n; ++i) {
    E(m + i, i) = kappa[i];
    E(m + i, n) = -1.0;
  }
  Eigen::VectorXd lower(m + n), upper(m + n), c = Eigen::VectorXd::Zero(n + 1);
  lower << tau, Eigen::VectorXd::Constant(n, -1e30);
  upper << tau, Eigen::VectorXd::Zero(n);
  c[n] = 1.0;
  Eigen::VectorXd col_upper = Eigen::VectorXd::Ones(n + 1), x;
  col_upper[n] = kappa.maxCoeff();
  double t = 0.0;
  EXPECT_EQ(test::clp_solve(E, lower, upper, c, Eigen::VectorXd::Zero(n + 1), col_upper, x, t),
            test::ClpResult::optimal);
  return t;
}

// Requests from an interior activation, or from one with muscles at both bounds (nearer the
// edge of the strength envelope), alternately.
Instance instance(std::mt19937& rng, double p, int k) {
  Instance x = random_instance(rng, p);
  if (k % 2 == 1) {
    const test::RandomProblem r = test::random_feasible(rng, axes, muscles);
    x.problem.torque_per_activation = r.A;
    x.problem.torques = r.tau;
  }
  return x;
}

struct Worst {
  int instances = 0, compared = 0, ipopt_failed = 0;
  double torque = 0.0, kkt = 0.0, activation = 0.0, objective = 0.0;
  void print(const char* name) const {
    std::printf("%s: %d instances optimal (%d against IPOPT, where IPOPT failed on %d more); "
                "worst torque %.2g, KKT %.2g, |a - a_IPOPT| %.2g, objective above IPOPT's by %.2g "
                "(relative)\n",
                name, instances, compared, ipopt_failed, torque, kkt, activation, objective);
  }
};

// Solves, checks the claim with the test's own KKT test, and compares with IPOPT.
void check(ActivationSolver& solver, const Instance& x, double p, bool against_ipopt, Worst& worst) {
  const ActivationSolution& s = solver.solve(x.problem);
  ASSERT_EQ(s.status, SolveStatus::optimal) << "p " << p << ": " << s.reason;
  const Eigen::MatrixXd& A = x.problem.torque_per_activation;
  const Eigen::VectorXd& tau = x.problem.torques;
  const Eigen::Index n = A.cols();
  // The cost normalised by its largest term (the test's own units: w a^p with max w^(1/p) a = 1),
  // so that for p = 100 neither the weights nor λ over- or underflow.
  Eigen::VectorXd kappa(n);
  for (Eigen::Index i = 0; i < n; ++i) kappa[i] = std::pow(x.weights[i], 1.0 / p);
  double beta = 0.0;
  for (Eigen::Index i = 0; i < n; ++i) beta = std::max(beta, kappa[i] * s.activations[i]);
  const Eigen::VectorXd w = (kappa / beta).array().pow(p).matrix();
  const double e_torque = torque_error(A, tau, s.activations);
  const double e_kkt = kkt_error(A, w, p, s.activations, s.scaled_multipliers);
  EXPECT_LT(e_torque, kkt_tolerance) << p;
  EXPECT_LT(e_kkt, kkt_tolerance) << p;
  EXPECT_GE(s.activations.minCoeff(), 0.0);
  EXPECT_LE(s.activations.maxCoeff(), 1.0);
  worst.torque = std::max(worst.torque, e_torque);
  worst.kkt = std::max(worst.kkt, e_kkt);
  ++worst.instances;
  if (!against_ipopt) return;
  const double t = min_max_level(A, tau, kappa);
  const Eigen::VectorXd v = (kappa / t).array().pow(p).matrix();
  Eigen::VectorXd reference;
  if (!test::ipopt_power_cost(A, tau, v, p, Eigen::VectorXd::Ones(n), reference)) {
    ++worst.ipopt_failed;  // (IPOPT's own failure: reported, not compared)
    return;
  }
  const double difference = (s.activations - reference).lpNorm<Eigen::Infinity>();
  EXPECT_LT(difference, ipopt_tolerance) << p;
  double f = 0.0, f_reference = 0.0;
  for (Eigen::Index i = 0; i < n; ++i) {
    f += v[i] * std::pow(s.activations[i], p);
    f_reference += v[i] * std::pow(std::max(reference[i], 0.0), p);
  }
  // Never above IPOPT's cost beyond what activations resolved to ~1e-10 change in Σ a^p
  // (p times their relative error).
  EXPECT_LE(f, f_reference * (1.0 + 1e-10 * p)) << p;
  worst.activation = std::max(worst.activation, difference);
  worst.objective = std::max(worst.objective, (f - f_reference) / f_reference);
  ++worst.compared;
}

TEST(Exponents, ConvergeAndAgreeWithIpopt) {
  // The default route (the dual up to p = 3, the barrier method beyond or when the dual's
  // answer fails its check) and the barrier method alone, on the same problems.
  for (bool barrier_only : {false, true}) {
    ActivationSolver solver(axes, muscles);
    if (barrier_only) solver.settings.dual_exponent_limit = 1.0;
    Worst worst;
    for (double p : exponents) {
      std::mt19937 rng(static_cast<unsigned>(100 * p));
      for (int k = 0; k < kProblemsPerExponent; ++k) {
        const Instance x = instance(rng, p, k);
        // IPOPT stalls near a = 0 for p close to 1.
        check(solver, x, p, k < 6 && p >= 1.5, worst);
        if (HasFatalFailure()) return;
      }
    }
    worst.print(barrier_only ? "barrier method alone" : "default route");
    EXPECT_EQ(worst.instances, kProblemsPerExponent * static_cast<int>(std::size(exponents)));
  }
}

// The default model, elbow at 90°, 10 N·m of elbow flexion asked for, every axis of the seed
// constrained (the seed's problem).
ActivationProblem elbow_flexion_problem() {
  const Model model = load_default_model();
  Data data = make_data(model);
  data.q[model.coordinate_index("UH")] = M_PI / 2.0;
  evaluate(model, data);
  const std::vector<int> axes_used = default_constrained_axes(model);
  ActivationProblem problem;
  make_activation_problem(model, static_cast<int>(axes_used.size()), problem);
  Eigen::VectorXd tau = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(model.coordinates.size()));
  tau[model.coordinate_index("UH")] = 10.0;
  fill_activation_problem(model, data, axes_used, tau, problem);
  return problem;
}

TEST(Exponents, DefaultModelElbowFlexion) {
  // The default model, elbow at 90°, 10 N·m of flexion, every axis of the seed constrained: the
  // shoulder-girdle muscles act about SC alone and, with no SC torque asked for, their optimum
  // is 0 with a vanishing multiplier (the case the barrier method alone cannot finish).
  ActivationProblem problem = elbow_flexion_problem();
  const int axes_used = static_cast<int>(problem.torque_per_activation.rows());
  const Eigen::Index n = problem.torque_per_activation.cols();
  ActivationSolver solver(axes_used, static_cast<int>(n));
  for (Cost cost : {Cost::sum_power, Cost::stress}) {
    for (double p : {1.5, 2.0, 3.0, 4.0, 5.5, 6.0, 10.0}) {
      problem.cost = cost;
      problem.exponent = p;
      const ActivationSolution& s = solver.solve(problem);
      ASSERT_EQ(s.status, SolveStatus::optimal) << p << ": " << s.reason;
      // The test's own check, with the cost over its largest term: w_i = (κ_i a_i / β)^p / a_i^p.
      Eigen::VectorXd kappa = Eigen::VectorXd::Ones(n);
      if (cost == Cost::stress) kappa = problem.max_force.cwiseQuotient(problem.pcsa);
      double beta = 0.0;
      for (Eigen::Index i = 0; i < n; ++i) beta = std::max(beta, kappa[i] * s.activations[i]);
      const Eigen::VectorXd w = (kappa / beta).array().pow(p).matrix();
      EXPECT_LT(torque_error(problem.torque_per_activation, problem.torques, s.activations), kkt_tolerance) << p;
      EXPECT_LT(kkt_error(problem.torque_per_activation, w, p, s.activations, s.scaled_multipliers), kkt_tolerance) << p;
    }
  }
}

TEST(Exponents, ObjectiveIsTheCost) {
  ActivationSolver solver(axes, muscles);
  for (double p : {1.5, 4.0, 10.0}) {
    std::mt19937 rng(static_cast<unsigned>(3 * p));
    const Instance x = random_instance(rng, p);
    const ActivationSolution& s = solver.solve(x.problem);
    ASSERT_EQ(s.status, SolveStatus::optimal) << p << ": " << s.reason;
    double f = 0.0;
    for (int i = 0; i < muscles; ++i) f += x.weights[i] * std::pow(s.activations[i], p);
    EXPECT_NEAR(s.objective, f, 1e-12 * f) << p;
  }
}

// A random instance made a stress problem: random PCSA (2-20 cm²) and maximum forces (100-1000 N),
// unit weights; the caller sets the instance's weights of Σ w a^n to compare against.
Instance stress_instance(std::mt19937& rng, double n, int k) {
  std::uniform_real_distribution<double> pcsa(2e-4, 2e-3), force(100.0, 1000.0);
  Instance x = instance(rng, n, k);
  ActivationProblem& p = x.problem;
  p.cost = Cost::stress;
  p.weights.resize(0);
  p.pcsa.resize(muscles);
  p.max_force.resize(muscles);
  for (int i = 0; i < muscles; ++i) {
    p.pcsa[i] = pcsa(rng);
    p.max_force[i] = force(rng);
  }
  return x;
}

TEST(Exponents, StressCostConverges) {
  // Crowninshield & Brand's stress criterion Σ (F/PCSA)^n on random PCSA and forces: the same
  // problem as Σ w a^n with w = (F_max/PCSA)^n, scaled here by the largest so that n = 100
  // stays finite ((F/PCSA)^100 ~ 1e600 Pa^100).
  std::mt19937 rng(31);
  ActivationSolver solver(axes, muscles);
  Worst worst;
  for (double n : exponents) {
    for (int k = 0; k < kProblemsPerExponent / 2; ++k) {
      Instance x = stress_instance(rng, n, k);
      ActivationProblem& p = x.problem;
      const Eigen::VectorXd stress = p.max_force.cwiseQuotient(p.pcsa);
      x.weights = (stress / stress.maxCoeff()).array().pow(n).matrix();
      check(solver, x, n, k < 3 && n >= 1.5, worst);
      if (HasFatalFailure()) return;
    }
  }
  worst.print("stress");
}

TEST(Exponents, StressScalesUnrepresentableEvenNormalisedAreRefused) {
  // κ_i = w_i^(1/n) σ_i over the largest must be a normal double: a weight of 1e-320 (subnormal)
  // at n = 1.5 gives κ ≈ 1e-213, fine; at n = 1.01 … its log ratio -729 is below DBL_MIN's.
  ActivationProblem p;
  p.cost = Cost::stress;
  p.pcsa = Eigen::VectorXd::Constant(2, 1e-3);
  p.max_force = Eigen::VectorXd::Constant(2, 600.0);
  p.weights = Eigen::Vector2d(1.0, 1e-320);
  p.exponent = 1.5;
  EXPECT_EQ(check_magnitudes(p), "");
  p.exponent = 1.01;
  EXPECT_NE(check_magnitudes(p).find("even in normalised form"), std::string::npos) << check_magnitudes(p);
  p.weights.resize(0);  // equal stresses: κ = 1 for every exponent
  p.exponent = 100.0;
  EXPECT_EQ(check_magnitudes(p), "");
}

TEST(Exponents, StressBeyondADoubleOverRandomProblems) {
  // The stress cost at n = 60, 80, 100 with stresses of 0.05 … 5 MPa: w σ^n reaches 1e402 …
  // 1e670 Pa^n, beyond a double, yet the minimiser is that of Σ ((σ_i/σ_max) a_i)^n. Each problem
  // passes the input's magnitude check, ends optimal by the test's own KKT check, agrees with
  // sum_power on the problem divided by σ_max^n (weights (σ_i/σ_max)^n, which a double holds)
  // and with IPOPT, and reports the cost's log10, computed here term by term in log form.
  std::mt19937 rng(61);
  ActivationSolver solver(axes, muscles), rescaled_solver(axes, muscles);
  Worst worst;
  int beyond = 0;
  double worst_activation = 0.0, worst_log = 0.0;
  for (double n : {60.0, 80.0, 100.0}) {
    for (int k = 0; k < kProblemsPerExponent / 2; ++k) {
      Instance x = stress_instance(rng, n, k);
      ActivationProblem& p = x.problem;
      EXPECT_EQ(check_magnitudes(p), "") << n;
      const Eigen::VectorXd stress = p.max_force.cwiseQuotient(p.pcsa);
      const double largest = stress.maxCoeff();
      x.weights = (stress / largest).array().pow(n).matrix();
      check(solver, x, n, k < 3, worst);
      if (HasFatalFailure()) return;
      const ActivationSolution& s = solver.solution();
      // log10 Σ σ_i^n a_i^n = n log10 σ_max + log10 Σ (σ_i a_i / σ_max)^n.
      double sum = 0.0;
      for (int i = 0; i < muscles; ++i) sum += std::pow(stress[i] * s.activations[i] / largest, n);
      const double log10_cost = n * std::log10(largest) + std::log10(sum);
      EXPECT_NEAR(s.objective_log10, log10_cost, 1e-9 * std::abs(log10_cost)) << n;
      worst_log = std::max(worst_log, std::abs(s.objective_log10 - log10_cost));
      if (log10_cost > std::log10(std::numeric_limits<double>::max())) {
        EXPECT_TRUE(std::isinf(s.objective)) << n;
        ++beyond;
      } else {
        EXPECT_NEAR(std::log10(s.objective), log10_cost, 1e-9 * std::abs(log10_cost)) << n;
      }
      ActivationProblem rescaled = p;
      rescaled.cost = Cost::sum_power;
      rescaled.weights = x.weights;
      const ActivationSolution& r = rescaled_solver.solve(rescaled);
      ASSERT_EQ(r.status, SolveStatus::optimal) << n << ": " << r.reason;
      const double difference = (r.activations - s.activations).lpNorm<Eigen::Infinity>();
      EXPECT_LT(difference, ipopt_tolerance) << n;
      worst_activation = std::max(worst_activation, difference);
      EXPECT_NEAR(r.objective_log10 + n * std::log10(largest), s.objective_log10, 1e-9 * s.objective_log10) << n;
    }
  }
  worst.print("stress, n = 60 … 100");
  std::printf("  %d of %d costs beyond a double; |a - a_sum_power| %.2g, |log10 cost error| %.2g\n", beyond,
              worst.instances, worst_activation, worst_log);
  EXPECT_GT(beyond, worst.instances / 2);  // the class the test is about
}

}  // namespace
}  // namespace sinew

namespace sinew {
namespace {

// The primal active-set method's release rule on a case worked by hand: min y1^p + y2^p with
// y1 + y2 = 1 from y = (1, 0). On the face y2 = 0 the multiplier is μ = p (∇f_1 = p y1^(p-1) =
// p), so y2's bound multiplier is ∇f_2 - μ = -p < 0: the bound holds y2 back and must be
// released; the answer is y = (1/2, 1/2). From y = (0, 1) with y2's column negative (y1 - y2 = 1
// has the answer y = (1, 0)), y2 = 0 is right and stays.
TEST(PrimalNewton, ReleasesABoundWhoseMultiplierHasTheWrongSignAndKeepsOneWithTheRightSign) {
  for (double p : {2.0, 3.0, 6.0}) {
    PrimalNewton primal(1, 2);
    Eigen::MatrixXd M(1, 2);
    M << 1.0, 1.0;
    Eigen::VectorXd b = Eigen::VectorXd::Ones(1), h = Eigen::VectorXd::Ones(2), y(2), mu(1);
    y << 1.0, 0.0;
    ASSERT_EQ(primal.solve(M, b, p, h, y, mu), PrimalStatus::converged) << p;
    EXPECT_NEAR(y[0], 0.5, 1e-12) << p;
    EXPECT_NEAR(y[1], 0.5, 1e-12) << p;
    EXPECT_NEAR(mu[0], p * std::pow(0.5, p - 1.0), 1e-12) << p;
    M << 1.0, -1.0;
    y << 1.0, 0.0;
    ASSERT_EQ(primal.solve(M, b, p, h, y, mu), PrimalStatus::converged) << p;
    EXPECT_EQ(y[1], 0.0) << p;
    EXPECT_NEAR(y[0], 1.0, 1e-12) << p;
  }
}

// Beyond the barrier method's reach on the default model (it stalls for p = 15 … 50 on 10 N·m
// of elbow flexion at 90°, every seed axis constrained), the primal finish from its point gives
// the answer, with and without the continuation in p behind it. (With the face-wide curvature
// floor alone the finish crawled, only the continuation solved p <= 25, and nothing p >= 30.)
TEST(Exponents, FinishFromTheBarrierPointBeyondItsReach) {
  ActivationProblem problem = elbow_flexion_problem();
  const int axes_used = static_cast<int>(problem.torque_per_activation.rows());
  problem.cost = Cost::sum_power;
  const Eigen::Index n = problem.torque_per_activation.cols();
  for (bool continuation : {false, true}) {
    for (double p : {15.0, 20.0, 25.0, 30.0, 40.0, 50.0}) {
      problem.exponent = p;
      ActivationSolver solver(axes_used, static_cast<int>(n));
      solver.settings.exponent_continuation = continuation;
      const ActivationSolution& s = solver.solve(problem);
      ASSERT_EQ(s.status, SolveStatus::optimal) << p << ": " << s.reason;
      double beta = 0.0;
      for (Eigen::Index i = 0; i < n; ++i) beta = std::max(beta, s.activations[i]);
      const Eigen::VectorXd w = Eigen::VectorXd::Constant(n, std::pow(1.0 / beta, p));
      EXPECT_LT(torque_error(problem.torque_per_activation, problem.torques, s.activations), kkt_tolerance) << p;
      EXPECT_LT(kkt_error(problem.torque_per_activation, w, p, s.activations, s.scaled_multipliers), kkt_tolerance)
          << p;
    }
  }
}

// The test's own KKT check of min Σ a^p s.t. A a = τ, G a <= g, 0 <= a <= 1 at (a, ν, λ), for
// the cost over its largest term, Σ (a/β)^p with β = max a (as inequalities_test.cpp, but so
// that at p = 100 no term falls into the subnormal range, where a^99 of a = 6e-4 keeps only a
// few digits): bound multipliers z = ∇f − Aᵀν + Gᵀλ, their complementarity relative to each
// muscle's own terms; λ >= 0, G a <= g and λ_k (g_k − G_k a) = 0 relative to the row's terms.
// ν is the solution's scaled_multipliers, λ its inequality_multipliers over β^p.
double kkt_error_with_rows(const ActivationProblem& problem, double p, const ActivationSolution& s) {
  const Eigen::MatrixXd& A = problem.torque_per_activation;
  const Eigen::MatrixXd& G = problem.inequality_matrix;
  const Eigen::VectorXd& a = s.activations;
  const double beta = a.maxCoeff();
  const Eigen::VectorXd& nu = s.scaled_multipliers;
  const Eigen::VectorXd lambda = s.inequality_multipliers * std::exp(-p * std::log(beta));
  double worst = 0.0;
  for (Eigen::Index i = 0; i < A.cols(); ++i) {
    const double grad = p / beta * std::pow(a[i] / beta, p - 1.0);
    const double scale = grad + A.col(i).cwiseAbs().dot(nu.cwiseAbs()) + G.col(i).cwiseAbs().dot(lambda.cwiseAbs());
    const double z = grad - A.col(i).dot(nu) + G.col(i).dot(lambda);
    if (scale > 0.0) worst = std::max(worst, (z > 0.0 ? z * a[i] : -z * (1.0 - a[i])) / scale);
  }
  for (Eigen::Index k = 0; k < G.rows(); ++k) {
    if (lambda[k] < 0.0) return std::numeric_limits<double>::infinity();
    const double slack = problem.inequality_bounds[k] - G.row(k).dot(a);
    const double row_scale = std::abs(problem.inequality_bounds[k]) + G.row(k).cwiseAbs().dot(a.transpose());
    worst = std::max(worst, std::max(-slack, 0.0) / row_scale);
    if (lambda[k] > 0.0) worst = std::max(worst, std::abs(slack) / row_scale);
  }
  return worst;
}

// `sinew pose --set UH=90 --torque UH=10 --cost sum_power --exponent P` up to P = 100, with and
// without the glenoid cone: optimal by the test's own KKT check, which includes G a <= g. The
// girdle's multipliers are down to 1e-88 of the elbow's at p = 100, the cuff's 1e-12 at p = 40
// (not_converged before the block split: p = 70-100 in both settings, 30 and 40 with the cone;
// 50 and 60 before the per-muscle curvature floor and the separate torque step).
TEST(Exponents, DefaultModelPoseUpToExponentOneHundred) {
  const Model model = load_default_model();
  Data data = make_data(model);
  data.q[model.coordinate_index("UH")] = M_PI / 2.0;
  evaluate(model, data);
  for (double p : {30.0, 40.0, 50.0, 60.0, 70.0, 100.0})
  for (bool stability : {false, true}) {
    StaticOptimisationSettings settings;
    settings.cost = Cost::sum_power;
    settings.exponent = p;
    settings.stability = stability;
    StaticOptimisation so = make_static_optimisation(model, data, settings);
    Eigen::VectorXd torques = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(model.coordinates.size()));
    torques[model.coordinate_index("UH")] = 10.0;
    const ActivationSolution& s = solve_static_optimisation(model, data, torques, HandLoad{}, false, so);
    ASSERT_EQ(s.status, SolveStatus::optimal) << p << ", " << stability << ": " << s.reason;
    EXPECT_LT(torque_error(so.problem.torque_per_activation, so.problem.torques, s.activations), kkt_tolerance);
    EXPECT_GE(s.activations.minCoeff(), 0.0);
    EXPECT_LE(s.activations.maxCoeff(), 1.0);
    EXPECT_LT(kkt_error_with_rows(so.problem, p, s), kkt_tolerance) << p << ", " << stability;
  }
}

// `sinew run --motion examples/arm_raise.mot --hand-load examples/arm_raise_hand_load.csv --cost
// sum_power --exponent 100`, frame by frame as the run solves them (warm-started along the motion):
// every frame optimal by the test's own KKT check. At t = 0.44 s the coarse answer of the block
// split stalled (an elbow muscle of negligible cost zigzagging to the primal method's iteration
// limit) and was not split: not_converged before the split from a stalled coarse answer.
TEST(Exponents, ArmRaiseUnderAHandLoadAtExponentOneHundred) {
  const Model model = load_default_model();
  const std::string examples = SINEW_SOURCE_DIR "/examples/";
  const Motion motion = motion_from_table(model, read_table(examples + "arm_raise.mot"), AngleUnit::degrees);
  const HandLoadSeries hand = hand_loads_from_table(read_table(examples + "arm_raise_hand_load.csv"), motion);
  RunLoads loads;
  loads.hand = &hand;
  RunSettings settings;
  settings.cost = Cost::sum_power;
  settings.exponent = 100.0;
  StaticOptimisation so = make_run_optimisation(model, settings, loads);
  Data data = make_data(model);
  Eigen::VectorXd torques = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(model.coordinates.size()));
  double worst = 0.0;
  for (int f = 0; f < motion.frames(); ++f) {
    evaluate_frame(model, motion, f, data);
    const double* h = hand.frame(f);
    const HandLoad load{Vec3(h[0], h[1], h[2]), Vec3(h[3], h[4], h[5])};
    static_torques(model, data, load, true, torques);
    const ActivationSolution& s = solve_static_optimisation(model, data, torques, load, true, so);
    ASSERT_EQ(s.status, SolveStatus::optimal) << "t " << motion.time[static_cast<std::size_t>(f)] << ": " << s.reason;
    EXPECT_LT(torque_error(so.problem.torque_per_activation, so.problem.torques, s.activations), kkt_tolerance) << f;
    const double e = kkt_error_with_rows(so.problem, 100.0, s);
    EXPECT_LT(e, kkt_tolerance) << f;
    worst = std::max(worst, e);
  }
  std::printf("arm_raise at p = 100: %d frames optimal, worst KKT (the test's own, with the rows) %.2g\n",
              motion.frames(), worst);
}

}  // namespace
}  // namespace sinew

namespace sinew {
namespace {

// Random problems shaped as the default model's girdle: rows asked for no torque (as SC and
// AC when only the arm is loaded) on which a block of muscles acts alone, and coupling muscles
// acting about them and about the loaded rows (as latissimus dorsi and pectoralis major). At
// high p every activation below the largest costs next to nothing, so the coupling muscles are
// recruited and the block must cancel their moments, while its multipliers are 1e-10 … 1e-80 of
// the loaded rows': the muscles of the block are then checked against their own tiny terms of
// stationarity. The test's own KKT check (every muscle against its own terms), and IPOPT (in
// units where the least max a is 1) on the cost, which no answer may undercut, and on the
// activations outside the block, which the cost determines to IPOPT's tolerance (the block's
// own cost is below IPOPT's).
constexpr int block_rows = 3, loaded_rows = 4, block_muscles = 8, coupling_muscles = 4, arm_muscles = 15;
constexpr int block_axes = block_rows + loaded_rows;
constexpr int block_total = block_muscles + coupling_muscles + arm_muscles;

ActivationProblem block_instance(std::mt19937& rng, double p) {
  std::normal_distribution<double> arm(0.0, 5.0);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(block_axes, block_total);
  for (int i = 0; i < block_muscles + coupling_muscles; ++i)
    for (int j = 0; j < block_rows; ++j) A(j, i) = arm(rng);
  for (int i = block_muscles; i < block_total; ++i)
    for (int j = block_rows; j < block_axes; ++j) A(j, i) = arm(rng);
  Eigen::VectorXd a0 = Eigen::VectorXd::Zero(block_total);
  for (int i = block_muscles + coupling_muscles; i < block_total; ++i) a0[i] = 0.05 + 0.4 * unit(rng);
  ActivationProblem problem = test::make_problem(A, A * a0);  // the block's rows: τ = 0
  problem.cost = Cost::sum_power;
  problem.exponent = p;
  return problem;
}

TEST(Exponents, BlocksOfNegligibleMultipliersOverRandomProblems) {
  ActivationSolver solver(block_axes, block_total);
  int compared = 0, coupled = 0;
  double worst_kkt = 0.0, worst_multiplier_ratio = 1.0;
  for (double p : {20.0, 50.0, 100.0}) {
    std::mt19937 rng(static_cast<unsigned>(7 * p));
    for (int k = 0; k < 6; ++k) {
      const ActivationProblem problem = block_instance(rng, p);
      const ActivationSolution& s = solver.solve(problem);
      ASSERT_EQ(s.status, SolveStatus::optimal) << "p " << p << " #" << k << ": " << s.reason;
      const Eigen::MatrixXd& A = problem.torque_per_activation;
      const Eigen::Index n = A.cols();
      const double beta = s.activations.maxCoeff();
      const Eigen::VectorXd w = Eigen::VectorXd::Constant(n, std::pow(1.0 / beta, p));
      const double e_kkt = kkt_error(A, w, p, s.activations, s.scaled_multipliers);
      EXPECT_LT(torque_error(A, problem.torques, s.activations), kkt_tolerance) << p << " #" << k;
      EXPECT_LT(e_kkt, kkt_tolerance) << p << " #" << k;
      worst_kkt = std::max(worst_kkt, e_kkt);
      if (s.activations.segment(block_muscles, coupling_muscles).maxCoeff() > 1e-3 * beta) ++coupled;
      const double block_weight = s.scaled_multipliers.head(block_rows).cwiseAbs().maxCoeff() /
                                  s.scaled_multipliers.tail(loaded_rows).cwiseAbs().maxCoeff();
      if (block_weight > 0.0) worst_multiplier_ratio = std::min(worst_multiplier_ratio, block_weight);
      if (k >= 3) continue;  // (IPOPT takes a second or more on some of these)
      const Eigen::VectorXd ones = Eigen::VectorXd::Ones(n);
      const double t = min_max_level(A, problem.torques, ones);
      const Eigen::VectorXd v = Eigen::VectorXd::Constant(n, std::pow(1.0 / t, p));
      Eigen::VectorXd reference;
      if (!test::ipopt_power_cost(A, problem.torques, v, p, ones, reference)) continue;
      double f = 0.0, f_reference = 0.0;
      for (Eigen::Index i = 0; i < n; ++i) {
        f += v[i] * std::pow(s.activations[i], p);
        f_reference += v[i] * std::pow(std::max(reference[i], 0.0), p);
      }
      EXPECT_LE(f, f_reference * (1.0 + 1e-10 * p)) << p << " #" << k;
      EXPECT_LT((s.activations - reference).tail(n - block_muscles).lpNorm<Eigen::Infinity>(), ipopt_tolerance)
          << p << " #" << k;
      ++compared;
    }
  }
  std::printf("18 block problems optimal, worst KKT %.2g, block multipliers down to %.2g of the loaded rows'; "
              "%d with the coupling muscles recruited, %d against IPOPT\n",
              worst_kkt, worst_multiplier_ratio, coupled, compared);
  EXPECT_GE(coupled, 12);  // the block must carry the coupling muscles' moments, or it tests nothing
  EXPECT_LT(worst_multiplier_ratio, 1e-10);
  EXPECT_GE(compared, 6);
}

}  // namespace
}  // namespace sinew
