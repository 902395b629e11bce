#pragma once
// The scapula gliding on the thorax (SPEC §1; seed ch. 4; the thorax ellipsoid and the two
// medial-border contact points of the Dutch shoulder model / DAS3, Chadwick et al. 2014).
//
// The AC joint's angles are not set by the user. With the upward rotation form of the rhythm,
// AC.z = offset + ratio * GH elevation, and AC.y and AC.x are solved by Newton's method so that
// both guide points lie on the thorax ellipsoid: two equations, two unknowns. With the
// regression (kinematics/rhythm.hpp), the third equation is the regression's lateral rotation of
// the scapula on the thorax, which depends on the humerus's orientation on the thorax and so on
// all three AC angles: three equations, three unknowns, solved together. With the regression
// driving the clavicle too (ScapularRhythm::clavicle), the SC angles are unknowns as well: six
// equations (GirdleEquations below), six unknowns, solved together.
#include <string>

#include "sinew/model/data.hpp"
#include "sinew/model/model.hpp"

namespace sinew {

// A guide point counts as on the surface when its first-order distance |f| / |∇f| from the
// ellipsoid is below this (m). SPEC asks for 1e-9 m; Newton converges quadratically, so the
// extra iteration that takes it from 1e-9 to below 1e-12 is nearly free.
inline constexpr double kScapulothoracicTolerance = 1e-12;
// Newton converges in 3 to 5 iterations from a warm start; more means no nearby solution.
inline constexpr int kScapulothoracicMaxIterations = 30;

// GH elevation: the angle between the humerus's y axis and the GH reference frame's y axis, rad.
double gh_elevation(const Model& model, const Data& data);

// The six equations of the rhythm that drives the clavicle, at the posture placed in data
// (forward_kinematics run): the two guide points on the ellipsoid (f_k = 0, as above); the
// clavicle's Y (protraction) and Z (elevation) and the scapula's Z (lateral rotation) on the
// thorax at their regressions (kinematics/rhythm.hpp); and AC.z at its default. The regression
// leaves the clavicle's axial rotation free (DAS3 solves it from the scapula, axclav.m), so the
// contact sets SC.x with AC.y and AC.x. The unknowns are the SC and AC coordinates.
struct GirdleEquations {
  static constexpr int kCount = 6;
  int driven[kCount] = {};          // the solved coordinates: SC's, then AC's
  double residual[kCount] = {};     // f_1, f_2, then rad
  Vec3 guide[2];                    // the guide points, world
  Vec3 grad[2];                     // ∇f_k, world
  int body[kCount] = {};            // angle equations 2..4: the body whose angle it is
  Vec3 d_body[kCount], d_humerus[kCount];  // and its derivatives by the angular velocities, world
  int held = -1;                    // equation 5: q[held] = its default
  double distance = 0.0;            // largest first-order distance of a guide point, m
  bool posterior = true;            // both guide points on the back of the thorax
  // ∂(equation e)/∂q_u at this posture, from the coordinates' motions in data.
  double derivative(const Model& model, const Data& data, int e, int u) const;
};
void girdle_equations(const Model& model, const Data& data, GirdleEquations& out);

// Why the model's rhythm cannot drive its clavicle ("" when it can): the contact's AC joint must
// hang from a body that hangs from the thorax by a ball joint of user coordinates.
std::string clavicle_rhythm_problem(const Model& model);

// Sets the rhythm of the model's contact and who drives the clavicle's coordinates: the
// scapulothoracic solve when the rhythm drives the clavicle, the user otherwise.
void set_scapular_rhythm(Model& model, const ScapularRhythm& rhythm);

// Solves the AC coordinates in data.q (warm-started from their current values, which hold
// the last solution) and records the outcome in data.scapulothoracic. Places the bodies
// up to the AC joint's parent on the way; forward_kinematics must run afterwards.
void solve_scapulothoracic(const Model& model, Data& data);

}  // namespace sinew
