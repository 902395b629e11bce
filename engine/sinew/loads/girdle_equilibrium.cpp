#include "sinew/loads/girdle_equilibrium.hpp"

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

namespace {
// B: the generalised force of a unit push along each guide point's normal, per coordinate.
void contact_torques(const Model& model, const Data& data, GirdleEquilibrium& g) {
  for (int k = 0; k < 2; ++k) {
    g.contact.points[k] = data.guide_points_world[k];
    g.contact.normals[k] = thorax_normal(model, data, g.contact.points[k]);
  }
  for (int c = 0; c < static_cast<int>(model.coordinates.size()); ++c)
    for (int k = 0; k < 2; ++k)
      g.contact_torques(c, k) =
          g.girdle[c] ? g.contact.normals[k].dot(data.coordinate_motion[c].velocity_at(g.contact.points[k])) : 0.0;
}

// |det B_P| / (σ₁σ₂ of B over the girdle rows): 1 when the pivots see the whole of B.
double conditioning(const GirdleEquilibrium& g, int p, int q) {
  const auto& B = g.contact_torques;
  const double det = B(p, 0) * B(q, 1) - B(p, 1) * B(q, 0);
  // σ₁σ₂ = √det(BᵀB) for a matrix of two columns.
  const double b00 = B.col(0).squaredNorm(), b11 = B.col(1).squaredNorm(), b01 = B.col(0).dot(B.col(1));
  const double gram = b00 * b11 - b01 * b01;
  return gram > 0.0 ? std::abs(det) / std::sqrt(gram) : 0.0;
}
}  // namespace

GirdleEquilibrium make_girdle_equilibrium(const Model& model, const Data& data, int first_inequality,
                                          bool balance_clavicle_axial) {
  assert(has_girdle_equilibrium(model));
  const int n = static_cast<int>(model.coordinates.size()), lines = static_cast<int>(model.lines.size());
  const int scapula = model.scapulothoracic.scapula;
  GirdleEquilibrium g;
  g.first_inequality = first_inequality;
  g.girdle.resize(n);
  const int clavicle_axial = balance_clavicle_axial ? -1 : model.coordinate_index("SC.y");
  for (int c = 0; c < n; ++c) g.girdle[c] = c != clavicle_axial && is_distal(model, model.coordinates[c].joint, scapula);
  g.contact.body = scapula;
  g.contact.thorax = model.scapulothoracic.thorax.body;
  g.contact_torques = Eigen::Matrix<double, Eigen::Dynamic, 2>::Zero(n, 2);
  g.pivot_torque_per_activation = Eigen::Matrix<double, 2, Eigen::Dynamic>::Zero(2, lines);
  contact_torques(model, data, g);
  double best = -1.0;
  for (int p = 0; p < n; ++p)
    for (int q = p + 1; q < n; ++q)
      if (g.girdle[p] && g.girdle[q] && conditioning(g, p, q) > best) {
        best = conditioning(g, p, q);
        g.pivot = {p, q};
      }
  g.conditioning = best;
  for (int c = 0; c < n; ++c) {
    const bool pivot = c == g.pivot[0] || c == g.pivot[1];
    const bool arm = !is_distal(model, model.coordinates[c].joint, scapula);  // GH, UH, UR
    if (g.girdle[c] ? !pivot : arm && model.coordinates[c].driver == CoordinateDriver::user) g.axes.push_back(c);
  }
  g.row_offsets = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(g.axes.size()));
  return g;
}

bool fill_girdle_equilibrium(const Model& model, const Data& data, const Eigen::VectorXd& torques,
                             GirdleEquilibrium& g, ActivationProblem& problem) {
  const int lines = static_cast<int>(model.lines.size());
  assert(problem.inequality_matrix.rows() >= g.first_inequality + girdle_contact_rows);
  contact_torques(model, data, g);
  const auto [p, q] = g.pivot;
  g.conditioning = conditioning(g, p, q);
  if (!(g.conditioning >= kGirdlePivotConditioning)) return false;
  Eigen::Matrix2d pivot_contact;
  pivot_contact << g.contact_torques.row(p), g.contact_torques.row(q);
  g.pivot_inverse = pivot_contact.inverse();
  for (int l = 0; l < lines; ++l) {  // torque per activation, as fill_activation_problem (seed eq. 3.15)
    g.pivot_torque_per_activation(0, l) = data.moment_arms(p, l) * problem.max_force[l];
    g.pivot_torque_per_activation(1, l) = data.moment_arms(q, l) * problem.max_force[l];
  }
  g.pivot_torques = {torques[p], torques[q]};
  // The girdle rows with the contact forces substituted: row i -= K_i (A_P a − τ_P).
  for (int r = 0; r < static_cast<int>(g.axes.size()); ++r) {
    const int c = g.axes[r];
    if (!g.girdle[c]) {
      g.row_offsets[r] = 0.0;
      continue;
    }
    const Eigen::RowVector2d k = g.contact_torques.row(c) * g.pivot_inverse;
    problem.torque_per_activation.row(r).noalias() -= k * g.pivot_torque_per_activation;
    g.row_offsets[r] = k.dot(g.pivot_torques);
    problem.torques[r] -= g.row_offsets[r];
  }
  // f = B_P⁻¹ (τ_P − A_P a) >= 0  ⇔  B_P⁻¹ A_P a <= B_P⁻¹ τ_P.
  problem.inequality_matrix.middleRows(g.first_inequality, girdle_contact_rows).noalias() =
      g.pivot_inverse * g.pivot_torque_per_activation;
  problem.inequality_bounds.segment(g.first_inequality, girdle_contact_rows).noalias() =
      g.pivot_inverse * g.pivot_torques;
  return true;
}

Eigen::Vector2d thorax_contact_forces(GirdleEquilibrium& g, const Eigen::VectorXd& activations) {
  const Eigen::Vector2d f = g.pivot_inverse * (g.pivot_torques - g.pivot_torque_per_activation * activations);
  for (int k = 0; k < 2; ++k) g.contact.forces[k] = f[k] * g.contact.normals[k];
  return f;
}

}  // namespace sinew
