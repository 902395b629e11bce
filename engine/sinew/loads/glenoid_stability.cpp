#include "sinew/loads/glenoid_stability.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>

#include "sinew/muscles/moment_arms.hpp"

namespace sinew {

namespace {
// Points sampled along each side's arc to measure the polygon's angular error.
constexpr int error_samples = 64;
// Upper bounds of the nearest-force LP's t and slack columns, in units of the largest force the
// rows can see (the LP needs finite bounds; these are never reached).
constexpr double slack_room = 4.0;
// The polygon's corners sit this fraction of the half-angles inside the rim (4e-6° for DAS3's).
constexpr double rim_margin = 1e-7;
}  // namespace

int glenoid_stability_rows(const Model& model) {
  return model.glenoid.enabled ? glenoid_polygon_sides + 1 : 0;
}

Vec3 glenoid_rim_direction(const Glenoid& g, double psi) {
  // DAS3's polar angles (joint_reactions.hpp): f = (cos θ cos φ, sin θ, cos θ sin φ).
  const double theta = g.half_angle_y * std::sin(psi), phi = g.half_angle_z * std::cos(psi);
  return {std::cos(theta) * std::cos(phi), std::sin(theta), std::cos(theta) * std::sin(phi)};
}

namespace {
// The inward unit normal of side k, through the rim directions k and k + 1 of a cone smaller
// by rim_margin: a force on a corner is then inside the cone to rounding, not on its edge.
Vec3 side_normal(const Glenoid& glenoid, int sides, int k) {
  Glenoid g = glenoid;
  g.half_angle_y *= 1.0 - rim_margin;
  g.half_angle_z *= 1.0 - rim_margin;
  const double step = 2.0 * M_PI / sides;
  Vec3 n = glenoid_rim_direction(g, k * step).cross(glenoid_rim_direction(g, (k + 1) * step)).normalized();
  if (n.x() < 0.0) n = -n;  // the normal (+x) is inside
  return n;
}
}  // namespace

double polygon_angular_error(const Glenoid& g, int sides) {
  const double step = 2.0 * M_PI / sides;
  double worst = 0.0;
  for (int k = 0; k < sides; ++k) {
    const Vec3 n = side_normal(g, sides, k);
    for (int s = 1; s < error_samples; ++s) {
      const Vec3 d = glenoid_rim_direction(g, (k + static_cast<double>(s) / error_samples) * step);
      worst = std::max(worst, std::asin(std::clamp(-n.dot(d), -1.0, 1.0)));  // outside the side
    }
  }
  return worst;
}

double degrees_outside_rim(const GlenoidLoad& load) {
  if (load.ellipse <= 1.0 && load.compressive) return 0.0;
  const double r = std::hypot(load.superior_angle, load.anterior_angle);
  return r * (1.0 - 1.0 / std::sqrt(load.ellipse)) * 180.0 / M_PI;
}

GlenoidStability make_glenoid_stability(const Model& model, int axes, int first_row) {
  assert(model.glenoid.enabled);
  const int sides = glenoid_polygon_sides, rows = sides + 1;
  const int lines = static_cast<int>(model.lines.size());
  GlenoidStability s{first_row,
                     Eigen::Matrix<double, Eigen::Dynamic, 3>(rows, 3),
                     Eigen::Matrix<double, 3, Eigen::Dynamic>::Zero(3, lines),
                     std::vector<char>(model.bodies.size()),
                     Vec3::Zero(),
                     DenseLp(axes + rows, lines + 1 + rows),
                     Eigen::MatrixXd::Zero(axes + rows, lines + 1 + rows),
                     Eigen::VectorXd::Zero(axes + rows),
                     Eigen::VectorXd::Zero(lines + 1 + rows),
                     Eigen::VectorXd::Zero(lines + 1 + rows),
                     Eigen::VectorXd::Zero(lines + 1 + rows)};
  for (int k = 0; k < sides; ++k) s.normals.row(k) = side_normal(model.glenoid, sides, k).transpose();
  s.normals.row(sides) = Vec3::UnitX().transpose();  // compression: f · x >= 0
  for (std::size_t b = 0; b < model.bodies.size(); ++b) s.humeral[b] = is_distal(model, model.glenoid.joint, static_cast<int>(b));
  return s;
}

void fill_glenoid_stability(const Model& model, const Data& data, const HandLoad& hand, bool weights,
                            GlenoidStability& s, ActivationProblem& problem) {
  const Glenoid& g = model.glenoid;
  const int lines = static_cast<int>(model.lines.size()), rows = static_cast<int>(s.normals.rows());
  const int joint = g.joint, scapula = model.joints[joint].parent;
  const Mat3 world_R_glenoid = data.world_T_body[scapula].rotation * g.parent_T_glenoid.rotation;
  // f₀: the head's force on the glenoid from the weights and the hand load alone: with no
  // tension, the joint holds the humerus's subtree against the external forces on it, so the
  // head passes their sum on (compute_joint_reactions with zero tensions, without its moments).
  Vec3 external = Vec3::Zero();
  if (weights)
    for (std::size_t b = 0; b < model.bodies.size(); ++b)
      if (s.humeral[b]) external += model.bodies[b].mass * model.gravity;
  if (model.hand_body >= 0 && s.humeral[model.hand_body]) external += hand.force;
  s.loads_force = world_R_glenoid.transpose() * external;
  // C: per line, F_max times its unit-tension forces on the bodies distal to GH (they act on
  // the humerus's subtree, and the head passes them to the glenoid).
  for (int l = 0; l < lines; ++l) {
    Vec3 pull = Vec3::Zero();
    for (const LineContact& c : data.lines[l].contacts)
      if (s.humeral[c.body]) pull += c.force;
    s.per_activation.col(l) = model.max_force(l) * (world_R_glenoid.transpose() * pull);
  }
  if (problem.inequality_matrix.rows() < s.first_row + rows) {  // (grown once)
    problem.inequality_matrix.conservativeResize(s.first_row + rows, lines);
    problem.inequality_bounds.conservativeResize(s.first_row + rows);
  }
  // n · (f₀ + C a) >= 0  ⇔  -(nᵀ C) a <= n · f₀.
  problem.inequality_matrix.middleRows(s.first_row, rows).noalias() = -s.normals * s.per_activation;
  problem.inequality_bounds.segment(s.first_row, rows).noalias() = s.normals * s.loads_force;
}

GlenoidLoad glenoid_load_at(const Model& model, const GlenoidStability& s, const Eigen::VectorXd& a) {
  return glenoid_load_of(model.glenoid, s.loads_force + s.per_activation * a);
}

bool nearest_glenoid_force(const Model& model, GlenoidStability& s, const ActivationProblem& problem,
                           Eigen::VectorXd& activations, GlenoidLoad& load) {
  // min t  s.t.  A a = τ,  G a - t + σ = g,  0 <= a <= 1,  t, σ in [0, room]: the least largest
  // violation (N) of a side of the polygon over the activations that meet the torques.
  const Eigen::MatrixXd& A = problem.torque_per_activation;
  const Eigen::Index m = A.rows(), n = A.cols(), k = s.normals.rows();
  const auto G = problem.inequality_matrix.middleRows(s.first_row, k);
  const auto g = problem.inequality_bounds.segment(s.first_row, k);
  const double room = slack_room * (G.cwiseAbs().rowwise().sum().maxCoeff() + g.cwiseAbs().maxCoeff() + 1.0);
  s.nearest_e.setZero();
  s.nearest_e.topLeftCorner(m, n) = A;
  s.nearest_e.block(m, 0, k, n) = G;
  s.nearest_e.block(m, n, k, 1).setConstant(-1.0);
  s.nearest_e.block(m, n + 1, k, k).setIdentity();
  s.nearest_b << problem.torques, g;
  s.nearest_c.setZero();
  s.nearest_c[n] = 1.0;
  s.nearest_lower.setZero();
  s.nearest_upper.head(n).setOnes();
  s.nearest_upper.tail(k + 1).setConstant(room);
  const LpStatus status = s.nearest_lp.solve(s.nearest_e, s.nearest_b, s.nearest_c, s.nearest_lower, s.nearest_upper);
  if (status != LpStatus::optimal) return false;
  activations = s.nearest_lp.x().head(n);
  load = glenoid_load_at(model, s, activations);
  return true;
}

}  // namespace sinew
