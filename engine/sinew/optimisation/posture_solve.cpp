#include "sinew/optimisation/posture_solve.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "sinew/optimisation/model_problem.hpp"
#include "sinew/optimisation/problem_limits.hpp"

namespace sinew {

namespace {

// Why an unstable request fails, with the nearest reachable force's angle outside the rim.
std::string dislocation(const Model& model, GlenoidStability& stability, const ActivationProblem& problem) {
  Eigen::VectorXd a;
  GlenoidLoad load;
  if (!nearest_glenoid_force(model, stability, problem, a, load))
    return "the humerus would dislocate: no activations that meet the torques keep the GH force inside the glenoid";
  char text[240];
  if (!load.compressive)
    std::snprintf(text, sizeof text,
                  "the humerus would dislocate: the nearest reachable force pulls the head out of the socket "
                  "(%.1f deg from the glenoid normal)", load.angle * 180.0 / M_PI);
  else
    std::snprintf(text, sizeof text,
                  "the humerus would dislocate: the nearest reachable force points %.1f deg outside the glenoid rim "
                  "(%.1f deg from the normal, %.0f N)",
                  degrees_outside_rim(load), load.angle * 180.0 / M_PI, load.force.norm());
  return text;
}

std::string girdle_indeterminate(const Model& model, const GirdleEquilibrium& girdle) {
  char text[200];
  std::snprintf(text, sizeof text, "the thorax contact forces are not determined at this posture: the %s and %s "
                "balance see them through a matrix of conditioning %.2g (below %.0e); --seven-axes solves without them",
                model.coordinates[girdle.pivot[0]].name.c_str(), model.coordinates[girdle.pivot[1]].name.c_str(),
                girdle.conditioning, kGirdlePivotConditioning);
  return text;
}

// Whether the torques are out of reach with the thorax contact compressive alone (rows [0,
// contact_end) of G), the other inequality rows left out.
bool lifts_off(const ActivationProblem& problem, int contact_end, int rows) {
  ActivationProblem contact_only = problem;
  contact_only.inequality_matrix.bottomRows(rows - contact_end).setZero();
  contact_only.inequality_bounds.tail(rows - contact_end).setOnes();
  ActivationSolver solver(static_cast<int>(problem.torques.size()), static_cast<int>(problem.max_force.size()), rows);
  const ActivationSolution& s = solver.solve(contact_only);
  return s.status == SolveStatus::infeasible && s.inequalities_unmet;
}

constexpr const char* kLiftOff =
    "the scapula would lift off the thorax: no activations that meet the torques keep both guide points "
    "(TS, AI) pressed on it";

}  // namespace

bool stability_supported(Cost cost, double exponent) {
  switch (cost) {
    case Cost::sum_squares:
    case Cost::force_ratio_squared: return true;
    case Cost::sum_power:
    case Cost::stress: return exponent > 1.0 && exponent <= ActivationSolverSettings{}.dual_exponent_limit;
    case Cost::min_max: return false;
  }
  return false;
}

std::string check_cost_magnitudes(const Model& model, Cost cost, double exponent) {
  ActivationProblem p;
  make_activation_problem(model, 1, p);  // F_max and PCSA of every line
  p.cost = cost;
  p.exponent = exponent;
  return check_magnitudes(p);
}

PostureSolver::PostureSolver(const Model& model, const Data& data, const PostureSolveOptions& options)
    : girdle_asked_(options.girdle),
      inequalities_(stability_supported(options.cost, options.exponent)),
      balanced_(girdle_asked_ && inequalities_),
      stable_(model.glenoid.enabled && options.stability && inequalities_),
      girdle_(balanced_ ? std::make_unique<GirdleEquilibrium>(make_girdle_equilibrium(model, data, 0, options.balance_sc_y))
                        : nullptr),
      axes_(balanced_ ? girdle_->axes : options.axes),
      contact_rows_(balanced_ ? girdle_contact_rows : 0),
      rows_(contact_rows_ + (stable_ ? glenoid_stability_rows(model) : 0)),
      solver_(static_cast<int>(axes_.size()), static_cast<int>(model.lines.size()), rows_),
      ranges_(static_cast<int>(axes_.size()), static_cast<int>(model.lines.size())),
      reactions_(make_joint_reactions(model)),
      torques_(Eigen::VectorXd::Zero(static_cast<Eigen::Index>(model.coordinates.size()))) {
  problem_.cost = options.cost;
  problem_.exponent = options.exponent;
}

bool PostureSolver::accepts_torque(int c) const {
  const bool pivot = balanced_ && (c == girdle_->pivot[0] || c == girdle_->pivot[1]);
  return pivot || std::find(axes_.begin(), axes_.end(), c) != axes_.end();
}

bool PostureSolver::solve(const Model& model, const Data& data, const PostureLoads& loads) {
  const bool weights = loads.hand_given && loads.weights;
  torques_.setZero();
  if (loads.hand_given) static_torques(model, data, loads.hand, weights, torques_);
  for (const auto& [c, tau] : loads.torques) torques_[c] += tau;
  const Cost cost = problem_.cost;
  const double exponent = problem_.exponent;
  make_activation_problem(model, static_cast<int>(axes_.size()), problem_);
  problem_.cost = cost;
  problem_.exponent = exponent;
  problem_.inequality_matrix = Eigen::MatrixXd::Zero(rows_, static_cast<Eigen::Index>(model.lines.size()));
  problem_.inequality_bounds = Eigen::VectorXd::Zero(rows_);
  fill_activation_problem(model, data, axes_, torques_, problem_);
  infeasible_cause_.clear();
  indeterminate_.clear();
  reacted_ = false;
  if (balanced_ && !fill_girdle_equilibrium(model, data, torques_, *girdle_, problem_)) {
    indeterminate_ = girdle_indeterminate(model, *girdle_);
    return false;
  }
  if (stable_) {
    stability_ = std::make_unique<GlenoidStability>(
        make_glenoid_stability(model, static_cast<int>(axes_.size()), contact_rows_));
    fill_glenoid_stability(model, data, loads.hand, weights, *stability_, problem_);
  }
  // Asked and achieved torques about each axis as the user gave them (the girdle rows'
  // right-hand sides have the contact's share of the pivots' torques taken out).
  requested_ = problem_.torques;
  if (balanced_) {
    offsets_ = girdle_->row_offsets;
    requested_ += offsets_;
  }
  const ActivationSolution& solution = solver_.solve(problem_);
  if (solution.inequalities_unmet)
    infeasible_cause_ = balanced_ && lifts_off(problem_, stable_ ? stability_->first_row : rows_, rows_) ? kLiftOff
                        : stable_ ? dislocation(model, *stability_, problem_)
                                  : std::string();
  ranges_shown_ = ranges_.compute(problem_.torque_per_activation, problem_.torques);
  if (balanced_)
    for (size_t k = 0; k < ranges_shown_.size(); ++k) {
      ranges_shown_[k].min += girdle_->row_offsets[static_cast<Eigen::Index>(k)];
      ranges_shown_[k].max += girdle_->row_offsets[static_cast<Eigen::Index>(k)];
    }
  // The reactions of the solved tensions against the loads the torques were computed from, and
  // the thorax contact that balances the girdle.
  reacted_ = solution.status == SolveStatus::optimal;
  if (reacted_ && balanced_) thorax_contact_forces(*girdle_, solution.activations);
  if (reacted_)
    compute_joint_reactions(model, data, solution.activations.cwiseProduct(problem_.max_force), loads.hand, weights,
                            reactions_, contact());
  return true;
}

}  // namespace sinew
