// Motion playback without a window: the clock over a motion's frames, a `sinew run` result
// read back for its motion, and the background run, checked against `sinew run` itself (the
// command line's option handling, writer and the studio's reader are the independent path).
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <thread>

#include <sys/wait.h>

#include <gtest/gtest.h>

#include "background_run.hpp"
#include "document.hpp"
#include "editor.hpp"
#include "playback.hpp"
#include "scene.hpp"
#include "script.hpp"
#include "sinew/error.hpp"
#include "sinew/io/read_table.hpp"
#include "sinew/model/load_model.hpp"
#include "wrapping/counting_new.hpp"

namespace sinew::studio {
namespace {

namespace fs = std::filesystem;

fs::path work_dir() {
  const fs::path d = fs::temp_directory_path() / ("sinew_playback_test_" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d;
}

void write(const fs::path& p, const std::string& text) { std::ofstream(p) << text; }

// A motion in degrees (CSV): the girdle at its defaults, the arm raised by `step` degrees a frame.
std::string motion_csv(int frames, double dt, double step) {
  std::string s = "time,SC_z,SC_y,SC_x,GH_z,GH_y,GH_x,UH,UR\n";
  for (int f = 0; f < frames; ++f) {
    char row[160];
    std::snprintf(row, sizeof row, "%.6f,6,-33,29,%.4f,0,0,%.4f,0\n", f * dt, 10 + step * (f % 160 < 80 ? f % 80 : 80 - f % 80),
                  20 + 0.5 * (f % 90));
    s += row;
  }
  return s;
}

std::string expect_input_error(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no InputError";
  return "";
}

TEST(Playback, TheClockWalksTheFramesAtTheChosenSpeed) {
  Motion m;
  m.time = {0.0, 0.1, 0.25, 0.5};  // irregular, as files may be
  m.coordinates = {0};
  m.q = {0, 1, 2, 3};
  m.lines = {2, 3, 4, 5};
  Playback p;
  p.load(m, 3);
  EXPECT_EQ(p.frame_at(-1), 0);
  EXPECT_EQ(p.frame_at(0.0999), 0);
  EXPECT_EQ(p.frame_at(0.1), 1);
  EXPECT_EQ(p.frame_at(0.3), 2);
  EXPECT_EQ(p.frame_at(9), 3);
  EXPECT_FALSE(p.advance(1.0));  // paused: nothing moves
  p.speed = 2;
  p.play();
  EXPECT_TRUE(p.advance(0.06));  // 0.12 s of motion
  EXPECT_EQ(p.frame(), 1);
  EXPECT_FALSE(p.advance(0.05));  // 0.22 s: still frame 1
  EXPECT_TRUE(p.advance(0.05));   // 0.32 s
  EXPECT_EQ(p.frame(), 2);
  EXPECT_TRUE(p.advance(10));     // past the end: stops on the last frame
  EXPECT_EQ(p.frame(), 3);
  EXPECT_FALSE(p.playing());
  p.play();                       // at the end: from the start again
  EXPECT_EQ(p.frame(), 0);
  p.loop = true;
  p.speed = 1;
  p.advance(0.65);                // 0.65 s on a 0.5 s motion: 0.15 s into the next pass
  EXPECT_TRUE(p.playing());
  EXPECT_EQ(p.frame(), 1);
}

TEST(Playback, SteppingShowsEveryFrameOnceAndStopsAtTheEnd) {
  Motion m;
  m.time = {0, 1, 2};
  m.coordinates = {0};
  m.q = {0, 1, 2};
  m.lines = {2, 3, 4};
  Playback p;
  p.load(m, 1);
  p.play();
  std::vector<int> seen{p.frame()};
  while (p.playing()) {
    p.step();
    seen.push_back(p.frame());
  }
  EXPECT_EQ(seen, (std::vector<int>{0, 1, 2}));
  EXPECT_FALSE(p.step());
}

TEST(Playback, SolvedActivationsAreForgottenWhenTheLoadsChange) {
  Motion m;
  m.time = {0, 1};
  m.coordinates = {0};
  m.q = {0, 1};
  m.lines = {2, 3};
  Playback p;
  p.load(m, 2);
  p.record_solved(1, Eigen::Vector2d(0.25, 0.5), true);
  EXPECT_FALSE(p.solved().known[0]);
  ASSERT_TRUE(p.solved().known[1]);
  EXPECT_EQ(p.solved().activation(1, 1), 0.5);
  p.record_solved(0, Eigen::Vector3d(0, 0, 0), true);  // not the model's lines: not recorded
  EXPECT_FALSE(p.solved().known[0]);
  p.forget_solved();
  EXPECT_FALSE(p.solved().known[1]);
}

// Playing a frame — the clock, posing the frame, the engine's evaluation and the activation
// solve (a hand load, the girdle in equilibrium), recording its activations — allocates nothing
// once the first frames have sized the solver's workspace.
TEST(Playback, PlayingAFrameAllocatesNothing) {
  Document doc = make_document(load_default_model());
  doc.loads.use_hand_load = true;
  doc.loads.hand_force = Vec3(0, -20, 0);
  Editor editor(std::move(doc));
  const fs::path dir = work_dir();
  write(dir / "m.csv", motion_csv(60, 0.01, 1.0));
  Playback p;
  p.load(read_motion(editor.document().model, (dir / "m.csv").string()), int(editor.document().model.lines.size()));
  fs::remove_all(dir);
  p.play();
  const auto play_frame = [&] {
    p.step();
    p.advance(0.004);
    editor.set_motion_frame(p.motion(), p.frame());
    editor.evaluate();
    p.record_solved(p.frame(), editor.document().solve.activation, editor.document().solve.status == SolveStatus::optimal);
  };
  for (int k = 0; k < 10; ++k) play_frame();
  const long before = test::allocation_count();
  for (int k = 0; k < 40; ++k) play_frame();
  EXPECT_EQ(test::allocation_count() - before, 0);
  EXPECT_EQ(p.frame(), 50);
  EXPECT_EQ(editor.document().solve.status, SolveStatus::optimal);
  EXPECT_TRUE(p.solved().known[p.frame()]);
}

// A bad motion is an InputError naming the file and line, as `sinew run` reports it.
TEST(Playback, ABadMotionNamesTheFileAndLine) {
  const Model model = load_default_model();
  const fs::path dir = work_dir();
  write(dir / "bad.csv", "time,SC_z,SC_y,SC_x,GH_z,GH_y,GH_x,UH,UR\n0,6,-33,29,10,0,0,10,0\n0.02,6,-33,29,ten,0,0,10,0\n");
  const std::string what = expect_input_error([&] { read_motion(model, (dir / "bad.csv").string()); });
  EXPECT_NE(what.find("bad.csv:3"), std::string::npos) << what;
  write(dir / "missing.csv", "time,GH_z\n0,10\n");
  const std::string missing = expect_input_error([&] { read_motion(model, (dir / "missing.csv").string()); });
  EXPECT_NE(missing.find("UH"), std::string::npos) << missing;  // the missing columns are listed
  fs::remove_all(dir);
}

bool have_cli() { return fs::exists(SINEW_CLI); }

// `sinew run`'s exit status: 0, or 2 when some frames have no solution (the table is written).
bool sinew_run(const std::string& args) {
  const int status = std::system(("\"" SINEW_CLI "\" run " + args + " >/dev/null 2>&1").c_str());
  return WIFEXITED(status) && (WEXITSTATUS(status) == 0 || WEXITSTATUS(status) == 2);
}

// Frame for frame, the same statuses, solved flags and activations in `ours` as in `written`
// (same number of frames); the number of solved frames.
int expect_same_frames(const Model& model, const MotionActivations& ours, const MotionActivations& written) {
  int known = 0;
  for (int f = 0; f < ours.frames(); ++f) {
    EXPECT_EQ(ours.status[f], written.status[f]) << "frame " << f;
    EXPECT_EQ(ours.known[f], written.known[f]) << "frame " << f;
    known += ours.known[f] != 0;
    for (int i = 0; i < int(model.lines.size()); ++i)
      EXPECT_EQ(ours.activation(i, f), written.activation(i, f)) << model.lines[i].name << " frame " << f;
  }
  return known;
}

// The background run with a hand load held over the motion gives, frame for frame, the
// activations and statuses `sinew run --hand-load` writes for the same load; read back with
// the studio's result reader, they are the same numbers (the writer's are shortest round-trip).
TEST(BackgroundRun, GivesTheActivationsSinewRunWrites) {
  if (!have_cli()) GTEST_SKIP() << "the sinew command line is not built";
  const fs::path dir = work_dir();
  const int frames = 40;
  write(dir / "motion.csv", motion_csv(frames, 0.02, 1.0));
  std::string hand = "time,force.x,force.y,force.z\n";
  for (int f = 0; f < frames; ++f) hand += std::to_string(f * 0.02) + ",0,-15,5\n";
  write(dir / "hand.csv", hand);
  ASSERT_TRUE(sinew_run("--motion " + (dir / "motion.csv").string() + " --hand-load " + (dir / "hand.csv").string() +
                      " --out " + (dir / "result.sto").string()));

  Document doc = make_document(load_default_model());
  doc.loads.use_hand_load = true;
  doc.loads.hand_force = Vec3(0, -15, 5);
  const Motion motion = read_motion(doc.model, (dir / "motion.csv").string());
  const MotionActivations written = read_result(doc.model, motion, (dir / "result.sto").string());

  BackgroundRun run;
  run.start(make_run_request(doc, motion, 1));
  while (!run.finished()) std::this_thread::sleep_for(std::chrono::milliseconds(5));
  EXPECT_EQ(run.error(), "");
  EXPECT_EQ(run.frames_done(), frames);
  const MotionActivations ours = run.take_result();
  ASSERT_EQ(ours.frames(), frames);
  ASSERT_EQ(written.frames(), frames);
  EXPECT_GT(expect_same_frames(doc.model, ours, written), frames / 2);  // the load is one the arm holds: mostly solved
  EXPECT_GT(written.activation.maxCoeff(), 0.01);
  fs::remove_all(dir);
}

// Run's loads from a table, varying over the motion (which the studio's own loads cannot):
// the activations `sinew run --hand-load FILE` and `sinew run --torques FILE` write.
TEST(BackgroundRun, TakesTorquesOrAHandLoadFromAFileAsSinewRunDoes) {
  if (!have_cli()) GTEST_SKIP() << "the sinew command line is not built";
  const fs::path dir = work_dir();
  const int frames = 30;
  write(dir / "motion.csv", motion_csv(frames, 0.02, 1.0));
  std::string hand = "time,force.x,force.y,force.z\n", torques = "time,SC.z,SC.y,GH.x,GH.y,GH.z,UH,UR\n";
  for (int f = 0; f < frames; ++f) {
    hand += std::to_string(f * 0.02) + ",0," + std::to_string(-5.0 - 0.5 * f) + ",2\n";
    torques += std::to_string(f * 0.02) + ",0,0,0,0," + std::to_string(0.2 * f) + "," + std::to_string(0.1 * f) + ",0\n";
  }
  write(dir / "hand.csv", hand);
  write(dir / "torques.csv", torques);
  for (const std::string kind : {"hand-load", "torques"}) {
    SCOPED_TRACE(kind);
    const fs::path loads = dir / (kind == "torques" ? "torques.csv" : "hand.csv");
    ASSERT_TRUE(sinew_run("--motion " + (dir / "motion.csv").string() + " --" + kind + " " + loads.string() + " --out " +
                          (dir / "result.sto").string()));
    Document doc = make_document(load_default_model());
    const Motion motion = read_motion(doc.model, (dir / "motion.csv").string());
    const MotionActivations written = read_result(doc.model, motion, (dir / "result.sto").string());
    BackgroundRun run;
    run.start(make_run_request(doc, motion, 1, loads.string()));
    while (!run.finished()) std::this_thread::sleep_for(std::chrono::milliseconds(5));
    EXPECT_EQ(run.error(), "");
    const MotionActivations ours = run.take_result();
    ASSERT_EQ(ours.frames(), frames);
    ASSERT_EQ(written.frames(), frames);
    EXPECT_GT(expect_same_frames(doc.model, ours, written), frames / 2);
    // The loads vary: the activations do too.
    EXPECT_GT((written.activation.col(frames - 1) - written.activation.col(0)).cwiseAbs().maxCoeff(), 1e-3);
  }
  const Document doc = make_document(load_default_model());
  const Motion motion = read_motion(doc.model, (dir / "motion.csv").string());
  const std::string missing = (dir / "missing.csv").string();
  EXPECT_NE(expect_input_error([&] { make_run_request(doc, motion, 1, missing); }).find("missing.csv"), std::string::npos);
  fs::remove_all(dir);
}

TEST(BackgroundRun, ResultsThatAreNotTheMotionsAreRefused) {
  if (!have_cli()) GTEST_SKIP() << "the sinew command line is not built";
  const fs::path dir = work_dir();
  write(dir / "motion.csv", motion_csv(6, 0.02, 2.0));
  write(dir / "longer.csv", motion_csv(7, 0.02, 2.0));
  write(dir / "later.csv", motion_csv(6, 0.03, 2.0));
  std::string hand = "time,force.x,force.y,force.z\n";
  for (int f = 0; f < 7; ++f) hand += std::to_string(f * 0.02) + ",0,-10,0\n";
  write(dir / "hand7.csv", hand);
  ASSERT_TRUE(sinew_run("--motion " + (dir / "longer.csv").string() + " --hand-load " + (dir / "hand7.csv").string() +
                      " --out " + (dir / "longer.sto").string()));
  ASSERT_TRUE(sinew_run("--motion " + (dir / "motion.csv").string() + " --out " + (dir / "kinematics.csv").string()));
  const Model model = load_default_model();
  const Motion motion = read_motion(model, (dir / "motion.csv").string());
  const std::string rows = expect_input_error([&] { read_result(model, motion, (dir / "longer.sto").string()); });
  EXPECT_NE(rows.find("7 rows"), std::string::npos) << rows;
  EXPECT_NE(rows.find("longer.sto"), std::string::npos) << rows;
  const std::string none = expect_input_error([&] { read_result(model, motion, (dir / "kinematics.csv").string()); });
  EXPECT_NE(none.find("no activation columns"), std::string::npos) << none;
  // The same number of rows at other times.
  const Motion later = read_motion(model, (dir / "later.csv").string());
  std::string six = "time,force.x,force.y,force.z\n";
  for (int f = 0; f < 6; ++f) six += std::to_string(f * 0.02) + ",0,-10,0\n";
  write(dir / "hand6.csv", six);
  ASSERT_TRUE(sinew_run("--motion " + (dir / "motion.csv").string() + " --hand-load " + (dir / "hand6.csv").string() +
                      " --out " + (dir / "six.csv").string()));
  const std::string times = expect_input_error([&] { read_result(model, later, (dir / "six.csv").string()); });
  EXPECT_NE(times.find("field 'time'"), std::string::npos) << times;
  EXPECT_NE(times.find("six.csv:3"), std::string::npos) << times;  // the first row whose time differs
  fs::remove_all(dir);
}

// A long run stops soon after cancel (the run checks between blocks of kColdStartBlock frames)
// and leaves no result; progress counts whole blocks.
TEST(BackgroundRun, CancelStopsARunAndLeavesNoResult) {
  const fs::path dir = work_dir();
  const int frames = 40 * kColdStartBlock;
  write(dir / "long.csv", motion_csv(frames, 0.01, 1.0));
  Document doc = make_document(load_default_model());
  doc.loads.use_hand_load = true;
  doc.loads.hand_force = Vec3(0, -20, 0);
  const Motion motion = read_motion(doc.model, (dir / "long.csv").string());
  BackgroundRun run;
  run.start(make_run_request(doc, motion, 1));
  EXPECT_TRUE(run.running());
  while (run.frames_done() == 0 && run.running()) std::this_thread::sleep_for(std::chrono::milliseconds(2));
  EXPECT_EQ(run.frames_done() % kColdStartBlock, 0);
  const auto t0 = std::chrono::steady_clock::now();
  run.cancel();
  while (!run.finished()) std::this_thread::sleep_for(std::chrono::milliseconds(2));
  const double waited = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_LT(run.frames_done(), frames);
  EXPECT_EQ(run.error(), "cancelled");
  EXPECT_TRUE(run.take_result().empty());
  // A block of 512 frames takes well under a second on one core; allow a loaded machine.
  EXPECT_LT(waited, 5.0);
  fs::remove_all(dir);
}

TEST(BackgroundRun, LoadsARunCannotPoseAreRefused) {
  Document doc = make_document(load_default_model());
  Motion m;
  m.time = {0};
  m.coordinates = {0};
  m.q = {0};
  m.lines = {2};
  // A hand load without the segment weights: `sinew run` cannot leave them out.
  doc.loads.use_hand_load = true;
  doc.settings.segment_weights = false;
  const std::string without = expect_input_error([&] { make_run_request(doc, m, 1); });
  EXPECT_NE(without.find("segment weights"), std::string::npos) << without;
  // Torques stand alone, whatever the weights' setting (as `sinew pose --torque`).
  doc.loads.use_hand_load = false;
  doc.loads.torque[doc.model.coordinate_index("UH")] = 5;
  doc.settings.segment_weights = true;
  const RunRequest r = make_run_request(doc, m, 1);
  EXPECT_FALSE(r.use_hand);
  ASSERT_EQ(r.torques.tau.size(), r.torques.axes.size());
  for (std::size_t k = 0; k < r.torques.axes.size(); ++k)
    EXPECT_EQ(r.torques.tau[k], r.torques.axes[k] == doc.model.coordinate_index("UH") ? 5.0 : 0.0);
}

// With a result shown, the tubes take the result's activations at the frame, not the solve's;
// a frame the result has none for is grey (values unknown), even where the solve has some.
TEST(Playback, TheViewShowsTheResultsFrame) {
  Document doc = make_document(load_default_model());
  doc.loads.use_hand_load = true;
  doc.loads.hand_force = Vec3(0, -20, 0);
  evaluate_document(doc);
  ASSERT_EQ(doc.solve.status, SolveStatus::optimal);
  const int nl = int(doc.model.lines.size());
  Eigen::VectorXd result = Eigen::VectorXd::LinSpaced(nl, 0.0, 1.0);
  SceneOptions o;
  o.shown = {true, result.data()};
  const Scene shown = build_scene(doc, o);
  ASSERT_TRUE(shown.values_known);
  EXPECT_EQ(shown.line_values, result);
  o.shown = {true, nullptr};
  EXPECT_FALSE(build_scene(doc, o).values_known);
  o.shown = {};
  const Scene solved = build_scene(doc, o);
  ASSERT_TRUE(solved.values_known);
  EXPECT_EQ(solved.line_values, doc.solve.activation);
}

TEST(Script, TimelineCommandsParse) {
  const auto e = parse_script("play\nframe 12\nopen motion /tmp/a b.mot  \nrun\nwait run\nscreenshot x.png\npause\n", "s");
  ASSERT_EQ(e.size(), 7u);
  EXPECT_EQ(e[1].key, "frame");
  EXPECT_EQ(e[1].x, 12);
  EXPECT_EQ(e[2].key, "open motion");
  EXPECT_EQ(e[2].text, "/tmp/a b.mot");
  EXPECT_FALSE(takes_frame(e[0]));
  EXPECT_TRUE(takes_frame(e[4]));
  EXPECT_TRUE(takes_frame(e[5]));
  const std::string what = expect_input_error([] { parse_script("play\nframe -1\n", "s.txt"); });
  EXPECT_NE(what.find("s.txt:2"), std::string::npos) << what;
  expect_input_error([] { parse_script("open film x\n", "s.txt"); });
}

}  // namespace
}  // namespace sinew::studio
