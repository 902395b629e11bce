// Glenohumeral stability rows (loads/glenoid_stability.hpp): the polygon is inscribed in
// DAS3's cone, the rows' affine force equals the joint reaction of the same tensions, and
// with stability the solved GH force is inside the cone (judged by the joint reactions, an
// independent route); a request the cone forbids is named as a dislocation.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "sinew/evaluate.hpp"
#include "sinew/loads/glenoid_stability.hpp"
#include "sinew/loads/joint_reactions.hpp"
#include "sinew/model/load_model.hpp"
#include "sinew/optimisation/activation_solver.hpp"
#include "sinew/optimisation/model_problem.hpp"

namespace sinew {
namespace {

constexpr double kDeg = M_PI / 180.0;

// Random directions: whatever the rows admit is inside DAS3's cone (inscribed), and whatever
// lies inside the cone by more than the stated angular error is admitted.
TEST(GlenoidStability, PolygonIsInscribedInTheCone) {
  const Model model = load_default_model();
  const GlenoidStability s = make_glenoid_stability(model, 7);
  const double error = polygon_angular_error(model.glenoid, glenoid_polygon_sides);
  std::printf("%d sides: the cone's boundary lies at most %.3f deg outside the polygon\n", glenoid_polygon_sides,
              error / kDeg);
  EXPECT_GT(error, 0.0);
  EXPECT_LT(error, 1.0 * kDeg);
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> theta(-60.0 * kDeg, 60.0 * kDeg), phi(-60.0 * kDeg, 60.0 * kDeg);
  int admitted = 0, deep_inside = 0;
  for (int k = 0; k < 20000; ++k) {
    const double t = theta(rng), f = phi(rng);
    const Vec3 d(std::cos(t) * std::cos(f), std::sin(t), std::cos(t) * std::sin(f));
    const GlenoidLoad load = glenoid_load_of(model.glenoid, 100.0 * d);
    const bool rows_hold = ((s.normals * d).array() >= 0.0).all();
    if (rows_hold) {
      ++admitted;
      EXPECT_TRUE(load.inside) << t / kDeg << " " << f / kDeg;
    }
    // Inside with a margin of the error (in the polar angles, shrinking the ellipse).
    const double ty = t / (model.glenoid.half_angle_y - 1.5 * error), tz = f / (model.glenoid.half_angle_z - 1.5 * error);
    if (ty * ty + tz * tz <= 1.0) {
      ++deep_inside;
      EXPECT_TRUE(rows_hold) << t / kDeg << " " << f / kDeg;
    }
  }
  EXPECT_GT(admitted, 1000);
  EXPECT_GT(deep_inside, 1000);
}

struct Posed {
  Model model = load_default_model();
  Data data = make_data(model);
  std::vector<int> axes = default_constrained_axes(model);
  ActivationProblem problem;
  GlenoidStability stability = make_glenoid_stability(model, static_cast<int>(axes.size()));
  JointReactions reactions = make_joint_reactions(model);
  Posed() { make_activation_problem(model, static_cast<int>(axes.size()), problem); }
  // Poses (random within the limits when rng given), applies the hand load, fills the rows.
  bool pose(std::mt19937* rng, const HandLoad& hand) {
    if (rng)
      for (int c = 0; c < static_cast<int>(model.coordinates.size()); ++c) {
        const Coordinate& co = model.coordinates[c];
        if (co.driver == CoordinateDriver::user)
          data.q[c] = std::uniform_real_distribution<double>(co.lower, co.upper)(*rng);
      }
    evaluate(model, data);
    if (data.scapulothoracic.status != ScapulothoracicStatus::converged) return false;
    Eigen::VectorXd tau(model.coordinates.size());
    static_torques(model, data, hand, true, tau);
    fill_activation_problem(model, data, axes, tau, problem);
    fill_glenoid_stability(model, data, hand, true, stability, problem);
    return true;
  }
};

TEST(GlenoidStability, RowsGiveTheJointReactionsForce) {
  // f₀ + C a against compute_joint_reactions with tensions a F_max, random a and hand loads.
  Posed p;
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::normal_distribution<double> load(0.0, 30.0);
  for (int k = 0; k < 100; ++k) {
    const HandLoad hand{Vec3(load(rng), load(rng), load(rng)), Vec3::Zero()};
    if (!p.pose(&rng, hand)) continue;
    Eigen::VectorXd a(p.model.lines.size());
    for (Eigen::Index i = 0; i < a.size(); ++i) a[i] = unit(rng);
    compute_joint_reactions(p.model, p.data, a.cwiseProduct(p.problem.max_force), hand, true, p.reactions);
    const GlenoidLoad rows = glenoid_load_at(p.model, p.stability, a);
    EXPECT_LT((rows.force - p.reactions.glenoid.force).norm(), 1e-9 * (1.0 + rows.force.norm()));
  }
}

TEST(GlenoidStability, SolvedForceIsInsideTheCone) {
  // Random postures and hand loads: every optimal answer with stability puts the GH reaction
  // (from the joint reactions of its tensions) inside the cone; without stability some do not.
  Posed p;
  ActivationSolver with(static_cast<int>(p.axes.size()), static_cast<int>(p.model.lines.size()),
                        glenoid_stability_rows(p.model));
  ActivationSolver without(static_cast<int>(p.axes.size()), static_cast<int>(p.model.lines.size()));
  std::mt19937 rng(4);
  std::normal_distribution<double> load(0.0, 20.0);
  int optimal = 0, outside_without = 0, unstable = 0, out_of_reach = 0, not_converged = 0;
  for (int k = 0; k < 300; ++k) {
    const HandLoad hand{Vec3(load(rng), load(rng), load(rng)), Vec3::Zero()};
    if (!p.pose(&rng, hand)) continue;
    const ActivationSolution& s = with.solve(p.problem);
    if (s.status == SolveStatus::optimal) {
      compute_joint_reactions(p.model, p.data, s.activations.cwiseProduct(p.problem.max_force), hand, true, p.reactions);
      EXPECT_TRUE(p.reactions.glenoid.inside) << k << ": " << p.reactions.glenoid.angle / kDeg;
      ++optimal;
    } else if (s.status == SolveStatus::infeasible && s.inequalities_unmet) {
      ++unstable;
    } else if (s.status == SolveStatus::infeasible) {
      ++out_of_reach;
    } else {
      ++not_converged;
      std::printf("  not converged: %s\n", s.reason.c_str());
    }
    ActivationProblem plain = p.problem;
    plain.inequality_matrix.resize(0, p.problem.torque_per_activation.cols());
    plain.inequality_bounds.resize(0);
    const ActivationSolution& t = without.solve(plain);
    if (t.status == SolveStatus::optimal) {
      compute_joint_reactions(p.model, p.data, t.activations.cwiseProduct(p.problem.max_force), hand, true, p.reactions);
      if (!p.reactions.glenoid.inside) ++outside_without;
    }
  }
  std::printf("with stability: %d optimal, %d unstable (named), %d torques out of reach, %d not converged; "
              "without: %d outside the cone\n", optimal, unstable, out_of_reach, not_converged, outside_without);
  EXPECT_GT(optimal, 100);
  EXPECT_GT(outside_without, 0);  // the constraint is not idle on these draws
}

TEST(GlenoidStability, ANarrowConeMakesADislocationInfeasible) {
  // A cone of 1° x 1° and a large abduction torque: the torques are in reach, the cone not.
  Posed p;
  p.model.glenoid.half_angle_y = p.model.glenoid.half_angle_z = 1.0 * kDeg;
  p.stability = make_glenoid_stability(p.model, static_cast<int>(p.axes.size()));
  p.data.q[p.model.coordinate_index("GH.z")] = 30.0 * kDeg;
  ASSERT_TRUE(p.pose(nullptr, HandLoad{}));
  Eigen::VectorXd tau = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(p.model.coordinates.size()));
  tau[p.model.coordinate_index("GH.z")] = -130.0;
  fill_activation_problem(p.model, p.data, p.axes, tau, p.problem);
  fill_glenoid_stability(p.model, p.data, HandLoad{}, false, p.stability, p.problem);
  ActivationSolver solver(static_cast<int>(p.axes.size()), static_cast<int>(p.model.lines.size()),
                          glenoid_stability_rows(p.model));
  const ActivationSolution& s = solver.solve(p.problem);
  ASSERT_EQ(s.status, SolveStatus::infeasible) << s.reason;
  EXPECT_TRUE(s.inequalities_unmet);
  Eigen::VectorXd a;
  GlenoidLoad nearest;
  ASSERT_TRUE(nearest_glenoid_force(p.model, p.stability, p.problem, a, nearest));
  EXPECT_GT(degrees_outside_rim(nearest), 1.0);
  // The nearest force's activations still meet the torques.
  const Eigen::VectorXd r = p.problem.torque_per_activation * a - p.problem.torques;
  EXPECT_LT(r.lpNorm<Eigen::Infinity>(), 1e-6);
}

}  // namespace
}  // namespace sinew
