#pragma once
// The strength envelope (SPEC §4): for every constrained axis k, the least and the largest
// torque the muscles can produce about it at this posture while every other axis keeps its
// requested torque,
//   max / min (A a)_k  s.t.  (A a)_j = τ_j for j != k,  0 <= a <= 1,
// two LPs per axis (dense bounded simplex), and G a <= g as well where the problem has
// inequality rows (the girdle's contact, glenohumeral stability), through a slack column per row:
// G a + s = g, 0 <= s <= g + Σ max(0, -G) (the most slack a box activation can leave).
// Sized at construction; compute() allocates nothing.
//
// Each of the LPs starts from its own optimal basis of the previous compute() (DenseLp's warm
// start) where that basis is still feasible: after a small change of posture or load the
// optimum is a few pivots away, or none, instead of a phase 1 from scratch. The answers are
// the cold ones (each LP's optimum is certified either way); only the pivots differ. The bases
// are this workspace's, not the model's.
#include <vector>

#include <Eigen/Core>

#include "sinew/optimisation/dense_lp.hpp"
#include "sinew/optimisation/problem.hpp"

namespace sinew {

class FeasibleRanges {
 public:
  // inequalities: the rows of G a <= g the problems carry (0: none).
  FeasibleRanges(int axes, int muscles, int inequalities = 0);

  const std::vector<AxisRange>& compute(const Eigen::MatrixXd& torque_per_activation,
                                        const Eigen::VectorXd& torques);
  // The problem's axes, box and inequality rows (sizes as the constructor's).
  const std::vector<AxisRange>& compute(const ActivationProblem& problem);
  const std::vector<AxisRange>& ranges() const { return ranges_; }
  int iterations() const { return iterations_; }  // simplex pivots of the last compute()
  int warm_starts() const { return warm_starts_; }  // LPs of the last compute() started warm
  // false: every LP starts cold (phase 1), as without the previous compute().
  bool warm_start = true;

 private:
  DenseLp lp_;
  const std::vector<AxisRange>& compute(const Eigen::MatrixXd& A, const Eigen::VectorXd& tau,
                                        const Eigen::MatrixXd* G, const Eigen::VectorXd* g);
  int muscles_, inequalities_;
  Eigen::MatrixXd others_;  // [(axes - 1 + inequalities) x (muscles + inequalities)] A without row k; [G I]
  Eigen::VectorXd others_tau_, cost_, start_, lower_, upper_;
  Eigen::VectorXd start_view_;  // [cols] the start of this compute()'s LPs (DenseLp takes a VectorXd)
  std::vector<AxisRange> ranges_;
  std::vector<LpBasis> bases_;  // [2 axes] the max's and the min's last optimal basis per axis
  int iterations_ = 0, warm_starts_ = 0;
};

// Ranges computed on a problem whose right-hand sides are the requested torques less `offsets`
// (StaticOptimisation::offsets: the girdle's contact share of each row), moved back into the
// torques as asked. An empty `offsets` (no girdle) leaves them as they are.
void shift_to_requested(std::vector<AxisRange>& ranges, const Eigen::VectorXd& offsets);

}  // namespace sinew
