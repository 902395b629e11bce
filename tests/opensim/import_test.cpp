// OpenSim models as sinew models: the four reference models load, every posture evaluates, the
// couplings hold, and the moment arms are -dL/dq (held, and with the coupled coordinates
// following) by finite differences. Skips where ../shared is absent.
#include <gtest/gtest.h>

#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <random>

#include "sinew/error.hpp"
#include "sinew/evaluate.hpp"
#include "sinew/kinematics/forward_kinematics.hpp"
#include "sinew/model/load_model.hpp"
#include "sinew/model_checks.hpp"
#include "sinew/model/osim_document.hpp"
#include "sinew/model/osim_import.hpp"
#include "sinew/muscles/moment_arms.hpp"
#include "sinew/wrapping/wrap_lines.hpp"
#include "support/run_cli.hpp"

namespace sinew {
namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;

std::string reference(const std::string& relative) { return std::string(SINEW_SHARED_DIR) + "/reference/" + relative; }

#define REQUIRE_REFERENCE(path)                                                               \
  if (!std::filesystem::exists(path)) GTEST_SKIP() << path << " is absent (the shared reference models)"

const char* kModels[] = {"arm26/arm26.osim", "mobl_arms/MOBL_ARMS_41.osim", "das3/das3_original.osim",
                         "das4/das4_v4.osim"};

// A posture with every user coordinate uniform in its range (the rest follow at evaluation).
void random_posture(const Model& model, Data& data, std::mt19937& rng) {
  for (std::size_t c = 0; c < model.coordinates.size(); ++c) {
    const Coordinate& co = model.coordinates[c];
    if (co.driver == CoordinateDriver::user) data.q[c] = std::uniform_real_distribution<double>(co.lower, co.upper)(rng);
  }
}

TEST(OsimImport, EveryReferenceModelLoadsWithTheFilesCounts) {
  for (const char* name : kModels) {
    const std::string path = reference(name);
    REQUIRE_REFERENCE(path);
    const OsimDocument doc = read_osim(path);
    const Model model = load_model(path);  // by the extension, as every command does
    SCOPED_TRACE(name);
    EXPECT_EQ(model.bodies.size(), doc.bodies.size());
    EXPECT_EQ(model.joints.size(), doc.joints.size());
    std::size_t coordinates = 0, muscles = 0, enforced = 0;
    for (const auto& j : doc.joints) coordinates += j.coordinates.size();
    for (const auto& m : doc.muscles) muscles += m.applies_force;
    for (const auto& k : doc.couplers) enforced += k.enforced;
    EXPECT_EQ(model.coordinates.size(), coordinates);
    EXPECT_EQ(model.lines.size(), muscles);
    EXPECT_EQ(model.couplers.size(), enforced);
    // Each muscle's line keeps its path points: origin, via points, insertion.
    for (std::size_t i = 0, l = 0; i < doc.muscles.size(); ++i) {
      if (!doc.muscles[i].applies_force) continue;
      int vias = 0;
      for (const PathElement& e : model.lines[l].path) vias += e.kind == PathElement::Kind::via;
      EXPECT_EQ(vias + 2, static_cast<int>(doc.muscles[i].path.size())) << doc.muscles[i].name;
      EXPECT_DOUBLE_EQ(model.max_force(static_cast<int>(l)), doc.muscles[i].max_isometric_force);
      ++l;
    }
    // Every ignored component is listed.
    EXPECT_GE(model.import_notes.size(), doc.ignored.size());
  }
}

// `check-model --list` names each wrap object's shape as the file gives it (WrapEllipsoid ->
// ellipsoid, ...), read here from the document.
TEST(OsimImport, CheckModelListsEachWrapObjectsShape) {
  for (const char* name : kModels) {
    const std::string path = reference(name);
    REQUIRE_REFERENCE(path);
    const OsimDocument doc = read_osim(path);
    const test::CliRun r = test::run_cli("check-model " + path + " --list");
    ASSERT_EQ(r.status, 0) << r.output;
    for (const osim::WrapObject& w : doc.wrap_objects) {
      if (!w.active) continue;  // an inactive one is ignored, with a note
      std::string shape = w.type.substr(4);  // WrapEllipsoid -> ellipsoid
      for (char& ch : shape) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
      const std::size_t at = r.output.find("\n  " + w.name + " ", r.output.find("wrap obstacles ("));
      ASSERT_NE(at, std::string::npos) << w.name << " is not listed in " << name;
      const std::string row = r.output.substr(at + 1, r.output.find('\n', at + 1) - at - 1);
      EXPECT_NE(row.find(" " + shape + " "), std::string::npos) << row;
    }
  }
}

// check-model's geometry checks take the path as it is at the default posture: moving points
// where their functions put them, conditional points only when on the path. MoBL-ARMS's
// latissimus and teres major have moving points whose fixed `position` is zero, which read as
// coincident points before. No reference model has an error.
TEST(OsimImport, GeometryChecksFindNoErrorsInTheReferenceModels) {
  for (const char* name : kModels) {
    const std::string path = reference(name);
    REQUIRE_REFERENCE(path);
    const Model model = load_model(path);
    Data data = make_data(model);
    evaluate(model, data);
    for (const ModelFinding& f : check_model_geometry(model, data))
      EXPECT_NE(f.severity, FindingSeverity::error) << name << ": " << f.field << ": " << f.message;
  }
}

// arm26's elbow: a pin about the ulna's axis through the elbow centre, in the file's own words
// (r_elbow location in the humerus, the child offset), checked through the placed bodies.
TEST(OsimImport, Arm26ElbowTurnsAboutTheFilesAxis) {
  const std::string path = reference("arm26/arm26.osim");
  REQUIRE_REFERENCE(path);
  const Model model = load_model(path);
  Data data = make_data(model);
  const int elbow = model.coordinate_index("r_elbow_flex");
  ASSERT_GE(elbow, 0);
  const int forearm = model.body_index("r_ulna_radius_hand");
  const Vec3 probe(0.01, -0.2, 0.02);
  data.q[elbow] = 30 * kDeg;
  evaluate_kinematics(model, data);
  const Vec3 a = data.world_T_body[forearm] * probe;
  const Twist motion = data.coordinate_motion[elbow];
  data.q[elbow] = 30 * kDeg + 1e-6;
  evaluate_kinematics(model, data);
  const Vec3 b = data.world_T_body[forearm] * probe;
  EXPECT_LT(((b - a) / 1e-6 - motion.velocity_at(a)).norm(), 1e-5);
  // The joint centre does not move as the elbow turns.
  const int joint = model.coordinates[elbow].joint;
  EXPECT_LT(motion.velocity_at(joint_centre(model, data, joint)).norm(), 1e-12);
}

// The coordinate motions are the true derivatives of the body placements on models whose joint
// axes are splines, translations and couplings of coordinates (MoBL-ARMS, DAS4).
TEST(OsimImport, CoordinateMotionsMatchFiniteDifferences) {
  for (const char* name : {"mobl_arms/MOBL_ARMS_41.osim", "das4/das4_v4.osim", "das3/das3_original.osim"}) {
    const std::string path = reference(name);
    REQUIRE_REFERENCE(path);
    Model model = load_model(path);
    for (Coordinate& c : model.coordinates) c.clamped = false;  // probes may step past a limit
    Data data = make_data(model);
    std::mt19937 rng(3);
    const Vec3 probe(0.02, -0.03, 0.01);
    double worst = 0.0;
    for (int trial = 0; trial < 20; ++trial) {
      random_posture(model, data, rng);
      evaluate_kinematics(model, data);
      const Eigen::VectorXd q = data.q;
      const std::vector<Twist> motion = data.coordinate_motion;
      const std::vector<Transform> placed = data.world_T_body;
      for (std::size_t c = 0; c < model.coordinates.size(); ++c) {
        const double h = 1e-7;
        data.q = q;
        data.q[c] += h;
        forward_kinematics(model, data);  // the coordinate alone, couplings not applied
        for (std::size_t b = 1; b < model.bodies.size(); ++b) {
          if (!is_distal(model, model.coordinates[c].joint, static_cast<int>(b))) continue;
          const Vec3 p = placed[b] * probe;
          const Vec3 moved = data.world_T_body[b] * probe;
          worst = std::max(worst, ((moved - p) / h - motion[c].velocity_at(p)).norm());
        }
      }
      data.q = q;
    }
    EXPECT_LT(worst, 2e-5) << name;  // forward differences, h = 1e-7: O(h) ≈ 1e-7 per unit curvature
  }
}

TEST(OsimImport, CouplingsHoldAtEveryEvaluation) {
  const std::string path = reference("mobl_arms/MOBL_ARMS_41.osim");
  REQUIRE_REFERENCE(path);
  const Model model = load_model(path);
  ASSERT_FALSE(model.couplers.empty());
  Data data = make_data(model);
  std::mt19937 rng(11);
  for (int trial = 0; trial < 200; ++trial) {
    random_posture(model, data, rng);
    for (std::size_t c = 0; c < model.coordinates.size(); ++c)  // whatever a caller left there
      if (model.coordinates[c].driver == CoordinateDriver::coupled) data.q[c] = 123.0;
    evaluate_kinematics(model, data);
    for (const CoordinateCoupler& k : model.couplers)
      EXPECT_DOUBLE_EQ(data.q[k.dependent], evaluate(model.functions[k.function], data.q[k.independent]));
  }
}

// Length of every line after moving coordinate c by h (the couplings following when `coupled`).
Eigen::VectorXd lengths_at(const Model& model, Data& data, const Eigen::VectorXd& q, int c, double h) {
  data.q = q;
  data.q[c] += h;
  evaluate(model, data);
  Eigen::VectorXd out(model.lines.size());
  for (std::size_t l = 0; l < model.lines.size(); ++l) out[l] = data.lines[l].length;
  return out;
}

// Moment arms = -dL/dq by central differences over arm26's two sweeps, each line, at 2.5°
// steps: the exact ones (others held) are what sinew reports.
TEST(OsimImport, Arm26MomentArmsAreMinusDLengthDq) {
  const std::string path = reference("arm26/arm26.osim");
  REQUIRE_REFERENCE(path);
  Model model = load_model(path);
  Data data = make_data(model);
  const double h = 1e-6;
  for (const char* swept : {"r_elbow_flex", "r_shoulder_elev"}) {
    const int c = model.coordinate_index(swept);
    const double from = std::string(swept) == "r_elbow_flex" ? 0.0 : -90.0;
    const double to = std::string(swept) == "r_elbow_flex" ? 130.0 : 180.0;
    double worst = 0.0;
    int compared = 0;
    for (double deg = from + 2.5; deg < to; deg += 2.5) {
      data.q = make_data(model).q;
      data.q[c] = deg * kDeg;
      evaluate(model, data);
      const Eigen::VectorXd q = data.q;
      const Eigen::MatrixXd arms = data.moment_arms;
      const Eigen::VectorXd plus = lengths_at(model, data, q, c, h), minus = lengths_at(model, data, q, c, -h);
      for (std::size_t l = 0; l < model.lines.size(); ++l) {
        const double fd = -(plus[l] - minus[l]) / (2 * h);
        worst = std::max(worst, std::abs(fd - arms(c, l)));
        ++compared;
      }
    }
    EXPECT_LT(worst, 1e-6) << swept << " over " << compared << " comparisons";
  }
}

// Over random postures of every model: no NaN, every line converged, and the moment arms (with
// the couplings following: OpenSim's definition) = -dL/dq_u along the coupled motion.
TEST(OsimImport, RandomPosturesEvaluateAndCoupledMomentArmsAreTotalDerivatives) {
  for (const char* name : kModels) {
    const std::string path = reference(name);
    REQUIRE_REFERENCE(path);
    const Model model = load_model(path);
    Data data = make_data(model);
    Eigen::MatrixXd coupled(model.coordinates.size(), model.lines.size());
    std::mt19937 rng(5);
    int not_converged = 0, nan = 0, fd_checked = 0;
    double worst = 0.0;
    constexpr int kPostures = 300;
    for (int trial = 0; trial < kPostures; ++trial) {
      random_posture(model, data, rng);
      evaluate(model, data);
      for (std::size_t l = 0; l < model.lines.size(); ++l) {
        not_converged += data.lines[l].status == LineStatus::not_converged;
        nan += !std::isfinite(data.lines[l].length) || !data.moment_arms.col(l).allFinite();
      }
      if (trial % 30 != 0) continue;
      compute_constrained_moment_arms(model, data, coupled);
      const Eigen::VectorXd q = data.q;
      for (std::size_t u = 0; u < model.coordinates.size(); ++u) {
        if (model.coordinates[u].driver != CoordinateDriver::user) continue;
        const double h = 1e-6;
        const Eigen::VectorXd plus = lengths_at(model, data, q, static_cast<int>(u), h);
        const Eigen::VectorXd minus = lengths_at(model, data, q, static_cast<int>(u), -h);
        for (std::size_t l = 0; l < model.lines.size(); ++l) {
          // A line left not_converged (counted above; here at the last probe) has no exact moment
          // arm to compare.
          if (data.lines[l].status == LineStatus::not_converged) continue;
          const double fd = -(plus[l] - minus[l]) / (2 * h);
          // Away from the ends of a coordinate's range, a conditional point's switch or a contact
          // change, where the one-sided lengths differ in kind.
          if (std::abs(fd - coupled(u, l)) > 1e-5 && std::abs(fd - coupled(u, l)) > 1e-3 * std::abs(fd)) {
            const double up = -(plus[l] - data.lines[l].length) / h;
            if (std::abs(up - fd) > 1e-4) continue;  // a kink between the two sides: not differentiable here
          }
          worst = std::max(worst, std::abs(fd - coupled(u, l)));
          ++fd_checked;
        }
      }
      data.q = q;
    }
    EXPECT_EQ(nan, 0) << name;
    EXPECT_LE(not_converged, static_cast<int>(model.lines.size()) * kPostures / 50) << name;  // counted below
    EXPECT_LT(worst, 1e-6) << name << " over " << fd_checked << " comparisons";
  }
}

// Distance outside an obstacle's solid (m, < 0 inside), written out here apart from the kernels.
// Cylinders are solid between their end planes only (sinew's and OpenSim's cylinders have no
// caps); the ellipsoid's is the normalised radius's excess times the smallest semi-axis (its
// sign exact, its size within the axis ratio of the distance).
double clearance(const PlacedObstacle& ob, const Vec3& world) {
  const Vec3 x = ob.world_T_obstacle.inverse() * world;
  switch (ob.shape) {
    case ObstacleShape::sphere: return x.norm() - ob.radius;
    case ObstacleShape::cylinder: return std::abs(x.z()) > 0.5 * ob.length ? INFINITY : x.head<2>().norm() - ob.radius;
    case ObstacleShape::ellipsoid: return (x.cwiseQuotient(ob.radii).norm() - 1.0) * ob.radii.minCoeff();
    case ObstacleShape::torus: return std::hypot(x.head<2>().norm() - ob.ring_radius, x.z()) - ob.radius;
  }
  return INFINITY;
}

double segment_clearance(const PlacedObstacle& ob, const Vec3& a, const Vec3& b) {
  double least = INFINITY;
  for (int k = 0; k <= 200; ++k) least = std::min(least, clearance(ob, a + (b - a) * (k / 200.0)));
  return least;
}

struct Census {
  long evaluations = 0, nan = 0, exceptions = 0, not_converged = 0, kernel_not_converged = 0, side_rules_relaxed = 0;
  long through_unreported = 0, through_reported = 0, surface_in_neighbour = 0;
  // Where not_converged comes from: per line, and per obstacle whose kernel returned it.
  std::map<std::string, long> line_not_converged, obstacle_not_converged;
};

// How deep line l's free segments go into the obstacles that act on them: each obstacle of a
// stretch between fixed points (origin, active via points, insertion) is checked on the
// segment it was wrapped between (the neighbouring touched obstacles' contacts, as the
// sub-path solver evaluates it); and how deep a touched obstacle's surface part goes into the
// stretch's other obstacles (overlapping obstacles, which one geodesic each cannot avoid).
void line_depths(const Model& model, const Data& data, int l, double& segment_depth, double& surface_depth) {
  const LineState& st = data.lines[l];
  std::vector<Vec3> fixed;
  for (const LineContact& c : st.contacts)
    if (c.kind != ContactKind::entry && c.kind != ContactKind::exit) fixed.push_back(c.point);
  segment_depth = surface_depth = 0.0;
  std::vector<int> members;
  std::size_t stretch = 0;
  auto check = [&]() {
    const Vec3 start = fixed[stretch], end = fixed[stretch + 1];
    for (std::size_t a = 0; a < members.size(); ++a) {
      const ObstacleWrap& ow = st.obstacles[members[a]];
      Vec3 before = start, after = end;
      for (std::size_t b = 0; b < a; ++b)
        if (const ObstacleWrap& w = st.obstacles[members[b]]; w.result.wrapped()) before = w.placed.world_T_obstacle * w.result.exit;
      for (std::size_t b = members.size(); b-- > a + 1;)
        if (const ObstacleWrap& w = st.obstacles[members[b]]; w.result.wrapped()) after = w.placed.world_T_obstacle * w.result.entry;
      const Transform& T = ow.placed.world_T_obstacle;
      const double d = ow.result.wrapped() ? std::min(segment_clearance(ow.placed, before, T * ow.result.entry),
                                                      segment_clearance(ow.placed, T * ow.result.exit, after))
                                           : segment_clearance(ow.placed, before, after);
      segment_depth = std::min(segment_depth, d);
      if (!ow.result.wrapped()) continue;
      std::vector<Vec3> surface;
      sample_wrap(ow.placed, ow.result, 64, surface);
      for (std::size_t b = 0; b < members.size(); ++b)
        if (b != a)
          for (const Vec3& p : surface) surface_depth = std::min(surface_depth, clearance(st.obstacles[members[b]].placed, T * p));
    }
    members.clear();
    ++stretch;
  };
  int element = 0;
  for (const PathElement& e : model.lines[l].path) {
    if (e.kind == PathElement::Kind::obstacle) {
      members.push_back(element++);
      continue;
    }
    const PathPoint& v = e.via;
    if (v.active_coordinate < 0 || (data.q[v.active_coordinate] >= v.active_lower && data.q[v.active_coordinate] <= v.active_upper))
      check();
  }
  check();
}

Census census(const Model& model, int postures) {
  Census c;
  Data data = make_data(model);
  std::mt19937 rng(7);
  // Deeper than this into a solid counts as through it: far above the kernels' tangency
  // (1e-10) and the sub-path tolerance (kTangentTolerance), far below anatomy.
  constexpr double kThrough = 1e-6;  // m
  for (int trial = 0; trial < postures; ++trial) {
    random_posture(model, data, rng);
    try {
      evaluate(model, data);
    } catch (const std::exception&) {
      ++c.exceptions;
      continue;
    }
    for (std::size_t l = 0; l < model.lines.size(); ++l) {
      const LineState& st = data.lines[l];
      ++c.evaluations;
      c.nan += !std::isfinite(st.length) || !data.moment_arms.col(l).allFinite();
      c.not_converged += st.status == LineStatus::not_converged;
      c.side_rules_relaxed += st.status == LineStatus::side_rules_relaxed;
      if (st.status == LineStatus::not_converged) ++c.line_not_converged[model.lines[l].name];
      for (const ObstacleWrap& ow : st.obstacles)
        if (ow.result.status == WrapStatus::not_converged) {
          ++c.kernel_not_converged;
          ++c.obstacle_not_converged[model.obstacles[ow.obstacle].name];
        }
      double segment_depth, surface_depth;
      line_depths(model, data, static_cast<int>(l), segment_depth, surface_depth);
      // A line whose status says so (beyond a cylinder's end, an end point inside an obstacle,
      // not converged) may cut an obstacle; any other may not (side_rules_relaxed passes some
      // obstacle on its wrong side, outside it).
      const bool reported = st.status != LineStatus::ok && st.status != LineStatus::degenerate &&
                            st.status != LineStatus::side_rules_relaxed;
      if (segment_depth < -kThrough) ++(reported ? c.through_reported : c.through_unreported);
      c.surface_in_neighbour += surface_depth < -kThrough;
    }
  }
  return c;
}

// Every line over random postures of every model (couplings applied by the evaluation): no
// exception, no NaN, no free segment through an obstacle unless the line's status reports it,
// and not_converged bounded at its measured rate. SINEW_OSIM_CENSUS_POSTURES sets the count
// (the figures in docs/opensim.md are from 10 000).
TEST(OsimImport, RandomPosturesCensus) {
  const char* env = std::getenv("SINEW_OSIM_CENSUS_POSTURES");
#ifdef __SANITIZE_ADDRESS__
  constexpr int kDefaultPostures = 50;  // ASan+UBSan is ~10x slower
#else
  constexpr int kDefaultPostures = 500;
#endif
  const int postures = env ? std::max(1, std::atoi(env)) : kDefaultPostures;
  for (const char* name : kModels) {
    const std::string path = reference(name);
    REQUIRE_REFERENCE(path);
    const Model model = load_model(path);
    const Census c = census(model, postures);
    std::printf("%s: %d postures, %ld line evaluations: %ld NaN, %ld exceptions, %ld not_converged (%ld obstacle "
                "kernels), %ld side_rules_relaxed, %ld through an obstacle unreported, %ld reported, %ld surface "
                "parts inside a neighbouring obstacle\n",
                name, postures, c.evaluations, c.nan, c.exceptions, c.not_converged, c.kernel_not_converged,
                c.side_rules_relaxed, c.through_unreported, c.through_reported, c.surface_in_neighbour);
    for (const auto& [what, counts] : {std::pair{"lines", &c.line_not_converged}, std::pair{"obstacle kernels", &c.obstacle_not_converged}}) {
      if (counts->empty()) continue;
      std::printf("  not_converged by %s:", what);
      for (const auto& [n, count] : *counts) std::printf(" %s %ld", n.c_str(), count);
      std::printf("\n");
    }
    EXPECT_EQ(c.exceptions, 0) << name;
    EXPECT_EQ(c.nan, 0) << name;
    EXPECT_EQ(c.through_unreported, 0) << name;
    // Measured rates over 10 000 postures (docs/opensim.md), bounded here with a quarter more.
    const std::string model_name = name;
    const double rate = model_name == "mobl_arms/MOBL_ARMS_41.osim" ? 0.00078
                        : model_name == "das4/das4_v4.osim"         ? 0.00061
                        : model_name == "das3/das3_original.osim"   ? 2e-6
                                                                    : 0.0;
    // (plus four standard deviations of a Poisson count, for the smaller sanitizer sample)
    const double expected = rate * c.evaluations;
    EXPECT_LE(c.not_converged, static_cast<long>(1.25 * expected + 4.0 * std::sqrt(expected))) << name;
  }
}

// WrapEllipsoid and WrapTorus become obstacles with the file's sizes: dimensions are the
// semi-axes; outer_radius the tube's centre circle, inner_radius the tube (WrapTorus::wrapLine);
// quadrants ±x/±y/±z of an ellipsoid and ±x/±y of a torus are sides in the wrap object's frame.
TEST(OsimImport, EllipsoidsAndToriBecomeObstacles) {
  for (const char* name : kModels) {
    const std::string path = reference(name);
    REQUIRE_REFERENCE(path);
    const OsimDocument doc = read_osim(path);
    const Model model = load_model(path);
    int smooth = 0;
    for (const osim::WrapObject& w : doc.wrap_objects) {
      if (w.shape != osim::WrapShape::ellipsoid && w.shape != osim::WrapShape::torus) continue;
      int index = -1;
      for (std::size_t k = 0; k < model.obstacles.size(); ++k)
        if (model.obstacles[k].name == w.name) index = static_cast<int>(k);
      if (!w.active) {
        EXPECT_LT(index, 0) << w.name;
        continue;
      }
      ASSERT_GE(index, 0) << name << " " << w.name;
      const Obstacle& o = model.obstacles[index];
      ++smooth;
      Vec3 side = Vec3::Zero();
      switch (w.quadrant) {
        case osim::Quadrant::positive_x: side = Vec3::UnitX(); break;
        case osim::Quadrant::negative_x: side = -Vec3::UnitX(); break;
        case osim::Quadrant::positive_y: side = Vec3::UnitY(); break;
        case osim::Quadrant::negative_y: side = -Vec3::UnitY(); break;
        case osim::Quadrant::positive_z: side = Vec3::UnitZ(); break;
        case osim::Quadrant::negative_z: side = -Vec3::UnitZ(); break;
        case osim::Quadrant::all: break;
      }
      if (w.shape == osim::WrapShape::ellipsoid) {
        EXPECT_EQ(o.shape, ObstacleShape::ellipsoid) << w.name;
        EXPECT_EQ(o.radii, w.dimensions) << w.name;
        EXPECT_EQ(o.side, side) << w.name;
      } else {
        EXPECT_EQ(o.shape, ObstacleShape::torus) << w.name;
        EXPECT_EQ(o.ring_radius, w.outer_radius) << w.name;
        EXPECT_EQ(o.radius, w.inner_radius) << w.name;
        EXPECT_EQ(o.side, side.z() == 0.0 ? side : Vec3::Zero()) << w.name;
      }
    }
    EXPECT_GT(smooth, 0) << name;  // every reference model has at least one ellipsoid
    for (const std::string& note : model.import_notes) EXPECT_EQ(note.find("not supported"), std::string::npos) << note;
  }
}

TEST(OsimImport, TorusWithoutAHoleIsRefused) {
  const char* text = R"(<?xml version="1.0" encoding="UTF-8" ?>
<OpenSimDocument Version="40000">
  <Model name="ring">
    <Ground name="ground"/>
    <BodySet><objects><Body name="arm"><mass>1</mass>
      <WrapObjectSet><objects>
        <WrapTorus name="ring">
          <inner_radius>0.02</inner_radius>
          <outer_radius>0.015</outer_radius>
        </WrapTorus>
      </objects></WrapObjectSet>
    </Body></objects></BodySet>
  </Model>
</OpenSimDocument>
)";
  try {
    (void)parse_osim(text, "ring.osim");
    FAIL() << "outer_radius <= inner_radius must be refused";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("ring.osim:9"), std::string::npos) << e.what();  // the outer_radius line
    EXPECT_NE(std::string(e.what()).find("outer_radius"), std::string::npos) << e.what();
  }
}

TEST(OsimImport, UnsupportedOrBrokenPiecesAreNamedWithTheirLine) {
  const char* two_wraps_text = R"(<?xml version="1.0" encoding="UTF-8" ?>
<OpenSimDocument Version="40000">
  <Model name="cycle">
    <Ground name="ground"/>
    <ConstraintSet>
      <objects>
        <CoordinateCouplerConstraint name="a_from_b">
          <coupled_coordinates_function><LinearFunction><coefficients>1 0</coefficients></LinearFunction></coupled_coordinates_function>
          <independent_coordinate_names>b</independent_coordinate_names>
          <dependent_coordinate_name>a</dependent_coordinate_name>
        </CoordinateCouplerConstraint>
        <CoordinateCouplerConstraint name="b_from_a">
          <coupled_coordinates_function><LinearFunction><coefficients>1 0</coefficients></LinearFunction></coupled_coordinates_function>
          <independent_coordinate_names>a</independent_coordinate_names>
          <dependent_coordinate_name>b</dependent_coordinate_name>
        </CoordinateCouplerConstraint>
      </objects>
    </ConstraintSet>
    <BodySet><objects><Body name="arm"><mass>1</mass></Body></objects></BodySet>
    <JointSet><objects>
      <CustomJoint name="j">
        <socket_parent_frame>/ground</socket_parent_frame>
        <socket_child_frame>/bodyset/arm</socket_child_frame>
        <coordinates>
          <Coordinate name="a"><range>-1 1</range></Coordinate>
          <Coordinate name="b"><range>-1 1</range></Coordinate>
        </coordinates>
        <SpatialTransform>
          <TransformAxis name="rotation1"><coordinates>a</coordinates><axis>0 0 1</axis><LinearFunction><coefficients>1 0</coefficients></LinearFunction></TransformAxis>
          <TransformAxis name="rotation2"><coordinates>b</coordinates><axis>0 1 0</axis><LinearFunction><coefficients>1 0</coefficients></LinearFunction></TransformAxis>
          <TransformAxis name="rotation3"><axis>1 0 0</axis><Constant><value>0</value></Constant></TransformAxis>
          <TransformAxis name="translation1"><axis>1 0 0</axis><Constant><value>0</value></Constant></TransformAxis>
          <TransformAxis name="translation2"><axis>0 1 0</axis><Constant><value>0</value></Constant></TransformAxis>
          <TransformAxis name="translation3"><axis>0 0 1</axis><Constant><value>0</value></Constant></TransformAxis>
        </SpatialTransform>
      </CustomJoint>
    </objects></JointSet>
  </Model>
</OpenSimDocument>
)";
  try {
    (void)model_from_osim(parse_osim(two_wraps_text, "cycle.osim"));
    FAIL() << "a cycle of couplings must be refused";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("cycle.osim:7"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("cycle"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace sinew
