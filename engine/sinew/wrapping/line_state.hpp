#pragma once
// Per-line wrapping state stored in Data (filled by wrap_lines, wrapping/wrap_lines.hpp).
// Sizes are fixed by make_line_states when the Data is made, so evaluation allocates nothing.
#include <vector>

#include "sinew/math/spatial.hpp"
#include "sinew/model/model.hpp"
#include "sinew/wrapping/wrap_path.hpp"

namespace sinew {

// The worst thing any obstacle of the line reported, in increasing severity.
// In rising severity: a line's status is the worst of its obstacles' and sub-paths'.
// side_rules_relaxed: a stretch over several obstacles passes some of them on the side their
// rule forbids, since no path meets every rule (PathStatus::side_rules_relaxed); the path is
// still the shortest over the obstacles it touches, clear of the others.
enum class LineStatus { ok, degenerate, side_rules_relaxed, beyond_ends, endpoint_inside, not_converged };
const char* to_string(LineStatus status);

enum class ContactKind { origin, via, entry, exit, insertion };

// A point where the line's tension acts on a body.
struct LineContact {
  ContactKind kind = ContactKind::origin;
  Vec3 point = Vec3::Zero();  // m, world
  Vec3 force = Vec3::Zero();  // N per N of tension, world: pull of the adjacent free segments
  int body = -1;              // Model::bodies index the force acts on
  int obstacle = -1;          // Model::obstacles index for entry/exit, else -1
  // A moving path point's own motion on its body: m per unit of q[moving_coordinate], world.
  int moving_coordinate = -1;
  Vec3 moving_velocity = Vec3::Zero();
};

// One obstacle element of the line's path.
struct ObstacleWrap {
  int obstacle = -1;          // Model::obstacles index
  PlacedObstacle placed;      // its shape and world pose at this evaluation
  WrapResult result;          // obstacle frame; also the warm start of the next evaluation
};

struct LineState {
  LineStatus status = LineStatus::ok;
  int sweeps = 0;                        // most sweeps any sub-path needed this evaluation
  double length = 0.0;                   // m
  std::vector<ObstacleWrap> obstacles;   // [obstacle elements of the path], path order
  // Path order: origin, (entry, exit) of each touched obstacle, via points, insertion.
  // Capacity 2 + vias + 2·obstacles is reserved; size is what this evaluation used.
  std::vector<LineContact> contacts;
  // Quasi-Newton state of each stretch between fixed points with two or more obstacles, kept
  // with the warm start and indexed by the stretch's first obstacle element (conditional path
  // points merge stretches when they leave the path); jacobian_span[k] is how many obstacles
  // that stretch had when jacobians[k] was made.
  std::vector<SubpathJacobian> jacobians;
  std::vector<int> jacobian_span;
};

// Sized for every line of the model (called by make_data).
std::vector<LineState> make_line_states(const Model& model);

}  // namespace sinew
