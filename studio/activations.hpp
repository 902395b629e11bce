#pragma once
// The static optimisation behind the activation chart, the line colours and the joint-load
// arrows: the document's loads solved as `sinew pose` solves them (the engine's PostureSolver:
// the girdle in equilibrium, glenohumeral stability), warm-started from the last solve; the
// activations, the feasible torque range of each axis (SPEC §4) and, when optimal, the glenoid
// load and the thorax contact (SPEC §10), into doc.solve.
#include <cstdint>
#include <vector>

#include "document.hpp"
#include "sinew/optimisation/feasible_range.hpp"

namespace sinew::studio {

// Leaves the feasible ranges pending (doc.solve.ranges_pending) unless doc.ranges_wanted or the
// request is infeasible (the message names the reachable range of each failing axis).
void solve_activations(Document& doc);
// The pending feasible ranges of the last solve, now.
void solve_ranges(Document& doc);
// The same, handed to doc.ranges_worker when there is one (collect_ranges brings them in),
// else now.
void request_ranges(Document& doc);
// Ranges of the problem solved for document `version`, one per axis (coordinate indices), in
// the torques as asked, into doc.solve; none pending when they are the last solve's.
void fill_ranges(Document& doc, std::uint64_t version, const std::vector<int>& axes, const std::vector<AxisRange>& ranges);

}  // namespace sinew::studio
