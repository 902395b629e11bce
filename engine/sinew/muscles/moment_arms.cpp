#include "sinew/muscles/moment_arms.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/LU>

#include "sinew/kinematics/forward_kinematics.hpp"
#include "sinew/kinematics/rhythm.hpp"
#include "sinew/kinematics/scapulothoracic.hpp"
#include "sinew/muscles/line_forces.hpp"

namespace sinew {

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
  std::vector<int>& count = data.subtree_contacts;
  for (int l = 0; l < nl; ++l) {
    const LineState& line = data.lines[l];
    std::fill(force.begin(), force.end(), Vec3::Zero());
    std::fill(moment.begin(), moment.end(), Vec3::Zero());
    std::fill(count.begin(), count.end(), 0);
    for (const LineContact& k : line.contacts) {
      if (k.body < 0) continue;
      force[k.body] += k.force;
      moment[k.body] += k.point.cross(k.force);
      ++count[k.body];
    }
    for (int b = nb - 1; b > 0; --b) {
      const int parent = model.bodies[b].parent;
      if (parent < 0) continue;
      force[parent] += force[b];
      moment[parent] += moment[b];
      count[parent] += count[b];
    }
    const int contacts = static_cast<int>(line.contacts.size());
    for (int c = 0; c < nq; ++c) {
      const int child = model.joints[model.coordinates[c].joint].child;
      const Twist& motion = data.coordinate_motion[c];
      // A line wholly distal to the joint does not cross it: its pulls are internal to the
      // distal bodies and their power is zero exactly, not the rounding of a sum that cancels
      // (which a solver would read as a 1e-17 m moment arm).
      data.moment_arms(c, l) =
          count[child] == contacts ? 0.0 : motion.angular.dot(moment[child]) + motion.linear.dot(force[child]);
    }
    for (const LineContact& k : line.contacts)  // OpenSim's MovingPathPoint: its own motion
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
// Three equations hold the AC angles: the two contact equations f_k = 0 and the rhythm's g = 0,
// g = AC.z - offset - ratio · GH elevation (upward rotation form) or the regression's residual
// (kinematics/rhythm.hpp).
struct ContactLinearisation {
  Vec3 grad[2];                 // ∇f of each contact equation, world
  Eigen::Matrix3d j_inv;        // (∂(f_1, f_2, g)/∂(AC.z, AC.y, AC.x))⁻¹
  Vec3 y_ref, y_hum;            // GH reference y and humeral long axis, world (upward rotation form)
  double sin_elevation = 0.0;
  Vec3 g_scapula = Vec3::Zero(), g_humerus = Vec3::Zero();  // ∂g by the angular velocities, world (regression)
  int ac = -1, gh = -1;
};

// ∂g/∂q_u (the AC coordinates included).
double rhythm_derivative(const Model& model, const Data& data, const ContactLinearisation& lin, int u) {
  const Scapulothoracic& st = model.scapulothoracic;
  const Vec3& w = data.coordinate_motion[u].angular;
  if (st.rhythm.regression) {
    const int joint = model.coordinates[u].joint;
    double d = 0.0;
    if (is_distal(model, joint, st.scapula)) d += lin.g_scapula.dot(w);
    if (is_distal(model, joint, st.humerus)) d += lin.g_humerus.dot(w);
    return d;
  }
  if (u == lin.ac) return 1.0;
  // Rhythm: AC.z = offset + ratio · elevation, elevation = acos(y_ref · y_humerus).
  if (st.rhythm.ratio != 0.0 && model.coordinates[u].joint == lin.gh && lin.sin_elevation > kElevationApex)
    return st.rhythm.ratio * lin.y_ref.dot(w.cross(lin.y_hum)) / lin.sin_elevation;
  return 0.0;
}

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
  lin.y_ref = data.world_T_reference[lin.gh].rotation.col(1);
  lin.y_hum = data.world_T_body[st.humerus].rotation * model.joints[lin.gh].child_T_local.rotation.col(1);
  lin.sin_elevation = lin.y_ref.cross(lin.y_hum).norm();
  if (st.rhythm.regression) {
    const Mat3 thorax_R_world = thorax.rotation.transpose();
    const RhythmResidual r = rhythm_residual(st.rhythm, thorax_R_world * data.world_T_body[st.scapula].rotation,
                                             thorax_R_world * data.world_T_body[st.humerus].rotation);
    lin.g_scapula = thorax.rotation * r.d_scapula;  // covectors back to the world frame
    lin.g_humerus = thorax.rotation * r.d_humerus;
  }
  Eigen::Matrix3d j;
  for (int a = 0; a < 3; ++a) {
    j.block<2, 1>(0, a) = contact_derivative(model, data, lin.ac + a, lin.grad);
    j(2, a) = rhythm_derivative(model, data, lin, lin.ac + a);
  }
  bool invertible = false;
  double det = 0.0;
  j.computeInverseAndDetWithCheck(lin.j_inv, det, invertible);
  return invertible && std::isfinite(det);
}

// ∂(AC.z, AC.y, AC.x)/∂q_u: the implicit function theorem on (f_1, f_2, g)(q) = 0.
Vec3 sensitivity_column(const Model& model, const Data& data, const ContactLinearisation& lin, int u) {
  if (u >= lin.ac && u < lin.ac + 3) return Vec3::Zero();
  Eigen::Vector3d rhs;
  rhs.head<2>() = contact_derivative(model, data, u, lin.grad);
  rhs[2] = rhythm_derivative(model, data, lin, u);
  return -(lin.j_inv * rhs);
}

// The rhythm that drives the clavicle: six equations over the SC and AC coordinates
// (kinematics/scapulothoracic.hpp, GirdleEquations); ∂q_driven/∂q_u = -J⁻¹ ∂(equations)/∂q_u.
using GirdleMatrix = Eigen::Matrix<double, GirdleEquations::kCount, GirdleEquations::kCount>;
using GirdleVector = Eigen::Matrix<double, GirdleEquations::kCount, 1>;

bool linearise_girdle(const Model& model, const Data& data, GirdleEquations& eq, Eigen::FullPivLU<GirdleMatrix>& lu) {
  girdle_equations(model, data, eq);
  GirdleMatrix j;
  for (int e = 0; e < GirdleEquations::kCount; ++e)
    for (int a = 0; a < GirdleEquations::kCount; ++a) j(e, a) = eq.derivative(model, data, e, eq.driven[a]);
  lu.compute(j);
  return lu.isInvertible() && j.allFinite();
}

bool is_driven(const GirdleEquations& eq, int u) {
  return std::find(std::begin(eq.driven), std::end(eq.driven), u) != std::end(eq.driven);
}

GirdleVector girdle_sensitivity_column(const Model& model, const Data& data, const GirdleEquations& eq,
                                       const Eigen::FullPivLU<GirdleMatrix>& lu, int u) {
  if (is_driven(eq, u)) return GirdleVector::Zero();
  GirdleVector rhs;
  for (int e = 0; e < GirdleEquations::kCount; ++e) rhs[e] = eq.derivative(model, data, e, u);
  return -lu.solve(rhs);
}

}  // namespace

ScapulothoracicStatus scapulothoracic_sensitivity(const Model& model, const Data& data,
                                                  Eigen::Ref<Eigen::MatrixXd> out) {
  out.setZero();
  if (!model.scapulothoracic.enabled) return ScapulothoracicStatus::disabled;
  if (data.scapulothoracic.status != ScapulothoracicStatus::converged) return data.scapulothoracic.status;
  if (model.scapulothoracic.rhythm.clavicle) {
    GirdleEquations eq;
    Eigen::FullPivLU<GirdleMatrix> lu;
    if (!linearise_girdle(model, data, eq, lu)) return ScapulothoracicStatus::no_solution;
    for (int u = 0; u < static_cast<int>(model.coordinates.size()); ++u)
      out.col(u) = girdle_sensitivity_column(model, data, eq, lu, u);
    return ScapulothoracicStatus::converged;
  }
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
  if (model.scapulothoracic.rhythm.clavicle) {
    GirdleEquations eq;
    Eigen::FullPivLU<GirdleMatrix> lu;
    if (data.scapulothoracic.status != ScapulothoracicStatus::converged || !linearise_girdle(model, data, eq, lu)) {
      out.setZero();
      return data.scapulothoracic.status == ScapulothoracicStatus::converged ? ScapulothoracicStatus::no_solution
                                                                             : data.scapulothoracic.status;
    }
    for (int u = 0; u < static_cast<int>(model.coordinates.size()); ++u) {
      if (is_driven(eq, u)) {
        out.row(u).setZero();  // driven by the rhythm and the contact, not a user coordinate
        continue;
      }
      const GirdleVector s = girdle_sensitivity_column(model, data, eq, lu, u);
      for (int a = 0; a < GirdleEquations::kCount; ++a) out.row(u) += s[a] * data.moment_arms.row(eq.driven[a]);
    }
    return ScapulothoracicStatus::converged;
  }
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
