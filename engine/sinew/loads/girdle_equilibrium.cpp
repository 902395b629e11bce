#include "sinew/loads/girdle_equilibrium.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>

#include "sinew/muscles/moment_arms.hpp"

namespace sinew {

bool has_girdle_equilibrium(const Model& model) { return model.scapulothoracic.enabled; }

Vec3 thorax_normal(const Model& model, const Data& data, const Vec3& point) {
  const Ellipsoid& e = model.scapulothoracic.thorax;
  const Transform& world_T_thorax = data.world_T_body[e.body];
  const Vec3 local = world_T_thorax.rotation.transpose() * (point - world_T_thorax.translation) - e.centre;
  // ∇ of (x/r_x)² + (y/r_y)² + (z/r_z)², up to the factor 2.
  return (world_T_thorax.rotation * local.cwiseQuotient(e.radii.cwiseAbs2())).normalized();
}

double conoid_length(const Model& model, const Data& data) {
  const GirdleLigament& l = model.scapulothoracic.conoid;
  return (data.world_T_body[l.origin_body] * l.origin - data.world_T_body[model.scapulothoracic.scapula] * l.insertion).norm();
}

namespace {
// B: the generalised force of a unit push along each guide point's normal and of a unit tension
// in the conoid, per coordinate.
void support_torques(const Model& model, const Data& data, GirdleEquilibrium& g) {
  for (int k = 0; k < 2; ++k) {
    g.contact.points[k] = data.guide_points_world[k];
    g.contact.normals[k] = thorax_normal(model, data, g.contact.points[k]);
  }
  LigamentPull& l = g.contact.conoid;
  if (g.conoid) {
    const GirdleLigament& c = model.scapulothoracic.conoid;
    l.origin = data.world_T_body[c.origin_body] * c.origin;
    l.insertion = data.world_T_body[l.insertion_body] * c.insertion;
    const Vec3 d = l.origin - l.insertion;
    const double length = d.norm();
    l.direction = length > 0.0 ? Vec3(d / length) : Vec3::Zero();
  }
  for (int c = 0; c < static_cast<int>(model.coordinates.size()); ++c) {
    for (int k = 0; k < 2; ++k)
      g.support_torques(c, k) =
          g.girdle[c] ? g.contact.normals[k].dot(data.coordinate_motion[c].velocity_at(g.contact.points[k])) : 0.0;
    if (!g.conoid) continue;
    // −∂L/∂q_c: the pull on the scapula's end, less that on the clavicle's where c moves it too
    // (for SC the two cancel: both ends turn together).
    const Twist& v = data.coordinate_motion[c];
    const int joint = model.coordinates[c].joint;
    double b = 0.0;
    if (g.girdle[c]) {
      b = l.direction.dot(v.velocity_at(l.insertion));
      if (is_distal(model, joint, l.origin_body)) b -= l.direction.dot(v.velocity_at(l.origin));
    }
    g.support_torques(c, 2) = b;
  }
}

// |det B_P| / (σ₁…σ_r of B over the girdle rows): 1 when the pivots see the whole of B
// (Cauchy–Binet: det(BᵀB) is the sum of det(B_P)² over every choice of r rows).
double conditioning(const GirdleEquilibrium& g, const std::array<int, kGirdleMaxSupports>& pivot) {
  const auto& B = g.support_torques;
  const int r = g.supports;
  SupportSquare bp(r, r);
  for (int i = 0; i < r; ++i) bp.row(i) = B.row(pivot[static_cast<size_t>(i)]);
  const SupportSquare gram = B.transpose().lazyProduct(B);  // coefficient-wise: no workspace
  const double det_gram = r == 2 ? gram.topLeftCorner<2, 2>().determinant() : gram.topLeftCorner<3, 3>().determinant();
  const double det = r == 2 ? bp.topLeftCorner<2, 2>().determinant() : bp.topLeftCorner<3, 3>().determinant();
  return det_gram > 0.0 ? std::abs(det) / std::sqrt(det_gram) : 0.0;
}
}  // namespace

int clavicle_axial_coordinate(const Model& model, const Data& data) {
  // The joint carrying the scapula (AC) and the one carrying its parent, the clavicle (SC).
  const int scapula = model.scapulothoracic.scapula;
  int ac = -1, sc = -1;
  for (int j = 0; j < static_cast<int>(model.joints.size()); ++j)
    if (model.joints[j].child == scapula) ac = j;
  if (ac < 0) return -1;
  for (int j = 0; j < static_cast<int>(model.joints.size()); ++j)
    if (model.joints[j].child == model.joints[ac].parent) sc = j;
  if (sc < 0) return -1;
  const Vec3 long_axis =
      (data.world_T_reference[ac].translation - data.world_T_reference[sc].translation).normalized();
  int best = -1;
  double best_cos = 0.0;
  for (int c = model.joints[sc].first_coordinate; c < model.joints[sc].first_coordinate + model.joints[sc].coordinate_count; ++c) {
    const double cos = std::abs(data.coordinate_motion[c].angular.normalized().dot(long_axis));
    if (cos > best_cos) {
      best_cos = cos;
      best = c;
    }
  }
  return best;
}

GirdleEquilibrium make_girdle_equilibrium(const Model& model, const Data& data, int first_inequality,
                                          int free_coordinate, bool conoid) {
  assert(has_girdle_equilibrium(model));
  const int n = static_cast<int>(model.coordinates.size()), lines = static_cast<int>(model.lines.size());
  const int scapula = model.scapulothoracic.scapula;
  GirdleEquilibrium g;
  g.conoid = conoid && model.scapulothoracic.conoid.enabled;
  g.supports = kGirdleContactSupports + (g.conoid ? 1 : 0);
  g.first_inequality = first_inequality;
  g.girdle.resize(n);
  g.free_coordinate = free_coordinate;
  for (int c = 0; c < n; ++c) g.girdle[c] = c != free_coordinate && is_distal(model, model.coordinates[c].joint, scapula);
  g.contact.body = scapula;
  g.contact.thorax = model.scapulothoracic.thorax.body;
  if (g.conoid) {
    g.contact.conoid.origin_body = model.scapulothoracic.conoid.origin_body;
    g.contact.conoid.insertion_body = scapula;
  }
  g.support_torques.setZero(n, g.supports);
  g.pivot_torque_per_activation.setZero(g.supports, lines);
  g.pivot_inverse.setZero(g.supports, g.supports);
  g.pivot_torques.setZero(g.supports);
  support_torques(model, data, g);
  // The best conditioned choice of r girdle coordinates.
  std::vector<int> candidates;
  for (int c = 0; c < n; ++c)
    if (g.girdle[c]) candidates.push_back(c);
  const int m = static_cast<int>(candidates.size());
  double best = -1.0;
  std::array<int, kGirdleMaxSupports> pick{-1, -1, -1};
  auto consider = [&] {
    const double k = conditioning(g, pick);
    if (k > best) {
      best = k;
      g.pivot = pick;
    }
  };
  for (int a = 0; a < m; ++a)
    for (int b = a + 1; b < m; ++b) {
      pick = {candidates[a], candidates[b], -1};
      if (g.supports == 2) {
        consider();
        continue;
      }
      for (int c = b + 1; c < m; ++c) {
        pick[2] = candidates[c];
        consider();
      }
    }
  g.conditioning = best;
  for (int c = 0; c < n; ++c) {
    const bool pivot = std::find(g.pivot.begin(), g.pivot.begin() + g.supports, c) != g.pivot.begin() + g.supports;
    const bool arm = !is_distal(model, model.coordinates[c].joint, scapula);  // GH, UH, UR
    if (g.girdle[c] ? !pivot : arm && model.coordinates[c].driver == CoordinateDriver::user) g.axes.push_back(c);
  }
  g.row_offsets = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(g.axes.size()));
  return g;
}

bool fill_girdle_equilibrium(const Model& model, const Data& data, const Eigen::VectorXd& torques,
                             GirdleEquilibrium& g, ActivationProblem& problem) {
  const int lines = static_cast<int>(model.lines.size()), r = g.supports;
  assert(problem.inequality_matrix.rows() >= g.first_inequality + r);
  support_torques(model, data, g);
  g.conditioning = conditioning(g, g.pivot);
  if (!(g.conditioning >= kGirdlePivotConditioning)) return false;
  SupportSquare pivot_supports(r, r);
  for (int i = 0; i < r; ++i) {
    const int p = g.pivot[static_cast<size_t>(i)];
    pivot_supports.row(i) = g.support_torques.row(p);
    for (int l = 0; l < lines; ++l)  // torque per activation, as fill_activation_problem (seed eq. 3.15)
      g.pivot_torque_per_activation(i, l) = data.moment_arms(p, l) * problem.max_force[l];
    g.pivot_torques[i] = torques[p];
  }
  if (r == 2)
    g.pivot_inverse = pivot_supports.topLeftCorner<2, 2>().inverse();
  else
    g.pivot_inverse = pivot_supports.topLeftCorner<3, 3>().inverse();
  // The girdle rows with the supports substituted: row i -= K_i (A_P a − τ_P).
  for (int row = 0; row < static_cast<int>(g.axes.size()); ++row) {
    const int c = g.axes[row];
    if (!g.girdle[c]) {
      g.row_offsets[row] = 0.0;
      continue;
    }
    const SupportVector k = g.pivot_inverse.transpose() * g.support_torques.row(c).transpose();  // K_iᵀ
    problem.torque_per_activation.row(row).noalias() -= k.transpose().lazyProduct(g.pivot_torque_per_activation);
    g.row_offsets[row] = k.dot(g.pivot_torques);
    problem.torques[row] -= g.row_offsets[row];
  }
  // s = B_P⁻¹ (τ_P − A_P a) >= 0  ⇔  B_P⁻¹ A_P a <= B_P⁻¹ τ_P.
  problem.inequality_matrix.middleRows(g.first_inequality, r).noalias() =
      g.pivot_inverse.lazyProduct(g.pivot_torque_per_activation);
  problem.inequality_bounds.segment(g.first_inequality, r).noalias() = g.pivot_inverse * g.pivot_torques;
  return true;
}

SupportVector girdle_supports(GirdleEquilibrium& g, const Eigen::VectorXd& activations) {
  SupportVector s = g.pivot_torques;
  s.noalias() -= g.pivot_torque_per_activation * activations;
  s = g.pivot_inverse * s;
  for (int k = 0; k < 2; ++k) g.contact.forces[k] = s[k] * g.contact.normals[k];
  if (g.conoid) g.contact.conoid.tension = s[2];
  return s;
}

}  // namespace sinew
