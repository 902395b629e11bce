#include "sinew/muscles/moment_arms.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/LU>

#include "sinew/kinematics/forward_kinematics.hpp"
#include "sinew/muscles/line_forces.hpp"

namespace sinew {

bool is_distal(const Model& model, int joint, int body) {
  const int child = model.joints[joint].child;
  for (int b = body; b >= 0; b = model.bodies[b].parent)
    if (b == child) return true;
  return false;
}

namespace {
// Bodies deeper than this below the root are not looked for in a line's ancestor chain (their
// moment arms keep the subtree sum, rounding included).
constexpr int max_chain = 64;

// Whether `ancestor` is `body` or above it in the tree.
bool is_ancestor_or_self(const Model& model, int ancestor, int body) {
  for (int b = body; b >= 0; b = model.bodies[b].parent)
    if (b == ancestor) return true;
  return false;
}
}  // namespace

void compute_moment_arms(const Model& model, Data& data) {
  // SPEC §3: the moment arm about q_c is the power of a unit tension on the bodies distal to
  // c's joint per unit rate of q_c, r = Σ_k f_k · (ω_c × p_k + v_c) over the contacts k on
  // those bodies (its moment about the axis for a rotation). With F = Σ f_k and M = Σ p_k × f_k
  // this is r = ω_c · M + v_c · F: one line's pulls are summed per body, then up the tree into
  // each body's subtree (bodies are parent-first), so a line costs O(contacts + bodies +
  // coordinates), not a tree walk per contact and coordinate.
  const int nq = static_cast<int>(model.coordinates.size());
  const int nl = static_cast<int>(model.lines.size());
  const int nb = static_cast<int>(model.bodies.size());
  std::vector<Vec3>& force = data.subtree_force;
  std::vector<Vec3>& moment = data.subtree_moment;
  for (int l = 0; l < nl; ++l) {
    std::fill(force.begin(), force.end(), Vec3::Zero());
    std::fill(moment.begin(), moment.end(), Vec3::Zero());
    for (const LineContact& k : data.lines[l].contacts) {
      if (k.body < 0) continue;
      force[k.body] += k.force;
      moment[k.body] += k.point.cross(k.force);
    }
    for (int b = nb - 1; b > 0; --b) {
      const int parent = model.bodies[b].parent;
      if (parent < 0) continue;
      force[parent] += force[b];
      moment[parent] += moment[b];
    }
    // A line wholly distal to a joint (every contact in the child's subtree) does not cross it:
    // its pulls are internal to that subtree and their power is zero exactly, not the rounding
    // of a cancelling sum (which a solver would read as a 1e-17 m moment arm). That holds when
    // the child is an ancestor (or self) of the contacts' lowest common ancestor: its chain.
    int chain[max_chain];
    int chain_size = 0;
    const std::vector<LineContact>& contacts = data.lines[l].contacts;
    int common = contacts.empty() ? -1 : contacts.front().body;
    for (const LineContact& k : contacts)
      while (common >= 0 && k.body >= 0 && !is_ancestor_or_self(model, common, k.body)) common = model.bodies[common].parent;
    for (int b = common; b >= 0 && chain_size < max_chain; b = model.bodies[b].parent) chain[chain_size++] = b;
    for (int c = 0; c < nq; ++c) {
      const int child = model.joints[model.coordinates[c].joint].child;
      const Twist& motion = data.coordinate_motion[c];
      const bool internal = std::find(chain, chain + chain_size, child) != chain + chain_size;
      data.moment_arms(c, l) = internal ? 0.0 : motion.angular.dot(moment[child]) + motion.linear.dot(force[child]);
    }
    for (const LineContact& k : data.lines[l].contacts)  // OpenSim's MovingPathPoint: its own motion
      if (k.moving_coordinate >= 0) data.moment_arms(k.moving_coordinate, l) += k.force.dot(k.moving_velocity);
    data.max_torques.col(l) = model.max_force(l) * data.moment_arms.col(l);  // SPEC §3, seed eq. 6.3
  }
}

double moment_arm_about_axis(const Model& model, const Data& data, int joint, int line, const Vec3& axis) {
  const Vec3 centre = joint_centre(model, data, joint);
  double r = 0.0;
  for_each_line_force(data.lines[line], [&](int body, const Vec3& point, const Vec3& force) {
    if (is_distal(model, joint, body)) r += axial_moment(axis, centre, point, force);
  });
  return r;
}

void compute_moment_arms_seed_method(const Model& model, const Data& data, Eigen::Ref<Eigen::MatrixXd> out) {
  const int nq = static_cast<int>(model.coordinates.size());
  const int nl = static_cast<int>(model.lines.size());
  for (int l = 0; l < nl; ++l) {
    const int body = model.lines[l].insertion.body;
    Vec3 point, direction;
    insertion_and_direction(data.lines[l], point, direction);
    for (int c = 0; c < nq; ++c) {
      const int joint = model.coordinates[c].joint;
      // seed eq. 6.1: M = r × F̂, r from the joint centre to the insertion.
      out(c, l) = is_distal(model, joint, body)
                      ? direction.dot(data.coordinate_motion[c].velocity_at(point))
                      : 0.0;
    }
  }
}

namespace {

// Rows of the contact equations f_k = Σ((p_k - c)/r)² - 1 differentiated by coordinate c:
// ∂f_k/∂q_c = ∇f_k · (axis_c × (p_k - origin_c)) for coordinates that move the scapula.
Eigen::Vector2d contact_derivative(const Model& model, const Data& data, int c, const Vec3 grad[2]) {
  Eigen::Vector2d d = Eigen::Vector2d::Zero();
  if (!is_distal(model, model.coordinates[c].joint, model.scapulothoracic.scapula)) return d;
  for (int k = 0; k < 2; ++k)
    d[k] = grad[k].dot(data.coordinate_motion[c].velocity_at(data.guide_points_world[k]));
  return d;
}

// Below this sin(elevation) the rhythm's elevation angle has no derivative (it is a cone
// apex: elevation ≈ |q| near the hanging arm); its sensitivity is taken as zero there.
constexpr double kElevationApex = 1e-9;

}  // namespace

namespace {

// What the sensitivity of the AC angles to every coordinate needs, computed once per posture.
struct ContactLinearisation {
  Vec3 grad[2];                 // ∇f of each contact equation, world
  Eigen::Matrix2d ja_inv;       // (∂f/∂(AC.y, AC.x))⁻¹
  Eigen::Vector2d dz_contact;   // ∂f/∂AC.z
  Vec3 y_ref, y_hum;            // GH reference y and humeral long axis, world (the rhythm)
  double sin_elevation = 0.0;
  int ac = -1, gh = -1;
};

bool linearise(const Model& model, const Data& data, ContactLinearisation& lin) {
  const Scapulothoracic& st = model.scapulothoracic;
  lin.ac = model.joints[st.joint].first_coordinate;  // AC.z, AC.y, AC.x
  lin.gh = model.bodies[st.humerus].joint;
  const Transform& thorax = data.world_T_body[st.thorax.body];
  for (int k = 0; k < 2; ++k) {
    // ∇f in world: the thorax-frame gradient 2 (p - c) / r², turned into the world frame.
    const Vec3 p = thorax.inverse() * data.guide_points_world[k];
    lin.grad[k] = thorax.rotate(2.0 * (p - st.thorax.centre).cwiseQuotient(st.thorax.radii.cwiseAbs2()));
  }
  Eigen::Matrix2d ja;
  ja.col(0) = contact_derivative(model, data, lin.ac + 1, lin.grad);
  ja.col(1) = contact_derivative(model, data, lin.ac + 2, lin.grad);
  bool invertible = false;
  double det = 0.0;
  ja.computeInverseAndDetWithCheck(lin.ja_inv, det, invertible);
  lin.dz_contact = contact_derivative(model, data, lin.ac, lin.grad);
  lin.y_ref = data.world_T_reference[lin.gh].rotation.col(1);
  lin.y_hum = data.world_T_body[st.humerus].rotation * model.joints[lin.gh].child_T_local.rotation.col(1);
  lin.sin_elevation = lin.y_ref.cross(lin.y_hum).norm();
  return invertible && std::isfinite(det);
}

// ∂(AC.z, AC.y, AC.x)/∂q_u.
Vec3 sensitivity_column(const Model& model, const Data& data, const ContactLinearisation& lin, int u) {
  if (u >= lin.ac && u < lin.ac + 3) return Vec3::Zero();
  const ScapularRhythm& rhythm = model.scapulothoracic.rhythm;
  double dz = 0.0;
  // Rhythm: AC.z = offset + ratio · elevation, elevation = acos(y_ref · y_humerus).
  if (rhythm.ratio != 0.0 && model.coordinates[u].joint == lin.gh && lin.sin_elevation > kElevationApex)
    dz = -rhythm.ratio * lin.y_ref.dot(data.coordinate_motion[u].angular.cross(lin.y_hum)) / lin.sin_elevation;
  // Implicit function theorem on f(q) = 0: J_a dq_a = -(∂f/∂q_u + ∂f/∂AC.z · dz).
  const Eigen::Vector2d dyx = -lin.ja_inv * (contact_derivative(model, data, u, lin.grad) + lin.dz_contact * dz);
  return {dz, dyx[0], dyx[1]};
}

}  // namespace

ScapulothoracicStatus scapulothoracic_sensitivity(const Model& model, const Data& data,
                                                  Eigen::Ref<Eigen::MatrixXd> out) {
  out.setZero();
  if (!model.scapulothoracic.enabled) return ScapulothoracicStatus::disabled;
  if (data.scapulothoracic.status != ScapulothoracicStatus::converged) return data.scapulothoracic.status;
  ContactLinearisation lin;
  if (!linearise(model, data, lin)) return ScapulothoracicStatus::no_solution;
  for (int u = 0; u < static_cast<int>(model.coordinates.size()); ++u)
    out.col(u) = sensitivity_column(model, data, lin, u);
  return ScapulothoracicStatus::converged;
}

namespace {

// OpenSim's moment arm about an independent coordinate u: -dL/dq_u with the coupled coordinates
// following it, r_u + Σ_d (dq_d/dq_u) r_d, dq_d/dq_u by the chain rule through the couplers
// (Model::couplers is ordered so that each independent coordinate comes first).
void coupled_moment_arms(const Model& model, const Data& data, Eigen::Ref<Eigen::MatrixXd> out) {
  const int nq = static_cast<int>(model.coordinates.size());
  double rate[kMaxCouplers];
  for (int u = 0; u < nq; ++u) {
    if (model.coordinates[u].driver != CoordinateDriver::user) {
      out.row(u).setZero();  // set by another coordinate or held
      continue;
    }
    out.row(u) = data.moment_arms.row(u);
    // dq/dq_u over the couplers' dependents, in coupler order (fixed capacity: no heap).
    for (std::size_t k = 0; k < model.couplers.size(); ++k) {
      const CoordinateCoupler& cp = model.couplers[k];
      double d_ind = cp.independent == u ? 1.0 : 0.0;
      for (std::size_t e = 0; e < k; ++e)
        if (model.couplers[e].dependent == cp.independent) d_ind = rate[e];
      double slope = 0.0;
      evaluate(model.functions[cp.function], data.q[cp.independent], &slope);
      rate[k] = slope * d_ind;
      if (rate[k] != 0.0) out.row(u) += rate[k] * data.moment_arms.row(cp.dependent);
    }
  }
}

}  // namespace

ScapulothoracicStatus compute_constrained_moment_arms(const Model& model, const Data& data,
                                                      Eigen::Ref<Eigen::MatrixXd> out) {
  out = data.moment_arms;
  if (!model.couplers.empty()) coupled_moment_arms(model, data, out);
  if (!model.scapulothoracic.enabled) return ScapulothoracicStatus::disabled;
  ContactLinearisation lin;
  if (data.scapulothoracic.status != ScapulothoracicStatus::converged || !linearise(model, data, lin)) {
    out.setZero();
    return data.scapulothoracic.status == ScapulothoracicStatus::converged ? ScapulothoracicStatus::no_solution
                                                                           : data.scapulothoracic.status;
  }
  for (int u = 0; u < static_cast<int>(model.coordinates.size()); ++u) {
    if (u >= lin.ac && u < lin.ac + 3) {
      out.row(u).setZero();  // driven by the contact, not a user coordinate
      continue;
    }
    const Vec3 s = sensitivity_column(model, data, lin, u);
    for (int a = 0; a < 3; ++a) out.row(u) += s[a] * data.moment_arms.row(lin.ac + a);
  }
  return ScapulothoracicStatus::converged;
}

}  // namespace sinew
