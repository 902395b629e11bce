#include "reference_solvers.hpp"

#include <cmath>
#include <cstdio>
#include <vector>

#include <coin/ClpSimplex.hpp>
#include <coin/IpIpoptApplication.hpp>
#include <coin/IpTNLP.hpp>

namespace sinew::test {

namespace {
using Ipopt::Index;
using Ipopt::Number;

// f(a) = Σ v a^p (least_squares = false) or ½|A a - τ|² (no constraints), dense Jacobian.
class BoxNlp : public Ipopt::TNLP {
 public:
  BoxNlp(const Eigen::MatrixXd& A, const Eigen::VectorXd& tau, const Eigen::VectorXd& v, double p,
         const Eigen::VectorXd& upper, bool least_squares)
      : A_(A), tau_(tau), v_(v), p_(p), upper_(upper), ls_(least_squares), a_(A.cols()) {}
  // Adds the rows G a <= g after A a = τ.
  void set_inequalities(const Eigen::MatrixXd& G, const Eigen::VectorXd& g) {
    G_ = &G;
    g_ = &g;
  }

  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac, Index& nnz_h, IndexStyleEnum& style) override {
    n = static_cast<Index>(A_.cols());
    m = ls_ ? 0 : static_cast<Index>(A_.rows() + (G_ ? G_->rows() : 0));
    nnz_jac = m * n;
    nnz_h = ls_ ? n * (n + 1) / 2 : n;
    style = C_STYLE;
    return true;
  }
  bool get_bounds_info(Index n, Number* xl, Number* xu, Index m, Number* gl, Number* gu) override {
    for (Index i = 0; i < n; ++i) { xl[i] = 0.0; xu[i] = upper_[i]; }
    const Index equalities = static_cast<Index>(A_.rows());
    for (Index j = 0; j < m; ++j) {
      gl[j] = j < equalities ? tau_[j] : -1e19;  // (IPOPT's minus infinity)
      gu[j] = j < equalities ? tau_[j] : (*g_)[j - equalities];
    }
    return true;
  }
  bool get_starting_point(Index n, bool, Number* x, bool, Number*, Number*, Index, bool, Number*) override {
    for (Index i = 0; i < n; ++i) x[i] = 0.5 * upper_[i];
    return true;
  }
  bool eval_f(Index n, const Number* x, bool, Number& f) override {
    const Eigen::Map<const Eigen::VectorXd> a(x, n);
    if (ls_) { f = 0.5 * (A_ * a - tau_).squaredNorm(); return true; }
    f = 0.0;
    for (Index i = 0; i < n; ++i) f += v_[i] * std::pow(x[i], p_);
    return true;
  }
  bool eval_grad_f(Index n, const Number* x, bool, Number* g) override {
    const Eigen::Map<const Eigen::VectorXd> a(x, n);
    if (ls_) { Eigen::Map<Eigen::VectorXd>(g, n) = A_.transpose() * (A_ * a - tau_); return true; }
    for (Index i = 0; i < n; ++i) g[i] = p_ * v_[i] * std::pow(x[i], p_ - 1.0);
    return true;
  }
  bool eval_g(Index n, const Number* x, bool, Index m, Number* g) override {
    const Eigen::Map<const Eigen::VectorXd> a(x, n);
    Eigen::Map<Eigen::VectorXd>(g, A_.rows()) = A_ * a;
    if (G_) Eigen::Map<Eigen::VectorXd>(g + A_.rows(), G_->rows()) = *G_ * a;
    (void)m;
    return true;
  }
  bool eval_jac_g(Index n, const Number*, bool, Index m, Index, Index* row, Index* col,
                  Number* values) override {
    for (Index j = 0, k = 0; j < m; ++j)
      for (Index i = 0; i < n; ++i, ++k) {
        if (values) values[k] = j < A_.rows() ? A_(j, i) : (*G_)(j - A_.rows(), i);
        else { row[k] = j; col[k] = i; }
      }
    return true;
  }
  bool eval_h(Index n, const Number* x, bool, Number factor, Index, const Number*, bool, Index,
              Index* row, Index* col, Number* values) override {
    if (ls_) {
      const Eigen::MatrixXd H = A_.transpose() * A_;
      for (Index i = 0, k = 0; i < n; ++i)
        for (Index j = 0; j <= i; ++j, ++k) {
          if (values) values[k] = factor * H(i, j);
          else { row[k] = i; col[k] = j; }
        }
      return true;
    }
    for (Index i = 0; i < n; ++i) {
      if (values) values[i] = factor * p_ * (p_ - 1.0) * v_[i] * std::pow(x[i], p_ - 2.0);
      else { row[i] = i; col[i] = i; }
    }
    return true;
  }
  void finalize_solution(Ipopt::SolverReturn status, Index n, const Number* x, const Number*,
                         const Number*, Index, const Number*, const Number*, Number,
                         const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) override {
    // (a tiny step: IPOPT can improve no further, as happens for Σ a^100 at the tight
    // complementarity tolerance set below; the tests compare what it has)
    ok_ = status == Ipopt::SUCCESS || status == Ipopt::STOP_AT_ACCEPTABLE_POINT ||
          status == Ipopt::STOP_AT_TINY_STEP;
    if (!ok_) std::fprintf(stderr, "IPOPT status %d\n", static_cast<int>(status));
    a_ = Eigen::Map<const Eigen::VectorXd>(x, n);
  }

  bool ok_ = false;

 private:
  const Eigen::MatrixXd& A_;
  const Eigen::VectorXd& tau_;
  Eigen::VectorXd v_;
  double p_;
  const Eigen::VectorXd& upper_;
  bool ls_;
  const Eigen::MatrixXd* G_ = nullptr;
  const Eigen::VectorXd* g_ = nullptr;

 public:
  Eigen::VectorXd a_;
};

bool run_ipopt(BoxNlp* nlp, Eigen::VectorXd& a) {
  Ipopt::SmartPtr<Ipopt::TNLP> holder = nlp;
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
  app->Options()->SetIntegerValue("print_level", 0);
  app->Options()->SetStringValue("sb", "yes");
  app->Options()->SetNumericValue("tol", 1e-12);
  app->Options()->SetIntegerValue("max_iter", 3000);
  // Σ a^1.5 has an unbounded Hessian at a = 0, where IPOPT may stall short of 1e-12.
  app->Options()->SetNumericValue("acceptable_tol", 1e-9);
  app->Options()->SetNumericValue("bound_relax_factor", 0.0);  // a^(p-1) needs a >= 0
  // Complementarity to 1e-14 (its default, 1e-4, lets a muscle whose bound multiplier is
  // nearly 0 sit at 1e-4 when its optimum is 0).
  app->Options()->SetNumericValue("compl_inf_tol", 1e-14);
  if (app->Initialize() != Ipopt::Solve_Succeeded) return false;
  app->OptimizeTNLP(holder);
  a = nlp->a_;
  return nlp->ok_;
}
}  // namespace

bool ipopt_power_cost(const Eigen::MatrixXd& A, const Eigen::VectorXd& tau,
                      const Eigen::VectorXd& v, double p, const Eigen::VectorXd& upper,
                      Eigen::VectorXd& a) {
  return run_ipopt(new BoxNlp(A, tau, v, p, upper, false), a);
}

bool ipopt_power_cost(const Eigen::MatrixXd& A, const Eigen::VectorXd& tau, const Eigen::MatrixXd& G,
                      const Eigen::VectorXd& g, const Eigen::VectorXd& v, double p,
                      const Eigen::VectorXd& upper, Eigen::VectorXd& a) {
  auto* nlp = new BoxNlp(A, tau, v, p, upper, false);
  nlp->set_inequalities(G, g);
  return run_ipopt(nlp, a);
}

bool ipopt_least_squares(const Eigen::MatrixXd& A, const Eigen::VectorXd& tau,
                         const Eigen::VectorXd& upper, Eigen::VectorXd& a) {
  return run_ipopt(new BoxNlp(A, tau, Eigen::VectorXd::Ones(A.cols()), 2.0, upper, true), a);
}

ClpResult clp_solve(const Eigen::MatrixXd& E, const Eigen::VectorXd& row_lower,
                    const Eigen::VectorXd& row_upper, const Eigen::VectorXd& c,
                    const Eigen::VectorXd& col_lower, const Eigen::VectorXd& col_upper,
                    Eigen::VectorXd& x, double& objective) {
  const int rows = static_cast<int>(E.rows()), cols = static_cast<int>(E.cols());
  std::vector<CoinBigIndex> start(cols + 1);
  std::vector<int> index;
  std::vector<double> value;
  for (int i = 0; i < cols; ++i) {
    start[i] = static_cast<CoinBigIndex>(index.size());
    for (int j = 0; j < rows; ++j)
      if (E(j, i) != 0.0) { index.push_back(j); value.push_back(E(j, i)); }
  }
  start[cols] = static_cast<CoinBigIndex>(index.size());
  ClpSimplex model;
  model.setLogLevel(0);
  model.loadProblem(cols, rows, start.data(), index.data(), value.data(), col_lower.data(),
                    col_upper.data(), c.data(), row_lower.data(), row_upper.data());
  model.setPrimalTolerance(1e-10);
  model.setDualTolerance(1e-10);
  model.dual();
  if (model.isProvenPrimalInfeasible()) return ClpResult::infeasible;
  if (!model.isProvenOptimal()) return ClpResult::other;
  x = Eigen::Map<const Eigen::VectorXd>(model.getColSolution(), cols);
  objective = model.objectiveValue();
  return ClpResult::optimal;
}

RandomProblem random_feasible(std::mt19937& rng, int axes, int muscles) {
  std::normal_distribution<double> arm(0.0, 5.0);       // N·m per unit activation
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  RandomProblem p{Eigen::MatrixXd(axes, muscles), Eigen::VectorXd(axes)};
  for (int i = 0; i < muscles; ++i)
    for (int j = 0; j < axes; ++j) p.A(j, i) = arm(rng);
  Eigen::VectorXd a0(muscles);
  for (int i = 0; i < muscles; ++i) {
    const double r = unit(rng);
    a0[i] = r < 0.15 ? 0.0 : r > 0.9 ? 1.0 : unit(rng);
  }
  p.tau = p.A * a0;
  return p;
}

}  // namespace sinew::test
