// Moment arms of the default model: exact (-dL/dq) against central finite differences of the
// wrapped length, the constrained variant against finite differences through the scapula
// solve, the seed's method where it must agree, paths outside their obstacles, anatomical signs.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "sinew/evaluate.hpp"
#include "sinew/kinematics/forward_kinematics.hpp"
#include "sinew/model/load_model.hpp"
#include "sinew/muscles/moment_arms.hpp"
#include "sinew/kinematics/humerothoracic.hpp"
#include "sinew/kinematics/rhythm.hpp"
#include "sinew/kinematics/scapulothoracic.hpp"
#include "sinew/wrapping/wrap_lines.hpp"
#include "support/random_posture.hpp"

namespace sinew {
namespace {

#ifdef __SANITIZE_ADDRESS__
constexpr int kPostures = 60;  // ASan+UBSan is ~10x slower
#else
constexpr int kPostures = 1000;
#endif
// Central-difference step: truncation ~h² L''' ≈ 1e-14 m, rounding ~1e-16 m / h ≈ 1e-10 m.
constexpr double kStep = 1e-6;  // rad
// SPEC §3: relative error 1e-5, measured against max(|r|, 1 mm) so that lines with
// a near-zero moment arm are held to 1e-8 m absolute.
constexpr double kRelTolerance = 1e-5;
constexpr double kScaleFloor = 1e-3;  // m
constexpr double kDeg = M_PI / 180.0;

bool line_is_smooth(const LineState& line) { return line.status == LineStatus::ok; }

// Same touched obstacles in the same order.
bool same_contacts(const LineState& a, const LineState& b) {
  if (a.contacts.size() != b.contacts.size()) return false;
  for (size_t i = 0; i < a.contacts.size(); ++i)
    if (a.contacts[i].kind != b.contacts[i].kind || a.contacts[i].obstacle != b.contacts[i].obstacle) return false;
  return true;
}

// How deep (m) the free segments of a line go into any obstacle on its path (<= 0: outside).
// The surface parts lie on the surface by construction; the free segments run between
// consecutive contacts except an obstacle's own entry -> exit.
double deepest_penetration(const Model& model, const Data& data, int line) {
  constexpr int kSamples = 200;
  const LineState& s = data.lines[line];
  double deepest = -1.0;
  for (size_t i = 0; i + 1 < s.contacts.size(); ++i) {
    const LineContact& a = s.contacts[i];
    const LineContact& b = s.contacts[i + 1];
    if (a.kind == ContactKind::entry && b.kind == ContactKind::exit) continue;
    for (const PathElement& e : model.lines[line].path) {
      if (e.kind != PathElement::Kind::obstacle) continue;
      const Obstacle& ob = model.obstacles[e.obstacle];
      const Transform obstacle_T_world = data.world_T_obstacle[e.obstacle].inverse();
      for (int k = 1; k < kSamples; ++k) {  // interior samples: the ends may touch the surface
        const Vec3 p = obstacle_T_world * (a.point + (b.point - a.point) * (double(k) / kSamples));
        double depth = -1.0;
        if (ob.shape == ObstacleShape::sphere) depth = ob.radius - p.norm();
        else if (std::abs(p.z()) <= 0.5 * ob.length) depth = ob.radius - p.head<2>().norm();
        deepest = std::max(deepest, depth);
      }
    }
  }
  return deepest;
}

// Cylinder contacts of line l on a rim (entry or exit on an end's circle), obstacle frame; to
// 1e-9 m, as a sub-path's contacts come from its Newton steps (kTangentTolerance).
int rim_contacts(const Model& model, const LineState& line) {
  int n = 0;
  for (const ObstacleWrap& ow : line.obstacles) {
    const Obstacle& ob = model.obstacles[ow.obstacle];
    if (ob.shape != ObstacleShape::cylinder || !ow.result.wrapped()) continue;
    for (const Vec3& p : {ow.result.entry, ow.result.exit})
      if (std::abs(p.head<2>().norm() - ob.radius) < 1e-9 && std::abs(std::abs(p.z()) - 0.5 * ob.length) < 1e-9) {
        ++n;
        break;
      }
  }
  return n;
}

// Places bodies for data.q as given (AC held), wraps, and returns the lengths.
Eigen::VectorXd lengths_at(const Model& model, Data& data) {
  forward_kinematics(model, data);
  place_obstacles(model, data);
  wrap_lines(model, data);
  Eigen::VectorXd l(model.lines.size());
  for (int i = 0; i < l.size(); ++i) l[i] = data.lines[i].length;
  return l;
}

// Lengths (and line states) with coordinate c moved by ±kStep from data's posture. Both probes
// start from the evaluated path, so they differentiate the path the line is on: a cylinder
// without a side can give two stationary paths (docs/wrapping.md).
struct CentralProbe {
  Eigen::VectorXd up, down;
  std::vector<LineState> up_lines, down_lines;
};
CentralProbe central_probe(const Model& model, const Data& data, Data& probe, int c);

// A random posture within the limits (coordinate box and humerothoracic range) with the scapula
// solved on the thorax.
bool random_posture(const Model& model, Data& data, std::mt19937& rng) {
  return testing::random_allowed_posture(model, data, rng);
}

TEST(MomentArms, DistalBodies) {
  const Model model = load_default_model();
  const int gh = model.joint_index("GH"), uh = model.joint_index("UH");
  EXPECT_TRUE(is_distal(model, gh, model.body_index("humerus")));
  EXPECT_TRUE(is_distal(model, gh, model.body_index("hand")));
  EXPECT_FALSE(is_distal(model, gh, model.body_index("scapula")));
  EXPECT_FALSE(is_distal(model, uh, model.body_index("humerus")));
  EXPECT_TRUE(is_distal(model, uh, model.body_index("radius")));
}

TEST(MomentArms, ExactlyZeroAboutJointsALineDoesNotCross) {
  // A line wholly on bodies distal to a joint (e.g. the brachialis, humerus to ulna, about SC
  // and GH) has no moment arm about it: exactly 0, not the rounding of a cancelling sum, which
  // a solver would take for a 1e-17 m lever. Over random postures.
  const Model model = load_default_model();
  Data data = make_data(model);
  std::mt19937 rng(17);
  int checked = 0;
  for (int k = 0; k < 50; ++k) {
    if (!random_posture(model, data, rng)) continue;
    for (std::size_t l = 0; l < model.lines.size(); ++l) {
      const LineState& line = data.lines[l];
      for (std::size_t c = 0; c < model.coordinates.size(); ++c) {
        const int joint = model.coordinates[c].joint;
        bool all_distal = !line.contacts.empty();
        for (const LineContact& contact : line.contacts) all_distal = all_distal && is_distal(model, joint, contact.body);
        if (!all_distal) continue;
        EXPECT_EQ(data.moment_arms(static_cast<Eigen::Index>(c), static_cast<Eigen::Index>(l)), 0.0)
            << model.lines[l].name << " about " << model.coordinates[c].name;
        ++checked;
      }
    }
  }
  EXPECT_GT(checked, 1000);
}

CentralProbe central_probe(const Model& model, const Data& data, Data& probe, int c) {
  CentralProbe r;
  probe.q = data.q;
  probe.lines = data.lines;
  probe.q[c] = data.q[c] + kStep;
  r.up = lengths_at(model, probe);
  r.up_lines = probe.lines;
  probe.lines = data.lines;
  probe.q[c] = data.q[c] - kStep;
  r.down = lengths_at(model, probe);
  r.down_lines = probe.lines;
  return r;
}

TEST(MomentArms, EqualMinusLengthDerivative) {
  const Model model = load_default_model();
  Data data = make_data(model), probe = make_data(model);
  std::mt19937 rng(20240611);
  const int nq = static_cast<int>(model.coordinates.size());
  int checked = 0, skipped = 0, postures = 0;
  for (int k = 0; k < kPostures; ++k) {
    if (!random_posture(model, data, rng)) continue;
    ++postures;
    for (int c = 0; c < nq; ++c) {
      const CentralProbe d = central_probe(model, data, probe, c);
      for (int l = 0; l < static_cast<int>(model.lines.size()); ++l) {
        // Smooth only where neither side changes which obstacles are touched.
        if (!line_is_smooth(d.up_lines[l]) || !line_is_smooth(d.down_lines[l]) ||
            !same_contacts(d.up_lines[l], d.down_lines[l]) || !same_contacts(data.lines[l], d.down_lines[l])) {
          ++skipped;
          continue;
        }
        const double fd = -(d.up[l] - d.down[l]) / (2.0 * kStep);
        const double r = data.moment_arms(c, l);
        ASSERT_NEAR(r, fd, kRelTolerance * std::max(std::abs(fd), kScaleFloor))
            << model.lines[l].name << " about " << model.coordinates[c].name << " at posture " << k;
        ++checked;
      }
    }
  }
  EXPECT_GT(postures, kPostures / 2) << "too few postures with a scapula pose";
  EXPECT_GT(checked, 20 * skipped) << "most checks must be on smooth paths";
}

TEST(MomentArms, EqualMinusLengthDerivativeOverARim) {
  // Where a line crosses a cylinder's rim (docs/wrapping.md, End rule) the exact moment arm
  // still comes from the unit-tension forces at the contacts: -dL/dq by central differences.
  const Model model = load_default_model();
  Data data = make_data(model), probe = make_data(model);
  std::mt19937 rng(7);
  const int nq = static_cast<int>(model.coordinates.size());
  int checked = 0;
  for (int k = 0; k < 4 * kPostures; ++k) {
    if (!random_posture(model, data, rng)) continue;
    std::vector<int> over_rim;
    for (int l = 0; l < static_cast<int>(model.lines.size()); ++l)
      if (line_is_smooth(data.lines[l]) && rim_contacts(model, data.lines[l]) > 0) over_rim.push_back(l);
    if (over_rim.empty()) continue;
    for (int c = 0; c < nq; ++c) {
      const CentralProbe d = central_probe(model, data, probe, c);
      for (int l : over_rim) {
        if (!line_is_smooth(d.up_lines[l]) || !line_is_smooth(d.down_lines[l]) ||
            !same_contacts(d.up_lines[l], d.down_lines[l]) || !same_contacts(data.lines[l], d.down_lines[l]) ||
            rim_contacts(model, d.up_lines[l]) == 0 || rim_contacts(model, d.down_lines[l]) == 0)
          continue;
        const double fd = -(d.up[l] - d.down[l]) / (2.0 * kStep);
        ASSERT_NEAR(data.moment_arms(c, l), fd, kRelTolerance * std::max(std::abs(fd), kScaleFloor))
            << model.lines[l].name << " about " << model.coordinates[c].name << " at posture " << k;
        ++checked;
      }
    }
  }
  std::printf("moment arms over a rim: %d line-coordinate pairs checked\n", checked);
  EXPECT_GT(checked, kPostures / 10);
}

TEST(MomentArms, MaxTorqueIsForceTimesMomentArm) {
  const Model model = load_default_model();
  Data data = make_data(model);
  evaluate(model, data);
  for (int l = 0; l < static_cast<int>(model.lines.size()); ++l)
    for (int c = 0; c < static_cast<int>(model.coordinates.size()); ++c)
      EXPECT_DOUBLE_EQ(data.max_torques(c, l), model.max_force(l) * data.moment_arms(c, l));
}

// Constrained moment arms against central differences of the path lengths, each user
// coordinate stepped and the scapula solved again (so moving along the rhythm and the contact).
void check_constrained_against_solve(const Model& model) {
  Data data = make_data(model), probe = make_data(model);
  Eigen::MatrixXd constrained(model.coordinates.size(), model.lines.size());
  std::mt19937 rng(7);
  // The solve is exact to 1e-12 m; a larger step keeps its noise (1e-12 / h) below 1e-8 m.
  constexpr double kSolveStep = 1e-5;
  constexpr double kConstrainedTolerance = 1e-4;  // relative; truncation ~h² grows with the solve's curvature
  int checked = 0;
  for (int k = 0; k < kPostures / 10; ++k) {
    if (!random_posture(model, data, rng)) continue;
    ASSERT_EQ(compute_constrained_moment_arms(model, data, constrained), ScapulothoracicStatus::converged);
    for (int c = 0; c < static_cast<int>(model.coordinates.size()); ++c) {
      if (model.coordinates[c].driver != CoordinateDriver::user) continue;
      Eigen::VectorXd len[2];
      bool ok = true;
      for (int s = 0; s < 2; ++s) {
        probe.q = data.q;
        probe.scapulothoracic = data.scapulothoracic;
        probe.q[c] = data.q[c] + (s == 0 ? kSolveStep : -kSolveStep);
        evaluate(model, probe);
        ok = ok && probe.scapulothoracic.status == ScapulothoracicStatus::converged;
        len[s].resize(model.lines.size());
        for (int l = 0; l < len[s].size(); ++l) len[s][l] = probe.lines[l].length;
      }
      if (!ok) continue;
      for (int l = 0; l < static_cast<int>(model.lines.size()); ++l) {
        if (!line_is_smooth(data.lines[l]) || !same_contacts(data.lines[l], probe.lines[l])) continue;
        const double fd = -(len[0][l] - len[1][l]) / (2.0 * kSolveStep);
        EXPECT_NEAR(constrained(c, l), fd, kConstrainedTolerance * std::max(std::abs(fd), kScaleFloor))
            << model.lines[l].name << " about " << model.coordinates[c].name;
        ++checked;
      }
    }
  }
  EXPECT_GT(checked, 1000);
}

TEST(MomentArms, ConstrainedEqualsDerivativeThroughScapulaSolve) { check_constrained_against_solve(load_default_model()); }

// The same along the regression form of the rhythm (de Groot & Brand 2001; kinematics/rhythm.hpp),
// where the scapula's lateral rotation follows the humerus and so every GH moment arm gains the
// scapula's motion.
TEST(MomentArms, ConstrainedFollowsTheRegressionRhythm) {
  Model model = load_default_model();
  model.scapulothoracic.rhythm = ScapularRhythm{};
  model.scapulothoracic.rhythm.regression = true;
  model.scapulothoracic.rhythm.offset = 30.8686254 * kDeg;  // the model's rest (models/default_arm.yaml)
  model.scapulothoracic.rhythm.elevation = 0.396;
  model.scapulothoracic.rhythm.plane = -0.079;
  check_constrained_against_solve(model);
  // and the rhythm does change them: the GH rows differ from the fixed form's
  Data data = make_data(model);
  data.q[model.coordinate_index("GH.z")] = 30 * kDeg;
  evaluate(model, data);
  Eigen::MatrixXd along(model.coordinates.size(), model.lines.size()), fixed = along;
  ASSERT_EQ(compute_constrained_moment_arms(model, data, along), ScapulothoracicStatus::converged);
  Model held = model;
  held.scapulothoracic.rhythm = ScapularRhythm{};
  held.scapulothoracic.rhythm.offset = data.q[model.coordinate_index("AC.z")];  // same posture, AC.z held
  Data same = make_data(held);
  same.q = data.q;
  evaluate(held, same);
  ASSERT_EQ(compute_constrained_moment_arms(held, same, fixed), ScapulothoracicStatus::converged);
  const int ghz = model.coordinate_index("GH.z"), trap = model.line_index("trapezius_upper");
  EXPECT_EQ(fixed(ghz, trap), 0.0) << "with AC.z held, the GH.z moment arm of a scapular muscle is zero";
  EXPECT_GT(std::abs(along(ghz, trap)), 1e-3) << "along the rhythm the scapula turns with GH.z";
}

// The same along the rhythm that drives the clavicle too (`--rhythm`): SC and AC follow every GH
// step, so the GH rows gain the clavicle's motion as well as the scapula's.
TEST(MomentArms, ConstrainedFollowsTheRhythmThatDrivesTheClavicle) {
  Model model = load_default_model();
  set_scapular_rhythm(model, default_regression_rhythm(model));
  check_constrained_against_solve(model);
  // SC is not the user's: its rows are zero; and the clavicle's share of a GH moment arm, the SC
  // moment arms times SC's sensitivity to GH, is not small for a scapular muscle.
  Data data = make_data(model);
  data.q[model.coordinate_index("GH.z")] = 30 * kDeg;
  evaluate(model, data);
  Eigen::MatrixXd along(model.coordinates.size(), model.lines.size()), s(6, model.coordinates.size());
  ASSERT_EQ(compute_constrained_moment_arms(model, data, along), ScapulothoracicStatus::converged);
  ASSERT_EQ(scapulothoracic_sensitivity(model, data, s), ScapulothoracicStatus::converged);
  for (const char* name : {"SC.z", "SC.y", "SC.x", "AC.z", "AC.y", "AC.x"})
    EXPECT_EQ(along.row(model.coordinate_index(name)).cwiseAbs().maxCoeff(), 0.0) << name;
  const int ghz = model.coordinate_index("GH.z"), sc = model.coordinate_index("SC.z");
  const int trap = model.line_index("trapezius_upper");
  double clavicle_share = 0.0;
  for (int k = 0; k < 3; ++k) clavicle_share += s(k, ghz) * data.moment_arms(sc + k, trap);
  EXPECT_GT(std::abs(clavicle_share), 1e-3) << "the clavicle turns with GH.z and carries the scapula with it";
  std::printf("trapezius_upper about GH.z at GH.z 30 along the rhythm: %.4f m, of which the clavicle's motion %.4f m\n",
              along(ghz, trap), clavicle_share);
}

TEST(MomentArms, SeedMethodAgreesForAStraightSingleBodyLine) {
  // Anconeus: humerus -> ulna, no obstacle. About UH only the insertion is on a distal body,
  // so r × F̂ at the insertion is the exact moment arm there.
  const Model model = load_default_model();
  Data data = make_data(model);
  Eigen::MatrixXd seed(model.coordinates.size(), model.lines.size());
  std::mt19937 rng(3);
  const int l = model.line_index("anconeus");
  ASSERT_GE(l, 0);
  ASSERT_TRUE(model.lines[l].path.empty());
  const int uh = model.coordinate_index("UH");
  for (int k = 0; k < 50; ++k) {
    if (!random_posture(model, data, rng)) continue;
    compute_moment_arms_seed_method(model, data, seed);
    EXPECT_NEAR(seed(uh, l), data.moment_arms(uh, l), 1e-12);
    EXPECT_LT(data.moment_arms(uh, l), 0.0);  // so the comparison is not of two zeros
  }
}

// Scaled radius of a world point in the thorax ellipsoid (thorax = world): < 1 inside.
double thorax_scaled_radius(const Model& model, const Vec3& p) {
  const Ellipsoid& e = model.scapulothoracic.thorax;
  return ((p - e.centre).array() / e.radii.array()).matrix().norm();
}

TEST(MomentArms, PathsStayOutsideTheirObstacles) {
  const Model model = load_default_model();
  Data data = make_data(model);
  std::mt19937 rng(11);
  // Sampled points may sit on the surface up to the tangent tolerance (1e-10 m) and rounding.
  constexpr double kInside = 1e-7;  // m
  for (int k = 0; k < kPostures / 4; ++k) {
    if (!random_posture(model, data, rng)) continue;
    for (int l = 0; l < static_cast<int>(model.lines.size()); ++l) {
      EXPECT_NE(data.lines[l].status, LineStatus::endpoint_inside) << model.lines[l].name;
      EXPECT_NE(data.lines[l].status, LineStatus::not_converged) << model.lines[l].name;
      // beyond_ends may cut a cylinder's end region by definition (docs/wrapping.md).
      if (data.lines[l].status == LineStatus::beyond_ends) continue;
      const double depth = deepest_penetration(model, data, l);
      EXPECT_LT(depth, kInside) << model.lines[l].name << " enters an obstacle by " << depth << " m";
    }
  }
}

// The deepest sampled point of line l in the thorax ellipsoid, as a scaled radius relative to
// min(1, its end points' own): the DAS3 ellipsoid is the scapula's gliding surface and reaches
// above the clavicle and in front of the sternum, so it holds some attachments (pectoralis
// major's clavicular origin at up to 27 % of the radii inside, the coracoid 18 %, the sternal
// origin 4 %), and a line cannot be held outside where it is attached.
double thorax_dip(const Model& model, const Data& data, int l, std::vector<Vec3>& points) {
  sample_line(model, data, l, 20, points);
  double deepest = 2.0;
  for (size_t i = 0; i + 1 < points.size(); ++i)
    for (int s = 0; s < 10; ++s)
      deepest = std::min(deepest, thorax_scaled_radius(model, points[i] + (points[i + 1] - points[i]) * (s / 10.0)));
  const double ends = std::min({1.0, thorax_scaled_radius(model, points.front()), thorax_scaled_radius(model, points.back())});
  return deepest / ends;
}

TEST(MomentArms, TrunkLinesStayOutsideTheThorax) {
  // Every line that runs over the ribcage, by group: the deepest sampled point (thorax_dip)
  // must keep at least `keep` of the ellipsoid's scaled radius (0.85 is ~14 mm under the
  // surface along z). Bounds: the worst case measured over 20 000 other postures, rounded
  // down (docs/muscles.md).
  struct Group {
    std::vector<const char*> lines;
    double keep;
  };
  const Group groups[] = {
      // No thorax obstacle (DAS3 has none): the chords dip a few mm (measured 0.92).
      {{"trapezius_middle", "trapezius_lower", "rhomboid_minor", "rhomboid_major"}, 0.90},
      // Serratus: circular cylinders can only approximate the ellipsoid (measured 0.87).
      {{"serratus_anterior_upper", "serratus_anterior_middle", "serratus_anterior_lower"}, 0.85},
      // Pectorals over their thorax obstacles (measured 0.84, 0.89, 0.81; straight 0.34-0.81).
      {{"pectoralis_minor", "pectoralis_major_upper_clavicular"}, 0.80},
      // The sternal line also crosses its cylinder's lower rim, below which the cylinder no
      // longer stands in for the ribcage (measured 0.76 in this set).
      {{"pectoralis_major_lower_sternal"}, 0.75},
      // Latissimus over its thorax obstacles (measured 0.86, 0.84, 0.86; straight 0.46-0.65).
      {{"latissimus_dorsi_upper", "latissimus_dorsi_middle", "latissimus_dorsi_lower"}, 0.82},
      // Scapulohumeral lines past the trunk, no thorax obstacle (measured 0.76, 0.83).
      {{"teres_major", "coracobrachialis"}, 0.75},
  };
  const Model model = load_default_model();
  Data data = make_data(model);
  std::mt19937 rng(23);
  std::vector<Vec3> points;
  int sampled = 0;
  for (int k = 0; sampled < kPostures && k < 4 * kPostures; ++k) {
    if (!random_posture(model, data, rng)) continue;
    ++sampled;
    for (const Group& g : groups)
      for (const char* name : g.lines) {
        const int l = model.line_index(name);
        ASSERT_GE(l, 0) << name;
        EXPECT_GT(thorax_dip(model, data, l, points), g.keep) << name << " dips into the thorax at posture " << k;
      }
  }
  EXPECT_GE(sampled, kPostures);
}

double arm(const Model& model, const Data& data, const char* coordinate, const char* line) {
  const int c = model.coordinate_index(coordinate), l = model.line_index(line);
  EXPECT_GE(c, 0) << coordinate;
  EXPECT_GE(l, 0) << line;
  return data.moment_arms(c, l);
}

TEST(MomentArms, AnatomicalSigns) {
  const Model model = load_default_model();
  Data data = make_data(model);
  // UH positive = flexion, UR positive = pronation, GH.z positive = abduction; SC.z positive =
  // clavicle elevation (docs/conventions.md).
  // Over the whole elbow and forearm range, every 10 deg in UH and 5 deg in UR.
  for (double uh = 0.0; uh <= 140.0; uh += 10.0) {
    for (double ur = -85.0; ur <= 70.0; ur += 5.0) {
      data.q = make_data(model).q;
      data.q[model.coordinate_index("UH")] = uh * kDeg;
      data.q[model.coordinate_index("UR")] = ur * kDeg;
      evaluate(model, data);
      const std::string at = " at UH " + std::to_string(uh) + ", UR " + std::to_string(ur);
      for (const char* flexor : {"biceps_long", "biceps_short", "brachialis", "brachioradialis"})
        EXPECT_GT(arm(model, data, "UH", flexor), 0.0) << flexor << at;
      for (const char* extensor : {"triceps_long", "triceps_lateral", "triceps_medial", "anconeus"})
        EXPECT_LT(arm(model, data, "UH", extensor), 0.0) << extensor << at;
      EXPECT_GT(arm(model, data, "UR", "pronator_teres"), 0.0) << "pronator_teres pronates" << at;
      for (const char* supinator : {"supinator_proximal", "supinator_distal", "biceps_long", "biceps_short"})
        EXPECT_LT(arm(model, data, "UR", supinator), 0.0) << supinator << " supinates" << at;
    }
  }
  data.q = make_data(model).q;
  for (double abduction : {0.0, 30.0, 60.0}) {
    data.q[model.coordinate_index("GH.z")] = abduction * kDeg;
    evaluate(model, data);
    EXPECT_GT(arm(model, data, "GH.z", "deltoid_lateral"), 0.0) << "abduction " << abduction;
  }
  // The sternal pectoralis major and latissimus adduct over the whole abduction range; the
  // clavicular head only up to about 60 deg, where its moment arm changes sign.
  for (double abduction = 0.0; abduction <= 90.0; abduction += 15.0) {
    data.q[model.coordinate_index("GH.z")] = abduction * kDeg;
    evaluate(model, data);
    for (const char* adductor : {"pectoralis_major_lower_sternal", "latissimus_dorsi_upper", "latissimus_dorsi_middle",
                                 "latissimus_dorsi_lower"})
      EXPECT_LT(arm(model, data, "GH.z", adductor), 0.0) << adductor << " at abduction " << abduction;
    if (abduction <= 45.0) {
      EXPECT_LT(arm(model, data, "GH.z", "pectoralis_major_upper_clavicular"), 0.0) << "at abduction " << abduction;
    }
  }
  data.q = make_data(model).q;
  evaluate(model, data);
  Eigen::MatrixXd constrained(model.coordinates.size(), model.lines.size());
  ASSERT_EQ(compute_constrained_moment_arms(model, data, constrained), ScapulothoracicStatus::converged);
  const int scz = model.coordinate_index("SC.z");
  for (const char* elevator : {"trapezius_upper", "levator_scapulae"})
    EXPECT_GT(constrained(scz, model.line_index(elevator)), 0.0) << elevator << " elevates the girdle";
}

// One step of a walk along a user coordinate (AC held, as the exact moment arms hold it):
// lengths and moment arms about it before and after, and each line's state before.
struct CoordinateStep {
  int coordinate;
  double dq;  // rad
  const Eigen::VectorXd &l0, &r0, &l1, &r1;
  const std::vector<LineState>& before;
};

// How many steps of dq from data.q along coordinate c stay within the box and the
// humerothoracic limits (AC held, as the walk holds it), up to `steps`.
int allowed_steps(const Model& model, Data& probe, const Eigen::VectorXd& start, int c, double dq, int steps) {
  const Coordinate& co = model.coordinates[c];
  probe.q = start;
  for (int step = 0; step < steps; ++step) {
    probe.q[c] += dq;
    if (probe.q[c] < co.lower || probe.q[c] > co.upper) return step;
    forward_kinematics(model, probe);
    if (!within_humerothoracic_limits(model, probe)) return step;
  }
  return steps;
}

// From the posture in `data`, walks each user coordinate by up to `steps` steps of `step_deg`
// and calls on_step(const CoordinateStep&) after each. Every posture of the walk lies within the
// limits: it goes the way that stays within them longer (towards the farther box limit on a tie)
// and stops at the last allowed step.
template <class OnStep>
void walk_user_coordinates(const Model& model, Data& data, int steps, double step_deg, OnStep&& on_step) {
  const Eigen::VectorXd start = data.q;
  Data probe = make_data(model);
  probe.scapulothoracic = data.scapulothoracic;
  for (int c = 0; c < static_cast<int>(model.coordinates.size()); ++c) {
    const Coordinate& co = model.coordinates[c];
    if (co.driver != CoordinateDriver::user) continue;
    data.q = start;
    double dq = (data.q[c] + steps * step_deg * kDeg <= co.upper ? 1.0 : -1.0) * step_deg * kDeg;
    int allowed = allowed_steps(model, probe, start, c, dq, steps);
    if (allowed < steps) {
      const int other = allowed_steps(model, probe, start, c, -dq, steps);
      if (other > allowed) {
        allowed = other;
        dq = -dq;
      }
    }
    Eigen::VectorXd l0 = lengths_at(model, data);
    compute_moment_arms(model, data);
    Eigen::VectorXd r0 = data.moment_arms.row(c).transpose();
    std::vector<LineState> before = data.lines;
    for (int step = 0; step < allowed; ++step) {
      data.q[c] += dq;
      const Eigen::VectorXd l1 = lengths_at(model, data);
      compute_moment_arms(model, data);
      const Eigen::VectorXd r1 = data.moment_arms.row(c).transpose();
      on_step(CoordinateStep{c, dq, l0, r0, l1, r1, before});
      l0 = l1;
      r0 = r1;
      before = data.lines;
    }
  }
}

TEST(MomentArms, LengthsHaveNoJumps) {
  // Along small steps of each user coordinate (AC held, as the exact moment arms hold it) a
  // path's length must change by the integral of -r: the trapezoid rule is good to
  // |r'| dq² / 2 ≈ 0.1 mm at 1 deg where an arm changes by 10 mm/deg over a sphere's pole, so
  // a change 1 mm off it is a jump of the path (a side rule going the long way round, a touched
  // set with no continuous fixed point). Cylinder-end jumps (beyond_ends) are inherent to finite
  // cylinders (docs/wrapping.md) and are skipped. Every posture walked lies within the limits,
  // which keep the humerus out of the trunk.
  constexpr double kJump = 1e-3;  // m
  constexpr double kStepDeg = 1.0;
  constexpr int kSteps = 20;
  const Model model = load_default_model();
  Data data = make_data(model);
  std::mt19937 rng(31);
  int checked = 0;
  for (int k = 0; k < kPostures / 10; ++k) {
    if (!random_posture(model, data, rng)) continue;
    walk_user_coordinates(model, data, kSteps, kStepDeg, [&](const CoordinateStep& st) {
      for (int l = 0; l < static_cast<int>(model.lines.size()); ++l) {
        if (data.lines[l].status == LineStatus::beyond_ends) continue;
        const double predicted = -0.5 * (st.r0[l] + st.r1[l]) * st.dq;
        EXPECT_LT(std::abs(st.l1[l] - st.l0[l] - predicted), kJump)
            << model.lines[l].name << " jumps by " << (st.l1[l] - st.l0[l]) * 1e3 << " mm in " << kStepDeg << " deg of "
            << model.coordinates[st.coordinate].name;
        ++checked;
      }
    });
  }
  EXPECT_GT(checked, 1000);
}

// Why a path's length left the integral of its moment arm over one step (see LengthsHaveNoJumps).
enum class JumpCause { endpoint_inside, beyond_ends, over_rim, contacts_changed, none, count };
const char* to_string(JumpCause c) {
  switch (c) {
    case JumpCause::endpoint_inside: return "an end point inside an obstacle";
    case JumpCause::beyond_ends: return "a contact past a cylinder's end";
    case JumpCause::over_rim: return "a path over a cylinder's rim";
    case JumpCause::contacts_changed: return "the touched obstacles changed";
    default: return "none of these";
  }
}
JumpCause jump_cause(const Model& model, const LineState& before, const LineState& after) {
  for (const LineState* s : {&before, &after}) {
    if (s->status == LineStatus::endpoint_inside) return JumpCause::endpoint_inside;
    for (const ObstacleWrap& ow : s->obstacles)
      if (ow.result.status == WrapStatus::endpoint_inside) return JumpCause::endpoint_inside;
  }
  if (before.status == LineStatus::beyond_ends || after.status == LineStatus::beyond_ends) return JumpCause::beyond_ends;
  if (rim_contacts(model, before) + rim_contacts(model, after) > 0) return JumpCause::over_rim;
  if (!same_contacts(before, after)) return JumpCause::contacts_changed;
  return JumpCause::none;
}

TEST(MomentArms, JumpCensusOverTheWholeRange) {
  // LengthsHaveNoJumps without its skips: every posture the limits allow, every line, 1 deg steps
  // of each user coordinate. Each jump is counted by its cause; the table is the record of what
  // remains (docs/muscles.md, "Continuity").
  constexpr double kJump = 1e-3;  // m, as LengthsHaveNoJumps
  constexpr double kStepDeg = 1.0;
  constexpr int kSteps = 20;
#ifdef __SANITIZE_ADDRESS__
  constexpr int kCensusPostures = 40;
#else
  constexpr int kCensusPostures = 700;  // x 8 user coordinates x 20 steps: over 10^5 steps
#endif
  const Model model = load_default_model();
  Data data = make_data(model);
  std::mt19937 rng(47);
  long steps = 0, cylinder_wrapped = 0, cylinder_over_rim = 0, cylinder_past_end = 0, cylinder_beyond_ends = 0;
  std::vector<long> jumps(static_cast<int>(JumpCause::count), 0);
  std::vector<std::vector<int>> by_line(model.lines.size(), std::vector<int>(static_cast<int>(JumpCause::count), 0));
  std::vector<std::string> examples(static_cast<int>(JumpCause::count));
  int sampled = 0;
  for (int k = 0; sampled < kCensusPostures && k < 4 * kCensusPostures; ++k) {
    if (!random_posture(model, data, rng)) continue;
    ++sampled;
    walk_user_coordinates(model, data, kSteps, kStepDeg, [&](const CoordinateStep& st) {
      ++steps;
      for (int l = 0; l < static_cast<int>(model.lines.size()); ++l) {
        for (const ObstacleWrap& ow : data.lines[l].obstacles) {
          if (model.obstacles[ow.obstacle].shape != ObstacleShape::cylinder) continue;
          if (ow.result.status == WrapStatus::beyond_ends) ++cylinder_beyond_ends;
          else if (ow.result.wrapped()) ++cylinder_wrapped;
        }
        cylinder_over_rim += rim_contacts(model, data.lines[l]);
        for (const ObstacleWrap& ow : data.lines[l].obstacles) {
          const Obstacle& ob = model.obstacles[ow.obstacle];
          if (ob.shape == ObstacleShape::cylinder && ow.result.wrapped() &&
              std::max(std::abs(ow.result.entry.z()), std::abs(ow.result.exit.z())) > 0.5 * ob.length + 1e-9)
            ++cylinder_past_end;
        }
        const double predicted = -0.5 * (st.r0[l] + st.r1[l]) * st.dq;
        const double off = st.l1[l] - st.l0[l] - predicted;
        if (std::abs(off) < kJump) continue;
        const JumpCause cause = jump_cause(model, st.before[l], data.lines[l]);
        ++jumps[static_cast<int>(cause)];
        ++by_line[l][static_cast<int>(cause)];
        if (examples[static_cast<int>(cause)].empty()) {
          std::string at;
          for (int j = 0; j < static_cast<int>(model.coordinates.size()); ++j)
            if (model.coordinates[j].driver == CoordinateDriver::user)
              at += " " + model.coordinates[j].name + "=" + std::to_string(data.q[j] / kDeg);
          examples[static_cast<int>(cause)] = model.lines[l].name + " by " + std::to_string(off * 1e3) + " mm stepping " +
                                              model.coordinates[st.coordinate].name + " to" + at;
        }
      }
    });
  }
  std::printf("jump census: %ld coordinate steps x %zu lines at %d postures\n", steps, model.lines.size(), sampled);
  std::printf("cylinder contacts: %ld wrapped, %ld of them over a rim, %ld with the helix continued past an end; %ld beyond_ends\n",
              cylinder_wrapped, cylinder_over_rim, cylinder_past_end, cylinder_beyond_ends);
  for (int j = 0; j < static_cast<int>(JumpCause::count); ++j)
    std::printf("  %-36s %6ld  e.g. %s\n", to_string(static_cast<JumpCause>(j)), jumps[j], examples[j].c_str());
  for (int l = 0; l < static_cast<int>(model.lines.size()); ++l) {
    int total = 0;
    for (int v : by_line[l]) total += v;
    if (total == 0) continue;
    std::printf("  %-36s", model.lines[l].name.c_str());
    for (int v : by_line[l]) std::printf(" %5d", v);
    std::printf("\n");
  }
  // A walk stops where the humerothoracic limits end it both ways (measured: 98.4 % of the full
  // 8 x 20 steps per posture are taken).
  EXPECT_GE(steps, 9 * kCensusPostures * 8L * kSteps / 10);
  // Within the limits the humerus is clear of the trunk, and the only jumps left are at a finite
  // cylinder's ends (docs/wrapping.md, End rule). Measured at 700 postures: none past an end
  // (35 while a contact past an end was left straight), 4 with a path over a rim before or after
  // (pectoralis major sternal: between two stationary paths over its obstacle's lower rim).
  // The bounds are twice that rate.
  const double line_steps = static_cast<double>(steps) * model.lines.size();
  const double rate = line_steps / (110249.0 * 35);
  EXPECT_EQ(jumps[static_cast<int>(JumpCause::endpoint_inside)], 0);
  EXPECT_EQ(jumps[static_cast<int>(JumpCause::contacts_changed)], 0);
  EXPECT_EQ(jumps[static_cast<int>(JumpCause::none)], 0);
  EXPECT_LE(jumps[static_cast<int>(JumpCause::beyond_ends)], 2);
  EXPECT_LE(jumps[static_cast<int>(JumpCause::over_rim)], 2.0 * 4 * rate + 2);
}

TEST(MomentArms, ForearmMomentArmsAreContinuous) {
  // A wrap that flips side shows as a jump of several mm between neighbouring postures
  // (docs/muscles.md); a smooth path changes by r·θ'' ≲ 0.3 mm per degree here.
  constexpr double kMaxChangePerDegree = 0.5e-3;  // m
  const Model model = load_default_model();
  Data data = make_data(model);
  const int uh = model.coordinate_index("UH"), ur = model.coordinate_index("UR");
  for (double h = 0.0; h <= 140.0; h += 20.0) {
    Eigen::MatrixXd previous;
    for (double r = -85.0; r <= 70.0; r += 1.0) {
      data.q = make_data(model).q;
      data.q[uh] = h * kDeg;
      data.q[ur] = r * kDeg;
      evaluate(model, data);
      if (previous.size() != 0) {
        for (const char* name : {"pronator_teres", "biceps_long", "biceps_short", "supinator_proximal", "supinator_distal"}) {
          const int l = model.line_index(name);
          for (int c : {uh, ur})
            EXPECT_LT(std::abs(data.moment_arms(c, l) - previous(c, l)), kMaxChangePerDegree)
                << name << " about " << model.coordinates[c].name << " at UH " << h << ", UR " << r;
        }
      }
      previous = data.moment_arms;
    }
  }
}

}  // namespace
}  // namespace sinew
