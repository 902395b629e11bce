// `sinew run` as a user meets it: example files run, results agree with `sinew pose`,
// bad inputs exit non-zero naming file, line and column, and outputs appear whole or not at all.
#include <gtest/gtest.h>

#include "support/run_cli.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <chrono>
#include <thread>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "sinew/io/read_table.hpp"

namespace sinew {
namespace {

namespace fs = std::filesystem;

using test::CliRun;
constexpr auto cli = &test::run_cli;

class RunCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir = fs::temp_directory_path() / ("sinew_run_cli_" + std::to_string(::getpid()) + "_" +
                                       ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir);
    fs::create_directories(dir);
  }
  void TearDown() override { fs::remove_all(dir); }
  std::string file(const std::string& name, const std::string& text) const {
    const std::string p = (dir / name).string();
    std::ofstream(p, std::ios::binary) << text;
    return p;
  }
  std::string read(const std::string& p) const {
    std::ifstream in(p, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
  }
  // Only the given files are in the folder (no temporary output left behind).
  size_t entries() const { return static_cast<size_t>(std::distance(fs::directory_iterator(dir), fs::directory_iterator{})); }
  fs::path dir;
};

const std::string kExamples = SINEW_SOURCE_DIR "/examples/";

TEST_F(RunCli, ExamplesRun) {
  for (const char* motion : {"arm_raise.mot", "arm_raise.csv"}) {
    const std::string out = (dir / "out.sto").string();
    const CliRun r = cli("run --motion " + kExamples + motion + " --torques " + kExamples + "arm_raise_torques.sto --out " + out +
                         " --lengths --moment-arms --threads 2");
    ASSERT_EQ(r.status, 0) << r.output;
    EXPECT_NE(r.output.find("101 frames"), std::string::npos) << r.output;
    const Table t = read_table(out);
    EXPECT_EQ(t.rows(), 101);
    EXPECT_EQ(t.columns.front(), "status");
    EXPECT_FALSE(*t.in_degrees);
  }
  // With the hand load the girdle is in equilibrium: every frame solved, the thorax pushing;
  // without the ligament SC.y is left to the joint.
  const std::string out = (dir / "hand.sto").string();
  const CliRun r = cli("run --motion " + kExamples + "arm_raise.mot --hand-load " + kExamples +
                       "arm_raise_hand_load.csv --out " + out + " --no-conoid");
  ASSERT_EQ(r.status, 0) << r.output;
  const Table t = read_table(out);
  const int ts = t.column_index("thorax_contact.TS"), ai = t.column_index("thorax_contact.AI");
  ASSERT_GE(ts, 0);
  ASSERT_GE(ai, 0);
  EXPECT_LT(t.column_index("SC.y.torque"), 0) << "SC.y is left to the joint";
  EXPECT_LT(t.column_index("conoid.tension"), 0);
  EXPECT_GE(t.column_index("AC.x.torque"), 0);
  double pushed = 0.0;
  for (int f = 0; f < t.rows(); ++f) {
    EXPECT_EQ(t.at(f, 0), 0.0) << "status at row " << f;
    EXPECT_GE(t.at(f, ts), 0.0);
    EXPECT_GE(t.at(f, ai), 0.0);
    pushed = std::max(pushed, t.at(f, ts) + t.at(f, ai));
  }
  EXPECT_GT(pushed, 1.0);
  EXPECT_EQ(cli("run --motion " + kExamples + "arm_raise.mot --hand-load " + kExamples + "arm_raise_hand_load.csv --out " +
                (dir / "seed.sto").string() + " --seven-axes").status, 0);
  EXPECT_LT(read_table((dir / "seed.sto").string()).column_index("thorax_contact.TS"), 0);
  // By default the ligament is held: SC and AC are balanced about every axis (SC.y a torque
  // column), and its tension is a column.
  const CliRun held = cli("run --motion " + kExamples + "arm_raise.mot --hand-load " + kExamples +
                          "arm_raise_hand_load.csv --out " + (dir / "conoid.sto").string());
  ASSERT_EQ(held.status, 0) << held.output;
  const Table c = read_table((dir / "conoid.sto").string());
  const int tension = c.column_index("conoid.tension");
  ASSERT_GE(tension, 0);
  EXPECT_GE(c.column_index("SC.y.torque"), 0) << "SC.y balanced with the ligament";
  for (int f = 0; f < c.rows(); ++f) {
    EXPECT_EQ(c.at(f, 0), 0.0) << "status at row " << f << " with the ligament";
    EXPECT_GE(c.at(f, tension), -1e-6);  // N: >= 0 to the solver's tolerance
  }
  EXPECT_EQ(cli("run --motion " + kExamples + "arm_raise.mot --torques " + kExamples + "arm_raise_torques.sto --out " +
                (dir / "x.sto").string() + " --seven-axes").status, 1);
}

TEST_F(RunCli, AgreesWithPoseFrameByFrame) {
  // Two frames with known coordinates (degrees); each must give `sinew pose`'s AC angles.
  const std::string motion = file("two.mot",
                                  "two\nversion=1\nnRows=2\nnColumns=9\ninDegrees=yes\nendheader\n"
                                  "time\tSC.z\tSC.y\tSC.x\tGH.z\tGH.y\tGH.x\tUH\tUR\n"
                                  "0\t10\t-30\t25\t40\t10\t20\t90\t0\n"
                                  "0.5\t20\t-25\t20\t70\t-20\t60\t30\t45\n");
  const std::string out = (dir / "two.csv").string();
  ASSERT_EQ(cli("run --motion " + motion + " --out " + out).status, 0);
  const Table t = read_table(out);
  const char* sets[2] = {"--set SC.z=10 --set SC.y=-30 --set SC.x=25 --set GH.z=40 --set GH.y=10 --set GH.x=20 --set UH=90",
                         "--set SC.z=20 --set SC.y=-25 --set SC.x=20 --set GH.z=70 --set GH.y=-20 --set GH.x=60 --set UH=30 --set UR=45"};
  constexpr double kPrinted = 1e-8;  // deg: `pose --json` prints 10 significant digits
  for (int f = 0; f < 2; ++f) {
    const CliRun pose = cli(std::string("pose --json ") + sets[f]);
    ASSERT_EQ(pose.status, 0) << pose.output;
    for (const char* ac : {"AC.z", "AC.y", "AC.x"}) {
      const std::string key = std::string("\"name\":\"") + ac + "\",\"value\":";
      const auto at = pose.output.find(key);
      ASSERT_NE(at, std::string::npos) << pose.output;
      const double degrees = std::strtod(pose.output.c_str() + at + key.size(), nullptr);
      EXPECT_NEAR(t.at(f, t.column_index(ac)) * 180.0 / 3.14159265358979323846, degrees, kPrinted) << ac << " frame " << f;
    }
  }
}

TEST_F(RunCli, ReactionsAgreeWithPose) {
  // One frame, 2.4 kg in the hand: `run --reactions` gives the GH reaction `pose` reports.
  const std::string motion = file("one.mot",
                                  "one\nversion=1\nnRows=1\nnColumns=9\ninDegrees=yes\nendheader\n"
                                  "time\tSC.z\tSC.y\tSC.x\tGH.z\tGH.y\tGH.x\tUH\tUR\n"
                                  "0\t6\t-33\t29\t30\t0\t0\t0\t0\n");
  const std::string hand = file("hand.csv", "time,force.x,force.y,force.z\n0,0,-23.5,0\n");
  const std::string out = (dir / "one.sto").string();
  const CliRun r = cli("run --motion " + motion + " --hand-load " + hand + " --reactions --out " + out);
  ASSERT_EQ(r.status, 0) << r.output;
  const Table t = read_table(out);
  ASSERT_EQ(t.at(0, 0), 0.0);
  // Both balance the whole girdle by default.
  const CliRun pose = cli("pose --json --set SC.z=6 --set SC.y=-33 --set SC.x=29 --set GH.z=30 --hand-load 0,-23.5,0");
  ASSERT_EQ(pose.status, 0) << pose.output;
  const std::string key = "\"joint\":\"GH\",\"force\":[";
  const auto at = pose.output.find(key);
  ASSERT_NE(at, std::string::npos) << pose.output;
  char* next = const_cast<char*>(pose.output.c_str() + at + key.size());
  constexpr double kSolved = 1e-4;  // N: both solve to the solver's tolerance, one warm, one cold
  for (const char* c : {"fx", "fy", "fz"}) {
    const double printed = std::strtod(next, &next);
    ++next;  // the comma
    EXPECT_NEAR(t.at(0, t.column_index(std::string("GH.reaction.") + c)), printed, kSolved) << c;
  }
  // Reactions need something solved.
  const CliRun alone = cli("run --motion " + motion + " --reactions --out " + (dir / "k.sto").string());
  EXPECT_EQ(alone.status, 1);
  EXPECT_NE(alone.output.find("--reactions"), std::string::npos) << alone.output;
}

TEST_F(RunCli, InfeasibleFramesAreWrittenAndExitTwoAsPoseDoes) {
  const std::string motion = file("two.mot",
                                  "two\nversion=1\ninDegrees=yes\nendheader\n"
                                  "time\tSC.z\tSC.y\tSC.x\tGH.z\tGH.y\tGH.x\tUH\tUR\n"
                                  "0\t10\t-30\t25\t40\t10\t20\t90\t0\n"
                                  "0.5\t20\t-25\t20\t70\t-20\t60\t30\t45\n");
  // Frame 2 asks the elbow for 500 N·m, which `sinew pose --torque UH=500` finds infeasible.
  const std::string torques = file("torques.csv", "time,SC_z,SC_y,GH_x,GH_y,GH_z,UH,UR\n0,0,0,0,0,0,5,0\n0.5,0,0,0,0,0,500,0\n");
  const std::string out = (dir / "out.csv").string();
  const CliRun r = cli("run --motion " + motion + " --torques " + torques + " --out " + out);
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("infeasible frames: 1"), std::string::npos) << r.output;
  const Table t = read_table(out);  // written all the same
  ASSERT_EQ(t.rows(), 2);
  EXPECT_EQ(t.at(0, t.column_index("status")), 0.0);
  EXPECT_EQ(t.at(1, t.column_index("status")), 1.0);
  EXPECT_EQ(t.at(1, t.column_index("UH.failing")), 1.0);
}

TEST_F(RunCli, BadMotionNamesFileLineColumnAndWritesNothing) {
  const std::string motion = file("bad.csv", "time,SC.z,SC.y,SC.x,GH.z,GH.y,GH.x,UH,UR\n0,10,-30,25,40,10,20,90,0\n0.1,10,-30,x25,40,10,20,90,0\n");
  const std::string out = file("out.sto", "previous results");
  const CliRun r = cli("run --motion " + motion + " --out " + out);
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.output.find(motion + ":3: field 'SC.x': 'x25' is not a number"), std::string::npos) << r.output;
  EXPECT_EQ(read(out), "previous results");
  EXPECT_EQ(entries(), 2u);
}

TEST_F(RunCli, MissingAndUnknownColumns) {
  const std::string motion = file("m.csv", "time,SC_z,SC_y,SC_x,GH_z,GH_y,GH_x,elbow\n0,10,-30,25,40,10,20,90\n");
  const CliRun r = cli("run --motion " + motion + " --out " + (dir / "o.csv").string());
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.output.find(motion + ":1: field 'elbow': unknown column 'elbow'"), std::string::npos) << r.output;
  const std::string m2 = file("m2.csv", "time,SC_z,SC_y,SC_x,GH_z,GH_y,GH_x\n0,10,-30,25,40,10,20\n");
  const CliRun r2 = cli("run --motion " + m2 + " --out " + (dir / "o.csv").string());
  EXPECT_EQ(r2.status, 1);
  EXPECT_NE(r2.output.find("missing columns for UH, UR"), std::string::npos) << r2.output;
  EXPECT_FALSE(fs::exists(dir / "o.csv"));
}

TEST_F(RunCli, DegreesInARadiansTable) {
  const std::string motion = file("m.sto", "m\ninDegrees=no\nendheader\ntime\tSC.z\tSC.y\tSC.x\tGH.z\tGH.y\tGH.x\tUH\tUR\n0\t0.1\t-0.5\t0.4\t45\t0\t0\t1\t0\n");
  const CliRun r = cli("run --motion " + motion + " --out " + (dir / "o.sto").string());
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.output.find(motion + ":5: field 'GH.z': 45 is beyond 2π"), std::string::npos) << r.output;
  // A CSV in radians, said so on the command line, is also checked.
  const std::string csv = file("m.csv", "time,SC_z,SC_y,SC_x,GH_z,GH_y,GH_x,UH,UR\n0,10,-30,25,40,10,20,90,0\n");
  EXPECT_EQ(cli("run --angles rad --motion " + csv + " --out " + (dir / "o.csv").string()).status, 1);
}

TEST_F(RunCli, TorquesAtOtherTimes) {
  const std::string torques = file("t.sto", "t\nendheader\ntime\tSC_z\tSC_y\tGH_x\tGH_y\tGH_z\tUH\tUR\n0\t0\t0\t0\t0\t0\t1\t0\n");
  const CliRun r = cli("run --motion " + kExamples + "arm_raise.mot --torques " + torques + " --out " + (dir / "o.sto").string());
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.output.find(torques + ":4: field 'time'"), std::string::npos) << r.output;
}

TEST_F(RunCli, HandLoadColumns) {
  const std::string bad = file("h.csv", "time,force.x,force_y,forse.z\n0,0,-10,0\n");
  const CliRun r = cli("run --motion " + kExamples + "arm_raise.mot --hand-load " + bad + " --out " + (dir / "o.sto").string());
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.output.find(bad + ":1: field 'forse.z': unknown column 'forse.z', did you mean 'force.z'"), std::string::npos)
      << r.output;
  const std::string both = cli("run --motion " + kExamples + "arm_raise.mot --hand-load " + kExamples +
                               "arm_raise_hand_load.csv --torques " + kExamples + "arm_raise_torques.sto --out " +
                               (dir / "o.sto").string())
                               .output;
  EXPECT_NE(both.find("not both"), std::string::npos) << both;
}

TEST_F(RunCli, RefusesToOverwriteAnInput) {
  const std::string motion = (dir / "arm.mot").string();
  fs::copy_file(kExamples + "arm_raise.mot", motion);
  const std::string before = read(motion);
  const CliRun r = cli("run --motion " + motion + " --out " + (dir / "." / "arm.mot").string());
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.output.find("refusing to overwrite an input"), std::string::npos) << r.output;
  EXPECT_EQ(read(motion), before);
  EXPECT_EQ(entries(), 1u);
}

TEST_F(RunCli, CostChangesTheActivations) {
  const std::string args = "run --motion " + kExamples + "arm_raise.mot --torques " + kExamples + "arm_raise_torques.sto --out ";
  const std::string squares = (dir / "squares.sto").string(), max = (dir / "max.sto").string();
  ASSERT_EQ(cli(args + squares).status, 0);
  const CliRun r = cli(args + max + " --cost min_max");
  ASSERT_EQ(r.status, 0) << r.output;
  const Table a = read_table(squares), b = read_table(max);
  ASSERT_EQ(a.columns, b.columns);
  // Σ a² spreads the load; min/max lowers the largest activation of every frame.
  double largest_a = 0.0, largest_b = 0.0;
  int lower = 0;
  for (int f = 0; f < a.rows(); ++f) {
    double fa = 0.0, fb = 0.0;
    for (size_t c = 0; c < a.columns.size(); ++c)
      if (a.columns[c].ends_with(".activation")) {
        fa = std::max(fa, a.at(f, static_cast<int>(c)));
        fb = std::max(fb, b.at(f, static_cast<int>(c)));
      }
    constexpr double kLpTolerance = 1e-9;  // the LP's optimality tolerance on max a
    EXPECT_LE(fb, fa + kLpTolerance) << "frame " << f;
    lower += fb < fa - 1e-6;
    largest_a = std::max(largest_a, fa);
    largest_b = std::max(largest_b, fb);
  }
  EXPECT_GT(lower, 0) << "--cost min_max changed nothing";
  EXPECT_NE(read(max).find("cost=min_max"), std::string::npos);
  // (Without stability: with it the dual method stalls at 2 of the 101 frames for p = 3,
  // docs/joint_loads.md "Known limits".)
  EXPECT_EQ(cli(args + max + " --cost sum_power --exponent 3 --no-stability").status, 0);
  EXPECT_NE(read(max).find("cost=sum_power exponent 3"), std::string::npos);
}

TEST_F(RunCli, BadCostIsRefusedBeforeAnythingIsWritten) {
  const std::string args = "run --motion " + kExamples + "arm_raise.mot --torques " + kExamples + "arm_raise_torques.sto --out ";
  const std::string out = (dir / "o.sto").string();
  const CliRun unknown = cli(args + out + " --cost sum_sqares");
  EXPECT_EQ(unknown.status, 1);
  EXPECT_NE(unknown.output.find("'--cost sum_sqares': unknown criterion"), std::string::npos) << unknown.output;
  EXPECT_NE(unknown.output.find("sum_squares"), std::string::npos) << unknown.output;
  const CliRun no_p = cli(args + out + " --cost sum_power");
  EXPECT_EQ(no_p.status, 1);
  EXPECT_NE(no_p.output.find("needs --exponent"), std::string::npos) << no_p.output;
  for (const char* p : {"0.5", "-1", "nan", "inf"}) {
    const CliRun r = cli(args + out + " --cost stress --exponent " + p);
    EXPECT_EQ(r.status, 1) << p << ": " << r.output;
  }
  EXPECT_EQ(entries(), 0u);
}

// Starts `sinew run` on a motion long enough to be still running many seconds later (even in
// Release) and returns its pid once it writes its temporary output (the motion has been read).
pid_t start_long_run(const fs::path& dir, const std::string& motion_path, const std::string& out) {
  constexpr int kFrames = 200000;
  std::string text = "time,SC_z,SC_y,SC_x,GH_z,GH_y,GH_x,UH,UR\n";
  for (int f = 0; f < kFrames; ++f)
    text += std::to_string(0.001 * f) + ",6,-33,29," + std::to_string(10 + 60 * std::sin(1e-3 * f)) + ",0,0,10,0\n";
  std::ofstream(motion_path, std::ios::binary) << text;
  const pid_t child = fork();
  if (child == 0) {
    const int null = ::open("/dev/null", O_WRONLY);
    ::dup2(null, STDOUT_FILENO);
    ::dup2(null, STDERR_FILENO);
    ::execl(SINEW_CLI, SINEW_CLI, "run", "--motion", motion_path.c_str(), "--out", out.c_str(), "--threads", "1",
            static_cast<char*>(nullptr));
    ::_exit(127);
  }
  constexpr auto kPoll = std::chrono::milliseconds(10);
  constexpr int kPolls = 6000;  // 60 s: reading 200 000 rows under ASan
  for (int polls = 0; child > 0 && !test::writes_temporary_in(child, dir) && polls < kPolls; ++polls)
    std::this_thread::sleep_for(kPoll);
  std::this_thread::sleep_for(10 * kPoll);  // into the frames
  return child;
}

TEST_F(RunCli, InterruptExits130AndWritesNothing) {
  const std::string out = file("out.sto", "previous results");
  const pid_t child = start_long_run(dir, (dir / "long.csv").string(), out);
  ASSERT_GT(child, 0);
  ::kill(child, SIGINT);
  int raw = 0;
  ASSERT_EQ(::waitpid(child, &raw, 0), child);
  ASSERT_TRUE(WIFEXITED(raw)) << "killed by signal " << (WIFSIGNALED(raw) ? WTERMSIG(raw) : 0);
  EXPECT_EQ(WEXITSTATUS(raw), 130);
  EXPECT_EQ(read(out), "previous results");
  EXPECT_EQ(entries(), 2u);  // the motion and the untouched output: no temporary left
}

TEST_F(RunCli, KilledRunLeavesNothingAndTheNextRunSucceeds) {
  // SIGKILL gives the program no chance to clean up: what it leaves is what the scheme leaves.
  const std::string out = file("out.sto", "previous results");
  const pid_t child = start_long_run(dir, (dir / "long.csv").string(), out);
  ASSERT_GT(child, 0);
  ASSERT_TRUE(test::writes_temporary_in(child, dir)) << "the run never started writing";
  ::kill(child, SIGKILL);
  int raw = 0;
  ASSERT_EQ(::waitpid(child, &raw, 0), child);
  ASSERT_TRUE(WIFSIGNALED(raw));
  EXPECT_EQ(read(out), "previous results");
  EXPECT_EQ(entries(), 2u) << "a killed run left a file beside its output";
  const CliRun again = cli("run --motion " + kExamples + "arm_raise.mot --out " + out);
  EXPECT_EQ(again.status, 0) << again.output;
  EXPECT_EQ(entries(), 2u);
  EXPECT_NE(read(out).find("endheader"), std::string::npos);
}

TEST_F(RunCli, OutputExtensionAndHelp) {
  const CliRun r = cli("run --motion " + kExamples + "arm_raise.mot --out " + (dir / "o.txt").string());
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.output.find("use .sto, .mot (OpenSim) or .csv"), std::string::npos) << r.output;
  EXPECT_EQ(cli("run --help").status, 0);
  EXPECT_EQ(cli("bench --help").status, 0);
}

TEST_F(RunCli, BenchReportsStages) {
  const CliRun r = cli("bench --json --postures 200 --rounds 3");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("\"kinematics\":"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("\"whole frame\":"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace sinew
