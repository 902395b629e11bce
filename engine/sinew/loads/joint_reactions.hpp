#pragma once
// Joint reactions (SPEC §10, "the shoulder in equilibrium"): the force and moment that each
// joint's parent body exerts on its child at the joint centre, from the quasi-static equilibrium
// of everything distal to the joint (docs/joint_loads.md):
//
//   F_j = −Σ_{b distal to j} F_b,      M_j = −Σ_{b distal to j} (M_b + (p − c_j) × F_b)
//
// summed over the loads on the distal bodies b: every line's tension at each of its contacts
// on b (origin, via points, obstacle entries and exits, insertion: wrapping/line_state.hpp),
// the weights m_b g at the centres of mass, and the hand load. A line's contacts on bodies
// proximal to j do not count: a line from the thorax to the humerus pulls the humerus's
// subtree at the GH joint, and both bodies at the SC and AC joints only through its contacts
// distal to them. c_j is the joint centre (Data::world_T_reference[j]).
//
// The moment arms (muscles/moment_arms.hpp) and the static torques (loads/static_torques.hpp)
// are components of the same sums about the coordinate axes, so for every coordinate c of j
//
//   a_c · M_j = τ_loads,c − Σ_l T_l r_cl
//
// (a_c the coordinate's world axis, τ_loads the static torques of the same loads, r the moment
// arms, T the tensions): zero about every axis whose torque the muscles were solved to balance
// against those loads, the frictionless joint carrying no moment about a free axis; the moment
// the joint itself must carry about the other axes. With the girdle in equilibrium
// (loads/girdle_equilibrium.hpp) the thorax's push on the scapula is one of the loads, and SC
// and AC then carry no moment about any axis.
#include <array>
#include <vector>

#include <Eigen/Core>

#include "sinew/loads/static_torques.hpp"
#include "sinew/model/data.hpp"
#include "sinew/model/model.hpp"

namespace sinew {

// A ligament's pull between two bodies: its tension pulls the insertion's body towards the
// origin and the origin's body towards the insertion. World points. origin_body < 0: none.
struct LigamentPull {
  int origin_body = -1;                  // the clavicle, for the conoid
  int insertion_body = -1;               // the scapula
  Vec3 origin = Vec3::Zero();
  Vec3 insertion = Vec3::Zero();
  Vec3 direction = Vec3::Zero();         // unit, from the insertion towards the origin
  double tension = 0.0;                  // N
};

// What holds the scapula besides its joint: the thorax's push at the two guide points (TS, AI;
// world points and forces, N, along the thorax's outward normal) and, where the girdle holds
// it, the conoid ligament (conoid.origin_body < 0: not held). body < 0: none.
struct ThoraxContact {
  int body = -1;                         // the scapula
  int thorax = -1;                       // the body that pushes (the thorax ellipsoid's)
  std::array<Vec3, 2> points{Vec3::Zero(), Vec3::Zero()};
  std::array<Vec3, 2> normals{Vec3::Zero(), Vec3::Zero()};  // unit, out of the thorax
  std::array<Vec3, 2> forces{Vec3::Zero(), Vec3::Zero()};   // N, on the scapula
  LigamentPull conoid;
};

struct JointReaction {
  Vec3 force = Vec3::Zero();            // N, world: the parent body's force on the child
  Vec3 moment = Vec3::Zero();           // N·m, world, about the joint centre
  Vec3 force_proximal = Vec3::Zero();   // N, the joint's reference frame (fixed on the parent)
  Vec3 moment_proximal = Vec3::Zero();  // N·m, the joint's reference frame
};

// The glenohumeral reaction seen from the glenoid (Model::glenoid, model.hpp): the force the
// humeral head presses on the glenoid, −F_GH, in the glenoid frame (x the normal into the
// glenoid, y superior, z = x × y), its angle to the normal, DAS3's polar angles (Blana et al.,
// DAS3 isometric_strength_sim.m: θ = asin f_y, φ = atan2(f_z, f_x) for the unit force f) and the
// elliptical-cone test (θ/a_y)² + (φ/a_z)² ≤ 1.
struct GlenoidLoad {
  bool evaluated = false;               // the model has a glenoid (Model::glenoid.enabled)
  Vec3 force = Vec3::Zero();            // N, glenoid frame: the humeral head's force on the glenoid
  double angle = 0.0;                   // rad, between that force and the glenoid normal (+x)
  double superior_angle = 0.0;          // rad, θ: towards +y (superior) out of the x-z plane
  double anterior_angle = 0.0;          // rad, φ: about y in the x-z plane, towards +z (anterior)
  double ellipse = 0.0;                 // (θ/a_y)² + (φ/a_z)²: ≤ 1 inside the cone
  bool loaded = false;                  // the force has a direction to judge (|force| ≥ 1e-9 N);
                                        // when not, the angles are 0 and the flags below false
  bool compressive = false;             // the force presses the head into the glenoid (f_x > 0)
  bool inside = false;                  // compressive and inside the cone
};

// Results and workspace, sized once for a model by make_joint_reactions.
struct JointReactions {
  std::vector<JointReaction> joints;    // [n_joints], Model::joints order
  GlenoidLoad glenoid;
  // Workspace: the loads on each body, then on each body's subtree, about the world origin.
  std::vector<Vec3> body_force;         // [n_bodies] N, world
  std::vector<Vec3> body_moment;        // [n_bodies] N·m, world, about the world origin
};

JointReactions make_joint_reactions(const Model& model);

// The reactions at every joint for the evaluated posture in `data` (forward kinematics and
// wrapped lines), line tensions `tensions` [n_lines] (N, e.g. activation × F_max), the hand
// load, the segment weights if `weights`, and the thorax's push on the scapula and the
// conoid's pull on the scapula and the clavicle if `contact` (the push's reaction on the
// thorax is left out, as every load on the root is). Also the glenoid load
// when the model has one. Allocation-free.
void compute_joint_reactions(const Model& model, const Data& data, const Eigen::Ref<const Eigen::VectorXd>& tensions,
                             const HandLoad& hand, bool weights, JointReactions& out,
                             const ThoraxContact* contact = nullptr);

// The glenoid load of the reaction `reaction` at Model::glenoid.joint. Needs model.glenoid.enabled.
GlenoidLoad glenoid_load(const Model& model, const Data& data, const JointReaction& reaction);
// The same judgement of a force (N) already in the glenoid frame.
GlenoidLoad glenoid_load_of(const Glenoid& glenoid, const Vec3& force);

}  // namespace sinew
