// `sinew convert`: what it writes loads back to the model it read, and every misuse exits as
// the other commands do (README.md, "Exit status") without writing anything.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "sinew/model/load_model.hpp"
#include "support/model_differences.hpp"
#include "support/run_cli.hpp"

namespace {

namespace fs = std::filesystem;
using sinew::test::CliRun;
constexpr auto run = &sinew::test::run_cli;

fs::path temp_dir() {
  const fs::path dir = fs::temp_directory_path() / ("sinew_cli_convert_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  return dir;
}

std::string read(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(Convert, DefaultModelWritesAFileThatLoadsBackEqual) {
  const fs::path out = temp_dir() / "default.yaml";
  const CliRun r = run("convert --out " + out.string());
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("7 bodies, 6 joints, 11 coordinates"), std::string::npos) << r.output;
  EXPECT_EQ(sinew::test::differences(sinew::load_default_model(), sinew::load_model(out.string())), "");
}

TEST(Convert, OpenSimModelKeepsItsImportNotes) {
  const std::string osim = std::string(SINEW_SHARED_DIR) + "/reference/arm26/arm26.osim";
  if (!fs::exists(osim)) GTEST_SKIP() << osim << " is absent (the shared reference models)";
  const fs::path out = temp_dir() / "arm26.yaml";
  const CliRun r = run("convert " + osim + " --out " + out.string());
  ASSERT_EQ(r.status, 0) << r.output;
  const sinew::Model original = sinew::load_model(osim);
  const sinew::Model converted = sinew::load_model(out.string());
  EXPECT_EQ(sinew::test::differences(original, converted), "");
  ASSERT_FALSE(converted.import_notes.empty());
  // The summary lists each note, and the file keeps them.
  for (const std::string& note : original.import_notes) EXPECT_NE(r.output.find(note), std::string::npos) << note;
  EXPECT_NE(read(out).find("import_notes:"), std::string::npos);
  // Any command runs on the converted file.
  const CliRun pose = run("--model " + out.string() + " pose --set r_elbow_flex=90");
  EXPECT_EQ(pose.status, 0) << pose.output;
}

TEST(Convert, MisuseExitsWithoutWriting) {
  const fs::path dir = temp_dir();
  const fs::path model = dir / "model.yaml";
  ASSERT_EQ(run("convert --out " + model.string()).status, 0);
  const std::string before = read(model);
  // The output is the input.
  CliRun r = run("convert " + model.string() + " --out " + model.string());
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_NE(r.output.find("refusing to overwrite an input"), std::string::npos) << r.output;
  r = run("--model " + model.string() + " convert --out " + (dir / "." / "model.yaml").string());
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_EQ(read(model), before);
  // Not a YAML name.
  r = run("convert " + model.string() + " --out " + (dir / "model.osim").string());
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_NE(r.output.find(".yaml or .yml"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir / "model.osim"));
  // A broken model: the message names its line and field; nothing is written.
  const fs::path broken = dir / "broken.yaml";
  std::ofstream(broken) << "sinew_model: 1\nname: broken\nunits: {length: m, angle: rad, area: m2, stress: Pa, mass: kg}\n"
                           "bodies:\n  - {name: base}\njoints: []\nfunctions:\n  - {name: f, kind: spline}\n";
  r = run("convert " + broken.string() + " --out " + (dir / "out.yaml").string());
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_NE(r.output.find("broken.yaml:8: field 'functions.f.kind'"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir / "out.yaml"));
  // No --out; two different models.
  EXPECT_EQ(run("convert " + model.string()).status, 64);
  r = run("--model " + broken.string() + " convert " + model.string() + " --out " + (dir / "out.yaml").string());
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_NE(r.output.find("two models"), std::string::npos) << r.output;
  fs::remove_all(dir);
}

}  // namespace
