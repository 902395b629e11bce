// The command line as a user meets it: exit codes, messages, JSON.
#include <gtest/gtest.h>

#include "support/run_cli.hpp"

#include <array>
#include <cstdio>
#include <string>

namespace {

using sinew::test::CliRun;
constexpr auto run = &sinew::test::run_cli;

TEST(Cli, PoseOfTheDefaultModel) {
  const CliRun r = run("pose --set GH.z=30 --set UH=90");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("GH.z"), std::string::npos);
  EXPECT_NE(r.output.find("solved (scapulothoracic)"), std::string::npos);
  EXPECT_NE(r.output.find("converged"), std::string::npos);
}

TEST(Cli, PoseJson) {
  const CliRun r = run("pose --set UH=90 --json");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_EQ(r.output.front(), '{');
  EXPECT_NE(r.output.find("\"name\":\"UH\",\"value\":90"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("\"status\":\"converged\""), std::string::npos);
}

TEST(Cli, UnknownCoordinateListsValidOnes) {
  const CliRun r = run("pose --set GH.q=10");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.output.find("unknown coordinate 'GH.q'"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("GH.z"), std::string::npos);
}

TEST(Cli, OutsideLimitsClampedOrRefused) {
  const CliRun clamped = run("pose --set UH=170");
  EXPECT_EQ(clamped.status, 0);
  EXPECT_NE(clamped.output.find("clamped (asked 170.00)"), std::string::npos) << clamped.output;
  const CliRun strict = run("pose --strict --set UH=170");
  EXPECT_EQ(strict.status, 1);
  EXPECT_NE(strict.output.find("outside the limits"), std::string::npos) << strict.output;
}

TEST(Cli, MalformedValue) {
  const CliRun r = run("pose --set UH=ninety");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.output.find("'ninety' is not a number"), std::string::npos) << r.output;
}

TEST(Cli, CheckModel) {
  const CliRun ok = run("check-model " SINEW_SOURCE_DIR "/models/default_arm.yaml");
  EXPECT_EQ(ok.status, 0) << ok.output;
  EXPECT_NE(ok.output.find("ok"), std::string::npos);
  const CliRun missing = run("check-model /nonexistent.yaml");
  EXPECT_EQ(missing.status, 1);
  EXPECT_NE(missing.output.find("/nonexistent.yaml"), std::string::npos) << missing.output;
}

TEST(Cli, HelpEverywhere) {
  EXPECT_EQ(run("--help").status, 0);
  EXPECT_EQ(run("pose --help").status, 0);
  EXPECT_EQ(run("check-model --help").status, 0);
}

}  // namespace

namespace {

TEST(Cli, PoseSolvesActivationsForTorques) {
  const CliRun r = run("pose --set UH=90 --torque UH=10 --json");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("\"status\":\"optimal\""), std::string::npos);
  EXPECT_NE(r.output.find("\"activations\":{"), std::string::npos);
  EXPECT_NE(r.output.find("\"path\":[["), std::string::npos);  // sampled wrapped paths
}

TEST(Cli, PoseReportsInfeasibleTorquesWithTheFailingAxis) {
  const CliRun r = run("pose --torque UH=500");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("infeasible"), std::string::npos);
  EXPECT_NE(r.output.find("cannot be met: UH"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("activation  force"), std::string::npos) << "no activations for an infeasible request";
}

TEST(Cli, PoseHandLoadAndBadLoads) {
  const CliRun ok = run("pose --set UH=90 --hand-load 0,-20,0");
  EXPECT_EQ(ok.status, 0) << ok.output;
  EXPECT_NE(ok.output.find("optimal"), std::string::npos);
  EXPECT_EQ(run("pose --hand-load 0,-20").status, 1);
  EXPECT_EQ(run("pose --torque SC.y=3").status, 1);
  EXPECT_EQ(run("pose --torque UH=8 --cost sum_sqares").status, 1);
  EXPECT_NE(run("pose --torque UH=8 --cost sum_sqares").output.find("did you mean 'sum_squares'"), std::string::npos);
}

}  // namespace
