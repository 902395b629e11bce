#include "sinew/kinematics/forward_kinematics.hpp"
#include "sinew/loads/joint_reactions.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace sinew {

namespace {
// Below this force (N) the glenohumeral reaction has no direction to judge.
constexpr double kNoForce = 1e-9;
}  // namespace

JointReactions make_joint_reactions(const Model& model) {
  JointReactions r;
  r.joints.resize(model.joints.size());
  r.body_force.resize(model.bodies.size());
  r.body_moment.resize(model.bodies.size());
  return r;
}

void compute_joint_reactions(const Model& model, const Data& data, const Eigen::Ref<const Eigen::VectorXd>& tensions,
                             const HandLoad& hand, bool weights, JointReactions& out,
                             const ThoraxContact* contact) {
  assert(tensions.size() == static_cast<Eigen::Index>(model.lines.size()));
  assert(out.joints.size() == model.joints.size() && out.body_force.size() == model.bodies.size());
  const int n_bodies = static_cast<int>(model.bodies.size());
  std::vector<Vec3>& force = out.body_force;
  std::vector<Vec3>& moment = out.body_moment;  // about the world origin
  auto apply = [&](int body, const Vec3& point, const Vec3& f) {
    force[body] += f;
    moment[body] += point.cross(f);
  };

  // The external loads on each body.
  for (int b = 0; b < n_bodies; ++b) {
    force[b].setZero();
    moment[b].setZero();
    if (weights && model.bodies[b].mass != 0.0)
      apply(b, data.world_T_body[b] * model.bodies[b].centre_of_mass, model.bodies[b].mass * model.gravity);
  }
  for (int l = 0; l < static_cast<int>(model.lines.size()); ++l) {
    const double tension = tensions[l];
    if (tension == 0.0) continue;
    for (const LineContact& c : data.lines[l].contacts) apply(c.body, c.point, tension * c.force);
  }
  if (model.hand_body >= 0) {
    apply(model.hand_body, data.world_T_body[model.hand_body] * model.hand_point, hand.force);
    moment[model.hand_body] += hand.moment;
  }
  if (contact && contact->body >= 0)
    for (int k = 0; k < 2; ++k) apply(contact->body, contact->points[k], contact->forces[k]);
  if (contact && contact->conoid.origin_body >= 0) {
    const LigamentPull& l = contact->conoid;
    apply(l.insertion_body, l.insertion, l.tension * l.direction);
    apply(l.origin_body, l.origin, -l.tension * l.direction);
  }

  // Each body's subtree: bodies are ordered parent first, so a backward sweep adds every
  // subtree into its parent after the subtree itself is complete.
  for (int b = n_bodies - 1; b >= 0; --b)
    if (model.bodies[b].parent >= 0) {
      force[model.bodies[b].parent] += force[b];
      moment[model.bodies[b].parent] += moment[b];
    }

  // The joint holds its child's subtree in equilibrium: F_j = −ΣF, M_j = −Σ(M − c × F) about c.
  for (int j = 0; j < static_cast<int>(model.joints.size()); ++j) {
    const int child = model.joints[j].child;
    const Transform& reference = data.world_T_reference[j];
    JointReaction& r = out.joints[j];
    r.force = -force[child];
    r.moment = -(moment[child] - joint_centre(model, data, j).cross(force[child]));
    r.force_proximal = reference.rotation.transpose() * r.force;
    r.moment_proximal = reference.rotation.transpose() * r.moment;
  }
  out.glenoid = model.glenoid.enabled ? glenoid_load(model, data, out.joints[model.glenoid.joint]) : GlenoidLoad{};
}

GlenoidLoad glenoid_load(const Model& model, const Data& data, const JointReaction& reaction) {
  const Glenoid& g = model.glenoid;
  assert(g.enabled);
  const int scapula = model.joints[g.joint].parent;
  const Mat3 world_R_glenoid = data.world_T_body[scapula].rotation * g.parent_T_glenoid.rotation;
  return glenoid_load_of(g, world_R_glenoid.transpose() * -reaction.force);  // the head on the glenoid
}

GlenoidLoad glenoid_load_of(const Glenoid& g, const Vec3& force) {
  GlenoidLoad out;
  out.evaluated = true;
  out.force = force;
  const double magnitude = out.force.norm();
  if (magnitude < kNoForce) return out;  // nothing presses: neither compressive nor inside
  out.loaded = true;
  const Vec3 f = out.force / magnitude;
  out.angle = std::atan2(std::hypot(f.y(), f.z()), f.x());
  // DAS3's polar angles (Blana et al., isometric_strength_sim.m): θ out of the x-z plane, φ in
  // it. DAS3 writes φ = asin(f_z / √(f_x² + f_z²)), which equals atan2 only for f_x > 0 and
  // folds a force pulling out of the glenoid back inside; atan2 keeps it outside.
  out.superior_angle = std::atan2(f.y(), std::hypot(f.x(), f.z()));
  out.anterior_angle = std::atan2(f.z(), f.x());
  const double ty = out.superior_angle / g.half_angle_y, tz = out.anterior_angle / g.half_angle_z;
  out.ellipse = ty * ty + tz * tz;
  out.compressive = f.x() > 0.0;
  out.inside = out.compressive && out.ellipse <= 1.0;
  return out;
}

}  // namespace sinew
