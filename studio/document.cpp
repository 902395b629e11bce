#include "document.hpp"

#include <chrono>

#include "activations.hpp"
#include "ranges_worker.hpp"
#include "sinew/evaluate.hpp"
#include "sinew/optimisation/model_problem.hpp"

namespace sinew::studio {

namespace {

struct CriterionInfo {
  const char* name;  // for people
  const char* key;   // for scenario files
  Cost cost;
  double exponent;
};

// Indexed by Criterion.
constexpr CriterionInfo kCriteria[kCriterionCount] = {
    {"sum of squared activations", "sum_squares", Cost::sum_squares, 2},  // seed eq. 3.11
    {"sum of cubed activations", "sum_cubes", Cost::sum_power, 3},
    {"sum of cubed muscle stress", "stress_cubed", Cost::stress, 3},     // Crowninshield & Brand 1981
    {"minimise the largest activation", "min_max", Cost::min_max, 2},
};

}  // namespace

const char* criterion_name(Criterion c) { return kCriteria[int(c)].name; }
const char* criterion_key(Criterion c) { return kCriteria[int(c)].key; }

void set_cost(Criterion c, ActivationProblem& problem) {
  problem.cost = kCriteria[int(c)].cost;
  problem.exponent = kCriteria[int(c)].exponent;
}

const char* solve_status_name(SolveStatus s) {
  switch (s) {
    case SolveStatus::no_lines: return "the model has no action lines";
    case SolveStatus::optimal: return "optimal";
    case SolveStatus::infeasible: return "infeasible";
    case SolveStatus::not_converged: return "not converged";
  }
  return "?";
}

Document make_document(Model model) {
  Document doc;
  doc.model = std::move(model);
  doc.data = make_data(doc.model);
  const auto nq = static_cast<int>(doc.model.coordinates.size());
  doc.posture = doc.data.q;
  doc.loads.torque = Eigen::VectorXd::Zero(nq);
  doc.settings.constrained.assign(nq, false);
  for (int c : default_constrained_axes(doc.model)) doc.settings.constrained[c] = true;
  doc.settings.line_visible.assign(doc.model.lines.size(), true);
  doc.settings.obstacle_visible.assign(doc.model.obstacles.size(), true);
  doc.solve.activation = Eigen::VectorXd::Zero(static_cast<int>(doc.model.lines.size()));
  return doc;
}

bool evaluate_document(Document& doc) {
  const bool changed = doc.evaluated_version != doc.version;
  if (!changed && !(doc.ranges_wanted && doc.solve.ranges_pending && !doc.solve.ranges_requested)) return false;
  const auto start = std::chrono::steady_clock::now();
  if (!changed) {
    request_ranges(doc);
  } else {
    // The pipeline depends on the posture and the muscles' strength, not on loads or settings.
    if (doc.evaluated_posture.size() != doc.posture.size() || doc.evaluated_posture != doc.posture ||
        doc.evaluated_muscle_version != doc.muscle_version) {
      // Only the user coordinates come from the posture: the AC angles in data.q hold the last
      // scapulothoracic solution, which warm-starts the next one.
      for (std::size_t i = 0; i < doc.model.coordinates.size(); ++i)
        if (doc.model.coordinates[i].driver == CoordinateDriver::user) doc.data.q[i] = doc.posture[i];
      evaluate(doc.model, doc.data);
      doc.evaluated_posture = doc.posture;
      doc.evaluated_muscle_version = doc.muscle_version;
    }
    solve_activations(doc);
  }
  doc.engine_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  doc.evaluated_version = doc.version;
  return true;
}

bool collect_ranges(Document& doc) {
  RangesResult r;
  if (!doc.ranges_worker || !doc.ranges_worker->collect(r)) return false;
  // Newer than those shown: the last solve's (then none are pending), or, along a drag, an
  // earlier frame's, shown until the last solve's arrive.
  if (r.version <= doc.solve.ranges_version || r.version > doc.evaluated_version) return false;
  fill_ranges(doc, r.version, r.axes, r.ranges);
  doc.ranges_seconds = r.seconds;
  return true;
}

}  // namespace sinew::studio
