#include "sinew/model/data.hpp"

namespace sinew {

Data make_data(const Model& model) {
  const auto nq = static_cast<int>(model.coordinates.size());
  const auto nl = static_cast<int>(model.lines.size());
  Data d;
  d.q = Eigen::VectorXd::Zero(nq);
  for (int i = 0; i < nq; ++i) d.q[i] = model.coordinates[i].default_value;
  d.limit_report.assign(nq, LimitReport::within);
  d.world_T_body.assign(model.bodies.size(), Transform{});
  d.world_T_reference.assign(model.joints.size(), Transform{});
  d.coordinate_motion.assign(nq, Twist{});
  d.guide_points_world.assign(2, Vec3::Zero());
  d.world_T_obstacle.assign(model.obstacles.size(), Transform{});
  d.lines = make_line_states(model);
  d.moment_arms = Eigen::MatrixXd::Zero(nq, nl);
  d.max_torques = Eigen::MatrixXd::Zero(nq, nl);
  d.subtree_force.assign(model.bodies.size(), Vec3::Zero());
  d.subtree_moment.assign(model.bodies.size(), Vec3::Zero());
  d.subtree_contacts.assign(model.bodies.size(), 0);
  return d;
}

const char* to_string(LimitReport report) {
  switch (report) {
    case LimitReport::within: return "within";
    case LimitReport::clamped_low: return "clamped_low";
    case LimitReport::clamped_high: return "clamped_high";
  }
  return "unknown";
}

const char* to_string(ScapulothoracicStatus status) {
  switch (status) {
    case ScapulothoracicStatus::disabled: return "disabled";
    case ScapulothoracicStatus::converged: return "converged";
    case ScapulothoracicStatus::not_converged: return "not_converged";
    case ScapulothoracicStatus::no_solution: return "no_solution";
  }
  return "unknown";
}

}  // namespace sinew
