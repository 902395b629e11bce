// The app itself, run headless under Xvfb with Mesa's software renderer: it renders a
// scenario to a PNG that shows the model where the camera puts it, and scripted input poses
// the arm as the bindings say. Skips (saying why) where xvfb-run is not installed.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include <sys/wait.h>

#include <gtest/gtest.h>
#include <stb_image.h>

#include "camera.hpp"
#include "document.hpp"
#include "editor.hpp"
#include "joint_loads.hpp"
#include "layout.hpp"
#include "playback.hpp"
#include "scenario.hpp"
#include "scene.hpp"
#include "sinew/evaluate.hpp"
#include "sinew/model/load_model.hpp"

namespace sinew::studio {
namespace {

namespace fs = std::filesystem;
constexpr double kDeg = M_PI / 180;

bool have_xvfb() { return std::system("command -v xvfb-run >/dev/null 2>&1") == 0; }

fs::path work_dir() {
  const fs::path d = fs::temp_directory_path() / ("sinew_studio_test_" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d;
}

int run_studio(const std::string& args) {
  const std::string cmd = "xvfb-run -a -s \"-screen 0 1280x720x24\" \"" SINEW_STUDIO "\" " + args + " >/dev/null 2>&1";
  return std::system(cmd.c_str());
}

void write(const fs::path& p, const std::string& text) { std::ofstream(p) << text; }

// The app's exit status (a crash is not an exit) and what it wrote to stderr.
struct Outcome {
  bool exited = false;
  int code = -1;
  std::string stderr_text;
};
Outcome run_studio_capturing(const std::string& args, const fs::path& dir) {
  const fs::path err = dir / "stderr.txt";
  const std::string cmd = "xvfb-run -a -s \"-screen 0 1280x720x24\" \"" SINEW_STUDIO "\" " + args + " >/dev/null 2>\"" +
                          err.string() + "\"";
  const int status = std::system(cmd.c_str());
  Outcome o;
  o.exited = WIFEXITED(status);
  o.code = o.exited ? WEXITSTATUS(status) : -1;
  std::ifstream in(err);
  o.stderr_text.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  return o;
}

struct Image {
  int w = 0, h = 0;
  std::vector<unsigned char> rgb;
  explicit Image(const fs::path& p) {
    int n = 0;
    unsigned char* d = stbi_load(p.c_str(), &w, &h, &n, 3);
    if (d) rgb.assign(d, d + std::size_t(w) * h * 3), stbi_image_free(d);
  }
  // Bone: a light, warm colour (red at least blue; its highlight is near white); the
  // background is a dark blue-grey.
  bool bone(int x, int y) const {
    const unsigned char* p = &rgb[(std::size_t(y) * w + x) * 3];
    return p[0] > 110 && p[0] >= p[2];
  }
  const unsigned char* at(int x, int y) const { return &rgb[(std::size_t(y) * w + x) * 3]; }
  bool background(int x, int y) const {
    const unsigned char* p = &rgb[(std::size_t(y) * w + x) * 3];
    return std::abs(p[0] - 41) < 6 && std::abs(p[1] - 43) < 6 && std::abs(p[2] - 51) < 6;
  }
  // Fraction of bone pixels in a (2r+1)² box.
  double bone_fraction(double cx, double cy, int r) const {
    int n = 0, k = 0;
    for (int y = int(cy) - r; y <= int(cy) + r; ++y)
      for (int x = int(cx) - r; x <= int(cx) + r; ++x, ++n)
        if (x >= 0 && y >= 0 && x < w && y < h && bone(x, y)) ++k;
    return double(k) / n;
  }
};

// A posed arm seen from a known camera, bones only so that bone shows pure.
const char* kScenario = R"(sinew_scenario: 1
posture: {GH.z: 40, UH: 70}
show_frames: false
show_thorax: false
show_lines: false
show_obstacles: false
show_joint_loads: false
view: {target: [0.15, -0.25, 0.0], distance: 1.4, yaw: 20, pitch: 10}
)";

// kScenario's document, evaluated at its posture, and its camera.
Document posed_scenario(Camera& cam) {
  Document doc = make_document(load_default_model());
  load_scenario_text(kScenario, "scenario", doc, &cam);
  for (std::size_t i = 0; i < doc.model.coordinates.size(); ++i)
    if (doc.model.coordinates[i].driver == CoordinateDriver::user) doc.data.q[i] = doc.posture[i];
  evaluate(doc.model, doc.data);
  return doc;
}

TEST(App, ScreenshotShowsTheModelWhereTheCameraPutsIt) {
  if (!have_xvfb()) GTEST_SKIP() << "xvfb-run is not installed (apt-get install xvfb xauth)";
  const fs::path dir = work_dir();
  write(dir / "posed.yaml", kScenario);
  ASSERT_EQ(run_studio("--no-panels --scenario " + (dir / "posed.yaml").string() + " --screenshot " +
                       (dir / "posed.png").string()), 0);
  const Image img(dir / "posed.png");
  ASSERT_EQ(img.w, 1280);
  ASSERT_EQ(img.h, 720);

  // Where the engine puts the shoulder and elbow, projected with the scenario's camera.
  Camera cam;
  const Document doc = posed_scenario(cam);
  const Viewport vp{0, 0, 1280, 720};
  for (const char* joint : {"GH", "UH"}) {
    const Vec3 centre = doc.data.world_T_reference[doc.model.joint_index(joint)].translation;
    Eigen::Vector3d px;
    ASSERT_TRUE(cam.project(centre, vp, px));
    EXPECT_GT(img.bone_fraction(px.x(), px.y(), 3), 0.8) << joint << " at pixel " << px.transpose();
    // A point 25 cm to the side of the joint, in the screen plane, is background.
    Eigen::Vector3d side;
    ASSERT_TRUE(cam.project(centre + 0.25 * Vec3(cam.view().block<1, 3>(0, 0).transpose()), vp, side));
    EXPECT_TRUE(img.background(int(side.x()), int(side.y()))) << joint << " side at " << side.transpose();
  }
  for (auto [x, y] : {std::pair{2, 2}, {1277, 2}, {2, 717}, {1277, 717}}) EXPECT_TRUE(img.background(x, y));
  fs::remove_all(dir);
}

// --empty-scene (the frame rate's floor under --measure-frames) clears the 3D view and draws
// nothing in it: where the same scenario shows bone at GH and UH, the picture is background.
TEST(App, AnEmptySceneDrawsNothingInTheView) {
  if (!have_xvfb()) GTEST_SKIP() << "xvfb-run is not installed (apt-get install xvfb xauth)";
  const fs::path dir = work_dir();
  write(dir / "posed.yaml", kScenario);
  ASSERT_EQ(run_studio("--no-panels --empty-scene --scenario " + (dir / "posed.yaml").string() + " --screenshot " +
                       (dir / "empty.png").string()), 0);
  const Image img(dir / "empty.png");
  ASSERT_EQ(img.w, 1280);
  Camera cam;
  const Document doc = posed_scenario(cam);
  for (const char* joint : {"GH", "UH"}) {
    Eigen::Vector3d px;
    ASSERT_TRUE(cam.project(doc.data.world_T_reference[doc.model.joint_index(joint)].translation, {0, 0, 1280, 720}, px));
    EXPECT_TRUE(img.background(int(px.x()), int(px.y()))) << joint << " at pixel " << px.transpose();
  }
  fs::remove_all(dir);
}

TEST(App, ScriptedWWithLeftDragRaisesGHz) {
  if (!have_xvfb()) GTEST_SKIP() << "xvfb-run is not installed (apt-get install xvfb xauth)";
  const fs::path dir = work_dir();
  // Over the 3D view (between the panels), hold w and drag the left button up by 60 px.
  write(dir / "pose.txt", "mouse move 640 400\nkey down w\nmouse drag left 0 -60 12\nkey up w\n");
  ASSERT_EQ(run_studio("--script " + (dir / "pose.txt").string() + " --save-scenario " + (dir / "out.yaml").string() +
                       " --screenshot " + (dir / "posed.png").string()), 0);
  Document doc = make_document(load_default_model());
  load_scenario((dir / "out.yaml").string(), doc, nullptr);
  // 0.5 deg per pixel (docs/studio.md): 60 px up = +30 deg; nothing else moved.
  EXPECT_NEAR(doc.posture[doc.model.coordinate_index("GH.z")], 30 * kDeg, 1e-6);
  EXPECT_NEAR(doc.posture[doc.model.coordinate_index("GH.x")], 0.0, 1e-9);
  EXPECT_NEAR(doc.posture[doc.model.coordinate_index("UH")], 0.0, 1e-9);
  fs::remove_all(dir);
}

// With a load in the hand, the humeral head's push on the glenoid shows as an arrow in the cone
// test's colour next to the glenoid's projected centre, and nowhere there with the toggle off.
TEST(App, TheGlenoidsLoadIsDrawnAtTheGlenoid) {
  if (!have_xvfb()) GTEST_SKIP() << "xvfb-run is not installed (apt-get install xvfb xauth)";
  const fs::path dir = work_dir();
  const std::string base = R"(sinew_scenario: 1
posture: {GH.z: 40, UH: 60}
hand_load: [0, -20, 0]
show_frames: false
show_thorax: false
show_lines: false
view: {target: [0.12, -0.12, 0.08], distance: 0.7, yaw: 140, pitch: 25}
)";
  write(dir / "on.yaml", base);
  write(dir / "off.yaml", base + "show_joint_loads: false\n");
  for (const char* name : {"on", "off"})
    ASSERT_EQ(run_studio(std::string("--no-panels --scenario ") + (dir / (std::string(name) + ".yaml")).string() +
                         " --screenshot " + (dir / (std::string(name) + ".png")).string()), 0) << name;

  Document doc = make_document(load_default_model());
  Camera cam;
  load_scenario_text(base, "scenario", doc, &cam);
  evaluate_document(doc);
  ASSERT_EQ(doc.solve.status, SolveStatus::optimal) << doc.solve.note;
  ASSERT_TRUE(doc.solve.reacted);
  const bool inside = doc.solve.glenoid.inside;
  Eigen::Vector3d px;
  ASSERT_TRUE(cam.project(glenoid_centre(doc.model, doc.data), {0, 0, 1280, 720}, px));
  // The arrow's colour, lit: green (inside the cone) or red (outside), unlike bone or background.
  const auto arrow_pixels = [&](const Image& img) {
    int n = 0;
    for (int y = int(px.y()) - 40; y <= int(px.y()) + 40; ++y)
      for (int x = int(px.x()) - 40; x <= int(px.x()) + 40; ++x) {
        if (x < 0 || y < 0 || x >= img.w || y >= img.h) continue;
        const int r = img.rgb[(std::size_t(y) * img.w + x) * 3], g = img.rgb[(std::size_t(y) * img.w + x) * 3 + 1],
                  b = img.rgb[(std::size_t(y) * img.w + x) * 3 + 2];
        n += inside ? (g > 140 && g > r + 60 && g > b + 50) : (r > 140 && r > g + 80 && r > b + 80);
      }
    return n;
  };
  const Image on(dir / "on.png"), off(dir / "off.png");
  ASSERT_EQ(on.w, 1280);
  ASSERT_EQ(off.w, 1280);
  EXPECT_GT(arrow_pixels(on), 100) << "glenoid at pixel " << px.transpose() << (inside ? ", inside" : ", outside");
  EXPECT_EQ(arrow_pixels(off), 0);
  fs::remove_all(dir);
}

// Seen from the right side, the lateral deltoid lies over the arm: a plain click on its middle
// selects the tube there, which is then drawn in the highlight colour (it was not before).
TEST(App, AClickOnATubeSelectsIt) {
  if (!have_xvfb()) GTEST_SKIP() << "xvfb-run is not installed (apt-get install xvfb xauth)";
  const fs::path dir = work_dir();
  const char* scenario = R"(sinew_scenario: 1
posture: {GH.z: 30}
show_frames: false
view: {target: [0.2, -0.12, 0.0], distance: 0.7, yaw: 90, pitch: 0}
)";
  write(dir / "side.yaml", scenario);
  Document doc = make_document(load_default_model());
  Camera cam;
  load_scenario_text(scenario, "scenario", doc, &cam);
  for (std::size_t i = 0; i < doc.model.coordinates.size(); ++i)
    if (doc.model.coordinates[i].driver == CoordinateDriver::user) doc.data.q[i] = doc.posture[i];
  evaluate(doc.model, doc.data);
  std::vector<Vec3> path;
  line_path(doc.model, doc.data, doc.model.line_index("deltoid_lateral"), path);
  ASSERT_GE(path.size(), 2u);
  // The point of the path halfway along its length, in pixels.
  double total = 0;
  for (std::size_t k = 1; k < path.size(); ++k) total += (path[k] - path[k - 1]).norm();
  Vec3 middle = path.front();
  double run = 0;
  for (std::size_t k = 1; k < path.size(); ++k) {
    const double step = (path[k] - path[k - 1]).norm();
    if (run + step >= total / 2) { middle = path[k - 1] + (total / 2 - run) / step * (path[k] - path[k - 1]); break; }
    run += step;
  }
  Eigen::Vector3d px;
  ASSERT_TRUE(cam.project(middle, {0, 0, 1280, 720}, px));
  const int x = int(px.x()), y = int(px.y());
  write(dir / "click.txt", "mouse move " + std::to_string(x) + " " + std::to_string(y) + "\nmouse down left\nmouse up left\n");
  ASSERT_EQ(run_studio("--no-panels --scenario " + (dir / "side.yaml").string() + " --screenshot " + (dir / "before.png").string()), 0);
  ASSERT_EQ(run_studio("--no-panels --scenario " + (dir / "side.yaml").string() + " --script " + (dir / "click.txt").string() +
                       " --screenshot " + (dir / "after.png").string()), 0);
  const auto highlighted = [&](const Image& img) {
    int n = 0;  // yellow pixels (kSelectedLineColour, shaded) in a 5 x 5 box
    for (int v = y - 2; v <= y + 2; ++v)
      for (int u = x - 2; u <= x + 2; ++u) {
        const unsigned char* p = &img.rgb[(std::size_t(v) * img.w + u) * 3];
        n += p[0] > 150 && p[1] > 140 && p[2] < 0.6 * p[1];
      }
    return n;
  };
  EXPECT_EQ(highlighted(Image(dir / "before.png")), 0);
  EXPECT_GT(highlighted(Image(dir / "after.png")), 12) << "at pixel " << x << ", " << y;
  fs::remove_all(dir);
}

TEST(App, BadArgumentsExitNonZeroWithoutCrashing) {
  if (!have_xvfb()) GTEST_SKIP() << "xvfb-run is not installed (apt-get install xvfb xauth)";
  EXPECT_NE(run_studio("--set GH.q=3 --screenshot /dev/null"), 0);
  EXPECT_NE(run_studio("--scenario /nonexistent.yaml --screenshot /dev/null"), 0);
}

// A motion of three frames, the arm straight and raised 0, 45 and 90 degrees, as the files
// `sinew run` reads (CSV, degrees).
const char* kThreeFrames =
    "time,SC_z,SC_y,SC_x,GH_z,GH_y,GH_x,UH,UR\n"
    "0,6,-33,29,0,0,0,0,0\n"
    "0.5,6,-33,29,45,0,0,0,0\n"
    "1.0,6,-33,29,90,0,0,0,0\n";

// Where the engine puts the elbow at each frame of a motion, projected by the scenario's camera.
std::vector<Eigen::Vector3d> elbow_pixels(const std::string& scenario, const fs::path& motion) {
  Document doc = make_document(load_default_model());
  Camera cam;
  load_scenario_text(scenario, "scenario", doc, &cam);
  Editor editor(std::move(doc));
  const Motion m = read_motion(editor.document().model, motion.string());
  std::vector<Eigen::Vector3d> out;
  for (int f = 0; f < m.frames(); ++f) {
    editor.set_motion_frame(m, f);
    editor.evaluate();
    const Document& d = editor.document();
    Eigen::Vector3d px;
    EXPECT_TRUE(cam.project(d.data.world_T_reference[d.model.joint_index("UH")].translation, {0, 0, 1280, 720}, px));
    out.push_back(px);
  }
  return out;
}

// Playing a motion of three frames draws three different pictures, each with the arm where the
// engine puts it at that frame: bone at the elbow, and none where the other frames put it.
TEST(App, PlayingAThreeFrameMotionDrawsEachFrame) {
  if (!have_xvfb()) GTEST_SKIP() << "xvfb-run is not installed (apt-get install xvfb xauth)";
  const fs::path dir = work_dir();
  write(dir / "posed.yaml", kScenario);
  write(dir / "three.csv", kThreeFrames);
  std::string script = "play\n";
  for (int f = 0; f < 3; ++f) script += "screenshot " + (dir / ("f" + std::to_string(f) + ".png")).string() + "\n";
  write(dir / "play.txt", script);
  ASSERT_EQ(run_studio("--no-panels --scenario " + (dir / "posed.yaml").string() + " --motion " + (dir / "three.csv").string() +
                       " --script " + (dir / "play.txt").string()), 0);
  const std::vector<Eigen::Vector3d> elbow = elbow_pixels(kScenario, dir / "three.csv");
  ASSERT_EQ(elbow.size(), 3u);
  std::vector<Image> frames;
  for (int f = 0; f < 3; ++f) frames.emplace_back(dir / ("f" + std::to_string(f) + ".png"));
  for (int f = 0; f < 3; ++f) {
    ASSERT_EQ(frames[f].w, 1280) << "frame " << f;
    // Bone around the elbow's centre (the joint's gap between humerus and forearm may fall on it),
    // and none within 5 px of where the other frames put it.
    EXPECT_GT(frames[f].bone_fraction(elbow[f].x(), elbow[f].y(), 5), 0.4) << "frame " << f << " elbow at " << elbow[f].transpose();
    for (int g = 0; g < 3; ++g)
      if (g != f) {
        EXPECT_GT((elbow[f] - elbow[g]).head<2>().norm(), 60) << "frames " << f << ", " << g << " put the elbow apart";
        EXPECT_EQ(frames[f].bone_fraction(elbow[g].x(), elbow[g].y(), 5), 0.0) << "frame " << f << " at frame " << g << "'s elbow";
      }
  }
  for (int f = 0; f < 3; ++f)
    for (int g = f + 1; g < 3; ++g) EXPECT_NE(frames[f].rgb, frames[g].rgb) << "frames " << f << " and " << g;
  fs::remove_all(dir);
}

// With a motion loaded the timeline plots the activations of the run the app made in the
// background (every frame in activation colours, none unknown) and marks the frame shown with
// a white line at that frame's column, and at no other frame's.
TEST(App, TheActivationPlotMarksTheFrameShown) {
  if (!have_xvfb()) GTEST_SKIP() << "xvfb-run is not installed (apt-get install xvfb xauth)";
  const fs::path dir = work_dir();
  write(dir / "load.yaml", "sinew_scenario: 1\nhand_load: [0, -20, 0]\n");
  write(dir / "three.csv", kThreeFrames);
  std::string script = "run\nwait run\n";
  for (int f = 0; f < 3; ++f) script += "frame " + std::to_string(f) + "\nscreenshot " + (dir / ("p" + std::to_string(f) + ".png")).string() + "\n";
  write(dir / "plot.txt", script);
  const Outcome o = run_studio_capturing("--scenario " + (dir / "load.yaml").string() + " --motion " + (dir / "three.csv").string() +
                                         " --script " + (dir / "plot.txt").string(), dir);
  ASSERT_TRUE(o.exited && o.code == 0) << o.stderr_text;
  const Viewport plot = timeline_plot(1280, 720);
  const auto white = [](const unsigned char* p) { return p[0] == kFrameMarkerRgb[0] && p[1] == kFrameMarkerRgb[1] && p[2] == kFrameMarkerRgb[2]; };
  const auto unknown = [](const unsigned char* p) { return p[0] == kUnknownCellRgb[0] && p[1] == kUnknownCellRgb[1] && p[2] == kUnknownCellRgb[2]; };
  for (int f = 0; f < 3; ++f) {
    const Image img(dir / ("p" + std::to_string(f) + ".png"));
    ASSERT_EQ(img.w, 1280) << "frame " << f;
    for (int g = 0; g < 3; ++g) {
      const int x = int(timeline_marker_x(plot, g, 3));
      int marked = 0;
      for (int y = plot.y; y < plot.y + plot.height; ++y) marked += white(img.at(x, y));
      if (g == f) EXPECT_GT(marked, 0.9 * plot.height) << "frame " << f << ": its marker at x " << x;
      else EXPECT_EQ(marked, 0) << "frame " << f << ": a marker at frame " << g << "'s x " << x;
    }
    // Each frame's column, a quarter of the way in: activation colours, not the unknown grey.
    int cells = 0, unknown_cells = 0;
    for (int g = 0; g < 3; ++g)
      for (int y = plot.y + 1; y < plot.y + plot.height - 1; y += 3, ++cells)
        unknown_cells += unknown(img.at(int(timeline_frame_x(plot, g + 0.25, 3)), y));
    EXPECT_EQ(unknown_cells, 0) << "of " << cells << " cells, frame " << f;
  }
  // A result `sinew run` wrote, given with --result, is plotted likewise; before any run or
  // result, only the frames the studio solved have activations (here the first, shown).
  const std::string run = "\"" SINEW_CLI "\" run --motion " + (dir / "three.csv").string() + " --hand-load " +
                          (dir / "hand.csv").string() + " --out " + (dir / "r.sto").string() + " >/dev/null";
  write(dir / "hand.csv", "time,force.x,force.y,force.z\n0,0,-20,0\n0.5,0,-20,0\n1,0,-20,0\n");
  const int status = std::system(run.c_str());
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) <= 2) << run;
  for (const std::string result : {"with", "without"}) {
    const fs::path png = dir / (result + ".png");
    ASSERT_EQ(run_studio("--scenario " + (dir / "load.yaml").string() + " --motion " + (dir / "three.csv").string() +
                         (result == "with" ? " --result " + (dir / "r.sto").string() : std::string()) + " --screenshot " +
                         png.string()), 0) << result;
    const Image img(png);
    ASSERT_EQ(img.w, 1280);
    EXPECT_TRUE(white(img.at(int(timeline_marker_x(plot, 0, 3)), plot.y + plot.height / 2))) << result;
    for (int g = 0; g < 3; ++g) {
      const unsigned char* cell = img.at(int(timeline_frame_x(plot, g + 0.25, 3)), plot.y + 1);
      EXPECT_EQ(unknown(cell), result == "without" && g > 0) << result << " a result, frame " << g;
    }
  }
  fs::remove_all(dir);
}

// A motion file that does not read: from the command line the app ends with the message (file
// and line) and status 1; opened in the running app (as the panel or a dropped file does), the
// message is shown and printed, and the app goes on drawing and exits normally.
TEST(App, ABadMotionFileIsAMessageNotACrash) {
  if (!have_xvfb()) GTEST_SKIP() << "xvfb-run is not installed (apt-get install xvfb xauth)";
  const fs::path dir = work_dir();
  write(dir / "bad.csv", "time,SC_z,SC_y,SC_x,GH_z,GH_y,GH_x,UH,UR\n0,6,-33,29,0,0,0,0,0\n0.5,6,-33,29,4o,0,0,0,0\n");
  const Outcome cli = run_studio_capturing("--motion " + (dir / "bad.csv").string() + " --screenshot " + (dir / "x.png").string(), dir);
  EXPECT_TRUE(cli.exited);
  EXPECT_EQ(cli.code, 1);
  EXPECT_NE(cli.stderr_text.find("bad.csv:3"), std::string::npos) << cli.stderr_text;
  EXPECT_FALSE(fs::exists(dir / "x.png"));

  write(dir / "open.txt", "open motion " + (dir / "bad.csv").string() + "\nopen motion " + (dir / "nowhere.mot").string() +
                              "\nplay\nscreenshot " + (dir / "after.png").string() + "\n");
  const Outcome ui = run_studio_capturing("--script " + (dir / "open.txt").string(), dir);
  EXPECT_TRUE(ui.exited);
  EXPECT_EQ(ui.code, 0) << ui.stderr_text;
  EXPECT_NE(ui.stderr_text.find("cannot open the motion: " + (dir / "bad.csv").string() + ":3"), std::string::npos) << ui.stderr_text;
  EXPECT_NE(ui.stderr_text.find("nowhere.mot"), std::string::npos) << ui.stderr_text;
  EXPECT_EQ(Image(dir / "after.png").w, 1280);  // it went on drawing
  // A result without its motion is refused likewise.
  const Outcome result = run_studio_capturing("--result " + (dir / "bad.csv").string() + " --screenshot " + (dir / "y.png").string(), dir);
  EXPECT_EQ(result.code, 1);
  EXPECT_NE(result.stderr_text.find("--result"), std::string::npos) << result.stderr_text;
  fs::remove_all(dir);
}

}  // namespace
}  // namespace sinew::studio
