// Joint reactions: a two-joint chain worked out by hand; every body of the default model in
// equilibrium over random postures, tensions and hand loads; the reaction moments' components
// about the coordinate axes against the moment arms and static torques; a solved hand load.
#include <gtest/gtest.h>

#include <random>

#include "sinew/evaluate.hpp"
#include "sinew/loads/joint_reactions.hpp"
#include "sinew/model/load_model.hpp"
#include "sinew/muscles/moment_arms.hpp"
#include "sinew/optimisation/activation_solver.hpp"
#include "sinew/optimisation/model_problem.hpp"
#include "support/random_posture.hpp"

namespace sinew {
namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;
// Equilibrium residual allowed on every body (SPEC §10 task: 1e-9), N and N·m.
constexpr double kEquilibrium = 1e-9;

// base -> upper (J1 at the origin) -> lower (J2 at [0, -0.3, 0], its reference frame turned
// 90° about x, the local frame with it so that q = 0 leaves the lower body unturned). One line
// from the base over a via point on the upper body to the lower body, chosen with 3-4-5
// segments: origin O = (0.03, -0.08, 0.16), via V = (0.03, -0.2, 0), insertion
// I = (0.03, -0.32, -0.09) (lower frame (0.03, -0.02, -0.09)).
const char* kChain = R"(
sinew_model: 1
name: two-joint chain
units: {length: m, angle: deg, area: cm2, stress: kPa, mass: kg}
gravity: [0, -9.81, 0]
bodies:
  - {name: base, mass: 0}
  - {name: upper, parent: base, mass: 2, centre_of_mass: [0, -0.15, 0]}
  - {name: lower, parent: upper, mass: 1, centre_of_mass: [0, -0.1, 0]}
joints:
  - {name: J1, type: hinge, parent: base, child: upper, reference: {origin: [0, 0, 0]},
     coordinates: {J1: {range: [-90, 90]}}}
  - {name: J2, type: hinge, parent: upper, child: lower,
     reference: {origin: [0, -0.3, 0], rotation: [[1, 0, 0], [0, 0, -1], [0, 1, 0]]},
     local: {origin: [0, 0, 0], rotation: [[1, 0, 0], [0, 0, -1], [0, 1, 0]]},
     coordinates: {J2: {range: [-90, 90]}}}
hand: {body: lower, point: [0, -0.2, 0]}
muscles:
  - name: m
    pcsa: 1
    lines:
      - name: m
        origin: {body: base, point: [0.03, -0.08, 0.16]}
        insertion: {body: lower, point: [0.03, -0.02, -0.09]}
        path: [{via: {body: upper, point: [0.03, -0.2, 0]}}]
)";

TEST(JointReactions, TwoJointChainByHand) {
  const Model model = load_model_text(kChain, "chain.yaml");
  Data data = make_data(model);
  evaluate(model, data);
  JointReactions r = make_joint_reactions(model);
  const Eigen::VectorXd tension = Eigen::VectorXd::Constant(1, 50.0);  // N
  const HandLoad hand{Vec3(5, 0, 0), Vec3(0, 0.5, 0)};
  compute_joint_reactions(model, data, tension, hand, true, r);
  // By hand. Unit directions: V−O = (0, −0.6, −0.8), I−V = (0, −0.8, −0.6). At T = 50 N the line
  // pulls the lower body at I with 50·(0, 0.8, 0.6) = (0, 40, 30) and the upper body at V with
  // 50·((0, 0.6, 0.8) + (0, −0.8, −0.6)) = (0, −10, 10). Weights (0, −19.62, 0) at
  // (0, −0.15, 0) and (0, −9.81, 0) at (0, −0.4, 0); hand (5, 0, 0) at (0, −0.5, 0) and
  // (0, 0.5, 0) N·m.
  // J2 holds the lower body: ΣF = (5, 40 − 9.81, 30); about (0, −0.3, 0): insertion
  // (0.03, −0.02, −0.09) × (0, 40, 30) = (3, −0.9, 1.2), weight on the line of the joint: 0,
  // hand (0, −0.2, 0) × (5, 0, 0) = (0, 0, 1), plus (0, 0.5, 0): ΣM = (3, −0.4, 2.2).
  const JointReaction& j2 = r.joints[1];
  EXPECT_LT((j2.force - Vec3(-5, -30.19, -30)).norm(), 1e-12);
  EXPECT_LT((j2.moment - Vec3(-3, 0.4, -2.2)).norm(), 1e-12);
  // In J2's reference frame (axes x, −z, y of the world): components (x, z, −y).
  EXPECT_LT((j2.force_proximal - Vec3(-5, -30, 30.19)).norm(), 1e-12);
  EXPECT_LT((j2.moment_proximal - Vec3(-3, -2.2, -0.4)).norm(), 1e-12);
  // J1 holds both: ΣF = (5, 30.19 − 10 − 19.62, 30 + 10) = (5, 0.57, 40); about the origin:
  // via (0.03, −0.2, 0) × (0, −10, 10) = (−2, −0.3, −0.3), insertion (0.03, −0.32, −0.09) ×
  // (0, 40, 30) = (−6, −0.9, 1.2), hand (0, −0.5, 0) × (5, 0, 0) = (0, 0, 2.5), plus
  // (0, 0.5, 0): ΣM = (−8, −0.7, 3.4). The line's origin is on the base: not counted.
  const JointReaction& j1 = r.joints[0];
  EXPECT_LT((j1.force - Vec3(-5, -0.57, -40)).norm(), 1e-12);
  EXPECT_LT((j1.moment - Vec3(8, 0.7, -3.4)).norm(), 1e-12);
  EXPECT_LT((j1.force_proximal - j1.force).norm(), 1e-15);  // J1's reference frame is the world's
  EXPECT_FALSE(r.glenoid.evaluated);
  // Without weights J1 holds the line's pulls (0, −10, 10) + (0, 40, 30) and the hand (5, 0, 0).
  compute_joint_reactions(model, data, tension, hand, false, r);
  EXPECT_LT((r.joints[0].force - Vec3(-5, -30, -40)).norm(), 1e-12);
}

// Independently of the code under test: the loads on `body` alone plus the reaction of its own
// joint minus the reactions of its children's joints, as a force and a moment about the world
// origin.
void body_residual(const Model& model, const Data& data, const Eigen::VectorXd& tension, const HandLoad& hand,
                   const JointReactions& r, int body, Vec3& force, Vec3& moment) {
  force.setZero();
  moment.setZero();
  auto add = [&](const Vec3& p, const Vec3& f) {
    force += f;
    moment += p.cross(f);
  };
  const Body& b = model.bodies[body];
  add(data.world_T_body[body] * b.centre_of_mass, b.mass * model.gravity);
  for (size_t l = 0; l < model.lines.size(); ++l)
    for (const LineContact& c : data.lines[l].contacts)
      if (c.body == body) add(c.point, tension[static_cast<Eigen::Index>(l)] * c.force);
  if (body == model.hand_body) {
    add(data.world_T_body[body] * model.hand_point, hand.force);
    moment += hand.moment;
  }
  for (size_t j = 0; j < model.joints.size(); ++j) {
    const Vec3& centre = data.world_T_reference[j].translation;
    const JointReaction& reaction = r.joints[j];
    if (model.joints[j].child == body) {  // the parent holds this body
      add(centre, reaction.force);
      moment += reaction.moment;
    } else if (model.joints[j].parent == body) {  // this body holds a child: equal and opposite
      add(centre, -reaction.force);
      moment -= reaction.moment;
    }
  }
}

// A random posture within the limits (coordinate box and humerothoracic range).
void random_posture(const Model& model, std::mt19937& rng, Data& data) { testing::random_allowed_posture(model, data, rng); }

Eigen::VectorXd random_tensions(const Model& model, std::mt19937& rng) {
  Eigen::VectorXd t(model.lines.size());
  for (int l = 0; l < t.size(); ++l) t[l] = std::uniform_real_distribution<double>(0.0, model.max_force(l))(rng);
  return t;
}

Vec3 random_vector(std::mt19937& rng, double scale) {
  std::uniform_real_distribution<double> u(-scale, scale);
  return {u(rng), u(rng), u(rng)};
}

// Random postures over the user coordinates' ranges: the scapula on the thorax where the
// contact solves, and with the contact switched off (every coordinate, AC too, random).
class EveryBody : public ::testing::TestWithParam<bool> {};

TEST_P(EveryBody, IsInEquilibrium) {
  Model model = load_default_model();
  const bool contact = GetParam();
  model.scapulothoracic.enabled = contact;
  if (!contact)
    for (Coordinate& c : model.coordinates) c.driver = CoordinateDriver::user;
  Data data = make_data(model);
  JointReactions r = make_joint_reactions(model);
  std::mt19937 rng(contact ? 3 : 4);
  int postures = 0;
  double worst_force = 0.0, worst_moment = 0.0, largest_reaction = 0.0;
  for (int trial = 0; trial < 400; ++trial) {
    random_posture(model, rng, data);
    evaluate(model, data);
    if (contact && data.scapulothoracic.status != ScapulothoracicStatus::converged) continue;
    ++postures;
    const Eigen::VectorXd tension = random_tensions(model, rng);
    const HandLoad hand{random_vector(rng, 100.0), random_vector(rng, 5.0)};
    compute_joint_reactions(model, data, tension, hand, true, r);
    for (int b = 0; b < static_cast<int>(model.bodies.size()); ++b) {
      if (model.bodies[b].parent < 0) continue;  // the thorax is held by the world
      Vec3 force, moment;
      body_residual(model, data, tension, hand, r, b, force, moment);
      worst_force = std::max(worst_force, force.norm());
      worst_moment = std::max(worst_moment, moment.norm());
    }
    for (const JointReaction& j : r.joints) largest_reaction = std::max(largest_reaction, j.force.norm());
  }
  EXPECT_GT(postures, 100);
  EXPECT_GT(largest_reaction, 1000.0);  // the tensions are large: the check is not vacuous
  EXPECT_LT(worst_force, kEquilibrium);
  EXPECT_LT(worst_moment, kEquilibrium);
}

INSTANTIATE_TEST_SUITE_P(ScapulaOnThoraxOrFree, EveryBody, ::testing::Values(true, false));

// a_c · M_j = τ_loads,c − Σ_l T_l r_cl for every coordinate c of every joint j, with the moment
// arms of compute_moment_arms and the torques of static_torques (two other routes).
TEST(JointReactions, AxialMomentsAreTheLoadTorquesLessTheMuscleTorques) {
  const Model model = load_default_model();
  Data data = make_data(model);
  JointReactions r = make_joint_reactions(model);
  Eigen::VectorXd tau(model.coordinates.size());
  std::mt19937 rng(5);
  int postures = 0;
  for (int trial = 0; trial < 200; ++trial) {
    random_posture(model, rng, data);
    evaluate(model, data);
    if (data.scapulothoracic.status != ScapulothoracicStatus::converged) continue;
    ++postures;
    compute_moment_arms(model, data);
    const Eigen::VectorXd tension = random_tensions(model, rng);
    const HandLoad hand{random_vector(rng, 100.0), random_vector(rng, 5.0)};
    compute_joint_reactions(model, data, tension, hand, true, r);
    static_torques(model, data, hand, true, tau);
    const Eigen::VectorXd muscle = data.moment_arms * tension;
    for (int c = 0; c < static_cast<int>(model.coordinates.size()); ++c) {
      const int j = model.coordinates[c].joint;
      EXPECT_NEAR(data.coordinate_motion[c].angular.dot(r.joints[j].moment), tau[c] - muscle[c], 1e-9)
          << model.coordinates[c].name;
    }
  }
  EXPECT_GT(postures, 50);
}

// `sinew pose --set GH.z=30 --hand-load 0,-23.5,0`: the solved tensions balance the load's
// torques about the seven constrained axes, so the reaction moments have no component about
// them (to the solver's torque residual); an extra requested torque is left to the joint.
TEST(JointReactions, SolvedTorquesLeaveNoMomentAboutTheConstrainedAxes) {
  const Model model = load_default_model();
  Data data = make_data(model);
  data.q[model.coordinate_index("GH.z")] = 30 * kDeg;
  evaluate(model, data);
  ASSERT_EQ(data.scapulothoracic.status, ScapulothoracicStatus::converged);
  compute_moment_arms(model, data);
  const std::vector<int> axes = default_constrained_axes(model);
  const HandLoad hand{Vec3(0, -23.5, 0), Vec3::Zero()};
  Eigen::VectorXd tau(model.coordinates.size());
  static_torques(model, data, hand, true, tau);
  for (const double extra : {0.0, 3.0}) {
    Eigen::VectorXd asked = tau;
    asked[model.coordinate_index("GH.x")] += extra;  // as `--torque GH.x=3` adds
    ActivationProblem problem;
    make_activation_problem(model, static_cast<int>(axes.size()), problem);
    fill_activation_problem(model, data, axes, asked, problem);
    ActivationSolver solver(static_cast<int>(axes.size()), static_cast<int>(model.lines.size()));
    const ActivationSolution& s = solver.solve(problem);
    ASSERT_EQ(s.status, SolveStatus::optimal);
    const Eigen::VectorXd tension = s.activations.cwiseProduct(problem.max_force);
    JointReactions r = make_joint_reactions(model);
    compute_joint_reactions(model, data, tension, hand, true, r);
    for (size_t k = 0; k < axes.size(); ++k) {
      const int c = axes[k];
      const double axial = data.coordinate_motion[c].angular.dot(r.joints[model.coordinates[c].joint].moment);
      const double expected = model.coordinates[c].name == "GH.x" ? -extra : 0.0;
      EXPECT_NEAR(axial, expected - s.torque_residual[static_cast<Eigen::Index>(k)], 1e-9) << model.coordinates[c].name;
      EXPECT_NEAR(axial, expected, 1e-6) << model.coordinates[c].name;
    }
    // The joint does carry a moment about the axis no muscle was asked to balance (SC.x, the
    // clavicle's axial rotation, which the seed's problem leaves free).
    EXPECT_GT(std::abs(data.coordinate_motion[model.coordinate_index("SC.x")].angular.dot(r.joints[0].moment)), 0.1);
  }
}

}  // namespace
}  // namespace sinew
