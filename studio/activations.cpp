#include "activations.hpp"

#include <algorithm>

#include "ranges_worker.hpp"
#include "sinew/loads/girdle_equilibrium.hpp"
#include "sinew/loads/static_torques.hpp"
#include "sinew/optimisation/model_problem.hpp"
#include "sinew/optimisation/posture_solve.hpp"

namespace sinew::studio {

// The engine's posture solve, as `sinew pose` asks for it, kept between evaluations so that
// every interaction warm-starts from the last solution. Rebuilt when the criterion, the
// constrained axes or the muscles' strength change (the problem takes F_max when it is made).
struct SolverCache {
  SolverCache(const Model& model, const Data& data, const PostureSolveOptions& o, Criterion c, std::vector<bool> k,
              std::uint64_t muscles)
      : criterion(c), stability(o.stability), constrained(std::move(k)), muscle_version(muscles), solver(model, data, o) {}
  Criterion criterion;
  bool stability;
  std::vector<bool> constrained;
  std::uint64_t muscle_version;
  PostureSolver solver;
};

namespace {

void required_torques(Document& doc) {
  auto& tau = doc.solve.required_torque;
  tau.setZero(static_cast<int>(doc.model.coordinates.size()));
  HandLoad hand;
  if (doc.loads.use_hand_load) hand.force = doc.loads.hand_force;
  // As `sinew pose`: the weights join a hand load; requested torques stand alone.
  if (doc.loads.use_hand_load) static_torques(doc.model, doc.data, hand, doc.settings.segment_weights, tau);
  else tau += doc.loads.torque;
}

SolveStatus from_engine(sinew::SolveStatus s) {
  switch (s) {
    case sinew::SolveStatus::optimal: return SolveStatus::optimal;
    case sinew::SolveStatus::infeasible: return SolveStatus::infeasible;
    case sinew::SolveStatus::not_converged: return SolveStatus::not_converged;
  }
  return SolveStatus::not_converged;
}

// `sinew pose`'s choice: the whole girdle in equilibrium on the thorax contact with the seed's
// axes (the default), or exactly the axes the user constrained otherwise; glenohumeral
// stability wherever the model has a glenoid, unless it is switched off.
PostureSolveOptions solve_options(const Document& doc) {
  const Model& m = doc.model;
  ActivationProblem cost;
  set_cost(doc.settings.criterion, cost);
  PostureSolveOptions o;
  o.cost = cost.cost;
  o.exponent = cost.exponent;
  o.stability = doc.settings.stability;
  std::vector<int> axes;
  for (int c = 0; c < int(m.coordinates.size()); ++c)
    if (doc.settings.constrained[c]) axes.push_back(c);
  std::vector<int> seed = default_constrained_axes(m);
  std::sort(seed.begin(), seed.end());
  o.girdle = has_girdle_equilibrium(m) && axes == seed;
  if (!o.girdle) o.axes = axes;
  return o;
}

void clear_ranges(SolveResult& s, int coordinates) {
  s.has_feasible_range = false;
  s.feasible_low.setZero(coordinates);
  s.feasible_high.setZero(coordinates);
  s.range_known.assign(static_cast<std::size_t>(coordinates), false);
  s.ranges_version = 0;
}

}  // namespace

void solve_activations(Document& doc) {
  auto& s = doc.solve;
  const Model& m = doc.model;
  const int nl = static_cast<int>(m.lines.size()), nq = static_cast<int>(m.coordinates.size());
  s.activation.setZero(nl);
  s.failing_axes.clear();
  s.ranges_pending = false;
  s.ranges_requested = false;
  // With the ranges on a worker, the last ones stay shown until the next arrive (a drag's
  // bands then follow it a frame behind instead of blinking off each frame).
  const bool keep_shown_ranges = doc.ranges_worker && doc.ranges_wanted && s.range_known.size() == std::size_t(nq);
  if (!keep_shown_ranges) clear_ranges(s, nq);
  s.note.clear();
  s.reacted = false;
  s.has_contact = false;
  s.glenoid = GlenoidLoad{};
  required_torques(doc);
  if (nl == 0) {
    s.status = SolveStatus::no_lines;
    clear_ranges(s, nq);
    return;
  }
  if (!doc.solver || doc.solver->criterion != doc.settings.criterion || doc.solver->stability != doc.settings.stability ||
      doc.solver->constrained != doc.settings.constrained || doc.solver->muscle_version != doc.muscle_version)
    doc.solver = std::make_shared<SolverCache>(m, doc.data, solve_options(doc), doc.settings.criterion, doc.settings.constrained,
                                               doc.muscle_version);
  // The loads as `sinew pose` takes them: a hand load with the segment weights (unless switched
  // off), or explicit torques about the axes the problem has (constrained axes, the girdle's pivots).
  const auto pose_loads = [&](const PostureSolver& solver) {
    PostureLoads loads;
    loads.hand_given = doc.loads.use_hand_load;
    if (doc.loads.use_hand_load) loads.hand.force = doc.loads.hand_force;
    loads.weights = doc.loads.use_hand_load && doc.settings.segment_weights;
    if (!doc.loads.use_hand_load)
      for (int c = 0; c < nq; ++c)
        if (doc.loads.torque[c] != 0.0 && solver.accepts_torque(c)) loads.torques.emplace_back(c, doc.loads.torque[c]);
    return loads;
  };
  const bool ranges = doc.ranges_wanted;
  const bool ranges_now = ranges && !doc.ranges_worker;  // else handed over once solved
  bool solved = doc.solver->solver.solve(m, doc.data, pose_loads(doc.solver->solver), ranges_now);
  if (!solved && doc.solver->solver.balanced()) {
    // The girdle's pivots were chosen at an earlier posture and are singular here: choose them
    // again at this one (as `sinew pose` would, starting here).
    doc.solver = std::make_shared<SolverCache>(m, doc.data, solve_options(doc), doc.settings.criterion, doc.settings.constrained,
                                               doc.muscle_version);
    solved = doc.solver->solver.solve(m, doc.data, pose_loads(doc.solver->solver), ranges_now);
  }
  const PostureSolver& solver = doc.solver->solver;
  s.girdle = solver.balanced();
  s.stable = solver.stable();
  s.axes = solver.axes();
  if (!solved) {
    clear_ranges(s, nq);
    s.status = SolveStatus::not_converged;
    s.note = solver.indeterminate();
    return;
  }
  const ActivationSolution& sol = solver.solution();
  s.status = from_engine(sol.status);
  s.note = solver.infeasible_cause();
  if (s.status == SolveStatus::optimal) s.activation = sol.activations;
  for (int k : sol.failing_axes) s.failing_axes.push_back(solver.axes()[k]);
  s.ranges_pending = true;
  // An infeasible request's message names the reachable range of each failing axis: now.
  if (s.status == SolveStatus::infeasible) solve_ranges(doc);
  else if (ranges) request_ranges(doc);
  s.reacted = solver.reacted();
  if (s.reacted) s.glenoid = solver.reactions().glenoid;
  if (const ThoraxContact* c = solver.contact(); s.reacted && c) {
    s.contact = *c;
    s.has_contact = true;
  }
}

void solve_ranges(Document& doc) {
  if (!doc.solve.ranges_pending || !doc.solver) return;
  PostureSolver& solver = doc.solver->solver;
  solver.compute_ranges();
  fill_ranges(doc, doc.version, solver.axes(), solver.ranges());
}

void request_ranges(Document& doc) {
  if (!doc.solve.ranges_pending || !doc.solver) return;
  if (!doc.ranges_worker) return solve_ranges(doc);
  const PostureSolver& solver = doc.solver->solver;
  doc.ranges_worker->submit(doc.version, solver.problem(), solver.offsets(), solver.axes());
  doc.solve.ranges_requested = true;
}

void fill_ranges(Document& doc, std::uint64_t version, const std::vector<int>& axes, const std::vector<AxisRange>& ranges) {
  auto& s = doc.solve;
  clear_ranges(s, static_cast<int>(doc.model.coordinates.size()));
  s.ranges_version = version;
  for (std::size_t k = 0; k < axes.size() && k < ranges.size(); ++k) {
    if (ranges[k].status != RangeStatus::ok) continue;
    const int c = axes[k];
    s.feasible_low[c] = ranges[k].min;
    s.feasible_high[c] = ranges[k].max;
    s.range_known[c] = true;
    s.has_feasible_range = true;
  }
  if (version != doc.evaluated_version && version != doc.version) return;  // an earlier problem's: still pending
  s.ranges_pending = false;
  s.ranges_requested = false;
}

}  // namespace sinew::studio
