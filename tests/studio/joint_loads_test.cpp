// The joint-load arrows: their geometry against the analytic arrow (length ∝ force, capped;
// tip at the point pushed on; along the force), the glenoid cone's rim against the engine's own
// cone test, and the document's solve against the one `sinew pose` makes (PostureSolver).
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "editor.hpp"
#include "joint_loads.hpp"
#include "scene.hpp"
#include "sinew/loads/girdle_equilibrium.hpp"
#include "sinew/model/load_model.hpp"
#include "sinew/optimisation/model_problem.hpp"
#include "sinew/optimisation/posture_solve.hpp"

namespace sinew::studio {
namespace {

constexpr double kDeg = M_PI / 180;

Vec3 vertex(const TubeBatch& b, std::size_t i) {
  const float* v = &b.vertices[i * kTubeVertexFloats];
  return {v[0], v[1], v[2]};
}
Vec3 normal(const TubeBatch& b, std::size_t i) {
  const float* v = &b.vertices[i * kTubeVertexFloats + 3];
  return {v[0], v[1], v[2]};
}

TEST(JointLoads, ArrowLengthIsOneMillimetrePerFiveNewtonsUpToTheCap) {
  EXPECT_DOUBLE_EQ(arrow_length(0.0), 0.0);
  EXPECT_NEAR(arrow_length(5.0), 0.001, 1e-15);
  EXPECT_NEAR(arrow_length(450.0), 0.09, 1e-15);
  EXPECT_NEAR(arrow_length(2 * 450.0), 2 * arrow_length(450.0), 1e-15);
  EXPECT_DOUBLE_EQ(arrow_length(1e5), kMaxArrowLength);
  EXPECT_DOUBLE_EQ(arrow_length(kMaxArrowLength / kArrowMetresPerNewton), kMaxArrowLength);
}

TEST(JointLoads, ArrowsEndAtThePointAndLieAlongTheForce) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  std::uniform_real_distribution<double> magnitude(20, 3000);  // some beyond the cap
  for (int trial = 0; trial < 200; ++trial) {
    const Vec3 point(u(rng), u(rng), u(rng));
    const Vec3 d = Vec3(u(rng), u(rng), u(rng)).normalized();
    const double f = magnitude(rng);
    TubeBatch b;
    append_arrow(b, point, f * d, kInsideConeColour);
    ASSERT_GT(b.vertex_count(), 0u);
    ASSERT_EQ(b.indices.size() % 3, 0u);
    const double length = std::min(f * kArrowMetresPerNewton, kMaxArrowLength);
    double lo = 1e9, hi = -1e9, tip_gap = 1e9, widest = 0;
    for (std::size_t i = 0; i < b.vertex_count(); ++i) {
      const Vec3 r = vertex(b, i) - point;
      const double along = r.dot(d);
      lo = std::min(lo, along), hi = std::max(hi, along);
      tip_gap = std::min(tip_gap, r.norm());
      widest = std::max(widest, (r - along * d).norm());
      EXPECT_NEAR(normal(b, i).norm(), 1.0, 1e-5);
    }
    EXPECT_NEAR(hi, 0.0, 1e-6) << "nothing beyond the point pushed on";
    EXPECT_NEAR(tip_gap, 0.0, 1e-6) << "the tip is at the point";
    EXPECT_NEAR(lo, -length, 1e-6) << "the tail is one arrow length back along the force";
    EXPECT_NEAR(widest, kArrowHeadRadius, 1e-6);
    for (std::uint32_t i : b.indices) ASSERT_LT(i, b.vertex_count());
    // Every triangle faces outwards: its normal points away from the arrow's axis or along it
    // (the head's side and the tip) or back (the head's base).
    for (std::size_t t = 0; t < b.indices.size(); t += 3) {
      const Vec3 a = vertex(b, b.indices[t]), p = vertex(b, b.indices[t + 1]), q = vertex(b, b.indices[t + 2]);
      const Vec3 n = (p - a).cross(q - a);
      const Vec3 c = (a + p + q) / 3 - point;
      const Vec3 radial = c - c.dot(d) * d;
      const bool outwards = n.dot(radial) > 1e-6 * n.norm() * radial.norm();
      const bool base = n.normalized().dot(-d) > 0.999;  // the head's base disc faces back
      EXPECT_TRUE(outwards || base) << "triangle " << t / 3;
    }
  }
  TubeBatch none;
  append_arrow(none, Vec3::Zero(), Vec3(1e-5, 0, 0), kInsideConeColour);
  EXPECT_EQ(none.vertex_count(), 0u) << "no arrow for no force";
}

TEST(JointLoads, ConeRimLiesOnDas3sEllipse) {
  const Model m = load_default_model();
  ASSERT_TRUE(m.glenoid.enabled);
  const Glenoid& g = m.glenoid;
  ASSERT_GT(g.half_angle_y, 0);
  ASSERT_GT(g.half_angle_z, 0);
  const int n = 64;
  const std::vector<Vec3> rim = glenoid_cone_rim(g, n);
  ASSERT_EQ(int(rim.size()), n);
  for (int k = 0; k < n; ++k) {
    EXPECT_NEAR(rim[k].norm(), 1.0, 1e-12);
    // The engine's judgement of a force along the rim direction: on the ellipse.
    const GlenoidLoad on = glenoid_load_of(g, 300.0 * rim[k]);
    EXPECT_NEAR(on.ellipse, 1.0, 1e-9) << k;
    EXPECT_TRUE(on.compressive);
    // A little towards the normal is inside, a little away outside.
    const double t = 2 * M_PI * k / n;
    const auto direction = [&](double s) {
      const double th = s * g.half_angle_y * std::sin(t), ph = s * g.half_angle_z * std::cos(t);
      return Vec3(std::cos(th) * std::cos(ph), std::sin(th), std::cos(th) * std::sin(ph));
    };
    EXPECT_TRUE(glenoid_load_of(g, 300.0 * direction(0.97)).inside) << k;
    EXPECT_FALSE(glenoid_load_of(g, 300.0 * direction(1.03)).inside) << k;
  }
  // The ends of the axes: anterior (t = 0) and superior (t = π/2) half-angles from the normal.
  EXPECT_NEAR(std::acos(rim[0].x()), g.half_angle_z, 1e-12);
  EXPECT_NEAR(rim[0].y(), 0.0, 1e-12);
  EXPECT_NEAR(std::acos(rim[n / 4].x()), g.half_angle_y, 1e-12);
  EXPECT_NEAR(rim[n / 4].z(), 0.0, 1e-12);
}

Editor loaded_editor() {
  Editor e(make_document(load_default_model()));
  const Model& m = e.document().model;
  e.set_coordinate(m.coordinate_index("GH.z"), 40 * kDeg);
  e.set_coordinate(m.coordinate_index("UH"), 60 * kDeg);
  e.set_hand_load(true, Vec3(0, -20, 0));
  e.evaluate();
  return e;
}

TEST(JointLoads, TheStudioSolvesWhatSinewPoseSolves) {
  Editor e = loaded_editor();
  const Document& doc = e.document();
  const Model& m = doc.model;
  ASSERT_EQ(doc.solve.status, SolveStatus::optimal) << doc.solve.note;
  ASSERT_TRUE(doc.solve.reacted);
  EXPECT_TRUE(doc.solve.girdle);
  EXPECT_TRUE(doc.solve.stable);
  ASSERT_TRUE(doc.solve.has_contact);

  // `sinew pose`'s solve of the same posture and hand load, from scratch.
  PostureSolveOptions o;
  o.girdle = has_girdle_equilibrium(m);
  PostureSolver pose(m, doc.data, o);
  PostureLoads loads;
  loads.hand_given = true;
  loads.hand.force = Vec3(0, -20, 0);
  loads.weights = true;  // `sinew pose --hand-load` adds them, and so does the studio by default
  ASSERT_TRUE(pose.solve(m, doc.data, loads));
  ASSERT_EQ(pose.solution().status, sinew::SolveStatus::optimal);
  EXPECT_LT((pose.solution().activations - doc.solve.activation).lpNorm<Eigen::Infinity>(), 1e-6);
  EXPECT_LT((pose.reactions().glenoid.force - doc.solve.glenoid.force).norm(), 1e-3);
  for (int k = 0; k < 2; ++k)
    EXPECT_LT((pose.contact()->forces[k] - doc.solve.contact.forces[k]).norm(), 1e-3) << k;
  const LigamentPull& conoid = doc.solve.contact.conoid;
  EXPECT_NEAR(pose.contact()->conoid.tension, conoid.tension, 1e-3);
  EXPECT_GT(conoid.tension, 1.0) << "the ligament, held by default, pulls at this posture (measured: 83 N)";

  // The scene: an arrow for GH, for each pressing guide point and for the ligament's pull, GH's
  // coloured by the cone test; the ligament's arrow starts on the scapula and points along it.
  const Scene s = build_scene(doc);
  const int pressing = (doc.solve.contact.forces[0].norm() >= 1e-3) + (doc.solve.contact.forces[1].norm() >= 1e-3);
  EXPECT_EQ(s.arrow_count, 1 + pressing + 1) << "GH " << doc.solve.glenoid.force.transpose() << " N, TS "
                                             << doc.solve.contact.forces[0].transpose() << ", AI "
                                             << doc.solve.contact.forces[1].transpose() << ", conoid "
                                             << conoid.tension << " N";
  EXPECT_GE(pressing, 1) << "the thorax holds the scapula up against the arm's pull";
  EXPECT_NEAR((conoid.origin - conoid.insertion).normalized().dot(conoid.direction), 1.0, 1e-12);
  int ligament = 0;
  Vec3 nearest_insertion(1e9, 1e9, 1e9);
  for (std::size_t i = 0; i < s.loads.vertex_count(); ++i)
    if (Eigen::Map<const Eigen::Vector4f>(&s.loads.vertices[i * kTubeVertexFloats + 6]).isApprox(kConoidColour)) {
      ++ligament;
      const Vec3 p = Eigen::Map<const Eigen::Vector3f>(&s.loads.vertices[i * kTubeVertexFloats]).cast<double>();
      if ((p - conoid.insertion).norm() < (nearest_insertion - conoid.insertion).norm()) nearest_insertion = p;
    }
  EXPECT_GT(ligament, 0);
  EXPECT_LT((nearest_insertion - conoid.insertion).norm(), 2 * kArrowHeadRadius) << "drawn from the scapula";
  ASSERT_FALSE(s.loads.indices.empty());
  const Eigen::Vector4f expected = doc.solve.glenoid.inside ? kInsideConeColour : kOutsideConeColour;
  int coloured = 0;
  for (std::size_t i = 0; i < s.loads.vertex_count(); ++i)
    coloured += Eigen::Map<const Eigen::Vector4f>(&s.loads.vertices[i * kTubeVertexFloats + 6]).isApprox(expected);
  EXPECT_GT(coloured, 0);
}

// Without the stability rows (switched off, as `sinew pose --no-stability`) the min–max answer's
// GH force leaves the cone; the arrow's colour follows the engine's judgement of it, and a
// force judged outside is drawn red.
TEST(JointLoads, TheArrowIsRedOutsideTheCone) {
  Editor e = loaded_editor();
  e.set_criterion(Criterion::min_max);
  e.set_stability(false);
  e.evaluate();
  const Document& doc = e.document();
  EXPECT_FALSE(doc.solve.stable);
  ASSERT_EQ(doc.solve.status, SolveStatus::optimal) << doc.solve.note;
  const auto count = [](const TubeBatch& b, const Eigen::Vector4f& c) {
    int n = 0;
    for (std::size_t i = 0; i < b.vertex_count(); ++i)
      n += Eigen::Map<const Eigen::Vector4f>(&b.vertices[i * kTubeVertexFloats + 6]).isApprox(c);
    return n;
  };
  const GlenoidLoad judged = glenoid_load_of(doc.model.glenoid, doc.solve.glenoid.force);
  EXPECT_EQ(judged.inside, doc.solve.glenoid.inside);
  TubeBatch b;
  append_joint_loads(doc, b);
  EXPECT_EQ(count(b, kInsideConeColour) > 0, judged.inside);
  EXPECT_EQ(count(b, kOutsideConeColour) > 0, !judged.inside);
  // The same document with the force tipped 60° superior, well past the 44° by 39° cone.
  Document tipped = doc;
  const double f = doc.solve.glenoid.force.norm();
  tipped.solve.glenoid = glenoid_load_of(doc.model.glenoid, f * Vec3(std::cos(60 * kDeg), std::sin(60 * kDeg), 0));
  ASSERT_FALSE(tipped.solve.glenoid.inside);
  TubeBatch red;
  append_joint_loads(tipped, red);
  EXPECT_GT(count(red, kOutsideConeColour), 0);
  EXPECT_EQ(count(red, kInsideConeColour), 0);
}

TEST(JointLoads, WarmStartedSolvesFollowTheInteraction) {
  Editor e = loaded_editor();
  const Model& m = e.document().model;
  const double before = e.document().solve.glenoid.force.norm();
  e.set_hand_load(true, Vec3(0, -60, 0));  // heavier: more pull up the arm, more GH compression
  e.evaluate();
  ASSERT_EQ(e.document().solve.status, SolveStatus::optimal) << e.document().solve.note;
  EXPECT_GT(e.document().solve.glenoid.force.norm(), before);
  e.set_coordinate(m.coordinate_index("GH.z"), 60 * kDeg);
  e.evaluate();
  EXPECT_EQ(e.document().solve.status, SolveStatus::optimal) << e.document().solve.note;
}

TEST(JointLoads, TheToggleHidesThem) {
  Editor e = loaded_editor();
  EXPECT_TRUE(e.document().settings.show_joint_loads) << "on by default";
  e.set_show_joint_loads(false);
  const Scene s = build_scene(e.document());
  EXPECT_EQ(s.arrow_count, 0);
  EXPECT_TRUE(s.loads.indices.empty());
}

}  // namespace
}  // namespace sinew::studio
