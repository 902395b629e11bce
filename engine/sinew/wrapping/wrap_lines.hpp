#pragma once
// The wrapping stage over a model: place obstacles in the world, then wrap every action line
// (SPEC §2) and record the unit-tension forces its contacts apply, for exact moment arms
// (SPEC §3: Σ over contacts on bodies distal to a joint of u·((p − c) × f) = −∂L/∂q).
#include <vector>

#include "sinew/model/data.hpp"
#include "sinew/model/model.hpp"

namespace sinew {

// data.world_T_obstacle[i] = data.world_T_body[body] * Model::obstacles[i].body_T_obstacle.
void place_obstacles(const Model& model, Data& data);

// Where path point `p` is at this posture, world: on its body, or for a moving point (OpenSim's
// MovingPathPoint) where its functions of data.q put it.
Vec3 path_point_world(const Model& model, const Data& data, const PathPoint& p);

// Whether `p` is on the path at this posture: a conditional point (OpenSim's
// ConditionalPathPoint) only inside its coordinate range, any other always.
bool on_path(const PathPoint& p, const Data& data);

// Fills data.lines from data.world_T_body and data.world_T_obstacle. Allocates nothing.
void wrap_lines(const Model& model, Data& data);

// World polyline of a wrapped line for drawing: origin, `points_per_obstacle` (>= 2) points on
// each touched obstacle, via points, insertion.
void sample_line(const Model& model, const Data& data, int line, int points_per_obstacle, std::vector<Vec3>& out);

}  // namespace sinew
