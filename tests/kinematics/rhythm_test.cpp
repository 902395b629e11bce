// The scapulohumeral rhythm (de Groot & Brand 2001; kinematics/rhythm.hpp): the DSEM Euler
// conventions against matrices written out here, round trips, the model's rest reproduced, the
// scapula's lateral rotation against the regression over sweeps of elevation, and the solve's
// sensitivity against finite differences.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "sinew/evaluate.hpp"
#include "sinew/kinematics/humerothoracic.hpp"
#include "sinew/kinematics/rhythm.hpp"
#include "sinew/kinematics/scapulothoracic.hpp"
#include "sinew/model/load_model.hpp"
#include "sinew/muscles/moment_arms.hpp"

namespace sinew {
namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;

// DAS3's roty, rotz, rotx (estimate_shoulder_angles.m), written out element by element.
Mat3 das3_roty(double t) {
  Mat3 r = Mat3::Zero();
  r(0, 0) = std::cos(t), r(0, 2) = std::sin(t), r(1, 1) = 1, r(2, 0) = -std::sin(t), r(2, 2) = std::cos(t);
  return r;
}
Mat3 das3_rotz(double t) {
  Mat3 r = Mat3::Zero();
  r(0, 0) = std::cos(t), r(0, 1) = -std::sin(t), r(1, 0) = std::sin(t), r(1, 1) = std::cos(t), r(2, 2) = 1;
  return r;
}
Mat3 das3_rotx(double t) {
  Mat3 r = Mat3::Zero();
  r(0, 0) = 1, r(1, 1) = std::cos(t), r(1, 2) = -std::sin(t), r(2, 1) = std::sin(t), r(2, 2) = std::cos(t);
  return r;
}

TEST(Rhythm, YzxAnglesRoundTripAndMatchDas3Matrices) {
  // The DSEM rest angles (DAS3 estimate_shoulder_angles.m: C0 clavicle, S0 scapula, Y-Z-X, deg).
  const Vec3 rests[] = {Vec3(-28.573324, 11.679804, 7.4820950), Vec3(32.047376, 10.669100, -10.320259)};
  for (const Vec3& rest : rests) {
    const Vec3 a = rest * kDeg;
    const Mat3 r = das3_roty(a[0]) * das3_rotz(a[1]) * das3_rotx(a[2]);
    EXPECT_TRUE(rotation_yzx(a).isApprox(r, 1e-15));
    EXPECT_TRUE(angles_yzx(r).isApprox(a, 1e-13)) << angles_yzx(r).transpose() / kDeg;
  }
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int k = 0; k < 1000; ++k) {
    const Vec3 a(u(rng) * 179 * kDeg, u(rng) * 89 * kDeg, u(rng) * 179 * kDeg);
    EXPECT_TRUE(angles_yzx(rotation_yzx(a)).isApprox(a, 1e-10));
    // and the model's own z-y-x joint angles of that rotation compose back to it
    const Mat3 r = rotation_yzx(a);
    const double phi = std::asin(-r(2, 0)), theta = std::atan2(r(1, 0), r(0, 0)), psi = std::atan2(r(2, 1), r(2, 2));
    EXPECT_TRUE(euler_zyx(theta, phi, psi).isApprox(r, 1e-12));
  }
}

TEST(Rhythm, ThoracohumeralAnglesRoundTrip) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int k = 0; k < 1000; ++k) {
    const double hy = u(rng) * 179 * kDeg, hz = (90 + u(rng) * 89) * kDeg, hyy = u(rng) * 179 * kDeg;
    const Mat3 r = das3_roty(hy) * das3_rotz(hz) * das3_roty(hyy);  // Y-Z-Y, DAS3's ThortoHum
    const HumerusAngles h = humerus_angles(r.col(1));
    EXPECT_NEAR(h.elevation, hz, 1e-12);
    EXPECT_NEAR(h.plane, hy, 1e-10);
  }
  // Signs: abduction in the frontal plane has Hy = 0, forward flexion Hy = +90 deg.
  const Vec3 abducted = das3_rotz(90 * kDeg).col(1), flexed = (Mat3(Eigen::AngleAxisd(90 * kDeg, Vec3::UnitX()))).col(1);
  EXPECT_NEAR(humerus_angles(abducted).plane, 0.0, 1e-12);  // shaft (-y) lateral
  EXPECT_NEAR(humerus_angles(flexed).plane, 90 * kDeg, 1e-12);  // shaft forward (-z)
  EXPECT_NEAR(humerus_angles(flexed).elevation, 90 * kDeg, 1e-12);
}

// The default model with the regression form of the rhythm (models/default_arm.yaml gives it;
// the offset is the model's lateral rotation at its default posture).
Model regression_model() {
  Model model = load_default_model();
  model.scapulothoracic.rhythm = ScapularRhythm{};
  model.scapulothoracic.rhythm.regression = true;
  model.scapulothoracic.rhythm.offset = 30.8686254 * kDeg;
  model.scapulothoracic.rhythm.elevation = 0.396;  // de Groot & Brand 2001
  model.scapulothoracic.rhythm.plane = -0.079;
  return model;
}

// The scapula's DSEM angles and the humerus's, thorax frame, at the solved posture.
struct GirdleAngles {
  Vec3 scapula, clavicle;
  HumerusAngles humerus;
};
GirdleAngles girdle_angles(const Model& model, const Data& data) {
  const Mat3 t = data.world_T_body[model.scapulothoracic.thorax.body].rotation.transpose();
  return {angles_yzx(t * data.world_T_body[model.scapulothoracic.scapula].rotation),
          angles_yzx(t * data.world_T_body[model.body_index("clavicle")].rotation),
          humerus_angles(t * data.world_T_body[model.scapulothoracic.humerus].rotation.col(1))};
}

TEST(Rhythm, DefaultPostureReproducesTheModelsRest) {
  const Model model = regression_model();
  Data data = make_data(model);
  evaluate_kinematics(model, data);
  ASSERT_EQ(data.scapulothoracic.status, ScapulothoracicStatus::converged);
  const int ac = model.joints[model.scapulothoracic.joint].first_coordinate;
  for (int k = 0; k < 3; ++k)
    EXPECT_NEAR(data.q[ac + k], model.coordinates[ac + k].default_value, 1e-8) << model.coordinates[ac + k].name;
  const GirdleAngles g = girdle_angles(model, data);
  EXPECT_LT(g.humerus.elevation, 1e-5);  // the GH reference rotation is given to 9 digits
  EXPECT_NEAR(g.scapula[1], model.scapulothoracic.rhythm.offset, 1e-9);
  // The offset is the fixed form's rest: the default AC angles' scapula, written out here.
  const Mat3 clavicle = euler_zyx(5.99071438 * kDeg, -33.34176643 * kDeg, 29.61326795 * kDeg);
  const Mat3 scapula = clavicle * euler_zyx(0.65460403 * kDeg, 58.78164878 * kDeg, -9.72818379 * kDeg);
  EXPECT_NEAR(std::asin(scapula(1, 0)), 30.8686254 * kDeg, 1e-9);
}

// The scapula's lateral rotation follows 0.396 deg per degree of thoracohumeral elevation (and
// -0.079 per degree of plane, past the fade-in), recomputed here from the placed bones, over
// sweeps of GH abduction and flexion with the clavicle at its default. Prints the table
// docs/validation.md quotes, with the AC angles this takes.
TEST(Rhythm, LateralRotationFollowsTheRegressionOverElevationSweeps) {
  const Model model = regression_model();
  Data data = make_data(model);
  evaluate_kinematics(model, data);
  const GirdleAngles rest = girdle_angles(model, data);
  const int ghz = model.coordinate_index("GH.z"), ghx = model.coordinate_index("GH.x");
  const int ac = model.joints[model.scapulothoracic.joint].first_coordinate;
  std::printf("sweep       Hz      Hy' |  Sz model  Sz regr |  dSy model  dSy regr |  dSx model  dSx regr | dCy regr dCz regr |  AC.z  AC.y  AC.x\n");
  int rows = 0;
  for (int sweep = 0; sweep < 2; ++sweep) {
    const int c = sweep == 0 ? ghz : ghx;
    for (double a = 0.0; a <= 50.0 + 1e-9; a += 10.0) {
      data.q = make_data(model).q;
      data.q[c] = a * kDeg;
      evaluate_kinematics(model, data);
      ASSERT_EQ(data.scapulothoracic.status, ScapulothoracicStatus::converged) << (sweep ? "GH.x " : "GH.z ") << a;
      const GirdleAngles g = girdle_angles(model, data);
      const double hz = g.humerus.elevation / kDeg, hy = g.humerus.plane / kDeg;
      // The regression, written out here (deg): Hz rounded over its first degree, the plane term
      // faded in by smoothstep over 20 deg and counted from -90 to 270 deg.
      const double hz_rounded = hz >= 1.0 ? hz - 0.5 : 0.5 * hz * hz;
      const double t = std::min(1.0, hz / 20.0), w = t * t * (3 - 2 * t);
      const double hy_eff = w * (hy >= -90 ? hy : 180 - 3 * (hy + 180));
      const double sz_regression = 30.8686254 + 0.396 * hz_rounded - 0.079 * hy_eff;
      EXPECT_NEAR(g.scapula[1] / kDeg, sz_regression, 1e-8) << (sweep ? "GH.x " : "GH.z ") << a;
      // Not imposed (the contact and SC set them): the regression's scapular protraction and
      // tilt, and its clavicle, as changes from rest.
      std::printf("%s %5.0f  %6.1f  %6.1f  |  %7.2f  %7.2f |  %8.2f  %8.2f |  %8.2f  %8.2f | %8.2f %8.2f | %5.1f %5.1f %5.1f\n",
                  sweep ? "GH.x" : "GH.z", a, hz, hy_eff, g.scapula[1] / kDeg, sz_regression,
                  (g.scapula[0] - rest.scapula[0]) / kDeg, 0.140 * hy_eff - 0.049 * hz,
                  (g.scapula[2] - rest.scapula[2]) / kDeg, -0.028 * hy_eff + 0.184 * hz, 0.120 * hy_eff - 0.242 * hz,
                  -0.046 * hy_eff + 0.123 * hz, data.q[ac] / kDeg, data.q[ac + 1] / kDeg, data.q[ac + 2] / kDeg);
      ++rows;
    }
  }
  EXPECT_EQ(rows, 12);
  // The rhythm turns the scapula upward as the arm rises: at GH.z = 50 the thoracohumeral
  // elevation exceeds the glenohumeral by the scapula's share.
  data.q = make_data(model).q;
  data.q[ghz] = 50 * kDeg;
  evaluate_kinematics(model, data);
  const GirdleAngles up = girdle_angles(model, data);
  EXPECT_GT(up.scapula[1] - rest.scapula[1], 20 * kDeg);
  EXPECT_GT(up.humerus.elevation, 65 * kDeg);
}

TEST(Rhythm, FixedFormStillHoldsAcZ) {
  Model model = load_default_model();
  model.scapulothoracic.rhythm = ScapularRhythm{};
  model.scapulothoracic.rhythm.offset = 5 * kDeg;
  Data data = make_data(model);
  data.q[model.coordinate_index("GH.z")] = 60 * kDeg;
  evaluate_kinematics(model, data);
  ASSERT_EQ(data.scapulothoracic.status, ScapulothoracicStatus::converged);
  EXPECT_NEAR(data.q[model.coordinate_index("AC.z")], 5 * kDeg, 1e-14);
}

// ∂(AC angles)/∂q_u through the rhythm and the contact, against central differences of the
// solved AC angles, over random postures (those with a contact pose).
TEST(Rhythm, SensitivityMatchesFiniteDifferencesOfTheSolve) {
  const Model model = regression_model();
  Data data = make_data(model), probe = make_data(model);
  const int nq = static_cast<int>(model.coordinates.size());
  const int ac = model.joints[model.scapulothoracic.joint].first_coordinate;
  Eigen::MatrixXd s(3, nq);
  std::mt19937 rng(11);
  constexpr double h = 1e-6;
  int checked = 0;
  for (int k = 0; k < 200; ++k) {
    for (int c = 0; c < nq; ++c) {
      const Coordinate& co = model.coordinates[c];
      if (co.driver == CoordinateDriver::user) data.q[c] = std::uniform_real_distribution<double>(co.lower, co.upper)(rng);
    }
    evaluate_kinematics(model, data);
    if (data.scapulothoracic.status != ScapulothoracicStatus::converged) continue;
    ASSERT_EQ(scapulothoracic_sensitivity(model, data, s), ScapulothoracicStatus::converged);
    for (int c = 0; c < nq; ++c) {
      if (model.coordinates[c].driver != CoordinateDriver::user) continue;
      Eigen::Vector3d q[2];
      bool ok = true;
      for (int side = 0; side < 2; ++side) {
        probe.q = data.q;
        probe.scapulothoracic = data.scapulothoracic;
        probe.q[c] += side == 0 ? h : -h;
        evaluate_kinematics(model, probe);
        ok = ok && probe.scapulothoracic.status == ScapulothoracicStatus::converged;
        q[side] = probe.q.segment<3>(ac);
      }
      if (!ok) continue;
      const Eigen::Vector3d fd = (q[0] - q[1]) / (2 * h);
      EXPECT_LT((s.col(c) - fd).cwiseAbs().maxCoeff(), 1e-5 * std::max(1.0, fd.cwiseAbs().maxCoeff()))
          << model.coordinates[c].name << " at posture " << k << ": " << s.col(c).transpose() << " vs " << fd.transpose();
      ++checked;
    }
  }
  EXPECT_GT(checked, 500);
}

// The rhythm that drives the clavicle too, as `--rhythm` sets it (default_regression_rhythm).
Model clavicle_model() {
  Model model = load_default_model();
  set_scapular_rhythm(model, default_regression_rhythm(model));
  return model;
}

// The model's rest, written out: the default SC and AC angles' clavicle and scapula on the
// thorax, DSEM Y-Z-X (models/default_arm.yaml; SC and AC are z-y-x, their reference frames
// parallel to the thorax's at rest).
struct Rest {
  Vec3 clavicle, scapula;
};
Rest written_out_rest() {
  const Mat3 clavicle = euler_zyx(5.99071438 * kDeg, -33.34176643 * kDeg, 29.61326795 * kDeg);
  const Mat3 scapula = clavicle * euler_zyx(0.65460403 * kDeg, 58.78164878 * kDeg, -9.72818379 * kDeg);
  return {angles_yzx(clavicle), angles_yzx(scapula)};
}

// de Groot & Brand 2001 as changes from the rest, deg, with Hz rounded over its first degree and
// the plane term faded in over 20 deg and counted from -90 to 270 deg (kinematics/rhythm.hpp).
struct Regression {
  double cy, cz, sy, sz, sx;
};
Regression regression_deg(const Rest& rest, double hz, double hy) {
  const double hz_r = hz >= 1.0 ? hz - 0.5 : 0.5 * hz * hz;
  const double t = std::min(1.0, hz / 20.0), w = t * t * (3 - 2 * t);
  const double p = w * (hy >= -90 ? hy : 180 - 3 * (hy + 180));
  return {rest.clavicle[0] / kDeg + 0.120 * p - 0.242 * hz_r, rest.clavicle[1] / kDeg - 0.046 * p + 0.123 * hz_r,
          rest.scapula[0] / kDeg + 0.140 * p - 0.049 * hz_r, rest.scapula[1] / kDeg - 0.079 * p + 0.396 * hz_r,
          rest.scapula[2] / kDeg - 0.028 * p + 0.184 * hz_r};
}

TEST(ClavicleRhythm, SignsOfTheClavicleAnglesByRotationMatrices) {
  // The SC joint is z-y-x in the thorax frame; de Groot & Brand's clavicle angles are Y-Z-X. Both
  // leave the clavicle's x axis (its long axis, lateral) independent of the last, axial angle:
  // Ry(Cy) Rz(Cz) e_x = (cos Cy cos Cz, sin Cz, -sin Cy cos Cz), Rz(z) Ry(y) e_x = (cos z cos y,
  // sin z cos y, -sin y). So SC.x and Cx are both the axial rotation, and SC.y, SC.z set the same
  // long axis as Cy, Cz: sin(SC.y) = sin Cy cos Cz, tan(SC.z) = tan Cz / cos Cy.
  const Rest rest = written_out_rest();
  const Mat3 clavicle = euler_zyx(5.99071438 * kDeg, -33.34176643 * kDeg, 29.61326795 * kDeg);
  const double cy = rest.clavicle[0], cz = rest.clavicle[1];
  EXPECT_NEAR(std::sin(-33.34176643 * kDeg), std::sin(cy) * std::cos(cz), 1e-12);
  EXPECT_NEAR(std::tan(5.99071438 * kDeg), std::tan(cz) / std::cos(cy), 1e-12);
  for (double axial : {-40.0, 0.0, 60.0}) {  // the long axis does not depend on the axial angles
    EXPECT_TRUE((euler_zyx(5.99071438 * kDeg, -33.34176643 * kDeg, axial * kDeg).col(0)).isApprox(clavicle.col(0), 1e-14));
    EXPECT_TRUE(rotation_yzx(Vec3(cy, cz, axial * kDeg)).col(0).isApprox(clavicle.col(0), 1e-14));
  }
  std::printf("model rest, DSEM Y-Z-X, deg: clavicle %.2f %.2f %.2f, scapula %.2f %.2f %.2f\n", rest.clavicle[0] / kDeg,
              rest.clavicle[1] / kDeg, rest.clavicle[2] / kDeg, rest.scapula[0] / kDeg, rest.scapula[1] / kDeg,
              rest.scapula[2] / kDeg);
  // Protraction (+Cy) turns the lateral end forward (-z), elevation (+Cz) up (+y).
  EXPECT_LT(rotation_yzx(Vec3(0.3, 0, 0)).col(0).z(), 0.0);
  EXPECT_GT(rotation_yzx(Vec3(0, 0.3, 0)).col(0).y(), 0.0);
}

TEST(ClavicleRhythm, DefaultPostureIsTheRest) {
  const Model model = clavicle_model();
  for (const char* name : {"SC.z", "SC.y", "SC.x", "AC.z", "AC.y", "AC.x"})
    EXPECT_EQ(model.coordinates[model.coordinate_index(name)].driver, CoordinateDriver::scapulothoracic) << name;
  Data data = make_data(model);
  for (int c = 0; c < static_cast<int>(model.coordinates.size()); ++c) data.q[c] += 0.05;  // away from the rest
  for (const char* name : {"GH.z", "GH.y", "GH.x", "UH", "UR"}) data.q[model.coordinate_index(name)] = 0.0;
  evaluate_kinematics(model, data);
  ASSERT_EQ(data.scapulothoracic.status, ScapulothoracicStatus::converged);
  for (const char* name : {"SC.z", "SC.y", "SC.x", "AC.z", "AC.y", "AC.x"}) {
    const int c = model.coordinate_index(name);
    EXPECT_NEAR(data.q[c], model.coordinates[c].default_value, 1e-7) << name;
  }
}

// The solved clavicle and scapula over sweeps of GH elevation in several planes against the
// regression evaluated here: the clavicle's protraction and elevation and the scapula's lateral
// rotation are imposed (to 1e-8 deg); its protraction and tilt come from the contact and are
// printed beside the regression's. Prints the table docs/validation.md quotes.
TEST(ClavicleRhythm, FollowsTheRegressionOverElevationSweepsInSeveralPlanes) {
  const Model model = clavicle_model();
  const Rest rest = written_out_rest();
  Data data = make_data(model);
  const int ghz = model.coordinate_index("GH.z"), ghx = model.coordinate_index("GH.x");
  const int sc = model.coordinate_index("SC.z"), ac = model.coordinate_index("AC.z");
  std::printf("sweep         Hz     Hy |   Cy    regr |   Cz    regr |   Sz    regr |   Sy    regr |   Sx    regr |  SC.z  SC.y  SC.x |  AC.z  AC.y  AC.x |  Cx  ACx(Y-Z-X)\n");
  // GH.z abduction, GH.x flexion, and both together (the scapular plane's neighbourhood).
  struct Sweep {
    const char* name;
    double z, x;  // deg of GH.z and GH.x per step
    int steps;
  };
  int rows = 0;
  for (const Sweep& sw : {Sweep{"abduction", 10, 0, 9}, Sweep{"flexion", 0, 10, 12}, Sweep{"z=x", 7.5, 7.5, 10}}) {
    data = make_data(model);
    for (int k = 0; k <= sw.steps; ++k) {
      data.q[ghz] = k * sw.z * kDeg;
      data.q[ghx] = k * sw.x * kDeg;
      evaluate_kinematics(model, data);
      if (data.scapulothoracic.status != ScapulothoracicStatus::converged) {
        std::printf("%-9s %3d  no contact pose (%s)\n", sw.name, k, to_string(data.scapulothoracic.status));
        continue;
      }
      const GirdleAngles g = girdle_angles(model, data);
      const double hz = g.humerus.elevation / kDeg, hy = g.humerus.plane / kDeg;
      const Regression r = regression_deg(rest, hz, hy);
      // To 1e-6 deg: the offsets are the model's angles at its default posture, whose Hz is not
      // 0 but below 1e-5 rad (the GH reference rotation is given to 9 digits).
      EXPECT_NEAR(g.clavicle[0] / kDeg, r.cy, 1e-6) << sw.name << " " << k;
      EXPECT_NEAR(g.clavicle[1] / kDeg, r.cz, 1e-6) << sw.name << " " << k;
      EXPECT_NEAR(g.scapula[1] / kDeg, r.sz, 1e-6) << sw.name << " " << k;
      // DAS3's own angles, for its ranges: the clavicle's axial rotation Cx and the scapula's X on
      // the clavicle, Y-Z-X.
      const Mat3 c = data.world_T_body[model.body_index("clavicle")].rotation;
      const double ac_x = angles_yzx(c.transpose() * data.world_T_body[model.scapulothoracic.scapula].rotation)[2];
      std::printf("%-9s %3d %6.1f %6.1f | %6.2f %6.2f | %6.2f %6.2f | %6.2f %6.2f | %6.2f %6.2f | %6.2f %6.2f | %5.1f %5.1f %5.1f | %5.1f %5.1f %5.1f | %5.1f %5.1f\n",
                  sw.name, k, hz, hy, g.clavicle[0] / kDeg, r.cy, g.clavicle[1] / kDeg, r.cz, g.scapula[1] / kDeg, r.sz,
                  g.scapula[0] / kDeg, r.sy, g.scapula[2] / kDeg, r.sx, data.q[sc] / kDeg, data.q[sc + 1] / kDeg,
                  data.q[sc + 2] / kDeg, data.q[ac] / kDeg, data.q[ac + 1] / kDeg, data.q[ac + 2] / kDeg,
                  g.clavicle[2] / kDeg, ac_x / kDeg);
      ++rows;
    }
  }
  EXPECT_GE(rows, 25);
}

// DAS3's joint ranges, its own Y-Z-X angles (DAS3 das3.osim; models/default_arm.yaml): SC the
// clavicle on the thorax, AC the scapula on the clavicle, deg.
struct Das3Range {
  Vec3 lower, upper;
};
const Das3Range kDas3Sc{Vec3(-65, 5, 0), Vec3(-19, 30, 83)};
const Das3Range kDas3Ac{Vec3(33, -22, -17), Vec3(69, 20, 18)};
bool within(const Das3Range& r, const Vec3& deg) {
  return (deg.array() >= r.lower.array()).all() && (deg.array() <= r.upper.array()).all();
}

// Random GH postures (GH uniform in its box; SC is solved) along a rhythm that drives the
// clavicle: how many have a contact pose, how many of those lie within the humerothoracic limits,
// and how many keep SC and AC within the model's ranges and within DAS3's (Y-Z-X); with the
// spread of each solved angle. Returns the number solved.
int measure_random_postures(const Model& model, const char* label) {
  std::mt19937 rng(2024);
  constexpr int kTrials = 10000;
  int solved = 0, allowed = 0, in_model = 0, in_das3 = 0, allowed_in_model = 0, allowed_in_das3 = 0;
  Data data = make_data(model);
  const Mat3 thorax_R_world = Mat3::Identity();
  const int clavicle = model.body_index("clavicle"), scapula = model.scapulothoracic.scapula;
  Vec3 lo[4], hi[4];  // SC (Y-Z-X), AC (Y-Z-X), SC model, AC model
  for (int k = 0; k < 4; ++k) lo[k] = Vec3::Constant(1e9), hi[k] = Vec3::Constant(-1e9);
  const int sc = model.coordinate_index("SC.z"), ac = model.coordinate_index("AC.z");
  int over_sc[3] = {0, 0, 0}, over_ac[3] = {0, 0, 0};  // allowed postures beyond DAS3's Y, Z, X ranges
  for (int trial = 0; trial < kTrials; ++trial) {
    for (const char* name : {"GH.z", "GH.y", "GH.x"}) {
      const int c = model.coordinate_index(name);
      data.q[c] = std::uniform_real_distribution<double>(model.coordinates[c].lower, model.coordinates[c].upper)(rng);
    }
    evaluate_kinematics(model, data);
    if (data.scapulothoracic.status != ScapulothoracicStatus::converged) continue;
    ++solved;
    const bool ht = within_humerothoracic_limits(model, data);
    allowed += ht;
    const Mat3 c = thorax_R_world * data.world_T_body[clavicle].rotation, s = data.world_T_body[scapula].rotation;
    const Vec3 a[4] = {angles_yzx(c) / kDeg, angles_yzx(c.transpose() * s) / kDeg, Vec3(data.q.segment<3>(sc)) / kDeg,
                       Vec3(data.q.segment<3>(ac)) / kDeg};
    if (ht)
      for (int k = 0; k < 4; ++k) lo[k] = lo[k].cwiseMin(a[k]), hi[k] = hi[k].cwiseMax(a[k]);
    const bool m = !data.scapulothoracic.outside_limits, d = within(kDas3Sc, a[0]) && within(kDas3Ac, a[1]);
    in_model += m, in_das3 += d, allowed_in_model += ht && m, allowed_in_das3 += ht && d;
    if (ht)
      for (int k = 0; k < 3; ++k) {
        over_sc[k] += a[0][k] < kDas3Sc.lower[k] || a[0][k] > kDas3Sc.upper[k];
        over_ac[k] += a[1][k] < kDas3Ac.lower[k] || a[1][k] > kDas3Ac.upper[k];
      }
  }
  std::printf("%s: %d of %d random GH postures solved (%d within the humerothoracic limits); SC and AC within the "
              "model's ranges %d (%d of the allowed), within DAS3's %d (%d of the allowed)\n",
              label, solved, kTrials, allowed, in_model, allowed_in_model, in_das3, allowed_in_das3);
  std::printf("  allowed postures beyond DAS3's ranges: SC Y %d, Z %d, X %d; AC Y %d, Z %d, X %d\n", over_sc[0],
              over_sc[1], over_sc[2], over_ac[0], over_ac[1], over_ac[2]);
  std::printf("  over the allowed postures:\n");
  const char* what[4] = {"SC Y-Z-X", "AC Y-Z-X", "SC.z,y,x", "AC.z,y,x"};
  for (int k = 0; k < 4; ++k)
    std::printf("  %s from (%.1f, %.1f, %.1f) to (%.1f, %.1f, %.1f) deg\n", what[k], lo[k][0], lo[k][1], lo[k][2],
                hi[k][0], hi[k][1], hi[k][2]);
  return solved;
}

// The sixth condition: AC.z held (the rhythm as `--rhythm` sets it) or the scapula's protraction
// on its regression; and the regression that leaves SC the user's (SC uniform in its box too, as
// docs/validation.md measured it) for comparison.
TEST(ClavicleRhythm, ShareOfRandomPosturesSolved) {
  const Model held = clavicle_model();
  Model protraction = held;
  ScapularRhythm r = held.scapulothoracic.rhythm;
  r.protraction = true;
  set_scapular_rhythm(protraction, r);
  const int with_held = measure_random_postures(held, "AC.z held");
  measure_random_postures(protraction, "scapula protraction on its regression");
  const Model scapula_only = regression_model();
  std::mt19937 rng(2024);
  Data data = make_data(scapula_only);
  int solved = 0;
  for (int trial = 0; trial < 10000; ++trial) {
    for (const char* name : {"SC.z", "SC.y", "SC.x", "GH.z", "GH.y", "GH.x"}) {
      const int c = scapula_only.coordinate_index(name);
      const Coordinate& co = scapula_only.coordinates[c];
      data.q[c] = std::uniform_real_distribution<double>(co.lower, co.upper)(rng);
    }
    evaluate_kinematics(scapula_only, data);
    solved += data.scapulothoracic.status == ScapulothoracicStatus::converged;
  }
  std::printf("scapula-only regression, SC and GH random: %d of 10000 solved\n", solved);
  EXPECT_GT(with_held, solved);
}

// ∂(SC, AC angles)/∂q_u through the six equations, against central differences of the solve.
TEST(ClavicleRhythm, SensitivityMatchesFiniteDifferencesOfTheSolve) {
  const Model model = clavicle_model();
  Data data = make_data(model), probe = make_data(model);
  const int nq = static_cast<int>(model.coordinates.size());
  const int sc = model.coordinate_index("SC.z"), ac = model.coordinate_index("AC.z");
  Eigen::MatrixXd s(6, nq);
  std::mt19937 rng(11);
  constexpr double h = 1e-6;
  int checked = 0;
  for (int k = 0; k < 200; ++k) {
    for (int c = 0; c < nq; ++c) {
      const Coordinate& co = model.coordinates[c];
      if (co.driver == CoordinateDriver::user) data.q[c] = std::uniform_real_distribution<double>(co.lower, co.upper)(rng);
    }
    evaluate_kinematics(model, data);
    if (data.scapulothoracic.status != ScapulothoracicStatus::converged) continue;
    ASSERT_EQ(scapulothoracic_sensitivity(model, data, s), ScapulothoracicStatus::converged);
    for (int c = 0; c < nq; ++c) {
      if (model.coordinates[c].driver != CoordinateDriver::user) continue;
      Eigen::Matrix<double, 6, 1> q[2];
      bool ok = true;
      for (int side = 0; side < 2; ++side) {
        probe.q = data.q;
        probe.scapulothoracic = data.scapulothoracic;
        probe.q[c] += side == 0 ? h : -h;
        evaluate_kinematics(model, probe);
        ok = ok && probe.scapulothoracic.status == ScapulothoracicStatus::converged;
        q[side] << probe.q.segment<3>(sc), probe.q.segment<3>(ac);
      }
      if (!ok) continue;
      const Eigen::Matrix<double, 6, 1> fd = (q[0] - q[1]) / (2 * h);
      EXPECT_LT((s.col(c) - fd).cwiseAbs().maxCoeff(), 1e-5 * std::max(1.0, fd.cwiseAbs().maxCoeff()))
          << model.coordinates[c].name << " at posture " << k << ": " << s.col(c).transpose() << " vs " << fd.transpose();
      ++checked;
    }
  }
  EXPECT_GT(checked, 300);
}

}  // namespace
}  // namespace sinew
