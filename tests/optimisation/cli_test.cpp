// `sinew solve`: the seed example end to end, infeasible requests, and bad input.
#include <gtest/gtest.h>

#include "support/run_cli.hpp"

#include <array>
#include <cstdio>
#include <fstream>
#include <string>

#include <yaml-cpp/yaml.h>

namespace {

using sinew::test::CliRun;
constexpr auto run = &sinew::test::run_cli;

std::string write_problem(const std::string& name, const std::string& text) {
  const std::string path = testing::TempDir() + name;
  std::ofstream(path) << text;
  return path;
}

const std::string good_head =
    "muscles: [a, b, c]\naxes: [x, y]\n";

TEST(SolveCommand, SeedExampleJson) {
  const CliRun r = run(std::string("solve --problem ") + SINEW_SOURCE_DIR + "/examples/seed_10_muscles.yaml --json");
  ASSERT_EQ(r.status, 0) << r.output;
  const YAML::Node json = YAML::Load(r.output);  // JSON is YAML
  EXPECT_EQ(json["status"].as<std::string>(), "optimal");
  const double published[] = {0.303, 0.186, 0.445, 0.384, 0, 0, 0, 0, 0.093, 0};  // seed
  const char* names[] = {"brachialis", "brachioradialis", "biceps_long", "biceps_short",
                         "triceps_lateral", "triceps_long", "triceps_medial", "pronator_teres",
                         "supinator", "anconeus"};
  for (int i = 0; i < 10; ++i)
    EXPECT_NEAR(json["activations"][names[i]].as<double>(), published[i], 0.005) << names[i];
  EXPECT_NEAR(json["axes"]["UH_z"]["residual"].as<double>(), 0.0, 1e-9);
  EXPECT_LE(json["axes"]["UH_z"]["range"]["min"].as<double>(), 10.0);
  EXPECT_GE(json["axes"]["UH_z"]["range"]["max"].as<double>(), 10.0);
}

TEST(SolveCommand, SeedExampleTable) {
  const CliRun r = run(std::string("solve --problem ") + SINEW_SOURCE_DIR + "/examples/seed_10_muscles.yaml");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("status: optimal"), std::string::npos);
  EXPECT_NE(r.output.find("brachialis"), std::string::npos);
}

TEST(SolveCommand, InfeasibleIsReportedWithExitTwo) {
  const std::string path = write_problem("infeasible.yaml", good_head +
      "torque_per_activation: [[1, 2, 3], [1, -1, 0]]\ntorques: [100, 0]\n");
  const CliRun r = run("solve --json --problem " + path);
  std::remove(path.c_str());
  EXPECT_EQ(r.status, 2) << r.output;
  const YAML::Node json = YAML::Load(r.output);
  EXPECT_EQ(json["status"].as<std::string>(), "infeasible");
  EXPECT_EQ(json["failing_axes"][0].as<std::string>(), "x");
}

TEST(SolveCommand, HugeMomentArmIsSolvedNotMissed) {
  // The seed example with the brachialis' elbow moment arm at 1e15 N·m: once reported optimal
  // with every activation 0 and the torques missed. The brachialis now makes the UH torque at
  // ~6e-15 and the biceps heads carry UR (claims_test.cpp has the closed form).
  const std::string path = write_problem("huge_arm.yaml",
      "muscles: [brachialis, brachioradialis, biceps_long, biceps_short, triceps_lateral,\n"
      "          triceps_long, triceps_medial, pronator_teres, supinator, anconeus]\n"
      "axes: [UR_z, UH_z]\n"
      "torque_per_activation:\n"
      "  - [0, 0.002, 1.281, 1.112, 0, 0, 0, -0.724, 0.025, 0]\n"
      "  - [1e15, 8.670, 4.833, 4.228, -2.640, -2.617, -2.636, 1.230, 4.012, 0.0112]\n"
      "torques: [1, 10]\n");
  const CliRun r = run("solve --json --problem " + path);
  std::remove(path.c_str());
  ASSERT_EQ(r.status, 0) << r.output;
  const YAML::Node json = YAML::Load(r.output);
  EXPECT_EQ(json["status"].as<std::string>(), "optimal");
  EXPECT_NEAR(json["axes"]["UR_z"]["residual"].as<double>(), 0.0, 1e-8);
  EXPECT_NEAR(json["axes"]["UH_z"]["residual"].as<double>(), 0.0, 1e-8);
  EXPECT_NEAR(json["activations"]["biceps_long"].as<double>(), 1.281 / 2.878134, 1e-6);
  EXPECT_GT(json["activations"]["brachialis"].as<double>(), 0.0);
}

void expect_bad_input(const std::string& name, const std::string& text, const std::string& field,
                      const std::string& line) {
  const std::string path = write_problem(name, text);
  const CliRun r = run("solve --problem " + path);
  std::remove(path.c_str());
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_NE(r.output.find(path + ":" + line), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("'" + field + "'"), std::string::npos) << r.output;
}

TEST(PoseCommand, StressCostBeyondADoubleIsSolvedAndItsCostSaidInLogForm) {
  // 600 kPa^70 is 1e404: the cost is beyond a double (1e345 here), its minimiser is not (the
  // solver works on Σ ((σ_i/σ_max) a_i)^n). The text gives the cost as mantissa and exponent,
  // JSON its log10.
  for (const char* n : {"70", "100 --no-stability"}) {
    const std::string args = std::string("pose --set UH=90 --torque UH=10 --cost stress --exponent ") + n;
    const CliRun text = run(args);
    ASSERT_EQ(text.status, 0) << text.output;
    EXPECT_NE(text.output.find("beyond a double"), std::string::npos) << text.output;
    EXPECT_EQ(text.output.find("objective inf"), std::string::npos) << text.output;
    const CliRun json = run(args + " --json");
    ASSERT_EQ(json.status, 0) << json.output;
    const YAML::Node o = YAML::Load(json.output)["optimisation"];
    EXPECT_EQ(o["status"].as<std::string>(), "optimal");
    EXPECT_TRUE(o["objective"].IsNull()) << json.output.substr(0, 400);
    EXPECT_GT(o["objective_log10"].as<double>(), 308.0);
  }
}

TEST(SolveCommand, BadInputNamesFileLineAndField) {
  expect_bad_input("short_row.yaml", good_head +
      "torque_per_activation:\n  - [1, 2, 3]\n  - [1, 2]\ntorques: [1, 0]\n",
      "torque_per_activation", "5");
  expect_bad_input("nan.yaml", good_head +
      "torque_per_activation: [[1, .nan, 3], [1, 2, 3]]\ntorques: [1, 0]\n",
      "torque_per_activation", "3");
  expect_bad_input("cost.yaml", good_head +
      "torque_per_activation: [[1, 2, 3], [1, 2, 3]]\ntorques: [1, 0]\ncost: least_effort\n",
      "cost", "5");
  expect_bad_input("missing.yaml", good_head + "torque_per_activation: [[1, 2, 3], [1, 2, 3]]\n",
                   "torques", "1");
  expect_bad_input("text.json",
      "{\"muscles\": [\"a\"], \"axes\": [\"x\"],\n \"torque_per_activation\": [[\"one\"]],\n \"torques\": [1]}\n",
      "torque_per_activation", "2");
}

TEST(SolveCommand, MissingFileIsAnError) {
  const CliRun r = run("solve --problem /nonexistent/problem.yaml");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.output.find("/nonexistent/problem.yaml"), std::string::npos);
}

}  // namespace
