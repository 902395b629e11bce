// The bone meshes sit where the model's joints and landmarks are. Each residual is measured
// on the mesh surface, independently of the landmark fit that placed it (the converter fits
// joint centres and axes; these check the bone shapes around them): SC and AC on the
// clavicle's ends, the humeral head centred on GH, the scapula's medial border through the TS
// and AI guide points, the elbow centre between the humeral condyles and the ulna's notch,
// the wrist at the distal radius and ulna, and the ribcage under the scapular guide points.
// Tolerances are the measured residual plus a margin; a transform off by 20 mm in any direction,
// or by 10° about any axis across the bone, moves at least one of them out of tolerance
// (tested). A spin about a bone's own long axis moves none of these end landmarks much.
#include <cmath>
#include <cstdio>
#include <random>

#include <Eigen/Eigenvalues>
#include <string>

#include <gtest/gtest.h>

#include "scene.hpp"
#include "sinew/evaluate.hpp"
#include "sinew/model/load_model.hpp"

namespace sinew::studio {
namespace {

// Distance from p to the nearest vertex of a mesh in the same frame. Vertices of these meshes
// lie 1–4 mm apart, so this is the distance to the surface within a few mm.
double nearest_vertex(const TriangleMesh& m, const Eigen::Isometry3d& frame_T_mesh, const Vec3& p) {
  double best = INFINITY;
  for (const auto& v : m.positions) best = std::min(best, (frame_T_mesh * v.cast<double>() - p).norm());
  return best;
}

// Least-squares sphere through points (algebraic fit: |x|² = 2 c·x + (r² − |c|²), linear in c).
Vec3 sphere_centre(const std::vector<Vec3>& pts) {
  Eigen::MatrixXd a(pts.size(), 4);
  Eigen::VectorXd b(pts.size());
  for (std::size_t i = 0; i < pts.size(); ++i) {
    a.row(i) << 2 * pts[i].transpose(), 1;
    b[i] = pts[i].squaredNorm();
  }
  return a.colPivHouseholderQr().solve(b).head<3>();
}

struct Residual {
  std::string name;
  double mm;
  double tolerance_mm;
  double at_least_mm = 0;  // a distance that must stay as measured, not only small
  bool ok() const { return mm < tolerance_mm && mm >= at_least_mm; }
};

// RMS distance from each vertex mirrored in the x = 0 plane (the body's midline) to the
// nearest vertex: how far the ribcage is from left-right symmetric about the model's midline.
double mirror_rms(const TriangleMesh& m, const Eigen::Isometry3d& frame_T_mesh) {
  std::vector<Vec3> p;
  for (const auto& v : m.positions) p.push_back(frame_T_mesh * v.cast<double>());
  double sum = 0;
  for (const Vec3& a : p) {
    const Vec3 mirrored(-a.x(), a.y(), a.z());
    double best = INFINITY;
    for (const Vec3& b : p) best = std::min(best, (b - mirrored).squaredNorm());
    sum += best;
  }
  return std::sqrt(sum / double(p.size()));
}

class BonePlacement : public ::testing::Test {
 protected:
  void SetUp() override {
    model = load_default_model();
    bones = load_bone_meshes(model, SINEW_STUDIO_ASSETS);
    for (const char* b : {"thorax", "clavicle", "scapula", "humerus", "ulna", "radius"})
      ASSERT_TRUE(bones.has(model.body_index(b))) << b << ": no mesh in " << SINEW_STUDIO_ASSETS "/bones";
    data = make_data(model);
    evaluate(model, data);  // the default posture: the scapula on the thorax
  }
  const TriangleMesh& mesh(const char* body) const { return bones.meshes[bones.body_mesh[model.body_index(body)]]; }

  // Every residual, with `perturb` applied to `moved`'s mesh (body frame) before measuring.
  std::vector<Residual> residuals(const std::string& moved = "", const Eigen::Isometry3d& perturb = Eigen::Isometry3d::Identity()) const {
    const auto placed = [&](const char* body) { return moved == body ? perturb : Eigen::Isometry3d::Identity(); };
    const auto joint_in = [&](const char* joint, bool in_parent) {
      const Joint& j = model.joints[model.joint_index(joint)];
      return in_parent ? Vec3(j.parent_T_reference.translation) : Vec3::Zero();
    };
    std::vector<Residual> r;
    r.push_back({"SC on the clavicle", nearest_vertex(mesh("clavicle"), placed("clavicle"), Vec3::Zero()), 10});
    r.push_back({"AC on the clavicle", nearest_vertex(mesh("clavicle"), placed("clavicle"), joint_in("AC", true)), 10});
    r.push_back({"AC on the acromion", nearest_vertex(mesh("scapula"), placed("scapula"), Vec3::Zero()), 10});
    // DAS3's TS and AI are the scapula's contact points with the thorax (model_struct
    // TSprojection, AIprojection): the bony landmarks carried forwards onto the gliding surface,
    // through the muscle between scapula and ribs, so they lie off the bone (17–24 mm here).
    const auto& st = model.scapulothoracic;
    r.push_back({"TS near the scapula", nearest_vertex(mesh("scapula"), placed("scapula"), st.guide_points[0]), 28});
    r.push_back({"AI near the scapula", nearest_vertex(mesh("scapula"), placed("scapula"), st.guide_points[1]), 22});
    r.push_back({"GH centre by the glenoid", nearest_vertex(mesh("scapula"), placed("scapula"), joint_in("GH", true)), 27, 17});  // about the head's radius
    {  // the humeral head: vertices within 28 mm of GH, on the proximal side
      std::vector<Vec3> head;
      for (const auto& v : mesh("humerus").positions) {
        const Vec3 p = placed("humerus") * v.cast<double>();
        if (p.norm() < 0.028 && p.y() > -0.02) head.push_back(p);
      }
      r.push_back({"humeral head centre to GH", head.size() >= 20 ? sphere_centre(head).norm() : 1.0, 6});
    }
    const Vec3 elbow_in_humerus = joint_in("UH", true);
    r.push_back({"elbow centre on the humerus", nearest_vertex(mesh("humerus"), placed("humerus"), elbow_in_humerus), 15});
    r.push_back({"elbow centre on the ulna", nearest_vertex(mesh("ulna"), placed("ulna"), Vec3::Zero()), 15});
    // The wrist (hand origin), in the radius frame, and in the ulna frame at the default pronation.
    const Vec3 wrist_in_radius = model.joints[model.joint_index("hand")].parent_T_reference.translation;
    // The hand origin is the radiocarpal joint centre, in the carpus beyond the radius's end.
    r.push_back({"wrist by the distal radius", nearest_vertex(mesh("radius"), placed("radius"), wrist_in_radius), 20, 13});
    const Transform ulna_T_world = data.world_T_body[model.body_index("ulna")].inverse();
    const Vec3 wrist_in_ulna = ulna_T_world * (data.world_T_body[model.body_index("hand")].translation);
    r.push_back({"wrist by the distal ulna", nearest_vertex(mesh("ulna"), placed("ulna"), wrist_in_ulna), 25});
    // The ribcage (thorax frame = world) under the guide points, which the contact holds on the
    // DAS3 thorax ellipsoid: that surface carries the muscle over the ribs, and the DAS4 ribs
    // lie 33–38 mm inside it here (the ellipsoid's back is 46 mm behind the ribs' back).
    for (int k = 0; k < 2; ++k)
      r.push_back({k ? "AI over the ribs" : "TS over the ribs", nearest_vertex(mesh("thorax"), placed("thorax"), data.guide_points_world[k]), 45, 25});
    r.push_back({"SC on the manubrium", nearest_vertex(mesh("thorax"), placed("thorax"), joint_in("SC", true)), 12});
    r.push_back({"ribcage mirrored in the midline", mirror_rms(mesh("thorax"), placed("thorax")), 6});
    {  // the radius's ends (its top and bottom 15 mm along the pronation axis): the head
       // centred on the axis, the distal end by the wrist
      const Joint& ur = model.joints[model.joint_index("UR")];
      const Vec3 axis = ur.child_T_local.rotation.col(2), at = ur.child_T_local.translation;
      double top = -INFINITY, bottom = INFINITY;
      for (const auto& v : mesh("radius").positions) {
        const double h = axis.dot(placed("radius") * v.cast<double>() - at);
        top = std::max(top, h), bottom = std::min(bottom, h);
      }
      Vec3 head = Vec3::Zero(), foot = Vec3::Zero();
      int nh = 0, nf = 0;
      for (const auto& v : mesh("radius").positions) {
        const Vec3 p = placed("radius") * v.cast<double>() - at;
        if (axis.dot(p) > top - 0.015) head += p, ++nh;
        if (axis.dot(p) < bottom + 0.015) foot += p, ++nf;
      }
      head /= nh;
      foot = foot / nf + at;
      r.push_back({"radial head off the pronation axis", (head - axis * axis.dot(head)).norm(), 10});
      r.push_back({"distal radius centre to the wrist", (foot - wrist_in_radius).norm(), 25});
    }
    for (auto& x : r) x.mm *= 1e3;  // m to mm
    return r;
  }

  Model model;
  BoneMeshSet bones;
  Data data;
};

TEST_F(BonePlacement, LandmarksLieOnTheBonesWithinTolerance) {
  for (const Residual& r : residuals()) {
    std::printf("  %-38s %6.1f mm (tolerance %4.0f mm%s)\n", r.name.c_str(), r.mm, r.tolerance_mm, r.at_least_mm > 0 ? (", at least " + std::to_string(int(r.at_least_mm)) + " mm").c_str() : "");
    EXPECT_TRUE(r.ok()) << r.name << ": " << r.mm << " mm";
  }
}

TEST_F(BonePlacement, AWrongTransformFails) {
  std::mt19937 rng(7);
  std::normal_distribution<double> n;
  for (const char* body : {"thorax", "clavicle", "scapula", "humerus", "ulna", "radius"}) {
    // The bone's long axis: its vertices' principal direction.
    const TriangleMesh& m = mesh(body);
    Vec3 mean = Vec3::Zero();
    for (const auto& v : m.positions) mean += v.cast<double>();
    mean /= double(m.positions.size());
    Mat3 cov = Mat3::Zero();
    for (const auto& v : m.positions) cov += (v.cast<double>() - mean) * (v.cast<double>() - mean).transpose();
    const Vec3 long_axis = Eigen::SelfAdjointEigenSolver<Mat3>(cov).eigenvectors().col(2);
    for (int trial = 0; trial < 8; ++trial) {
      Vec3 axis = Vec3(n(rng), n(rng), n(rng)).normalized();
      // A spin about the bone's own long axis moves none of its end landmarks: not tested.
      if (trial % 2 == 0) axis = (axis - long_axis * long_axis.dot(axis)).normalized();
      Eigen::Isometry3d wrong = Eigen::Isometry3d::Identity();
      if (trial % 2 == 0) wrong.linear() = Eigen::AngleAxisd(10 * M_PI / 180, axis).toRotationMatrix();
      else wrong.translation() = 0.02 * axis;
      bool failed = false;
      std::string all;
      for (const Residual& r : residuals(body, wrong)) failed |= !r.ok(), all += "\n  " + r.name + " " + std::to_string(r.mm);
      EXPECT_TRUE(failed) << all << "\n" << body << " moved by " << (trial % 2 ? "20 mm" : "10 deg") << " along/about " << axis.transpose();
    }
  }
}

}  // namespace
}  // namespace sinew::studio
