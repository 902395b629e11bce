// The girdle in equilibrium (loads/girdle_equilibrium.hpp): the thorax contact forces eliminated
// from the SC and AC balance. Judged by routes that do not use the elimination: the joint
// reactions of the solved tensions and contact forces (forces and moments summed body by body),
// and IPOPT on the problem with the contact forces as unknowns.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "reference_solvers.hpp"
#include "sinew/evaluate.hpp"
#include "sinew/loads/girdle_equilibrium.hpp"
#include "sinew/loads/glenoid_stability.hpp"
#include "sinew/loads/joint_reactions.hpp"
#include "sinew/model/load_model.hpp"
#include "sinew/optimisation/activation_solver.hpp"
#include "sinew/optimisation/model_problem.hpp"
#include "sinew/optimisation/static_optimisation.hpp"
#include "support/random_posture.hpp"

namespace sinew {
namespace {

struct Girdle {
  Model model = load_default_model();
  Data data = make_data(model);
  GirdleEquilibrium girdle;
  ActivationProblem problem;
  Eigen::VectorXd tau;
  JointReactions reactions = make_joint_reactions(model);
  HandLoad hand;
  // free: the name of the girdle coordinate left unbalanced, "" for none; conoid: the ligament held.
  explicit Girdle(const char* free = "", bool conoid = true) {
    evaluate(model, data);
    const int f = model.coordinate_index(free);
    if (*free) {
      EXPECT_GE(f, 0) << free;
    }
    girdle = make_girdle_equilibrium(model, data, 0, f, conoid);
    make_activation_problem(model, static_cast<int>(girdle.axes.size()), problem);
    problem.inequality_matrix = Eigen::MatrixXd::Zero(girdle.supports, static_cast<Eigen::Index>(model.lines.size()));
    problem.inequality_bounds = Eigen::VectorXd::Zero(girdle.supports);
    tau.resize(static_cast<Eigen::Index>(model.coordinates.size()));
  }
  // A random posture within the limits (coordinate box and humerothoracic range) and a random hand load; false if the scapula has no pose
  // or the contact forces are not determined there.
  bool pose(std::mt19937& rng, double load) {
    if (!testing::random_allowed_posture(model, data, rng)) return false;
    std::normal_distribution<double> n(0.0, load);
    hand.force = Vec3(n(rng), n(rng) - 9.81 * 2.4, n(rng));
    static_torques(model, data, hand, true, tau);
    fill_activation_problem(model, data, girdle.axes, tau, problem);
    return fill_girdle_equilibrium(model, data, tau, girdle, problem);
  }
  // The moment the joint of coordinate c carries about c's axis.
  double carried(int c) const {
    const int j = model.coordinates[c].joint;
    return data.coordinate_motion[c].angular.dot(reactions.joints[j].moment);
  }
};

std::string names(const Model& m, const std::vector<int>& coordinates) {
  std::string out;
  for (int c : coordinates) out += m.coordinates[c].name + " ";
  return out;
}

TEST(GirdleEquilibrium, DefaultModelPivotsAndRows) {
  // Which coordinates see the supports best is measured, not assumed. Without the ligament, on
  // the default model, they are two AC coordinates. The ligament's column is zero in SC's rows
  // (an SC rotation moves both its ends together), so with it at least one pivot is an AC
  // coordinate; on the default model SC.x, AC.z and AC.y.
  const Model m = load_default_model();
  const int ac = m.coordinates[m.coordinate_index("AC.x")].joint;
  for (const bool conoid : {true, false}) {
    const Girdle g("", conoid);
    const std::vector<int> pivots(g.girdle.pivot.begin(), g.girdle.pivot.begin() + g.girdle.supports);
    EXPECT_EQ(g.girdle.supports, conoid ? 3 : 2);
    int on_ac = 0;
    for (int p : pivots) {
      EXPECT_TRUE(g.girdle.girdle[p]) << g.model.coordinates[p].name;
      on_ac += g.model.coordinates[p].joint == ac;
    }
    EXPECT_GE(on_ac, conoid ? 1 : 2);
    std::printf("%s: pivots %s; rows %s; conditioning %.2f\n", conoid ? "conoid" : "no conoid", names(g.model, pivots).c_str(),
                names(g.model, g.girdle.axes).c_str(), g.girdle.conditioning);
    EXPECT_EQ(g.girdle.axes.size(), conoid ? 8u : 9u);  // the girdle's six less the pivots, GH ×3, UH, UR
    EXPECT_GT(g.girdle.conditioning, 0.3);
    if (conoid)
      for (int c = 0; c < static_cast<int>(m.coordinates.size()); ++c)
        if (m.coordinates[c].joint != ac) {
          EXPECT_NEAR(g.girdle.support_torques(c, 2), 0.0, 1e-12) << m.coordinates[c].name;
        }
  }
  EXPECT_EQ(Girdle("SC.x", false).girdle.axes.size(), 8u);
}

TEST(GirdleEquilibrium, TheClaviclesAxialRotationIsScX) {
  // The coordinate that turns the clavicle about its long axis (SC centre to AC centre) is the
  // one whose axis lies along that line, measured at the default posture (SC.x 7.7 deg from it);
  // the others turn it about axes far from it (elevation SC.z 50 deg, the clavicle being
  // retracted 33 deg; protraction SC.y 86 deg).
  const Girdle g;
  const Model& m = g.model;
  const int sc = m.coordinates[m.coordinate_index("SC.x")].joint, ac = m.coordinates[m.coordinate_index("AC.x")].joint;
  const Vec3 long_axis = (g.data.world_T_reference[ac].translation - g.data.world_T_reference[sc].translation).normalized();
  for (const char* name : {"SC.z", "SC.y", "SC.x"}) {
    const int c = m.coordinate_index(name);
    const double angle = std::acos(std::abs(g.data.coordinate_motion[c].angular.normalized().dot(long_axis))) * 180.0 / M_PI;
    std::printf("%s axis %.1f deg from the clavicle's long axis\n", name, angle);
    if (std::string(name) == "SC.x") {
      EXPECT_LT(angle, 15.0);
    } else {
      EXPECT_GT(angle, 45.0) << name;
    }
  }
  EXPECT_EQ(clavicle_axial_coordinate(m, g.data), m.coordinate_index("SC.x"));
  // A finite difference says the same: turning SC.x moves AC least.
  double least = 1e9;
  int stillest = -1;
  for (const char* name : {"SC.z", "SC.y", "SC.x"}) {
    Data d = make_data(m);
    d.q = g.data.q;
    d.q[m.coordinate_index(name)] += 1e-3;
    Model held = m;
    held.scapulothoracic.enabled = false;
    for (auto& co : held.coordinates)
      if (co.driver == CoordinateDriver::scapulothoracic) co.driver = CoordinateDriver::user;
    evaluate(held, d);
    const double moved = (d.world_T_reference[ac].translation - g.data.world_T_reference[ac].translation).norm();
    if (moved < least) least = moved, stillest = m.coordinate_index(name);
  }
  EXPECT_EQ(stillest, m.coordinate_index("SC.x"));
}

TEST(GirdleEquilibrium, SolvedGirdleClosesBodyByBody) {
  // At every optimal answer the supports press or pull as they can (>= 0), and the joint
  // reactions of the tensions, weights, hand load, contact forces and the conoid's pull leave SC
  // and AC carrying no moment about any balanced axis, and GH, UH, UR none about theirs: the
  // elimination solved the whole balance. The counts say what each problem can hold.
  struct Case {
    const char* free;
    bool conoid;
    int least_optimal;
  };
  for (const Case& k : {Case{"SC.x", false, 120}, Case{"SC.y", false, 20}, Case{"", false, 20}, Case{"", true, 120}}) {
    Girdle g(k.free, k.conoid);
    const int r = g.girdle.supports;
    ActivationSolver solver(static_cast<int>(g.girdle.axes.size()), static_cast<int>(g.model.lines.size()), r);
    // The seed's seven axes on the same draws, for the count of what each problem can hold.
    const std::vector<int> seven = default_constrained_axes(g.model);
    ActivationProblem plain;
    make_activation_problem(g.model, static_cast<int>(seven.size()), plain);
    ActivationSolver plain_solver(static_cast<int>(seven.size()), static_cast<int>(g.model.lines.size()));
    std::mt19937 rng(11);
    int optimal = 0, unmet = 0, tried = 0, seven_optimal = 0;
    double worst = 0.0, most_tension = 0.0;
    for (int draw = 0; draw < 200; ++draw) {
      if (!g.pose(rng, 15.0)) continue;
      ++tried;
      fill_activation_problem(g.model, g.data, seven, g.tau, plain);
      seven_optimal += plain_solver.solve(plain).status == SolveStatus::optimal;
      const ActivationSolution& s = solver.solve(g.problem);
      if (s.status == SolveStatus::infeasible && s.inequalities_unmet) ++unmet;
      if (s.status != SolveStatus::optimal) continue;
      ++optimal;
      const SupportVector f = girdle_supports(g.girdle, s.activations);
      const double scale = 1.0 + g.problem.inequality_bounds.cwiseAbs().maxCoeff();
      EXPECT_GE(f.minCoeff(), -1e-9 * scale);
      if (k.conoid) most_tension = std::max(most_tension, f[2]);
      compute_joint_reactions(g.model, g.data, s.activations.cwiseProduct(g.problem.max_force), g.hand, true,
                              g.reactions, &g.girdle.contact);
      double torque_scale = 1.0;
      for (int c = 0; c < static_cast<int>(g.model.coordinates.size()); ++c) torque_scale = std::max(torque_scale, std::abs(g.tau[c]));
      for (int c = 0; c < static_cast<int>(g.model.coordinates.size()); ++c) {
        const bool balanced = g.girdle.girdle[c] || std::find(g.girdle.axes.begin(), g.girdle.axes.end(), c) != g.girdle.axes.end();
        if (!balanced) continue;
        EXPECT_NEAR(g.carried(c), 0.0, 1e-9 * torque_scale) << g.model.coordinates[c].name << " at draw " << draw;
        worst = std::max(worst, std::abs(g.carried(c)) / torque_scale);
      }
    }
    std::printf("%s%s: %d postures, %d optimal, %d with the supports' rows unmet (the seed's seven axes: %d optimal); "
                "largest moment left on a balanced axis %.1e of the torques; largest conoid tension %.1f N\n",
                *k.free ? (std::string(k.free) + " free").c_str() : "all balanced", k.conoid ? ", conoid" : "", tried,
                optimal, unmet, seven_optimal, worst, most_tension);
    EXPECT_GT(optimal, k.least_optimal);
  }
}

TEST(GirdleEquilibrium, SevenAxesLeaveTheAcMomentsUnbalanced) {
  // The seed's problem meets its seven axes but leaves AC carrying moment: the test above is not
  // passing for want of anything to balance.
  Girdle g;
  const std::vector<int> seven = default_constrained_axes(g.model);
  ActivationProblem p;
  make_activation_problem(g.model, static_cast<int>(seven.size()), p);
  ActivationSolver solver(static_cast<int>(seven.size()), static_cast<int>(g.model.lines.size()));
  std::mt19937 rng(12);
  int unbalanced = 0, optimal = 0;
  for (int k = 0; k < 40; ++k) {
    if (!g.pose(rng, 15.0)) continue;
    fill_activation_problem(g.model, g.data, seven, g.tau, p);
    const ActivationSolution& s = solver.solve(p);
    if (s.status != SolveStatus::optimal) continue;
    ++optimal;
    compute_joint_reactions(g.model, g.data, s.activations.cwiseProduct(p.max_force), g.hand, true, g.reactions);
    if (std::abs(g.carried(g.model.coordinate_index("AC.x"))) > 0.1) ++unbalanced;
  }
  EXPECT_GT(optimal, 20);
  EXPECT_GT(unbalanced, optimal / 2);
}

TEST(GirdleEquilibrium, AgreesWithIpoptOnTheProblemWithSupportUnknowns) {
  // IPOPT on min Σ a² s.t. [A_g | B] [a; s] = τ over every balanced girdle coordinate and the
  // arm's, 0 <= a <= 1, s >= 0: the contact forces (and the conoid's tension) as unknowns,
  // nothing eliminated.
  for (const bool conoid : {true, false}) {
    Girdle g(conoid ? "" : "SC.x", conoid);
    const int lines = static_cast<int>(g.model.lines.size()), r = g.girdle.supports;
    std::vector<int> rows = g.girdle.axes;
    rows.insert(rows.end(), g.girdle.pivot.begin(), g.girdle.pivot.begin() + r);
    const auto m = static_cast<Eigen::Index>(rows.size());
    Eigen::MatrixXd A(m, lines + r);
    Eigen::VectorXd tau(m), v = Eigen::VectorXd::Ones(lines + r), upper = Eigen::VectorXd::Ones(lines + r);
    v.tail(r).setZero();            // the supports cost nothing
    upper.tail(r).setConstant(1e4);  // N, far above any support force here
    ActivationSolver solver(static_cast<int>(g.girdle.axes.size()), lines, r);
    std::mt19937 rng(13);
    int compared = 0;
    for (int k = 0; k < 60 && compared < 25; ++k) {
      if (!g.pose(rng, 10.0)) continue;
      const ActivationSolution& s = solver.solve(g.problem);
      if (s.status != SolveStatus::optimal) continue;
      for (Eigen::Index row = 0; row < m; ++row) {
        const int c = rows[static_cast<size_t>(row)];
        for (int l = 0; l < lines; ++l) A(row, l) = g.data.moment_arms(c, l) * g.problem.max_force[l];
        A.row(row).tail(r) = g.girdle.support_torques.row(c);
        tau[row] = g.tau[c];
      }
      Eigen::VectorXd x;
      ASSERT_TRUE(test::ipopt_power_cost(A, tau, v, 2.0, upper, x)) << "draw " << k;
      const SupportVector f = girdle_supports(g.girdle, s.activations);
      EXPECT_LT((x.head(lines) - s.activations).cwiseAbs().maxCoeff(), 1e-5) << "draw " << k;
      EXPECT_LT((x.tail(r) - f).cwiseAbs().maxCoeff(), 1e-3 * (1.0 + f.cwiseAbs().maxCoeff())) << "draw " << k;
      ++compared;
    }
    EXPECT_GE(compared, 20) << (conoid ? "conoid" : "no conoid");
  }
}

// The model with AC set by hand (the contact solve off), for finite differences about one posture.
Model held_girdle(const Model& m) {
  Model held = m;
  held.scapulothoracic.enabled = false;
  for (auto& co : held.coordinates)
    if (co.driver == CoordinateDriver::scapulothoracic) co.driver = CoordinateDriver::user;
  return held;
}

TEST(GirdleEquilibrium, ContactTorquesAreTheWorkOfAPush) {
  // b_ck against a finite difference: the work a unit push along n_k does when coordinate c
  // moves the guide point (AC held, every other coordinate held).
  Girdle g;
  const double h = 1e-6;
  const Model free_model = held_girdle(g.model);
  for (int c = 0; c < static_cast<int>(g.model.coordinates.size()); ++c) {
    if (!g.girdle.girdle[c]) continue;
    Data plus = make_data(free_model), minus = make_data(free_model);
    plus.q = g.data.q;
    minus.q = g.data.q;
    plus.q[c] += h;
    minus.q[c] -= h;
    evaluate(free_model, plus);
    evaluate(free_model, minus);
    const Transform& sp = plus.world_T_body[g.model.scapulothoracic.scapula];
    const Transform& sm = minus.world_T_body[g.model.scapulothoracic.scapula];
    for (int k = 0; k < 2; ++k) {
      const Vec3 local = g.data.world_T_body[g.model.scapulothoracic.scapula].inverse() * g.girdle.contact.points[k];
      const double fd = g.girdle.contact.normals[k].dot(sp * local - sm * local) / (2.0 * h);
      EXPECT_NEAR(g.girdle.support_torques(c, k), fd, 1e-6) << g.model.coordinates[c].name << " point " << k;
    }
  }
}

TEST(GirdleEquilibrium, ConoidTorqueIsMinusItsLengthsDerivative) {
  // A unit tension in the ligament does −∂L/∂q_c of work per unit of q_c: against central
  // differences of its length, at the default posture and at random ones. SC moves both ends
  // together, so its entries are zero, which the length says independently.
  Girdle g;
  ASSERT_TRUE(g.girdle.conoid);
  const Model held = held_girdle(g.model);
  std::mt19937 rng(21);
  double largest_ac = 0.0;
  for (int draw = 0; draw < 8; ++draw) {
    if (draw > 0 && !g.pose(rng, 1.0)) continue;  // draw 0: the default posture
    const double h = 1e-6;
    for (int c = 0; c < static_cast<int>(g.model.coordinates.size()); ++c) {
      if (!g.girdle.girdle[c]) continue;
      Data plus = make_data(held), minus = make_data(held);
      plus.q = g.data.q;
      minus.q = g.data.q;
      plus.q[c] += h;
      minus.q[c] -= h;
      evaluate(held, plus);
      evaluate(held, minus);
      const double fd = -(conoid_length(held, plus) - conoid_length(held, minus)) / (2.0 * h);
      EXPECT_NEAR(g.girdle.support_torques(c, 2), fd, 1e-7) << g.model.coordinates[c].name << " draw " << draw;
      const bool sc = g.model.coordinates[c].joint == g.model.coordinates[g.model.coordinate_index("SC.x")].joint;
      if (sc) {
        EXPECT_NEAR(fd, 0.0, 1e-7) << g.model.coordinates[c].name;
      } else {
        largest_ac = std::max(largest_ac, std::abs(fd));
      }
    }
  }
  EXPECT_GT(largest_ac, 0.01);  // m per rad: the ligament does turn the scapula about AC
}

TEST(GirdleEquilibrium, ALigamentThatWouldHaveToPushIsNamed) {
  // The muscles between the thorax and the scapula can stand in for a push of the ligament up to
  // their strength, so over random hand loads a push is rarely the only way (none in 400 random
  // postures with hand loads of 40 N per axis). Here the request is made so: 2.4 kg in the hand plus torques about
  // the girdle's axes that a push of T along the ligament would balance (−T times its column b),
  // with T beyond what the muscles can take over. The verdict is checked by CLP on the problem
  // with the supports as unknowns (nothing eliminated): no solution with the tension >= 0, one
  // with it free, which pushes.
  Girdle g;
  StaticOptimisationSettings settings;
  settings.stability = false;  // the supports' rows alone
  settings.conoid = true;
  StaticOptimisation so = make_static_optimisation(g.model, g.data, settings);
  ASSERT_TRUE(so.girdle && so.girdle_equilibrium->conoid);
  const GirdleEquilibrium& ge = *so.girdle_equilibrium;
  const int lines = static_cast<int>(g.model.lines.size()), r = ge.supports;
  std::vector<int> rows = ge.axes;
  rows.insert(rows.end(), ge.pivot.begin(), ge.pivot.begin() + r);
  const auto m = static_cast<Eigen::Index>(rows.size());
  g.hand.force = Vec3(0.0, -9.81 * 2.4, 0.0);
  for (const double push : {20.0, 3000.0}) {  // N
    static_torques(g.model, g.data, g.hand, true, g.tau);
    ASSERT_TRUE(fill_girdle_equilibrium(g.model, g.data, g.tau, g.girdle, g.problem));  // b at this posture
    g.tau -= push * g.girdle.support_torques.col(2);
    const ActivationSolution& s = solve_static_optimisation(g.model, g.data, g.tau, g.hand, true, so);
    const std::string cause = inequality_cause(g.model, so, s);
    std::printf("T = %.0f N: %s %s\n", push, to_string(s.status), cause.c_str());
    if (push < 100.0) {  // the muscles take it over: the ligament pulls or is slack
      ASSERT_EQ(s.status, SolveStatus::optimal);
      EXPECT_GE(girdle_supports(*so.girdle_equilibrium, s.activations)[2], -1e-9);
      continue;
    }
    EXPECT_EQ(s.status, SolveStatus::infeasible);
    EXPECT_EQ(cause.rfind("the conoid ligament would have to push", 0), 0u) << cause;
    Eigen::MatrixXd E(m, lines + r);
    Eigen::VectorXd tau(m);
    for (Eigen::Index row = 0; row < m; ++row) {
      const int c = rows[static_cast<size_t>(row)];
      for (int l = 0; l < lines; ++l) E(row, l) = g.data.moment_arms(c, l) * so.problem.max_force[l];
      E.row(row).tail(r) = ge.support_torques.row(c);
      tau[row] = g.tau[c];
    }
    Eigen::VectorXd lower = Eigen::VectorXd::Zero(lines + r), upper = Eigen::VectorXd::Ones(lines + r), x;
    upper.tail(r).setConstant(1e5);
    double objective = 0.0;
    const Eigen::VectorXd c = Eigen::VectorXd::Zero(lines + r);
    EXPECT_EQ(test::clp_solve(E, tau, tau, c, lower, upper, x, objective), test::ClpResult::infeasible);
    lower[lines + 2] = -1e5;  // the ligament may push
    ASSERT_EQ(test::clp_solve(E, tau, tau, c, lower, upper, x, objective), test::ClpResult::optimal);
    EXPECT_LT(x[lines + 2], 0.0);
  }
}

}  // namespace
}  // namespace sinew
