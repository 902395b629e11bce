#pragma once
// Independent solvers the tests compare against: IPOPT (interior point NLP) and COIN-OR CLP.
#include <random>

#include <Eigen/Core>

#include "sinew/optimisation/problem.hpp"

namespace sinew::test {

// min Σ v_i a_i^p s.t. A a = τ, 0 <= a <= u, by IPOPT. Returns false unless IPOPT converged.
bool ipopt_power_cost(const Eigen::MatrixXd& A, const Eigen::VectorXd& tau,
                      const Eigen::VectorXd& v, double p, const Eigen::VectorXd& upper,
                      Eigen::VectorXd& a);

// The same with G a <= g as well.
bool ipopt_power_cost(const Eigen::MatrixXd& A, const Eigen::VectorXd& tau, const Eigen::MatrixXd& G,
                      const Eigen::VectorXd& g, const Eigen::VectorXd& v, double p,
                      const Eigen::VectorXd& upper, Eigen::VectorXd& a);

// min |A a - τ|² over 0 <= a <= u by IPOPT (the nearest achievable torques).
bool ipopt_least_squares(const Eigen::MatrixXd& A, const Eigen::VectorXd& tau,
                         const Eigen::VectorXd& upper, Eigen::VectorXd& a);

enum class ClpResult { optimal, infeasible, other };
// min cᵀx s.t. row_lower <= E x <= row_upper, col_lower <= x <= col_upper, by CLP.
ClpResult clp_solve(const Eigen::MatrixXd& E, const Eigen::VectorXd& row_lower,
                    const Eigen::VectorXd& row_upper, const Eigen::VectorXd& c,
                    const Eigen::VectorXd& col_lower, const Eigen::VectorXd& col_upper,
                    Eigen::VectorXd& x, double& objective);

// A random 7 x 35-like problem that is feasible by construction: τ = A a0, 0 <= a0 <= 1 with
// some entries at the bounds. Moment arms of both signs, torque scale ~10 N·m.
struct RandomProblem {
  Eigen::MatrixXd A;
  Eigen::VectorXd tau;
};
RandomProblem random_feasible(std::mt19937& rng, int axes, int muscles);

inline ActivationProblem make_problem(const Eigen::MatrixXd& A, const Eigen::VectorXd& tau) {
  ActivationProblem p;
  p.torque_per_activation = A;
  p.torques = tau;
  return p;
}

}  // namespace sinew::test
