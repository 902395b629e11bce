#pragma once
// One posture's static optimisation as `sinew pose` and the Python binding ask for it: the
// requested torques (explicit ones plus, with a hand load, those of the load and the segment
// weights: loads/static_torques.hpp); the activation problem about the constrained axes, or
// with the whole shoulder girdle in equilibrium on the thorax contact where the model has one
// (loads/girdle_equilibrium.hpp); the glenohumeral stability rows where the model has a glenoid
// (loads/glenoid_stability.hpp) — both where the cost is solved with inequalities; the feasible
// range of every axis (feasible_range.hpp); and, when optimal, the joint reactions of the solved
// tensions (loads/joint_reactions.hpp). The problem itself is static_optimisation.hpp's, which
// `sinew run` solves frame by frame; this adds what one posture's report needs. Made for one
// evaluated posture (the girdle's pivots are chosen there); solve() may be called again for
// other loads, or at other postures.
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "sinew/loads/girdle_equilibrium.hpp"
#include "sinew/loads/glenoid_stability.hpp"
#include "sinew/loads/joint_reactions.hpp"
#include "sinew/loads/static_torques.hpp"
#include "sinew/model/data.hpp"
#include "sinew/model/model.hpp"
#include "sinew/optimisation/activation_solver.hpp"
#include "sinew/optimisation/feasible_range.hpp"
#include "sinew/optimisation/problem.hpp"
#include "sinew/optimisation/static_optimisation.hpp"

namespace sinew {

// What the muscles must balance at the posture.
struct PostureLoads {
  std::vector<std::pair<int, double>> torques;  // explicit torques: (coordinate, N·m), added in order
  bool hand_given = false;  // a hand load is part of the loads (even a zero one: the weights act)
  HandLoad hand;            // at Model::hand_point, world frame
  bool weights = false;     // with a hand load: add the segment weights
};

struct PostureSolveOptions {
  Cost cost = Cost::sum_squares;
  double exponent = 2.0;
  bool stability = true;      // glenohumeral stability where the model has a glenoid
  bool girdle = true;         // the girdle in equilibrium (asked: the model has the contact, and
                              // neither the seed's seven axes nor other axes were asked for)
  bool conoid = true;         // with the girdle: the conoid ligament held where the model has it
  bool balance_sc_y = false;  // with the girdle but no ligament: balance SC.y as well
  std::vector<int> axes;      // the constrained axes when the girdle is not balanced
};

// The criterion's derived magnitudes for this model's muscles (optimisation/problem_limits.hpp):
// "" when fine, else what is wrong.
std::string check_cost_magnitudes(const Model& model, Cost cost, double exponent);

class PostureSolver {
 public:
  PostureSolver(const Model& model, const Data& data, const PostureSolveOptions& options);
  PostureSolver(const PostureSolver&) = delete;  // points into its own workspace
  PostureSolver& operator=(const PostureSolver&) = delete;

  // Solves at the evaluated posture in `data`. False when the girdle's contact forces are not
  // determined at this posture (indeterminate() says why): nothing is solved. ranges = false
  // leaves the feasible ranges for compute_ranges() (an app that does not show them yet).
  bool solve(const Model& model, const Data& data, const PostureLoads& loads, bool ranges = true);
  // The feasible ranges of the last solved problem, if solve() left them (and the problem
  // is still the last solve's); each LP warm-starts from its basis at the previous ranges.
  void compute_ranges();
  bool ranges_computed() const { return ranges_computed_; }
  const FeasibleRanges& feasible_ranges() const { return ranges_; }

  bool stable() const { return so_.stability; }          // stability rows applied
  bool balanced() const { return so_.girdle; }           // the girdle in equilibrium
  bool girdle_asked() const { return girdle_asked_; }    // asked for (not applied with this cost unless balanced)
  const std::vector<int>& axes() const { return so_.axes; }
  const GirdleEquilibrium* girdle() const { return so_.girdle ? &*so_.girdle_equilibrium : nullptr; }
  // Whether an explicit torque about coordinate c is part of the problem: an axis, or one of
  // the girdle's pivots (whose balance gives the contact forces).
  bool accepts_torque(int c) const;

  const StaticOptimisation& static_optimisation() const { return so_; }
  const ActivationProblem& problem() const { return so_.problem; }
  const ActivationSolution& solution() const { return *solution_; }
  // [axes] N·m, the torques as asked about each axis (the problem's right-hand sides plus the
  // girdle rows' contact share).
  const Eigen::VectorXd& requested() const { return so_.requested; }
  // [axes] the girdle rows' contact share of the requested torques (zero without the girdle).
  const Eigen::VectorXd& offsets() const { return so_.offsets; }
  // Feasible range of every axis within the same constraints (box, contact, stability), in the
  // torques as asked; those of the last solve when ranges_computed().
  const std::vector<AxisRange>& ranges() const { return ranges_shown_; }
  // Infeasible only because of the inequality rows: why (dislocation, lift-off); "" otherwise.
  const std::string& infeasible_cause() const { return infeasible_cause_; }
  // The girdle's contact forces not determined at this posture: why; "" otherwise.
  const std::string& indeterminate() const { return indeterminate_; }
  // Joint reactions of the solved tensions against the loads and, with the girdle, the thorax
  // contact; valid when reacted().
  const JointReactions& reactions() const { return reactions_; }
  const ThoraxContact* contact() const { return contact_; }
  bool reacted() const { return reacted_; }

 private:
  bool girdle_asked_;
  StaticOptimisation so_;
  const ActivationSolution* solution_;
  FeasibleRanges ranges_;
  std::vector<AxisRange> ranges_shown_;
  JointReactions reactions_;
  Eigen::VectorXd torques_;  // [n_coordinates] N·m, requested
  std::string infeasible_cause_, indeterminate_;
  const ThoraxContact* contact_ = nullptr;
  bool reacted_ = false;
  bool solved_ = false, ranges_computed_ = false;
};

}  // namespace sinew
