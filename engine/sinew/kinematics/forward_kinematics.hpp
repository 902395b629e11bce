#pragma once
// Forward kinematics: body placements and coordinate motions from the coordinates in data.q.
#include "sinew/model/data.hpp"
#include "sinew/model/model.hpp"

namespace sinew {

// True when `body` is the child of `joint` or lies below it in the hierarchy.
bool is_distal(const Model& model, int joint, int body);

// The joint transform M(q): the local frame in the reference frame (model.hpp, Joint): the
// rotation axes in sequence, then the translation axes. `q` is the whole coordinate vector.
Transform joint_transform(const Model& model, const Joint& joint, const double* q);

// world_T_body of one body from its parent's (which must be up to date), and the placement of
// its joint's reference frame.
void place_body(const Model& model, Data& data, int body);

// The joint centre, world: the origin of its local frame (the reference frame's origin for a
// joint without translations). Needs the placed bodies.
inline Vec3 joint_centre(const Model& model, const Data& data, int joint) {
  const Joint& j = model.joints[joint];
  return data.world_T_body[j.child] * j.child_T_local.translation;
}

// One body's placement, its joint's reference frame and its joint's coordinates' motions, from
// its parent's (which must be up to date).
void place_body_and_motions(const Model& model, Data& data, int body);

// Every body, every joint reference frame and every coordinate's motion, from data.q.
void forward_kinematics(const Model& model, Data& data);

}  // namespace sinew
