// The command line as a user meets it: exit codes, messages, JSON.
#include <gtest/gtest.h>

#include <cmath>

#include <yaml-cpp/yaml.h>

#include "support/run_cli.hpp"

#include <array>
#include <cstdio>
#include <fstream>
#include <sstream>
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

// The humerothoracic limits (docs/model_file.md, Range of motion): at the default girdle GH = 0
// hangs the humerus with its frame parallel to the thorax, so GH.y alone is its axial rotation,
// and 80° of internal rotation at the side exceeds the default model's 70° ([AAOS]).
TEST(Cli, PoseOutsideTheHumerothoracicLimitsNotedOrRefused) {
  const CliRun noted = run("pose --set GH.y=80");
  EXPECT_EQ(noted.status, 0) << noted.output;
  EXPECT_NE(noted.output.find("note: humerus internal rotation 80.0° exceeds the"), std::string::npos) << noted.output;
  const CliRun strict = run("pose --strict --set GH.y=80");
  EXPECT_EQ(strict.status, 1);
  EXPECT_NE(strict.output.find("'--set': humerus internal rotation 80.0° exceeds the"), std::string::npos) << strict.output;
  EXPECT_NE(strict.output.find("humerothoracic limit at"), std::string::npos) << strict.output;
  EXPECT_EQ(run("pose --strict --set GH.y=60").status, 0);
}

TEST(Cli, SweepLabelsStepsOutsideTheHumerothoracicLimitsOrRefusesThem) {
  const std::string sweep = "sweep --coordinate GH.y --from 0 --to 90 --step 10 --lines deltoid_lateral";
  const CliRun labelled = run(sweep);
  EXPECT_EQ(labelled.status, 0) << labelled.output;
  // 70, 80 and 90 exceed the internal rotation at the default arm's 1.5° of elevation (69.8°:
  // 70° at the side, 55° at 90°, linear); 0-60 do not.
  int outside = 0;
  std::istringstream rows(labelled.output);
  for (std::string row; std::getline(rows, row);)
    outside += row.find("outside the humerothoracic internal_rotation limit") != std::string::npos;
  EXPECT_EQ(outside, 3) << labelled.output;
  EXPECT_NE(labelled.output.find("3 of 10 steps lie outside the humerothoracic limits"), std::string::npos) << labelled.output;
  const CliRun strict = run(sweep + " --strict");
  EXPECT_EQ(strict.status, 1);
  EXPECT_NE(strict.output.find("'--coordinate GH.y at 70': humerus internal rotation 70.0° exceeds the 69.8°"),
            std::string::npos)
      << strict.output;
  EXPECT_EQ(strict.output.find("deltoid_lateral"), std::string::npos) << "nothing is written before the refusal";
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

TEST(Cli, CheckModelListsTheConstraints) {
  // The default model's glenoid cone is DAS3's (Blana et al. 2008 / Chadwick et al. 2014:
  // 44.37 x 38.55 deg); its contact and humerothoracic sections are named.
  const CliRun r = run("check-model --list");
  EXPECT_EQ(r.status, 0) << r.output;
  for (const char* expected : {"44.37 deg (superior-inferior) x 38.55 deg (anterior-posterior)",
                               "scapulothoracic contact: joint AC", "humerothoracic range of motion",
                               "largest elevation, deg, by plane", "axial rotation, deg (internal / external)",
                               "kept clear of the thorax"})
    EXPECT_NE(r.output.find(expected), std::string::npos) << expected << "\n" << r.output;
  // A model without them (OpenSim's arm26: no girdle, no limits) lists none of them.
  const std::string arm26 = std::string(SINEW_SHARED_DIR) + "/reference/arm26/arm26.osim";
  if (!std::ifstream(arm26)) GTEST_SKIP() << arm26 << " is absent: the model without constraints is not checked";
  const CliRun plain = run("check-model --list " + arm26);
  EXPECT_EQ(plain.status, 0) << plain.output;
  for (const char* absent : {"scapulothoracic contact", "glenohumeral stability", "humerothoracic"})
    EXPECT_EQ(plain.output.find(absent), std::string::npos) << absent << "\n" << plain.output;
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
  // Without the ligament the clavicle's protraction is left to SC.
  const CliRun free = run("pose --torque SC.y=3 --no-conoid");
  EXPECT_EQ(free.status, 1);
  EXPECT_NE(free.output.find("drop --no-conoid"), std::string::npos) << free.output;
  EXPECT_EQ(run("pose --torque UH=8 --cost sum_sqares").status, 1);
  EXPECT_NE(run("pose --torque UH=8 --cost sum_sqares").output.find("did you mean 'sum_squares'"), std::string::npos);
}

TEST(Cli, PoseReportsJointReactionsWithTheSolve) {
  // 2.4 kg in the hand, arm abducted 30°, the seed's seven axes: docs/joint_loads.md quotes this case.
  const CliRun r = run("pose --set GH.z=30 --hand-load 0,-23.5,0 --seven-axes --json");
  ASSERT_EQ(r.status, 0) << r.output;
  const YAML::Node json = YAML::Load(r.output);  // JSON is YAML
  const YAML::Node reactions = json["joint_reactions"];
  ASSERT_TRUE(reactions.IsSequence()) << r.output;
  const char* joints[] = {"SC", "AC", "GH", "UH", "UR", "hand"};
  ASSERT_EQ(reactions.size(), 6u);
  for (size_t j = 0; j < 6; ++j) {
    EXPECT_EQ(reactions[j]["joint"].as<std::string>(), joints[j]);
    for (const char* key : {"force", "moment", "force_proximal", "moment_proximal"})
      EXPECT_EQ(reactions[j][key].size(), 3u) << joints[j] << " " << key;
  }
  // The wrist (the weld to the hand) holds the hand's weight, 0.525 kg × 9.81 m/s² (the model's
  // hand mass), and the 23.5 N load: no muscle inserts on the hand.
  const YAML::Node wrist = reactions[5];
  EXPECT_NEAR(wrist["force"][0].as<double>(), 0.0, 1e-9);
  EXPECT_NEAR(wrist["force"][1].as<double>(), 23.5 + 0.525 * 9.81, 1e-7);
  EXPECT_NEAR(wrist["magnitude"].as<double>(), 23.5 + 0.525 * 9.81, 1e-7);
  // All three GH axes are constrained: the muscles balance every GH moment, the joint carries none.
  const YAML::Node gh = reactions[2];
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(gh["moment"][k].as<double>(), 0.0, 1e-6);
  EXPECT_GT(gh["magnitude"].as<double>(), 100.0);
  EXPECT_TRUE(gh["loaded"].as<bool>());
  EXPECT_TRUE(gh["compressive"].as<bool>());
  EXPECT_LT(gh["angle_deg"].as<double>(), 38.55);
  EXPECT_TRUE(gh["inside_glenoid"].as<bool>());
  EXPECT_FALSE(reactions[0]["angle_deg"].IsDefined()) << "only GH is judged against the glenoid";
  // Golden: the numbers docs/joint_loads.md quotes for this case (update both together). Σ a² has
  // one optimum, so any correct solver gives them.
  EXPECT_NEAR(gh["magnitude"].as<double>(), 892.5, 0.05);
  EXPECT_NEAR(gh["angle_deg"].as<double>(), 5.1, 0.05);

  const CliRun table = run("pose --set GH.z=30 --hand-load 0,-23.5,0");
  ASSERT_EQ(table.status, 0) << table.output;
  EXPECT_NE(table.output.find("Joint reactions"), std::string::npos) << table.output;
  EXPECT_NE(table.output.find("GH in the glenoid:"), std::string::npos) << table.output;
  // No solve, no reactions; an infeasible request reports no activations and so no reactions.
  EXPECT_EQ(run("pose --set GH.z=30").output.find("Joint reactions"), std::string::npos);
  EXPECT_EQ(run("pose --torque UH=500").output.find("Joint reactions"), std::string::npos);
  EXPECT_EQ(run("pose --torque UH=500 --json").output.find("joint_reactions"), std::string::npos);
}

TEST(Cli, PoseBalancesTheGirdleWithTheThoraxContact) {
  // By default the girdle is in equilibrium: the thorax presses on the scapula at TS and AI,
  // the conoid ligament pulls it towards the clavicle, and SC and AC carry no moment; with
  // --no-conoid SC carries the moment about SC.y, the clavicle's protraction
  // (loads/girdle_equilibrium.hpp).
  const CliRun r = run("pose --set GH.z=30 --hand-load 0,-23.5,0 --json");
  ASSERT_EQ(r.status, 0) << r.output;
  const YAML::Node json = YAML::Load(r.output);
  const YAML::Node contact = json["thorax_contact"];
  ASSERT_TRUE(contact.IsSequence()) << r.output;
  ASSERT_EQ(contact.size(), 2u);
  EXPECT_EQ(contact[0]["point"].as<std::string>(), "TS");
  EXPECT_EQ(contact[1]["point"].as<std::string>(), "AI");
  for (size_t k = 0; k < 2; ++k) {
    EXPECT_GE(contact[k]["magnitude"].as<double>(), 0.0);
    // The push is along the outward normal: compressive.
    double along = 0.0;
    for (int i = 0; i < 3; ++i) along += contact[k]["force"][i].as<double>() * contact[k]["normal"][i].as<double>();
    EXPECT_NEAR(along, contact[k]["magnitude"].as<double>(), 1e-6);
  }
  const YAML::Node conoid = json["conoid"];
  ASSERT_TRUE(conoid.IsMap()) << r.output;
  EXPECT_GE(conoid["tension"].as<double>(), 0.0);
  double unit = 0.0;
  for (int i = 0; i < 3; ++i) unit += std::pow(conoid["direction"][i].as<double>(), 2);
  EXPECT_NEAR(unit, 1.0, 1e-9);
  const YAML::Node reactions = json["joint_reactions"];
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(reactions[1]["moment"][k].as<double>(), 0.0, 1e-6) << "AC";
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(reactions[0]["moment"][k].as<double>(), 0.0, 1e-6) << "SC";
  // Without the ligament SC carries the moment about SC.y.
  const CliRun loose = run("pose --set GH.z=30 --hand-load 0,-23.5,0 --no-conoid --json");
  ASSERT_EQ(loose.status, 0) << loose.output;
  const YAML::Node loose_json = YAML::Load(loose.output);
  EXPECT_FALSE(loose_json["conoid"]) << "no conoid key without the ligament";
  const YAML::Node sc_loose = loose_json["joint_reactions"][0]["moment"];
  EXPECT_GT(std::abs(sc_loose[0].as<double>()) + std::abs(sc_loose[1].as<double>()) + std::abs(sc_loose[2].as<double>()), 1.0);
  const CliRun full = run("pose --set GH.z=30 --hand-load 0,-23.5,0 --no-conoid --balance-sc-y --json");
  ASSERT_EQ(full.status, 0) << full.output;
  const YAML::Node sc = YAML::Load(full.output)["joint_reactions"][0];
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(sc["moment"][k].as<double>(), 0.0, 1e-6) << "SC with --balance-sc-y";
  // The table says how the girdle was balanced, and names the contact.
  const CliRun table = run("pose --set GH.z=30 --hand-load 0,-23.5,0");
  EXPECT_NE(table.output.find("girdle in equilibrium"), std::string::npos) << table.output;
  EXPECT_NE(table.output.find("Thorax contact"), std::string::npos) << table.output;
  EXPECT_EQ(run("pose --set GH.z=30 --hand-load 0,-23.5,0 --seven-axes").output.find("Thorax contact"), std::string::npos);
  // Conflicting or idle options are refused.
  EXPECT_EQ(run("pose --torque UH=5 --seven-axes --axes UH").status, 1);
  EXPECT_EQ(run("pose --torque UH=5 --seven-axes --balance-sc-y").status, 1);
  EXPECT_EQ(run("pose --torque UH=5 --seven-axes --no-conoid").status, 1);
  // SC.y asked balanced while the ligament, which balances it, is held.
  const CliRun twice = run("pose --set GH.z=30 --hand-load 0,-23.5,0 --balance-sc-y");
  EXPECT_EQ(twice.status, 1);
  EXPECT_NE(twice.output.find("--no-conoid"), std::string::npos) << twice.output;
  // A load the scapula cannot take on the thorax is named as a lift-off (without the ligament,
  // which holds this one).
  const CliRun lift = run("pose --hand-load -3,-40,-1 --set SC.z=5 --set SC.y=-60 --set SC.x=4 --set GH.z=61 "
                          "--set GH.y=74 --set GH.x=114 --set UH=23 --set UR=-52 --no-conoid");
  EXPECT_EQ(lift.status, 2) << lift.output;
  EXPECT_NE(lift.output.find("the scapula would lift off the thorax"), std::string::npos) << lift.output;
}

}  // namespace
