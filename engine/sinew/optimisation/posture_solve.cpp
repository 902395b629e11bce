#include "sinew/optimisation/posture_solve.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "sinew/optimisation/model_problem.hpp"
#include "sinew/optimisation/problem_limits.hpp"

namespace sinew {

std::string check_cost_magnitudes(const Model& model, Cost cost, double exponent) {
  ActivationProblem p;
  make_activation_problem(model, 1, p);  // F_max and PCSA of every line
  p.cost = cost;
  p.exponent = exponent;
  return check_magnitudes(p);
}

namespace {
StaticOptimisationSettings static_settings(const PostureSolveOptions& options) {
  StaticOptimisationSettings s;
  s.cost = options.cost;
  s.exponent = options.exponent;
  s.axes = options.axes;
  s.girdle = options.girdle;
  s.conoid = options.conoid;
  s.balance_sc_y = options.balance_sc_y;
  s.stability = options.stability;
  return s;
}
}  // namespace

PostureSolver::PostureSolver(const Model& model, const Data& data, const PostureSolveOptions& options)
    : girdle_asked_(options.girdle),
      so_(make_static_optimisation(model, data, static_settings(options))),
      solution_(&so_.solver.solution()),
      ranges_(static_cast<int>(so_.axes.size()), static_cast<int>(model.lines.size()),
              static_cast<int>(so_.problem.inequality_matrix.rows())),
      reactions_(make_joint_reactions(model)),
      torques_(Eigen::VectorXd::Zero(static_cast<Eigen::Index>(model.coordinates.size()))) {}

bool PostureSolver::accepts_torque(int c) const {
  const GirdleEquilibrium* g = so_.girdle ? &*so_.girdle_equilibrium : nullptr;
  const bool pivot = g && std::find(g->pivot.begin(), g->pivot.begin() + g->supports, c) != g->pivot.begin() + g->supports;
  return pivot || std::find(so_.axes.begin(), so_.axes.end(), c) != so_.axes.end();
}

bool PostureSolver::solve(const Model& model, const Data& data, const PostureLoads& loads, bool ranges) {
  const bool weights = loads.hand_given && loads.weights;
  torques_.setZero();
  if (loads.hand_given) static_torques(model, data, loads.hand, weights, torques_);
  for (const auto& [c, tau] : loads.torques) torques_[c] += tau;
  infeasible_cause_.clear();
  indeterminate_.clear();
  reacted_ = false;
  contact_ = nullptr;
  solved_ = ranges_computed_ = false;
  solution_ = &solve_static_optimisation(model, data, torques_, loads.hand, weights, so_);
  if (solution_ == &so_.indeterminate) {
    indeterminate_ = so_.indeterminate.reason;
    return false;
  }
  solved_ = true;
  infeasible_cause_ = inequality_cause(model, so_, *solution_);
  if (ranges) compute_ranges();
  // The reactions of the solved tensions against the loads the torques were computed from, and
  // the thorax contact that balances the girdle.
  reacted_ = solution_->status == SolveStatus::optimal;
  contact_ = thorax_contact(so_, *solution_);
  if (reacted_)
    compute_joint_reactions(model, data, solution_->activations.cwiseProduct(so_.problem.max_force), loads.hand,
                            weights, reactions_, contact_);
  return true;
}

void PostureSolver::compute_ranges() {
  if (!solved_ || ranges_computed_) return;
  // Ranges within the same constraints (the contact pressing, the GH force in the cone), in the
  // torques as asked: the problem's right-hand sides plus the girdle's offsets.
  ranges_shown_ = ranges_.compute(so_.problem);
  shift_to_requested(ranges_shown_, so_.offsets);
  ranges_computed_ = true;
}

}  // namespace sinew
