// The wrapping stage over a hand-built model: obstacles follow their bodies, the unit-tension
// forces give moment arms equal to −∂L/∂q (central differences), drawing samples, no heap.
#include <gtest/gtest.h>

#include <cmath>

#include "counting_new.hpp"
#include "sinew/model/data.hpp"
#include "sinew/wrapping/wrap_lines.hpp"
#include "test_support.hpp"

namespace sinew {
namespace {

// A fixed path point (body, position in its frame).
PathPoint path_point(int body, const Vec3& position) {
  PathPoint p;
  p.body = body;
  p.position = position;
  return p;
}

// Thorax (0) – humerus (1, ball joint at the origin) – forearm (2, hinge about z at the elbow).
// Kinematics are set by hand here; the engine's kinematics stage is tested elsewhere.
constexpr double kElbowY = -0.30;

Model arm() {
  Model m;
  m.bodies = {Body{"thorax"}, Body{"humerus", 0}, Body{"forearm", 1}};
  Obstacle head{"humeral_head", 1, ObstacleShape::sphere, Transform{}, 0.025};
  Obstacle elbow{"elbow", 2, ObstacleShape::cylinder, Transform{}, 0.02, 0.08, Vec3(1, 0, 0)};
  m.obstacles = {head, elbow};
  ActionLine a;  // over the head, a via point on the humerus, round the elbow
  a.name = "long_line";
  a.origin = path_point(0, Vec3(-0.06, 0.012, 0.005));
  a.path = {PathElement{PathElement::Kind::obstacle, 0, {}},
            PathElement{PathElement::Kind::via, -1, path_point(1, Vec3(0.03, -0.05, 0.0))},
            PathElement{PathElement::Kind::obstacle, 1, {}}};
  a.insertion = path_point(2, Vec3(-0.01, -0.06, 0.01));
  ActionLine b;  // thorax to forearm with no path elements
  b.name = "straight_line";
  b.origin = path_point(0, Vec3(0.02, -0.02, 0.03));
  b.insertion = path_point(2, Vec3(0.0, -0.04, 0.0));
  m.lines = {a, b};
  return m;
}

// q = (shoulder z, y, x Euler angles, elbow angle). Fills world_T_body and the world axes.
struct Axes { Vec3 u[4]; Vec3 c[4]; };
Axes pose(Data& d, const double q[4]) {
  const Mat3 shoulder = euler_zyx(q[0], q[1], q[2]);
  d.world_T_body[0] = Transform{};
  d.world_T_body[1] = Transform{shoulder, Vec3::Zero()};
  d.world_T_body[2] = d.world_T_body[1] * Transform{rotation_z(q[3]), Vec3(0, kElbowY, 0)};
  Axes ax;
  ax.u[0] = Vec3::UnitZ();
  ax.u[1] = rotation_z(q[0]) * Vec3::UnitY();
  ax.u[2] = shoulder * Vec3::UnitX();
  ax.u[3] = shoulder * Vec3::UnitZ();
  for (int i = 0; i < 3; ++i) ax.c[i] = Vec3::Zero();
  ax.c[3] = d.world_T_body[2].translation;
  return ax;
}

void evaluate(const Model& m, Data& d) {
  place_obstacles(m, d);
  wrap_lines(m, d);
}

double length_at(const Model& m, Data d, const double q[4], int line) {  // copy: keeps warm start
  pose(d, q);
  evaluate(m, d);
  return d.lines[line].length;
}

TEST(WrapLines, ObstaclesFollowTheirBodies) {
  const Model m = arm();
  Data d = make_data(m);
  const double q[4] = {0.3, -0.2, 0.1, 0.8};
  pose(d, q);
  place_obstacles(m, d);
  EXPECT_LT((d.world_T_obstacle[1].translation - d.world_T_body[2].translation).norm(), 1e-15);
  EXPECT_LT((d.world_T_obstacle[1].rotation - d.world_T_body[2].rotation).norm(), 1e-15);
}

TEST(WrapLines, MomentArmsFromForcesEqualMinusLengthGradient) {
  const Model m = arm();
  Data d = make_data(m);
  test::Rng rng;
  int wrapped_head = 0, wrapped_elbow = 0;
  const int postures = 200;  // cheap even under ASan; fewer give too few elbow wraps to count
  for (int n = 0; n < postures; ++n) {
    double q[4] = {rng.uniform(-0.4, 0.4), rng.uniform(-0.4, 0.4), rng.uniform(-0.4, 0.4), rng.uniform(0.0, 2.0)};
    const Axes ax = pose(d, q);
    evaluate(m, d);
    for (int l = 0; l < 2; ++l) {
      const LineState& st = d.lines[l];
      ASSERT_EQ(st.status, LineStatus::ok) << n;
      if (l == 0) {
        wrapped_head += st.obstacles[0].result.wrapped();
        wrapped_elbow += st.obstacles[1].result.wrapped();
      }
      for (int i = 0; i < 4; ++i) {
        // Bodies distal to coordinate i: humerus and forearm for the shoulder, forearm for the elbow.
        double arm_by_forces = 0.0;
        for (const LineContact& c : st.contacts)
          if (c.body == 2 || (c.body == 1 && i < 3)) arm_by_forces += ax.u[i].dot((c.point - ax.c[i]).cross(c.force));
        constexpr double h = 1e-6;
        double qp[4], qm[4];
        std::copy(q, q + 4, qp);
        std::copy(q, q + 4, qm);
        qp[i] += h;
        qm[i] -= h;
        const double fd = -(length_at(m, d, qp, l) - length_at(m, d, qm, l)) / (2 * h);
        ASSERT_NEAR(arm_by_forces, fd, 1e-8) << "posture " << n << " line " << l << " coordinate " << i;
      }
    }
  }
  EXPECT_GT(wrapped_head, postures / 4);
  EXPECT_GT(wrapped_elbow, postures / 4);
}

// Poses the arm at the first elbow angle where the long line touches both obstacles.
void wrap_both(const Model& m, Data& d) {
  for (int k = 0; k <= 40; ++k) {
    const double q[4] = {0.1, 0.0, 0.0, 0.05 * k};
    pose(d, q);
    evaluate(m, d);
    if (d.lines[0].obstacles[0].result.wrapped() && d.lines[0].obstacles[1].result.wrapped()) return;
  }
  FAIL() << "no elbow angle wraps both obstacles";
}

TEST(WrapLines, ContactsTaggedWithBodies) {
  const Model m = arm();
  Data d = make_data(m);
  wrap_both(m, d);
  const LineState& st = d.lines[0];
  ASSERT_TRUE(st.obstacles[0].result.wrapped());
  ASSERT_TRUE(st.obstacles[1].result.wrapped());
  ASSERT_EQ(st.contacts.size(), 7u);
  const ContactKind kinds[7] = {ContactKind::origin, ContactKind::entry, ContactKind::exit, ContactKind::via,
                                ContactKind::entry, ContactKind::exit, ContactKind::insertion};
  const int bodies[7] = {0, 1, 1, 1, 2, 2, 2};
  for (int c = 0; c < 7; ++c) {
    EXPECT_EQ(st.contacts[c].kind, kinds[c]);
    EXPECT_EQ(st.contacts[c].body, bodies[c]);
  }
  // Forces of a unit tension: unit at the ends, and along the free segments.
  EXPECT_NEAR(st.contacts[0].force.norm(), 1.0, 1e-15);
  EXPECT_NEAR(st.contacts[6].force.norm(), 1.0, 1e-15);
  // The whole line is in equilibrium with its contacts only if all are summed: Σ f over a
  // frictionless string's contacts is zero (each free segment pulls both its ends equally).
  Vec3 sum = Vec3::Zero();
  for (const LineContact& c : st.contacts) sum += c.force;
  EXPECT_LT(sum.norm(), 1e-14);
}

TEST(WrapLines, SampledPolylineFollowsTheExactPath) {
  const Model m = arm();
  Data d = make_data(m);
  wrap_both(m, d);
  std::vector<Vec3> pts;
  double previous_chord = 0.0;
  for (int per : {2, 5, 50}) {
    sample_line(m, d, 0, per, pts);
    ASSERT_EQ(pts.size(), static_cast<std::size_t>(3 + 2 * per));
    EXPECT_EQ(pts.front(), d.lines[0].contacts.front().point);
    EXPECT_EQ(pts.back(), d.lines[0].contacts.back().point);
    double chord = 0.0;
    for (std::size_t k = 1; k < pts.size(); ++k) chord += (pts[k] - pts[k - 1]).norm();
    EXPECT_LE(chord, d.lines[0].length + 1e-15);  // chords cut the arcs short
    EXPECT_GT(chord, previous_chord);
    previous_chord = chord;
  }
  EXPECT_NEAR(previous_chord, d.lines[0].length, 1e-5);
}

TEST(WrapLines, EvaluationAllocatesNothing) {
  const Model m = arm();
  Data d = make_data(m);
  const double q[4] = {0.2, 0.1, 0.0, 1.2};
  pose(d, q);
  const long before = test::allocation_count();
  for (int k = 0; k < 10; ++k) evaluate(m, d);
  EXPECT_EQ(test::allocation_count(), before);
}

}  // namespace
}  // namespace sinew
