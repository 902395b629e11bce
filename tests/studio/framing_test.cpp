// What the studio opens on, for the default model and for the OpenSim models of the shared
// reference set: a camera that frames the whole model (every bone and tube inside the 3D view,
// filling it and centred) at start and after each preset view, and charts that open on a joint
// the muscles cross (not a ground-to-thorax joint no muscle crosses). The .osim models skip
// when the shared data is absent.
#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include <unistd.h>

#include <gtest/gtest.h>
#include <stb_image.h>

#include "camera.hpp"
#include "chart_rows.hpp"
#include "document.hpp"
#include "layout.hpp"
#include "scene.hpp"
#include "sinew/model/load_model.hpp"

namespace sinew::studio {
namespace {

namespace fs = std::filesystem;

const char* const kOsimModels[] = {"mobl_arms/MOBL_ARMS_41.osim", "arm26/arm26.osim", "das3/das3_original.osim",
                                   "das4/das4_v4.osim"};

struct Loaded {
  Document doc;
  BoneMeshSet bones;
  Scene scene;
};

Loaded load(const std::string& file) {
  Loaded l{make_document(file.empty() ? load_default_model() : load_model(file)), {}, {}};
  evaluate_document(l.doc);
  l.bones = load_bone_meshes(l.doc.model, SINEW_STUDIO_ASSETS);
  l.scene = build_scene(l.doc, {&l.bones});
  return l;
}

// The models to try: the default, and each reference .osim model present.
std::vector<std::string> model_files() {
  std::vector<std::string> files{""};
  for (const char* f : kOsimModels) {
    const fs::path p = fs::path(SINEW_SHARED_DIR) / "reference" / f;
    if (fs::exists(p)) files.push_back(p.string());
  }
  return files;
}

// Every point projects inside the view; their projection spans at least `min_fill` of the
// view's width or height and its middle is near the view's middle.
void expect_framed(const Camera& cam, const std::vector<Eigen::Vector3d>& points, const Viewport& vp, const std::string& what) {
  ASSERT_FALSE(points.empty()) << what;
  Eigen::AlignedBox2d box;
  for (const Eigen::Vector3d& p : points) {
    Eigen::Vector3d px;
    ASSERT_TRUE(cam.project(p, vp, px)) << what << ": a point behind the camera";
    box.extend(px.head<2>());
  }
  EXPECT_GE(box.min().x(), vp.x) << what;
  EXPECT_GE(box.min().y(), vp.y) << what;
  EXPECT_LE(box.max().x(), vp.x + vp.width) << what;
  EXPECT_LE(box.max().y(), vp.y + vp.height) << what;
  const double fill = std::max(box.sizes().x() / vp.width, box.sizes().y() / vp.height);
  EXPECT_GT(fill, 0.8) << what << ": the model spans " << box.sizes().transpose() << " px of " << vp.width << "x" << vp.height;
  const Eigen::Vector2d middle(vp.x + vp.width / 2.0, vp.y + vp.height / 2.0);
  EXPECT_LT(std::abs(box.center().x() - middle.x()), 0.05 * vp.width) << what;
  EXPECT_LT(std::abs(box.center().y() - middle.y()), 0.05 * vp.height) << what;
}

// The front view looks at each model's front, and the side view at its right arm's lateral
// side, whatever the model's axes. The front is written out here per file from its published
// frame conventions: sinew's, DAS3's and DAS4's thorax x lateral, z posterior (DSEM); OpenSim's
// ground x anterior, z right (arm26); MoBL-ARMS's thorax frame, turned in its ground, x
// anterior, z right.
TEST(Framing, TheFrontViewFacesEachModelsFront) {
  for (const std::string& file : model_files()) {
    const Loaded l = load(file);
    const std::string name = file.empty() ? "default model" : file;
    Eigen::Vector3d anterior = -Eigen::Vector3d::UnitZ(), lateral = Eigen::Vector3d::UnitX();
    if (name.find("arm26") != std::string::npos) anterior = Eigen::Vector3d::UnitX(), lateral = Eigen::Vector3d::UnitZ();
    if (name.find("MOBL") != std::string::npos) {
      const int thorax = l.doc.model.body_index("thorax");
      ASSERT_GE(thorax, 0);
      const Eigen::Matrix3d r = l.doc.data.world_T_body[thorax].rotation;
      anterior = r.col(0), lateral = r.col(2);
    }
    const double facing = facing_yaw(l.doc);
    Camera front, side;
    front.set_preset(PresetView::front, facing);
    side.set_preset(PresetView::side, facing);
    const auto looking_from = [](const Camera& c) { return Eigen::Vector3d((c.eye() - c.target).normalized()); };
    EXPECT_GT(looking_from(front).dot(anterior), 0.99) << name;
    EXPECT_GT(looking_from(side).dot(lateral), 0.99) << name;
  }
}

TEST(Framing, EveryModelFillsTheViewAtStartAndInEachPresetView) {
  for (const std::string& file : model_files()) {
    const Loaded l = load(file);
    const std::string name = file.empty() ? "default model" : file;
    const std::vector<Eigen::Vector3d> points = framing_points(l.scene, &l.bones);
    // Bones, shapes and tubes: more points than tube vertices alone.
    EXPECT_GT(points.size(), l.scene.tubes.vertex_count()) << name;
    for (const Viewport& vp : {scene_viewport(1280, 720, true), scene_viewport(1280, 720, false), scene_viewport(1600, 900, true, true)}) {
      const std::string at = name + " in " + std::to_string(vp.width) + "x" + std::to_string(vp.height);
      const double facing = facing_yaw(l.doc);
      expect_framed(home_camera(points, vp, facing), points, vp, at + ", start");
      const char* names[] = {"front", "side", "top", "back"};
      for (int v = 0; v < 4; ++v) {
        Camera c = home_camera(points, vp, facing);
        c.set_preset(PresetView(v), facing);
        expect_framed(framed(c, points, vp), points, vp, at + ", " + names[v]);
      }
    }
  }
}

// The frame fits exactly: one point of a cube's corners touches the view's edge on the tight
// axis, so the fill asked for is the fill seen (within a pixel).
TEST(Framing, ACubeTouchesTheEdgeOfItsFill) {
  std::vector<Eigen::Vector3d> corners;
  for (int k = 0; k < 8; ++k) corners.emplace_back(k & 1 ? 0.3 : 0.1, k & 2 ? 1.2 : 0.9, k & 4 ? -0.2 : 0.1);
  const Viewport vp{100, 0, 500, 400};
  Camera c;
  c.yaw = 0.3;
  c.pitch = 0.2;
  const Camera f = framed(c, corners, vp, 0.9);
  EXPECT_DOUBLE_EQ(f.yaw, c.yaw);
  EXPECT_DOUBLE_EQ(f.pitch, c.pitch);
  Eigen::AlignedBox2d box;
  for (const auto& p : corners) {
    Eigen::Vector3d px;
    ASSERT_TRUE(f.project(p, vp, px));
    box.extend(px.head<2>());
  }
  // The tight axis: the half-extent in NDC reaches 0.9 of the half-view's tangent ratio, i.e.
  // the box spans 90 % of the view there (perspective maps tangents linearly to pixels).
  const double span_x = box.sizes().x() / vp.width, span_y = box.sizes().y() / vp.height;
  EXPECT_NEAR(std::max(span_x, span_y), 0.9, 1.0 / vp.height);
}

// As a user sees it: the app's first frame of each .osim model, with its panels, shows the
// model's bones (warm, light pixels) across most of the 3D view's height or width and about its
// middle (DAS3's and DAS4's first frames spanned 58-60 % before the framing).
TEST(Framing, TheAppShowsEachOsimModelAcrossItsView) {
  if (std::system("command -v xvfb-run >/dev/null 2>&1") != 0) GTEST_SKIP() << "xvfb-run is not installed";
  const fs::path dir = fs::temp_directory_path() / ("sinew_framing_test_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  int shown = 0;
  for (const std::string& file : model_files()) {
    if (file.empty()) continue;
    const fs::path png = dir / "shot.png";
    const std::string cmd = "xvfb-run -a -s \"-screen 0 1280x720x24\" \"" SINEW_STUDIO "\" --model \"" + file +
                            "\" --screenshot \"" + png.string() + "\" >/dev/null 2>&1";
    ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
    int w = 0, h = 0, n = 0;
    unsigned char* rgb = stbi_load(png.c_str(), &w, &h, &n, 3);
    ASSERT_NE(rgb, nullptr) << file;
    ASSERT_EQ(w, 1280);
    const Viewport vp = scene_viewport(w, h, true);
    Eigen::AlignedBox2d bone;
    for (int y = vp.y; y < vp.y + vp.height; ++y)
      for (int x = vp.x; x < vp.x + vp.width; ++x) {
        // Not the colour key (bottom left) nor the axes' key (bottom right).
        const bool key = (y >= vp.y + vp.height - 60 && x < vp.x + 200) || (y >= vp.y + vp.height - 140 && x >= vp.x + vp.width - 160);
        const unsigned char* p = rgb + (std::size_t(y) * w + x) * 3;
        if (!key && p[0] > 110 && p[1] > 90 && p[1] <= p[0] && p[0] > p[2] + 15) bone.extend(Eigen::Vector2d(x, y));
      }
    stbi_image_free(rgb);
    ASSERT_FALSE(bone.isEmpty()) << file << ": no bone in view";
    EXPECT_GT(std::max(bone.sizes().x() / vp.width, bone.sizes().y() / vp.height), 0.62) << file << ": bones span " << bone.sizes().transpose();
    EXPECT_LT(std::abs(bone.center().x() - (vp.x + vp.width / 2.0)), 0.1 * vp.width) << file;
    EXPECT_LT(std::abs(bone.center().y() - (vp.y + vp.height / 2.0)), 0.1 * vp.height) << file;
    ++shown;
  }
  fs::remove_all(dir);
  if (shown == 0) GTEST_SKIP() << "no reference .osim model under " << SINEW_SHARED_DIR;
}

TEST(Charts, OpenOnTheShoulderJointWhichTheMusclesCross) {
  for (const std::string& file : model_files()) {
    const Loaded l = load(file);
    const Model& m = l.doc.model;
    const std::string name = file.empty() ? "default model" : file;
    const int j = default_chart_joint(m, l.doc.data);
    ASSERT_GE(j, 0) << name;
    ASSERT_LT(j, int(m.joints.size())) << name;
    const Joint& joint = m.joints[j];
    ASSERT_GT(joint.coordinate_count, 0) << name;
    EXPECT_EQ(m.coordinates[joint.first_coordinate].driver, CoordinateDriver::user) << name << ": " << joint.name;
    // A muscle crosses it: some line has a moment arm about the chosen coordinate.
    const int c = default_chart_coordinate(m, l.doc.data, j);
    ASSERT_GE(c, joint.first_coordinate) << name;
    ASSERT_LT(c, joint.first_coordinate + joint.coordinate_count) << name;
    EXPECT_GT(l.doc.data.moment_arms.row(c).cwiseAbs().maxCoeff(), 1e-3) << name << ": " << m.coordinates[c].name;
    // The shoulder: the joint moves the humerus (its child is the humerus or one of the
    // humerus's ancestors), and its parent is not the model's root.
    EXPECT_NE(joint.parent, 0) << name << ": " << joint.name << " hangs from the root";
    int humerus = -1;
    for (int b = 0; b < int(m.bodies.size()); ++b)
      if (m.bodies[b].name.find("humer") != std::string::npos) humerus = b;
    ASSERT_GE(humerus, 0) << name;
    bool moves_humerus = false;
    for (int b = humerus; b >= 0; b = m.bodies[b].parent) moves_humerus |= b == joint.child;
    EXPECT_TRUE(moves_humerus) << name << ": " << joint.name;
  }
  const Loaded d = load("");
  EXPECT_EQ(default_chart_joint(d.doc.model, d.doc.data), d.doc.model.joint_index("GH"));
}

}  // namespace
}  // namespace sinew::studio
