#pragma once
// Moment arms and maximum torques of the action lines (SPEC §3).
//
// The moment arm of line l about coordinate c is the moment, about c's world axis through the
// joint centre, of a unit tension acting on every body distal to c's joint: at the segment ends
// (origin, via points, insertion) and at every obstacle contact. For a shortest path this equals
// -∂L/∂q_c with every other coordinate held (the envelope theorem: the tangent points' motion
// along the surface does not change L to first order). Sign: positive = a tension turns the
// distal bodies in the +q_c direction (e.g. UH flexion, UR pronation; docs/conventions.md).
//
// Unit: m. Torques (F_max × moment arm) in N·m, about the same axes.
#include <span>

#include "sinew/kinematics/forward_kinematics.hpp"  // is_distal
#include "sinew/model/data.hpp"
#include "sinew/model/model.hpp"

namespace sinew {

// Moment about the axis (unit, through `axis_origin`) of a force acting at `point`.
inline double axial_moment(const Vec3& axis, const Vec3& axis_origin, const Vec3& point, const Vec3& force) {
  return axis.dot((point - axis_origin).cross(force));
}

// Exact moment arms of every line about every coordinate into data.moment_arms and
// F_max × moment arm into data.max_torques. Needs the placed bodies (forward kinematics) and
// the wrapped lines (wrap_lines). Allocation-free.
void compute_moment_arms(const Model& model, Data& data);

// Moment arm of `line` about any unit world `axis` through the centre of `joint`: the moment of a
// unit tension on the bodies distal to the joint, as compute_moment_arms takes about the
// coordinate axes. For an axis no coordinate turns about, e.g. the humerus's long axis when GH
// is flexed (GH.y then turns about the thorax vertical, not the shaft). Needs the wrapped lines.
double moment_arm_about_axis(const Model& model, const Data& data, int joint, int line, const Vec3& axis);

// The seed's method (seed eq. 6.1), for comparison only: r × F̂ with r from the joint centre to
// the insertion and F̂ the unit line direction at the insertion, counted for every joint the
// insertion's body is distal to. It ignores wrapping on intermediate bodies and a line's
// origin when that also moves, so it is wrong for lines that cross several joints or wrap
// over bones between the joint and the insertion. Writes `out` [n_coordinates × n_lines], m.
void compute_moment_arms_seed_method(const Model& model, const Data& data, Eigen::Ref<Eigen::MatrixXd> out);

// The moment arm along the constrained motion: -dL/dq_u of a user coordinate u when the
// coupled coordinates follow their couplers (OpenSim's definition of a moment arm on a model
// with CoordinateCouplerConstraints) and the AC angles follow the scapulothoracic solve (the
// rhythm and both guide points on the thorax). Rows of coordinates that are not set by the user
// are zero. Chain rule over the exact moment arms:
//   r_u + Σ_a r_a ∂q_a/∂q_u   (a = the AC coordinates, and SC's when the rhythm drives the clavicle),
// with ∂q_a/∂q_u from the implicit function theorem on the two contact equations and the
// rhythm's (any form, kinematics/scapulothoracic.hpp).
// Needs compute_moment_arms first. Writes `out` [n_coordinates × n_lines] (AC rows: zero), m.
// Returns converged when the contact pose was solved and its linearisation is regular; disabled
// (out = data.moment_arms) when the model has no scapulothoracic contact; otherwise the failure
// (out = 0: there is no constrained motion to differentiate).
ScapulothoracicStatus compute_constrained_moment_arms(const Model& model, const Data& data,
                                                      Eigen::Ref<Eigen::MatrixXd> out);

// ∂q_a/∂q_u for every solved coordinate a (rows: AC.z, AC.y, AC.x; or SC.z, SC.y, SC.x, AC.z,
// AC.y, AC.x when the rhythm drives the clavicle) and every coordinate u (columns), at the
// current posture. Zero columns for the solved coordinates themselves.
// Writes `out` [3 or 6 × n_coordinates]; status as compute_constrained_moment_arms. For tests.
ScapulothoracicStatus scapulothoracic_sensitivity(const Model& model, const Data& data,
                                                  Eigen::Ref<Eigen::MatrixXd> out);

}  // namespace sinew
