// Running whole motions: the output equals evaluate() called frame by frame, results do not
// depend on the thread count (bit for bit), and cancelling stops the run.
#include <gtest/gtest.h>

#include <array>
#include <atomic>

#include "sinew/batch/run_motion.hpp"
#include "sinew/batch/sweep.hpp"
#include "sinew/evaluate.hpp"
#include "sinew/io/read_table.hpp"
#include "sinew/io/write_table.hpp"
#include "sinew/loads/static_torques.hpp"
#include "sinew/model/load_model.hpp"

namespace sinew {
namespace {

#ifdef __SANITIZE_ADDRESS__
constexpr int kFrames = 3 * kColdStartBlock + 17;  // ~10x slower under ASan
#else
constexpr int kFrames = 8 * kColdStartBlock + 123;  // not a whole number of blocks
#endif

// Runs and returns the whole output table text (header + rows), as the CLI writes it.
std::string run_text(const Model& model, const Motion& motion, const RunSettings& settings, TableFormat format,
                     RunSummary* summary = nullptr) {
  TableHeader header;
  header.columns = make_run_layout(model, settings, RunLoads{}).columns;
  header.rows = motion.frames();
  std::string text = format_header(format, header);
  long last_done = 0;
  const RunSummary s = run_motion(model, motion, RunLoads{}, settings, format, [&](const std::string& rows, long done) {
    EXPECT_GT(done, last_done);  // in order, growing
    last_done = done;
    text += rows;
  });
  EXPECT_EQ(last_done, motion.frames());
  if (summary) *summary = s;
  return text;
}

TEST(RunMotion, LineCrossingFollowsTheTree) {
  const Model m = load_default_model();
  const auto crosses = [&](const char* line, const char* coordinate) {
    const int l = m.line_index(line), q = m.coordinate_index(coordinate);
    EXPECT_GE(l, 0) << line;
    return line_crosses(m, l, q);
  };
  EXPECT_TRUE(crosses("trapezius_upper", "SC.z"));   // thorax to scapula
  EXPECT_TRUE(crosses("trapezius_upper", "AC.y"));
  EXPECT_FALSE(crosses("trapezius_upper", "GH.x"));
  EXPECT_FALSE(crosses("biceps_long", "SC.z"));      // scapula to radius
  EXPECT_TRUE(crosses("biceps_long", "GH.y"));
  EXPECT_TRUE(crosses("biceps_long", "UR"));
  EXPECT_TRUE(crosses("brachialis", "UH"));          // humerus to ulna
  EXPECT_FALSE(crosses("brachialis", "UR"));
  EXPECT_FALSE(crosses("brachialis", "GH.z"));
}

TEST(RunMotion, OutputIsEvaluateFrameByFrame) {
  const Model model = load_default_model();
  const Motion motion = sweep_motion(model, kFrames);
  RunSettings settings;
  settings.lengths = settings.moment_arms = true;
  settings.threads = 2;
  RunSummary summary;
  const Table out = parse_table(run_text(model, motion, settings, TableFormat::storage, &summary), "run", TableFormat::storage);
  EXPECT_EQ(summary.frames, kFrames);
  EXPECT_EQ(summary.invalid_postures, 0);
  ASSERT_EQ(out.rows(), kFrames);
  EXPECT_EQ(out.time, motion.time);

  // An independent route: every frame from a freshly made Data (no warm start at all). The
  // run warm-starts, so agreement is to the solvers' tolerances, not to the bit.
  constexpr double kAngleTolerance = 1e-9;   // rad; the scapula solve converges to 1e-12 m
  constexpr double kLengthTolerance = 1e-9;  // m; wrapping converges to 1e-10 m
  const RunLayout layout = make_run_layout(model, settings, RunLoads{});
  for (int f = 0; f < kFrames; f += 7) {
    Data d = make_data(model);
    evaluate_frame(model, motion, f, d);
    ASSERT_EQ(d.scapulothoracic.status, ScapulothoracicStatus::converged);
    EXPECT_EQ(out.at(f, out.column_index("status")), 0.0);
    int clamped = 0;
    for (const LimitReport r : d.limit_report) clamped += r != LimitReport::within;
    EXPECT_EQ(out.at(f, out.column_index("clamped")), clamped);
    for (const char* ac : {"AC.z", "AC.y", "AC.x"})
      EXPECT_NEAR(out.at(f, out.column_index(ac)), d.q[model.coordinate_index(ac)], kAngleTolerance) << ac << " frame " << f;
    for (int i = 0; i < static_cast<int>(model.lines.size()); ++i) {
      const double length = out.at(f, out.column_index(model.lines[i].name + ".length"));
      EXPECT_GT(length, 0.0);
      EXPECT_NEAR(length, d.lines[i].length, kLengthTolerance) << model.lines[i].name << " frame " << f;
    }
    for (const auto& [q, i] : layout.moment_arms)
      EXPECT_NEAR(out.at(f, out.column_index(model.lines[i].name + ".moment_arm." + model.coordinates[q].name)),
                  d.moment_arms(q, i), kLengthTolerance);
  }
}

TEST(RunMotion, ThreadCountDoesNotChangeABit) {
  const Model model = load_default_model();
  const Motion motion = sweep_motion(model, kFrames);
  RunSettings settings;
  settings.lengths = settings.moment_arms = true;
  settings.threads = 1;
  const std::string one = run_text(model, motion, settings, TableFormat::csv);
  for (int threads : {2, 3, 5}) {
    settings.threads = threads;
    const std::string many = run_text(model, motion, settings, TableFormat::csv);
    ASSERT_EQ(one.size(), many.size()) << threads << " threads";
    EXPECT_TRUE(one == many) << threads << " threads: output differs";
  }
  // And the numbers round-trip exactly, so equal text is equal doubles.
  const Table a = parse_table(one, "one", TableFormat::csv);
  EXPECT_EQ(a.rows(), kFrames);
}

TEST(RunMotion, WarmStartWithinBlocksColdAtBoundaries) {
  // A frame's result depends only on its own block: running the motion from a block boundary
  // gives the same bits for the frames after it.
  const Model model = load_default_model();
  const Motion full = sweep_motion(model, 3 * kColdStartBlock);
  Motion tail = full;
  const size_t skip = kColdStartBlock, width = full.coordinates.size();
  tail.time.erase(tail.time.begin(), tail.time.begin() + skip);
  tail.lines.erase(tail.lines.begin(), tail.lines.begin() + skip);
  tail.q.erase(tail.q.begin(), tail.q.begin() + skip * width);
  RunSettings settings;
  settings.lengths = true;
  const Table a = parse_table(run_text(model, full, settings, TableFormat::csv), "a", TableFormat::csv);
  const Table b = parse_table(run_text(model, tail, settings, TableFormat::csv), "b", TableFormat::csv);
  for (int r = 0; r < b.rows(); ++r)
    for (int c = 0; c < b.cols(); ++c) ASSERT_EQ(a.at(r + kColdStartBlock, c), b.at(r, c)) << "row " << r << " col " << c;
}

TEST(RunMotion, HandLoadGivesTheStaticTorques) {
  const Model model = load_default_model();
  const Motion motion = sweep_motion(model, kColdStartBlock + 50);
  HandLoadSeries hand;
  for (int f = 0; f < motion.frames(); ++f)
    for (double v : {1.0 + f * 1e-3, -20.0, 3.0, 0.1, 0.0, -0.2}) hand.values.push_back(v);
  RunLoads loads;
  loads.hand = &hand;
  loads.axes = default_constrained_axes(model);
  ASSERT_EQ(loads.axes.size(), 7u);
  RunSettings settings;
  settings.threads = 2;
  TableHeader header;
  const RunLayout layout = make_run_layout(model, settings, loads);
  header.columns = layout.columns;
  std::string text = format_header(TableFormat::csv, header);
  run_motion(model, motion, loads, settings, TableFormat::csv, [&](const std::string& rows, long) { text += rows; });
  const Table out = parse_table(text, "o", TableFormat::csv);
  constexpr double kTorqueTolerance = 1e-9;  // N·m; postures agree to the scapula solve's tolerance
  Eigen::VectorXd tau(static_cast<Eigen::Index>(model.coordinates.size()));
  for (int f = 0; f < motion.frames(); f += 13) {
    Data d = make_data(model);
    evaluate_frame(model, motion, f, d);
    const double* h = hand.frame(f);
    static_torques(model, d, HandLoad{Vec3(h[0], h[1], h[2]), Vec3(h[3], h[4], h[5])}, true, tau);
    for (const int q : layout.axes)  // the girdle's rows and the arm's, as asked
      EXPECT_NEAR(out.at(f, out.column_index(model.coordinates[q].name + ".torque")), tau[q], kTorqueTolerance)
          << model.coordinates[q].name << " frame " << f;
  }
}

TEST(RunMotion, CancelStops) {
  const Model model = load_default_model();
  const Motion motion = sweep_motion(model, 4 * kColdStartBlock);
  std::atomic<bool> cancel{false};
  RunSettings settings;
  settings.threads = 2;
  settings.cancel = &cancel;
  long blocks = 0;
  EXPECT_THROW(run_motion(model, motion, RunLoads{}, settings, TableFormat::csv,
                          [&](const std::string&, long) {
                            ++blocks;
                            cancel = true;
                          }),
               std::runtime_error);
  EXPECT_EQ(blocks, 1);
}

TEST(RunMotion, InvalidPostureIsFlaggedNotInvented) {
  // A girdle posture with no scapulothoracic contact: the frame says so and carries zeros.
  const Model model = load_default_model();
  Motion motion = sweep_motion(model, 3);
  // SC at its elevated, retracted corner: the guide points cannot both reach the thorax.
  constexpr double kDeg = 3.14159265358979323846 / 180.0;
  const double corner[][2] = {{0, 35 * kDeg}, {1, -20 * kDeg}, {2, 26.5 * kDeg}};  // SC.z, SC.y, SC.x
  const size_t width = motion.coordinates.size();
  for (const auto& [name, value] : corner) {
    const int q = model.coordinate_index(std::array{"SC.z", "SC.y", "SC.x"}[static_cast<int>(name)]);
    for (size_t k = 0; k < width; ++k)
      if (motion.coordinates[k] == q) motion.q[width + k] = value;
  }
  Data d = make_data(model);
  evaluate_frame(model, motion, 1, d);
  ASSERT_NE(d.scapulothoracic.status, ScapulothoracicStatus::converged) << "the corner posture has a contact pose";
  RunSettings settings;
  settings.lengths = true;
  RunSummary s;
  const Table out = parse_table(run_text(model, motion, settings, TableFormat::csv, &s), "o", TableFormat::csv);
  EXPECT_EQ(s.invalid_postures, 1);
  EXPECT_EQ(s.first_invalid, 1);
  EXPECT_EQ(out.at(1, 0), static_cast<double>(FrameStatus::invalid_posture));
  EXPECT_EQ(out.at(1, out.column_index("deltoid_lateral.length")), 0.0);
  EXPECT_EQ(out.at(2, 0), 0.0);
}

}  // namespace
}  // namespace sinew
