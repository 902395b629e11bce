#include "sinew/kinematics/scapulothoracic.hpp"

#include <cmath>

#include <Eigen/LU>

#include "sinew/kinematics/forward_kinematics.hpp"
#include "sinew/kinematics/rhythm.hpp"

namespace sinew {

double gh_elevation(const Model& model, const Data& data) {
  const Joint& gh = model.joints[model.bodies[model.scapulothoracic.humerus].joint];
  const Mat3 r = joint_transform(model, gh, data.q.data()).rotation;
  return std::acos(std::clamp(r(1, 1), -1.0, 1.0));
}

namespace {

struct Contact {
  Eigen::Vector2d residual;  // ellipsoid function f_k = Σ((p - c)/r)² - 1 of each guide point
  Eigen::Matrix2d jacobian;  // ∂f_k/∂(AC.y, AC.x)
  Eigen::Vector2d d_theta;   // ∂f_k/∂AC.z
  double distance = 0.0;     // largest first-order distance |f| / |∇f|, m
  bool posterior = true;     // both points on the back of the thorax (z beyond the centre)
};

// Evaluates the two contact equations at AC angles (theta, phi, psi).
Contact evaluate_contact(const Scapulothoracic& st, const Transform& world_T_ac_reference,
                         const Transform& local_T_scapula, const Transform& thorax_T_world, double theta,
                         double phi, double psi, Vec3 guide_world[2]) {
  Contact c;
  const Mat3 rz = rotation_z(theta);
  const Mat3 rzy = rz * rotation_y(phi);
  const Mat3 r = rzy * rotation_x(psi);
  // Euler axes of φ and ψ in the thorax frame (see forward_kinematics).
  const Mat3 thorax_R_reference = thorax_T_world.rotation * world_T_ac_reference.rotation;
  const Vec3 axis_theta = thorax_R_reference.col(2);
  const Vec3 axis_phi = thorax_R_reference * rz.col(1);
  const Vec3 axis_psi = thorax_R_reference * rzy.col(0);
  const Vec3 centre = thorax_T_world * world_T_ac_reference.translation;
  const Vec3 inv_r2 = st.thorax.radii.cwiseInverse().cwiseAbs2();
  for (int k = 0; k < 2; ++k) {
    const Vec3 local = local_T_scapula * st.guide_points[k];
    guide_world[k] = world_T_ac_reference * (r * local);
    const Vec3 p = thorax_T_world * guide_world[k];
    const Vec3 d = p - st.thorax.centre;
    const Vec3 grad = 2.0 * d.cwiseProduct(inv_r2);
    c.residual[k] = d.cwiseProduct(d).dot(inv_r2) - 1.0;
    c.d_theta[k] = grad.dot(axis_theta.cross(p - centre));
    c.jacobian(k, 0) = grad.dot(axis_phi.cross(p - centre));
    c.jacobian(k, 1) = grad.dot(axis_psi.cross(p - centre));
    c.distance = std::max(c.distance, std::abs(c.residual[k]) / grad.norm());
    c.posterior = c.posterior && d.z() > 0.0;
  }
  return c;
}

// Newton's method from (phi, psi); returns the iterations used, or -1 without convergence.
int newton(const Scapulothoracic& st, const Transform& w, const Transform& local_T_scapula,
           const Transform& thorax_T_world, double theta, double& phi, double& psi, Contact& c,
           Vec3 guide_world[2]) {
  for (int it = 0; it < kScapulothoracicMaxIterations; ++it) {
    c = evaluate_contact(st, w, local_T_scapula, thorax_T_world, theta, phi, psi, guide_world);
    if (c.distance < kScapulothoracicTolerance) return it;
    const double det = c.jacobian.determinant();
    if (!std::isfinite(det) || std::abs(det) < 1e-14) return -1;  // contact singular: no unique pose
    const Eigen::Vector2d step = c.jacobian.inverse() * c.residual;
    // Damp huge steps: a step beyond ~30 degrees leaves the basin of the anatomical solution.
    const double scale = std::min(1.0, 0.5 / step.cwiseAbs().maxCoeff());
    phi -= scale * step[0];
    psi -= scale * step[1];
  }
  c = evaluate_contact(st, w, local_T_scapula, thorax_T_world, theta, phi, psi, guide_world);
  return c.distance < kScapulothoracicTolerance ? kScapulothoracicMaxIterations : -1;
}

// The regression form (kinematics/rhythm.hpp): AC.z is unknown too, and the third equation is
// the rhythm's, g = Sz(scapula) - target(humerus) = 0; the humerus hangs from the scapula
// through the fixed GH rotation scapula_R_humerus, so both turn with every AC angle.
struct RhythmStep {
  double g = 0.0;
  Eigen::Vector3d row = Eigen::Vector3d::Zero();  // ∂g/∂(AC.z, AC.y, AC.x)
};

RhythmStep evaluate_rhythm(const ScapularRhythm& rhythm, const Transform& world_T_ac_reference,
                           const Transform& local_T_scapula, const Transform& thorax_T_world,
                           const Mat3& scapula_R_humerus, double theta, double phi, double psi) {
  const Mat3 rz = rotation_z(theta);
  const Mat3 rzy = rz * rotation_y(phi);
  const Mat3 thorax_R_reference = thorax_T_world.rotation * world_T_ac_reference.rotation;
  const Mat3 thorax_R_scapula = thorax_R_reference * rzy * rotation_x(psi) * local_T_scapula.rotation;
  const RhythmResidual r = rhythm_residual(rhythm, thorax_R_scapula, thorax_R_scapula * scapula_R_humerus);
  const Vec3 d = r.d_scapula + r.d_humerus;
  RhythmStep s;
  s.g = r.value;
  s.row = {d.dot(thorax_R_reference.col(2)), d.dot(thorax_R_reference * rz.col(1)), d.dot(thorax_R_reference * rzy.col(0))};
  return s;
}

// Newton's method on the two contact equations and the rhythm's, from (theta, phi, psi);
// returns the iterations used, or -1 without convergence.
int newton_with_rhythm(const Scapulothoracic& st, const Transform& w, const Transform& local_T_scapula,
                       const Transform& thorax_T_world, const Mat3& scapula_R_humerus, double& theta, double& phi,
                       double& psi, Contact& c, Vec3 guide_world[2]) {
  for (int it = 0; it <= kScapulothoracicMaxIterations; ++it) {
    c = evaluate_contact(st, w, local_T_scapula, thorax_T_world, theta, phi, psi, guide_world);
    const RhythmStep g = evaluate_rhythm(st.rhythm, w, local_T_scapula, thorax_T_world, scapula_R_humerus, theta, phi, psi);
    if (c.distance < kScapulothoracicTolerance && std::abs(g.g) < kScapulothoracicTolerance) return it;
    if (it == kScapulothoracicMaxIterations) break;
    Eigen::Matrix3d j;
    j << c.d_theta[0], c.jacobian(0, 0), c.jacobian(0, 1),
         c.d_theta[1], c.jacobian(1, 0), c.jacobian(1, 1),
         g.row[0], g.row[1], g.row[2];
    const double det = j.determinant();
    if (!std::isfinite(det) || std::abs(det) < 1e-14) return -1;  // no unique pose
    const Eigen::Vector3d step = j.inverse() * Eigen::Vector3d(c.residual[0], c.residual[1], g.g);
    const double scale = std::min(1.0, 0.5 / step.cwiseAbs().maxCoeff());  // as in newton()
    theta -= scale * step[0];
    phi -= scale * step[1];
    psi -= scale * step[2];
  }
  return -1;
}

// Newton's method on the six equations of the rhythm that drives the clavicle, over the SC and
// AC coordinates in data.q (from their values there); the bodies up to the humerus are placed by
// the model's own forward kinematics at every iteration, whose coordinate motions give the
// Jacobian's columns. Returns the iterations used, or -1 without convergence.
int newton_with_clavicle(const Model& model, Data& data, GirdleEquations& eq) {
  using Matrix6d = Eigen::Matrix<double, GirdleEquations::kCount, GirdleEquations::kCount>;
  using Vector6d = Eigen::Matrix<double, GirdleEquations::kCount, 1>;
  const int humerus = model.scapulothoracic.humerus;  // bodies are parent-first: its chain precedes it
  for (int it = 0; it <= kScapulothoracicMaxIterations; ++it) {
    for (int b = 0; b <= humerus; ++b) place_body_and_motions(model, data, b);
    girdle_equations(model, data, eq);
    double angles = 0.0;
    for (int e = 2; e < GirdleEquations::kCount; ++e) angles = std::max(angles, std::abs(eq.residual[e]));
    if (eq.distance < kScapulothoracicTolerance && angles < kScapulothoracicTolerance) return it;
    if (it == kScapulothoracicMaxIterations) break;
    Matrix6d j;
    for (int e = 0; e < GirdleEquations::kCount; ++e)
      for (int a = 0; a < GirdleEquations::kCount; ++a) j(e, a) = eq.derivative(model, data, e, eq.driven[a]);
    const Eigen::FullPivLU<Matrix6d> lu(j);
    if (!lu.isInvertible()) return -1;  // no unique pose
    const Vector6d step = lu.solve(Eigen::Map<const Vector6d>(eq.residual));
    if (!step.allFinite()) return -1;
    const double scale = std::min(1.0, 0.5 / step.cwiseAbs().maxCoeff());  // as in newton()
    for (int a = 0; a < GirdleEquations::kCount; ++a) data.q[eq.driven[a]] -= scale * step[a];
  }
  return -1;
}

// The rhythm that drives the clavicle: SC and AC solved together (GirdleEquations).
void solve_with_clavicle(const Model& model, Data& data) {
  const Scapulothoracic& st = model.scapulothoracic;
  ScapulothoracicResult& result = data.scapulothoracic;
  const int sc = model.joints[st.clavicle_joint].first_coordinate, ac = model.joints[st.joint].first_coordinate;
  double start[GirdleEquations::kCount];
  for (int k = 0; k < 3; ++k) start[k] = data.q[sc + k], start[3 + k] = data.q[ac + k];
  GirdleEquations eq;
  int iterations = -1;
  const bool warm = result.status == ScapulothoracicStatus::converged || result.status == ScapulothoracicStatus::disabled;
  if (warm) iterations = newton_with_clavicle(model, data, eq);
  if (iterations < 0 || !eq.posterior) {
    for (int k = 0; k < 3; ++k) data.q[sc + k] = model.coordinates[sc + k].default_value;
    for (int k = 0; k < 3; ++k) data.q[ac + k] = model.coordinates[ac + k].default_value;
    iterations = newton_with_clavicle(model, data, eq);
  }
  result.iterations = iterations < 0 ? kScapulothoracicMaxIterations : iterations;
  result.residual = eq.distance;
  if (iterations < 0 || !eq.posterior) {
    // Keep the last good angles in q so the next call warm-starts from a sensible place.
    for (int k = 0; k < 3; ++k) data.q[sc + k] = start[k], data.q[ac + k] = start[3 + k];
    result.status = iterations < 0 ? ScapulothoracicStatus::not_converged : ScapulothoracicStatus::no_solution;
    result.outside_limits = false;
    return;
  }
  data.guide_points_world[0] = eq.guide[0];
  data.guide_points_world[1] = eq.guide[1];
  result.status = ScapulothoracicStatus::converged;
  result.outside_limits = false;
  for (int a = 0; a < GirdleEquations::kCount; ++a) {
    const int q = eq.driven[a];
    const Coordinate& coord = model.coordinates[q];
    result.outside_limits = result.outside_limits || data.q[q] < coord.lower || data.q[q] > coord.upper;
  }
}

}  // namespace

void girdle_equations(const Model& model, const Data& data, GirdleEquations& eq) {
  const Scapulothoracic& st = model.scapulothoracic;
  const ScapularRhythm& rhythm = st.rhythm;
  const int sc = model.joints[st.clavicle_joint].first_coordinate, ac = model.joints[st.joint].first_coordinate;
  for (int k = 0; k < 3; ++k) eq.driven[k] = sc + k, eq.driven[3 + k] = ac + k;
  const Transform& thorax = data.world_T_body[st.thorax.body];
  const Transform thorax_T_world = thorax.inverse();
  const Vec3 inv_r2 = st.thorax.radii.cwiseInverse().cwiseAbs2();
  eq.distance = 0.0;
  eq.posterior = true;
  for (int k = 0; k < 2; ++k) {
    eq.guide[k] = data.world_T_body[st.scapula] * st.guide_points[k];
    const Vec3 d = thorax_T_world * eq.guide[k] - st.thorax.centre;
    const Vec3 grad = 2.0 * d.cwiseProduct(inv_r2);
    eq.residual[k] = d.cwiseProduct(d).dot(inv_r2) - 1.0;
    eq.grad[k] = thorax.rotate(grad);
    eq.distance = std::max(eq.distance, std::abs(eq.residual[k]) / grad.norm());
    eq.posterior = eq.posterior && d.z() > 0.0;
  }
  const Mat3 thorax_R_world = thorax.rotation.transpose();
  const Mat3 thorax_R_humerus = thorax_R_world * data.world_T_body[st.humerus].rotation;
  const int clavicle = model.joints[st.joint].parent;
  struct Line {
    const RhythmTerms terms;
    YzxAngle angle;
    int body;
  };
  const Line lines[3] = {{rhythm.clavicle_protraction, YzxAngle::y, clavicle},
                         {rhythm.clavicle_elevation, YzxAngle::z, clavicle},
                         {{rhythm.offset, rhythm.elevation, rhythm.plane}, YzxAngle::z, st.scapula}};
  for (int k = 0; k < 3; ++k) {
    const RhythmResidual r = regression_residual(lines[k].terms, lines[k].angle,
                                                 thorax_R_world * data.world_T_body[lines[k].body].rotation, thorax_R_humerus);
    eq.residual[2 + k] = r.value;
    eq.body[2 + k] = lines[k].body;
    eq.d_body[2 + k] = thorax.rotation * r.d_scapula;  // covectors back to the world frame
    eq.d_humerus[2 + k] = thorax.rotation * r.d_humerus;
  }
  if (rhythm.protraction) {
    const RhythmResidual r = regression_residual(rhythm.scapula_protraction, YzxAngle::y,
                                                 thorax_R_world * data.world_T_body[st.scapula].rotation, thorax_R_humerus);
    eq.held = -1;
    eq.residual[5] = r.value;
    eq.body[5] = st.scapula;
    eq.d_body[5] = thorax.rotation * r.d_scapula;
    eq.d_humerus[5] = thorax.rotation * r.d_humerus;
  } else {
    eq.held = ac;  // AC.z
    eq.residual[5] = data.q[ac] - model.coordinates[ac].default_value;
  }
}

double GirdleEquations::derivative(const Model& model, const Data& data, int e, int u) const {
  const Scapulothoracic& st = model.scapulothoracic;
  const int joint = model.coordinates[u].joint;
  const Twist& motion = data.coordinate_motion[u];
  if (e < 2) return is_distal(model, joint, st.scapula) ? grad[e].dot(motion.velocity_at(guide[e])) : 0.0;
  if (e == 5 && held >= 0) return u == held ? 1.0 : 0.0;
  double d = 0.0;
  if (is_distal(model, joint, body[e])) d += d_body[e].dot(motion.angular);
  if (is_distal(model, joint, st.humerus)) d += d_humerus[e].dot(motion.angular);
  return d;
}

std::string clavicle_rhythm_problem(const Model& model) {
  const Scapulothoracic& st = model.scapulothoracic;
  if (!st.enabled) return "the model has no scapulothoracic contact";
  const Joint& ac = model.joints[st.joint];
  const int sc = model.bodies[ac.parent].joint;
  if (sc < 0 || model.joints[sc].type != JointType::ball || model.joints[sc].parent != st.thorax.body)
    return "the body above joint '" + ac.name +
           "' must hang from the thorax by a ball joint (the regression gives the clavicle's angles on the thorax)";
  const Joint& j = model.joints[sc];
  for (int k = 0; k < j.coordinate_count; ++k) {
    const Coordinate& c = model.coordinates[j.first_coordinate + k];
    if (c.driver != CoordinateDriver::user && c.driver != CoordinateDriver::scapulothoracic)
      return "coordinate '" + c.name + "' of joint '" + j.name + "' is " + to_string(c.driver) +
             ": a rhythm that drives the clavicle solves all of the joint's coordinates";
  }
  for (const CoordinateCoupler& k : model.couplers)
    if (model.coordinates[k.independent].joint == sc)
      return "coordinate '" + model.coordinates[k.dependent].name + "' is coupled to '" +
             model.coordinates[k.independent].name + "', which a rhythm that drives the clavicle solves";
  return "";
}

void set_scapular_rhythm(Model& model, const ScapularRhythm& rhythm) {
  Scapulothoracic& st = model.scapulothoracic;
  st.rhythm = rhythm;
  if (st.clavicle_joint < 0) st.clavicle_joint = model.bodies[model.joints[st.joint].parent].joint;
  const Joint& sc = model.joints[st.clavicle_joint];
  for (int k = 0; k < sc.coordinate_count; ++k) {
    CoordinateDriver& driver = model.coordinates[sc.first_coordinate + k].driver;
    if (rhythm.clavicle) driver = CoordinateDriver::scapulothoracic;
    else if (driver == CoordinateDriver::scapulothoracic) driver = CoordinateDriver::user;
  }
}

void solve_scapulothoracic(const Model& model, Data& data) {
  const Scapulothoracic& st = model.scapulothoracic;
  ScapulothoracicResult& result = data.scapulothoracic;
  if (!st.enabled) {
    result = ScapulothoracicResult{};
    return;
  }
  if (st.rhythm.clavicle) {
    solve_with_clavicle(model, data);
    return;
  }
  const Joint& ac = model.joints[st.joint];
  // Bodies up to the clavicle: the chain from the root to the AC joint's parent.
  for (int b = 0; b <= ac.parent; ++b) place_body(model, data, b);
  const Transform w = data.world_T_body[ac.parent] * ac.parent_T_reference;
  const Transform local_T_scapula = ac.child_T_local.inverse();
  const Transform thorax_T_world = data.world_T_body[st.thorax.body].inverse();

  const int c = ac.first_coordinate;
  Contact contact;
  Vec3 guides[2];
  // Warm start from the previous solution; if that fails, start again from the model default.
  double theta = data.q[c], phi = data.q[c + 1], psi = data.q[c + 2];
  int iterations = -1;
  const bool warm = result.status == ScapulothoracicStatus::converged || result.status == ScapulothoracicStatus::disabled;
  if (st.rhythm.regression) {
    const Joint& gh = model.joints[model.bodies[st.humerus].joint];
    const Mat3 scapula_R_humerus =
        gh.parent_T_reference.rotation * joint_transform(model, gh, data.q.data()).rotation * gh.child_T_local.rotation.transpose();
    if (warm)
      iterations = newton_with_rhythm(st, w, local_T_scapula, thorax_T_world, scapula_R_humerus, theta, phi, psi, contact, guides);
    if (iterations < 0 || !contact.posterior) {
      theta = model.coordinates[c].default_value;
      phi = model.coordinates[c + 1].default_value;
      psi = model.coordinates[c + 2].default_value;
      iterations = newton_with_rhythm(st, w, local_T_scapula, thorax_T_world, scapula_R_humerus, theta, phi, psi, contact, guides);
    }
  } else {
    theta = st.rhythm.offset + (st.rhythm.ratio != 0.0 ? st.rhythm.ratio * gh_elevation(model, data) : 0.0);
    if (warm) iterations = newton(st, w, local_T_scapula, thorax_T_world, theta, phi, psi, contact, guides);
    if (iterations < 0 || !contact.posterior) {
      phi = model.coordinates[c + 1].default_value;
      psi = model.coordinates[c + 2].default_value;
      iterations = newton(st, w, local_T_scapula, thorax_T_world, theta, phi, psi, contact, guides);
    }
  }
  result.iterations = iterations < 0 ? kScapulothoracicMaxIterations : iterations;
  result.residual = contact.distance;
  if (iterations < 0 || !contact.posterior) {
    // Keep the last good angles in q so the next call warm-starts from a sensible place.
    result.status = iterations < 0 ? ScapulothoracicStatus::not_converged : ScapulothoracicStatus::no_solution;
    result.outside_limits = false;
    return;
  }
  data.q[c] = theta;
  data.q[c + 1] = phi;
  data.q[c + 2] = psi;
  data.guide_points_world[0] = guides[0];
  data.guide_points_world[1] = guides[1];
  result.status = ScapulothoracicStatus::converged;
  result.outside_limits = false;
  for (int k = 0; k < 3; ++k) {
    const Coordinate& coord = model.coordinates[c + k];
    result.outside_limits = result.outside_limits || data.q[c + k] < coord.lower || data.q[c + k] > coord.upper;
  }
}

}  // namespace sinew
