#pragma once
// Data: everything one evaluation of a Model writes. Made once per model by make_data();
// sizes are fixed then, so evaluating allocates nothing (as mjData, pinocchio::Data).
// Every field states its shape, unit and frame. "world" is the thorax frame.
#include <vector>

#include <Eigen/Core>

#include "sinew/math/spatial.hpp"
#include "sinew/model/model.hpp"
#include "sinew/wrapping/line_state.hpp"

namespace sinew {

// What set_posture did to a coordinate that was asked for outside its limits.
enum class LimitReport { within, clamped_low, clamped_high };

enum class ScapulothoracicStatus {
  disabled,        // the model has no scapulothoracic contact; AC is a user coordinate
  converged,       // both guide points on the thorax to the tolerance
  not_converged,   // Newton ran out of iterations: the pose is not returned as valid
  no_solution,     // no AC angles put both guide points on the posterior thorax surface
};

struct ScapulothoracicResult {
  ScapulothoracicStatus status = ScapulothoracicStatus::disabled;
  int iterations = 0;
  double residual = 0.0;           // m, largest guide-point distance from the surface (1st order)
  bool outside_limits = false;     // solved AC angles lie outside the AC coordinate limits
};

struct Data {
  Eigen::VectorXd q;                        // [n_coordinates] rad, Model::coordinates order
  std::vector<LimitReport> limit_report;    // [n_coordinates] from the last set_posture
  std::vector<Transform> world_T_body;      // [n_bodies]
  std::vector<Transform> world_T_reference; // [n_joints] each joint's reference frame
  // Per coordinate: how the bodies distal to its joint move per unit of it (world; math/spatial.hpp).
  // A ball joint's angles turn about its Euler axes through the joint centre (reference z for θ,
  // the once-turned y for φ, the twice-turned x for ψ): angular is that unit axis.
  std::vector<Twist> coordinate_motion;     // [n_coordinates] rad or m per unit of q, world
  ScapulothoracicResult scapulothoracic;
  std::vector<Vec3> guide_points_world;     // [2] m, world: TS and AI on the thorax

  std::vector<Transform> world_T_obstacle;  // [n_obstacles]
  std::vector<LineState> lines;             // [n_lines] wrapped paths (wrapping/line_state.hpp)

  Eigen::MatrixXd moment_arms;              // [n_coordinates x n_lines] m (= -dL/dq)
  Eigen::MatrixXd max_torques;              // [n_coordinates x n_lines] N·m (F_max * moment arm)

  // Workspace of compute_moment_arms: one line's unit-tension pull on each body and on the
  // bodies it carries, as a force and its moment about the world origin.
  std::vector<Vec3> subtree_force;          // [n_bodies] N per N of tension, world
  std::vector<Vec3> subtree_moment;         // [n_bodies] N·m per N of tension, world origin
  std::vector<int> subtree_contacts;        // [n_bodies] how many of the line's contacts
};

Data make_data(const Model& model);

const char* to_string(LimitReport report);
const char* to_string(ScapulothoracicStatus status);

}  // namespace sinew
