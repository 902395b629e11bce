// Loads in the app's document reach the activations: a torque slider moved through an Editor
// action changes what the static optimisation predicts, and an impossible request is reported
// with its failing axis.
#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

#include "editor.hpp"
#include "sinew/loads/static_torques.hpp"
#include "sinew/model/load_model.hpp"

namespace sinew::studio {
namespace {

constexpr double kDeg = M_PI / 180;

Editor posed_editor() {
  Editor e(make_document(load_default_model()));
  const Model& m = e.document().model;
  e.set_coordinate(m.coordinate_index("GH.z"), 40 * kDeg);
  e.set_coordinate(m.coordinate_index("UH"), 80 * kDeg);
  e.evaluate();
  return e;
}

// As `sinew pose`: requested torques stand alone; a hand load carries the segment weights with
// it unless they are switched off.
TEST(Loads, TheWeightsJoinTheHandLoadAndNotTheTorques) {
  Editor e = posed_editor();
  const Model& m = e.document().model;
  const int uh = m.coordinate_index("UH");
  ASSERT_TRUE(e.document().settings.segment_weights) << "on by default";
  e.set_torque(uh, 5.0);
  e.evaluate();
  const Eigen::VectorXd& asked = e.document().solve.required_torque;
  for (int c = 0; c < asked.size(); ++c) EXPECT_EQ(asked[c], c == uh ? 5.0 : 0.0) << m.coordinates[c].name;

  const Vec3 force(0, -20, 0);
  e.set_hand_load(true, force);
  e.evaluate();
  Eigen::VectorXd expected(static_cast<Eigen::Index>(m.coordinates.size()));
  HandLoad hand;
  hand.force = force;
  static_torques(m, e.document().data, hand, true, expected);
  Eigen::VectorXd hand_alone(expected.size());
  static_torques(m, e.document().data, hand, false, hand_alone);
  EXPECT_GT((expected - hand_alone).cwiseAbs().maxCoeff(), 1.0) << "the forearm's weight about UH at 80 deg";
  EXPECT_LT((e.document().solve.required_torque - expected).cwiseAbs().maxCoeff(), 1e-12);
  e.set_segment_weights(false);
  e.evaluate();
  EXPECT_LT((e.document().solve.required_torque - hand_alone).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(Loads, MovingATorqueChangesTheActivations) {
  Editor e = posed_editor();
  const Model& m = e.document().model;
  ASSERT_EQ(e.document().solve.status, SolveStatus::optimal);
  const Eigen::VectorXd before = e.document().solve.activation;
  e.set_torque(m.coordinate_index("UH"), 10.0);  // elbow flexion, N·m
  e.evaluate();
  ASSERT_EQ(e.document().solve.status, SolveStatus::optimal);
  const Eigen::VectorXd after = e.document().solve.activation;
  EXPECT_GT((after - before).norm(), 1e-3);
  // More flexion torque takes more from the elbow flexors (seed results chapter).
  EXPECT_GT(after[m.line_index("brachialis")], before[m.line_index("brachialis")]);
  // The requested torque is what the lines produce about UH at those activations.
  const int uh = m.coordinate_index("UH");
  EXPECT_NEAR(e.document().data.max_torques.row(uh).dot(after), 10.0, 1e-5);
}

TEST(Loads, AnImpossibleTorqueIsInfeasibleAndNamesItsAxis) {
  Editor e = posed_editor();
  const Model& m = e.document().model;
  const int uh = m.coordinate_index("UH");
  ASSERT_TRUE(e.document().solve.range_known[uh]);
  const double beyond = e.document().solve.feasible_high[uh] + 20.0;  // N·m past the strongest flexion
  e.set_torque(uh, beyond);
  e.evaluate();
  EXPECT_EQ(e.document().solve.status, SolveStatus::infeasible);
  const auto& failing = e.document().solve.failing_axes;
  EXPECT_NE(std::find(failing.begin(), failing.end(), uh), failing.end());
  ASSERT_TRUE(e.undo());  // back to a request the muscles can meet
  e.evaluate();
  EXPECT_EQ(e.document().solve.status, SolveStatus::optimal);
}

TEST(Loads, TheSeedsSevenAxesAreConstrainedAtFirst) {
  const Document doc = make_document(load_default_model());
  const Model& m = doc.model;
  int count = 0;
  for (bool on : doc.settings.constrained) count += on;
  EXPECT_EQ(count, 7);  // SC's elevation and protraction, GH about x, y, z, UH, UR (SPEC §4)
  EXPECT_FALSE(doc.settings.constrained[m.coordinate_index("SC.x")]);  // the clavicle's axial rotation
  EXPECT_TRUE(doc.settings.constrained[m.coordinate_index("UR")]);
}

TEST(Loads, ShowingOrHidingALineDoesNotReEvaluate) {
  Editor e = posed_editor();
  e.set_line_visible(0, false);
  EXPECT_FALSE(e.evaluate());  // the feasible-range LPs wait for a change the engine sees
  e.set_torque(e.document().model.coordinate_index("UH"), 1.0);
  EXPECT_TRUE(e.evaluate());
}

TEST(Loads, AHandLoadBecomesJointTorques) {
  Editor e = posed_editor();
  const Model& m = e.document().model;
  e.set_hand_load(true, Vec3(0, -20, 0));  // 2 kg in the hand
  e.evaluate();
  // Held in front with the elbow flexed, a weight in the hand needs elbow flexion torque.
  EXPECT_GT(e.document().solve.required_torque[m.coordinate_index("UH")], 0.5);
}

}  // namespace
}  // namespace sinew::studio

namespace sinew::studio {
namespace {

// What an evaluation of the same posture, loads, settings and muscles gives from scratch.
Document fresh_evaluation(const Document& doc) {
  Editor fresh(make_document(load_default_model()));
  fresh.replace(doc);
  fresh.evaluate();
  return fresh.document();
}

void expect_same_solve(const Document& a, const Document& b, const char* step) {
  SCOPED_TRACE(step);
  EXPECT_LE((a.data.max_torques - b.data.max_torques).cwiseAbs().maxCoeff(), 1e-9);
  ASSERT_EQ(a.solve.status, b.solve.status);
  EXPECT_LE((a.solve.activation - b.solve.activation).cwiseAbs().maxCoeff(), 1e-5);
  ASSERT_EQ(a.solve.range_known, b.solve.range_known);
  for (std::size_t c = 0; c < a.solve.range_known.size(); ++c) {
    if (!a.solve.range_known[c]) continue;
    EXPECT_NEAR(a.solve.feasible_low[c], b.solve.feasible_low[c], 1e-6) << c;
    EXPECT_NEAR(a.solve.feasible_high[c], b.solve.feasible_high[c], 1e-6) << c;
  }
}

// An evaluation re-runs only what a change reaches (the pipeline for the posture and the
// muscles' strength, the ranges when wanted), and still gives what a fresh one does.
TEST(Loads, EvaluatingWhatChangedGivesWhatAFreshEvaluationGives) {
  Editor e = posed_editor();
  const Model& m = e.document().model;
  const int uh = m.coordinate_index("UH");
  e.set_torque(uh, 5.0);  // loads only
  ASSERT_TRUE(e.evaluate());
  expect_same_solve(e.document(), fresh_evaluation(e.document()), "torque");
  const double before = e.document().data.max_torques.row(uh).cwiseAbs().sum();
  int brachialis = -1;
  for (int i = 0; i < int(m.muscles.size()); ++i)
    if (m.muscles[i].name == "brachialis") brachialis = i;
  ASSERT_GE(brachialis, 0);
  e.set_pcsa(brachialis, 2.0 * m.muscles[brachialis].pcsa);  // strength
  ASSERT_TRUE(e.evaluate());
  EXPECT_GT(e.document().data.max_torques.row(uh).cwiseAbs().sum(), before);  // the maximal torques follow
  expect_same_solve(e.document(), fresh_evaluation(e.document()), "PCSA");
  e.set_criterion(Criterion::sum_cubes);  // settings only
  ASSERT_TRUE(e.evaluate());
  expect_same_solve(e.document(), fresh_evaluation(e.document()), "criterion");
  e.set_coordinate(m.coordinate_index("GH.z"), 50 * kDeg);  // posture
  ASSERT_TRUE(e.evaluate());
  expect_same_solve(e.document(), fresh_evaluation(e.document()), "posture");
  // Not shown, the ranges wait; shown again, they come without any other change.
  e.want_ranges(false);
  e.set_torque(uh, 6.0);
  ASSERT_TRUE(e.evaluate());
  EXPECT_TRUE(e.document().solve.ranges_pending);
  EXPECT_FALSE(e.document().solve.has_feasible_range);
  EXPECT_FALSE(e.evaluate());  // nothing changed, nothing wanted
  e.want_ranges(true);
  ASSERT_TRUE(e.evaluate());
  EXPECT_FALSE(e.document().solve.ranges_pending);
  EXPECT_TRUE(e.document().solve.range_known[uh]);
  expect_same_solve(e.document(), fresh_evaluation(e.document()), "ranges wanted again");
  EXPECT_FALSE(e.evaluate());
}

// The interactive app's worker: along a drag the last ranges stay shown until newer ones
// arrive, an evaluation never hands the same problem over twice, and once the last solve's
// are done they are those a fresh evaluation computes within itself.
TEST(Loads, RangesFromTheWorkerAreThoseOfTheLastChange) {
  Editor e = posed_editor();
  e.ranges_on_worker(true);
  const Model& m = e.document().model;
  const int gh = m.coordinate_index("GH.z"), uh = m.coordinate_index("UH");
  int collected = 0;
  for (int step = 0; step < 12; ++step) {
    e.add_to_coordinate(gh, (step % 3 == 2 ? -1.0 : 1.5) * kDeg);
    ASSERT_TRUE(e.evaluate());
    EXPECT_TRUE(e.document().solve.ranges_requested);
    EXPECT_FALSE(e.evaluate());  // handed over once, not again each frame
    const bool waited = step % 4 == 3 && e.wait_for_ranges();
    if (waited) EXPECT_FALSE(e.document().solve.ranges_pending);
    if ((waited || e.collect_ranges()) && !e.document().solve.ranges_pending) {
      ++collected;
      expect_same_solve(e.document(), fresh_evaluation(e.document()), "collected along the drag");
    }
    // Until the last solve's arrive, an earlier frame's stay shown: never none along the drag.
    if (step > 0) EXPECT_TRUE(e.document().solve.has_feasible_range) << step;
  }
  EXPECT_GE(collected, 3);  // at least those waited for
  e.set_torque(uh, 4.0);
  ASSERT_TRUE(e.evaluate());
  e.wait_for_ranges();
  EXPECT_FALSE(e.document().solve.ranges_pending);
  expect_same_solve(e.document(), fresh_evaluation(e.document()), "after the drag");
  // An infeasible request's message needs its ranges at once.
  e.set_torque(uh, e.document().solve.feasible_high[uh] + 20.0);
  ASSERT_TRUE(e.evaluate());
  ASSERT_EQ(e.document().solve.status, SolveStatus::infeasible);
  EXPECT_FALSE(e.document().solve.ranges_pending);
  EXPECT_TRUE(e.document().solve.range_known[uh]);
  // Off the worker while some are under way: the next evaluation computes them itself.
  e.set_torque(uh, 3.0);
  ASSERT_TRUE(e.evaluate());
  ASSERT_TRUE(e.document().solve.ranges_requested);
  e.ranges_on_worker(false);
  ASSERT_TRUE(e.evaluate());
  EXPECT_FALSE(e.document().solve.ranges_pending);
  ASSERT_TRUE(e.document().solve.range_known[uh]);
  const Document fresh = fresh_evaluation(e.document());
  ASSERT_TRUE(fresh.solve.range_known[uh]);
  EXPECT_NEAR(e.document().solve.feasible_low[uh], fresh.solve.feasible_low[uh], 1e-6);
  EXPECT_NEAR(e.document().solve.feasible_high[uh], fresh.solve.feasible_high[uh], 1e-6);
}

}  // namespace
}  // namespace sinew::studio
