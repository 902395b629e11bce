// The command line as a class of input: every numeric option of every subcommand (found in
// `--help`, so a new one is covered as it is added) refuses what is not a finite number within
// its bounds; NAME=VALUE assignments, vectors, file and folder options and options that would
// change nothing are refused naming the option; the exit status tells usage errors, input
// errors and unsolved requests apart; `sweep` labels clamped values with the value used.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <regex>
#include <sstream>

#include "sinew/evaluate.hpp"
#include "sinew/kinematics/humerothoracic.hpp"
#include "sinew/model/load_model.hpp"
#include "support/run_cli.hpp"

namespace sinew {
namespace {

namespace fs = std::filesystem;
using test::CliRun;
constexpr auto run = &test::run_cli;
constexpr int kInputError = 1, kUnsolved = 2, kUsageError = 64;

const std::string kExamples = SINEW_SOURCE_DIR "/examples/";

fs::path temp_dir() {
  const fs::path dir = fs::temp_directory_path() / ("sinew_cli_input_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  return dir;
}

// The smallest valid invocation of every subcommand; each test adds what it tries.
const std::map<std::string, std::string>& bases() {
  static const std::map<std::string, std::string> b{
      {"pose", "pose"},
      {"check-model", "check-model"},
      {"sweep", "sweep --coordinate UH --from 0 --to 10"},
      {"validate", "validate"},
      {"strength", "strength"},
      {"solve", "solve --problem " + kExamples + "seed_10_muscles.yaml"},
      {"run", "run --motion " + kExamples + "arm_raise.mot --out " + (temp_dir() / "out.sto").string()},
      {"bench", "bench --postures 10 --rounds 1"},
      {"convert", "convert --out " + (temp_dir() / "converted.yaml").string()},
  };
  return b;
}

std::vector<std::string> subcommands() {
  const std::string help = run("--help").output;
  std::vector<std::string> out;
  std::istringstream lines(help.substr(help.find("Subcommands:")));
  std::string line;
  std::getline(lines, line);
  while (std::getline(lines, line)) {
    std::istringstream words(line);
    std::string name;
    if (words >> name) out.push_back(name);
  }
  return out;
}

struct NumericOption {
  std::string command, name;
  bool whole = false;   // INT
  bool bounded = false;  // else any finite value
  double lowest = 0, highest = 0;
};

// Every FLOAT and INT option of every subcommand, with the bounds its --help states.
std::vector<NumericOption> numeric_options() {
  std::vector<NumericOption> out;
  const std::regex option(R"(^\s+(--[a-z-]+) (FLOAT|INT):(finite|\[([^,]+), ([^\]]+)\]))");
  for (const std::string& command : subcommands()) {
    std::istringstream help(run(command + " --help").output);
    std::string line;
    std::smatch m;
    while (std::getline(help, line))
      if (std::regex_search(line, m, option)) {
        NumericOption o{command, m[1], m[2] == "INT"};
        o.bounded = m[3] != "finite";
        if (o.bounded) {
          o.lowest = std::stod(m[4]);
          o.highest = std::stod(m[5]);
        }
        out.push_back(o);
      }
  }
  return out;
}

// `base` with `--name value` added (any earlier value of it removed).
std::string with_option(const std::string& base, const std::string& name, const std::string& value) {
  std::string args = base;
  const std::regex earlier(" " + name + " [^ ]+");
  args = std::regex_replace(args, earlier, "");
  return args + " " + name + " '" + value + "'";
}

TEST(CliInput, EverySubcommandHasABaseInvocation) {
  const std::vector<std::string> commands = subcommands();
  EXPECT_GE(commands.size(), 7u);
  for (const std::string& c : commands) EXPECT_TRUE(bases().count(c)) << "no base invocation for " << c << ": add one";
}

// Bad values tried per option: all of them, or under the sanitizers (whose every run of the
// command costs some 10x) every third, shifted from option to option so that each kind of bad
// value still meets several options.
#ifdef __SANITIZE_ADDRESS__
constexpr size_t kBadValueStride = 3;
#else
constexpr size_t kBadValueStride = 1;
#endif

TEST(CliInput, EveryNumericOptionRefusesWhatIsNotAFiniteNumberInItsBounds) {
  const std::vector<NumericOption> options = numeric_options();
  ASSERT_GE(options.size(), 10u);
  std::mt19937 rng(31);
  size_t shift = 0;
  for (const NumericOption& o : options) {
    std::vector<std::string> bad{"nan", "-nan", "inf", "-inf", "1e999", "-1e999", "abc", "0x10", "1,5", "", " 7", "--"};
    for (int k = 0; k < 3; ++k) {  // random junk around a number
      std::string junk = std::to_string(rng() % 100);
      junk.insert(rng() % (junk.size() + 1), 1, "xyz:;#%@!"[rng() % 9]);
      bad.push_back(junk);
    }
    if (o.whole) bad.insert(bad.end(), {"1.5", "2e0", "99999999999999999999"});
    if (o.bounded) {
      const double below = o.lowest - (std::abs(o.lowest) + 1.0), above = o.highest + (std::abs(o.highest) + 1.0);
      for (const double v : {below, above, o.lowest - std::abs(o.lowest) * 1e3 - 1e3, o.highest * 1e3 + 1e3}) {
        char text[64];
        std::snprintf(text, sizeof text, o.whole ? "%.0f" : "%.9g", v);
        bad.push_back(text);
      }
    }
    for (size_t i = shift++ % kBadValueStride; i < bad.size(); i += kBadValueStride) {
      const std::string& value = bad[i];
      const CliRun r = run(with_option(bases().at(o.command), o.name, value));
      EXPECT_EQ(r.status, kInputError) << o.command << " " << o.name << " '" << value << "': " << r.output;
      EXPECT_NE(r.output.find("field '" + o.name + "'"), std::string::npos)
          << o.command << " " << o.name << " '" << value << "': " << r.output;
      EXPECT_EQ(r.output.find("must not be below"), std::string::npos) << r.output;  // says what is wrong
    }
  }
}

TEST(CliInput, AssignmentsAreRefusedNamingTheOption) {
  const Model model = load_default_model();
  std::vector<std::string> user;
  for (const Coordinate& c : model.coordinates)
    if (c.driver == CoordinateDriver::user) user.push_back(c.name);
  std::mt19937 rng(32);
  for (int trial = 0; trial < 40; ++trial) {
    const std::string option = trial % 2 ? "--torque" : "--set";
    const std::string a = user[rng() % user.size()], b = user[rng() % user.size()];
    std::string args;
    switch (trial % 10 / 2) {
      case 0: args = option + " " + a + "=1 " + option + " " + a + "=2"; break;  // given twice
      case 1: args = option + " " + a + "=" + std::vector<std::string>{"nan", "inf", "1e999", "x", ""}[rng() % 5]; break;
      case 2: args = option + " " + a; break;                                   // no '='
      case 3: args = option + " " + a + "q=1 " + option + " " + b + "=1"; break;  // unknown name
      case 4: args = option + " " + a + "=2e6"; break;                            // beyond the bounds (torques)
    }
    if (option == "--set" && trial % 10 / 2 == 4) continue;  // angles are clamped or --strict, not bounded
    const CliRun r = run("pose " + args);
    EXPECT_EQ(r.status, kInputError) << args << ": " << r.output;
    EXPECT_NE(r.output.find("field '" + option + " "), std::string::npos) << args << ": " << r.output;
  }
  const CliRun ac = run("pose --set AC.z=3");
  EXPECT_EQ(ac.status, kInputError);
  EXPECT_NE(ac.output.find("solved by the scapulothoracic contact"), std::string::npos) << ac.output;
}

TEST(CliInput, VectorsAreThreeFiniteNumbersWithinTheirBounds) {
  for (const std::string v : {"0,-20", "0,-20,0,1", "0,nan,0", "0,-20,", ",,", "0;-20;0", "0,-2e7,0", "1e999,0,0"}) {
    const CliRun r = run("pose --hand-load '" + v + "'");
    EXPECT_EQ(r.status, kInputError) << v << ": " << r.output;
    EXPECT_NE(r.output.find("field '--hand-load " + v + "'"), std::string::npos) << r.output;
  }
  EXPECT_EQ(run("pose --hand-moment 0,0,2e6").status, kInputError);
  EXPECT_EQ(run("pose --set UH=90 --hand-load 0,-20,0").status, 0);
}

// A model file: the default model with the top-level sections `keys` cut out.
std::string model_without(std::initializer_list<std::string> keys) {
  std::ifstream in(SINEW_SOURCE_DIR "/models/default_arm.yaml");
  std::stringstream s;
  s << in.rdbuf();
  std::string text = s.str(), name = "no";
  for (const std::string& key : keys) {
    const auto start = text.find("\n" + key + ":");
    auto end = start + 1;
    do end = text.find('\n', end) + 1;
    while (end < text.size() && (text[end] == ' ' || text[end] == '#' || text[end] == '\n'));
    text.erase(start + 1, end - start - 1);
    name += "_" + key;
  }
  const std::string path = (temp_dir() / (name + ".yaml")).string();
  std::ofstream(path) << text;
  return path;
}

// --scapular-rotation holds AC.z on a model whose rhythm is the regression, as on the fixed form.
TEST(CliInput, ScapularRotationHoldsAcZOverTheRegression) {
  std::ifstream in(SINEW_SOURCE_DIR "/models/default_arm.yaml");
  std::stringstream s;
  s << in.rdbuf();
  std::string text = s.str();
  const std::string fixed = "rhythm: {offset: 0.65460403, ratio: 0}";
  const auto at = text.find(fixed);
  ASSERT_NE(at, std::string::npos);
  text.replace(at, fixed.size(), "rhythm: {offset: 30.8686254, elevation: 0.396, plane: -0.079}");
  const std::string path = (temp_dir() / "regression.yaml").string();
  std::ofstream(path) << text;
  const CliRun along = run("--model " + path + " pose --set GH.z=30 --json");
  ASSERT_EQ(along.status, 0) << along.output;
  EXPECT_EQ(along.output.find("\"name\":\"AC.z\",\"value\":0.65460403,"), std::string::npos) << "AC.z follows the rhythm";
  const CliRun held = run("--model " + path + " pose --set GH.z=30 --scapular-rotation 0.65460403 --json");
  ASSERT_EQ(held.status, 0) << held.output;
  EXPECT_NE(held.output.find("\"name\":\"AC.z\",\"value\":0.65460403,"), std::string::npos) << held.output.substr(0, 800);
}

// --rhythm drives the clavicle: SC is solved, not set, and setting it (or giving it as a motion's
// column) is refused, naming the way to switch the rhythm off.
TEST(CliInput, RhythmDrivesTheClavicle) {
  const CliRun along = run("pose --rhythm --set GH.z=30 --json");
  ASSERT_EQ(along.status, 0) << along.output;
  EXPECT_EQ(along.output.find("\"name\":\"SC.z\",\"value\":5.99071438,"), std::string::npos) << "SC.z follows the rhythm";
  const CliRun still = run("pose --set GH.z=30 --json");
  ASSERT_EQ(still.status, 0) << still.output;
  EXPECT_NE(still.output.find("\"name\":\"SC.z\",\"value\":5.99071438,"), std::string::npos) << still.output.substr(0, 800);
  const CliRun set = run("pose --rhythm --set SC.z=10");
  EXPECT_EQ(set.status, kInputError) << set.output;
  EXPECT_NE(set.output.find("--set SC.z=10"), std::string::npos) << set.output;
  EXPECT_NE(set.output.find("leave out --rhythm"), std::string::npos) << set.output;
  const CliRun motion =
      run("run --rhythm --motion " + kExamples + "arm_raise.mot --out " + (temp_dir() / "rhythm.sto").string());
  EXPECT_EQ(motion.status, kInputError) << motion.output;
  EXPECT_NE(motion.output.find("SC.z"), std::string::npos) << motion.output;
  EXPECT_NE(motion.output.find("leave out --rhythm"), std::string::npos) << motion.output;
  const CliRun both = run("pose --rhythm --scapular-rotation 5");
  EXPECT_EQ(both.status, kInputError) << both.output;
  EXPECT_NE(both.output.find("give one"), std::string::npos) << both.output;
  const CliRun sweep = run("sweep --rhythm --coordinate GH.z --from 0 --to 60 --step 10 --method constrained --lines trapezius_upper");
  EXPECT_EQ(sweep.status, 0) << sweep.output;
}

TEST(CliInput, OptionsThatWouldChangeNothingAreRefused) {
  struct Case {
    std::string args, field, says;
  };
  const std::string motion = "run --motion " + kExamples + "arm_raise.mot --out " + (temp_dir() / "o.sto").string();
  const std::vector<Case> cases{
      {"pose --exponent 3", "--exponent", "none are requested"},
      {"pose --cost stress", "--cost", "none are requested"},
      {"pose --axes UH", "--axes", "none are requested"},
      {"pose --torque UH=5 --exponent 3", "--exponent", "has no exponent"},
      {"pose --torque UH=5 --cost min_max --exponent 2", "--exponent", "has no exponent"},
      {"pose --torque UH=5 --axes ''", "--axes", "no axes given"},
      {"pose --torque UH=5 --axes ,", "--axes", "no axes given"},
      {"pose --no-weights --torque UH=5", "--no-weights", "no --hand-load"},
      {"pose --set UH=30 --set UH=40", "--set UH=40", "already given"},
      {"sweep --coordinate UH --from 0 --to 10 --set UH=10", "--set", "sweeps"},
      {"sweep --coordinate UH --from 0 --to 10 --lines brachialis,brachialis", "--lines", "twice"},
      {motion + " --cost stress", "--cost", "none are requested"},
      {motion + " --exponent 3", "--exponent", "has no exponent"},
      {"--model " + model_without({"muscles"}) + " pose --torque UH=5", "--torque or --hand-load", "no muscle lines"},
      {"--model " + model_without({"muscles"}) + " pose --hand-load 0,-10,0", "--torque or --hand-load", "no muscle lines"},
      {"--model " + model_without({"scapulothoracic", "limits"}) + " pose --scapular-rotation 10", "--scapular-rotation",
       "no scapulothoracic contact"},
      {"--model " + model_without({"hand"}) + " pose --hand-load 0,-10,0", "--hand-load", "has no hand"},
      {"run --motion " + kExamples + "arm_raise.mot --angles rad --out " + (temp_dir() / "o.csv").string(), "--angles rad",
       "declares inDegrees=yes"},
      {"check-model " + kExamples + "../models/default_arm.yaml --model /elsewhere.yaml", "--model", "two models"},
      {"--model " + model_without({"hand"}) + " pose --hand-moment 0,0,1", "--hand-moment", "has no hand"},
      {"--model " + model_without({"hand"}) + " run --motion " + kExamples + "arm_raise.csv --hand-load " + kExamples +
           "arm_raise_hand_load.csv --out " + (temp_dir() / "o.csv").string(),
       "--hand-load", "has no hand"},
  };
  for (const Case& c : cases) {
    const CliRun r = run(c.args);
    EXPECT_EQ(r.status, kInputError) << c.args << ": " << r.output;
    EXPECT_NE(r.output.find("field '" + c.field + "'"), std::string::npos) << c.args << ": " << r.output;
    EXPECT_NE(r.output.find(c.says), std::string::npos) << c.args << ": " << r.output;
  }
  // Within the cores it runs; beyond them it says so; far beyond it is refused (run's --help
  // states the bound).
  const CliRun threads = run(motion + " --threads 100000");
  EXPECT_EQ(threads.status, kInputError) << threads.output;
}

TEST(CliInput, FoldersAndFilesAreNamedForWhatTheyAre) {
  const fs::path dir = temp_dir() / "a_folder.yaml";
  fs::create_directories(dir);
  const std::string folder = dir.string(), file = (temp_dir() / "a_file").string();
  std::ofstream(file) << "x";
  const std::string motion = kExamples + "arm_raise.mot", out = (temp_dir() / "o.sto").string();
  const std::vector<std::string> folder_as_file{
      "--model " + folder + " pose",
      "check-model " + folder,
      "solve --problem " + folder,
      "run --motion " + folder + " --out " + out,
      "run --motion " + motion + " --torques " + folder + " --out " + out,
      "run --motion " + motion + " --hand-load " + folder + " --out " + out,
      "run --motion " + motion + " --out " + folder,
  };
  for (const std::string& args : folder_as_file) {
    const CliRun r = run(args);
    EXPECT_EQ(r.status, kInputError) << args << ": " << r.output;
    EXPECT_NE(r.output.find(folder + ": "), std::string::npos) << args << ": " << r.output;
    EXPECT_NE(r.output.find("is a folder"), std::string::npos) << args << ": " << r.output;
  }
  const CliRun plots = run("validate --plots " + file);
  EXPECT_EQ(plots.status, kInputError) << plots.output;
  EXPECT_NE(plots.output.find("is a file, not a folder"), std::string::npos) << plots.output;
}

TEST(CliInput, ExitStatusTellsUsageInputAndUnsolvedApart) {
  for (const std::string& c : subcommands()) {
    const CliRun unknown = run(bases().at(c) + " --no-such-option");
    EXPECT_EQ(unknown.status, kUsageError) << c << ": " << unknown.output;
    EXPECT_EQ(run(c + " --help").status, 0) << c;
  }
  EXPECT_EQ(run("no-such-command").status, kUsageError);
  EXPECT_EQ(run("").status, kUsageError);                                // a subcommand is required
  EXPECT_EQ(run("sweep --coordinate UH --from 0").status, kUsageError);  // --to missing
  EXPECT_EQ(run("solve").status, kUsageError);
  EXPECT_EQ(run("pose --set").status, kUsageError);                      // no value
  EXPECT_EQ(run("sweep --coordinate UH --from 0 --to 1 --csv --json").status, kUsageError);
  EXPECT_EQ(run("pose --set UH=ninety").status, kInputError);
  EXPECT_EQ(run("--model /nonexistent.yaml pose").status, kInputError);
  EXPECT_EQ(run("pose --torque UH=500").status, kUnsolved);
  EXPECT_EQ(run("pose --set UH=90 --torque UH=10").status, 0);
}

// `sweep` over random ranges, partly beyond the limits: every row is labelled with the value
// used (the limit where the asked value lies beyond it) and carries the asked value; a note
// says how many were clamped; --strict refuses exactly the ranges that leave the limits (the
// coordinate box, and the humerothoracic range).
TEST(CliInput, SweepLabelsClampedValuesWithTheValueUsedOrRefusesThemUnderStrict) {
  const Model model = load_default_model();
  std::mt19937 rng(33);
  for (int trial = 0; trial < 12; ++trial) {
    std::vector<int> user;
    for (int c = 0; c < static_cast<int>(model.coordinates.size()); ++c)
      if (model.coordinates[c].driver == CoordinateDriver::user) user.push_back(c);
    const Coordinate& c = model.coordinates[user[rng() % user.size()]];
    const double lower = c.lower * 180 / M_PI, upper = c.upper * 180 / M_PI, span = upper - lower;
    std::uniform_real_distribution<double> u(lower - 0.6 * span, upper + 0.6 * span);
    double from = std::round(u(rng)), to = std::round(u(rng));
    if (to < from) std::swap(from, to);
    const double step = std::max(1.0, std::round((to - from) / 6));
    char range[160];
    std::snprintf(range, sizeof range, "sweep --coordinate %s --from %g --to %g --step %g --lines %s", c.name.c_str(), from,
                  to, step, model.lines.front().name.c_str());
    const CliRun r = run(std::string(range) + " --csv");
    ASSERT_EQ(r.status, 0) << range << ": " << r.output;
    std::istringstream rows(r.output);
    std::string row;
    int clamped = 0, steps = 0;
    double last = from;
    while (std::getline(rows, row)) {
      if (row.empty() || !(std::isdigit(static_cast<unsigned char>(row[0])) || row[0] == '-')) continue;
      const double used = std::stod(row.substr(0, row.find(','))), asked = std::stod(row.substr(row.rfind(',') + 1));
      EXPECT_NEAR(asked, from + steps * step, 1e-9) << row;
      EXPECT_NEAR(used, std::clamp(asked, lower, upper), 1e-6) << range << ": " << row;
      clamped += asked < lower - 1e-9 || asked > upper + 1e-9;
      last = asked;
      ++steps;
    }
    EXPECT_EQ(steps, static_cast<int>(std::floor((to - from) / step + 1e-9)) + 1) << r.output;
    EXPECT_EQ(r.output.find("steps lie beyond") != std::string::npos, clamped > 0) << range << ": " << r.output;
    const CliRun strict = run(std::string(range) + " --strict --csv");
    const bool inside = from >= lower - 1e-9 && last <= upper + 1e-9;
    // Within the box, --strict also refuses a step outside the humerothoracic limits
    // (kinematics/humerothoracic.hpp, tested there), from the default posture.
    bool anatomical = true;
    Data data = make_data(model);
    for (int k = 0; inside && k < steps; ++k) {
      data.q = make_data(model).q;
      data.q[model.coordinate_index(c.name)] = (from + k * step) * M_PI / 180;
      evaluate_kinematics(model, data);
      anatomical = anatomical && within_humerothoracic_limits(model, data);
    }
    EXPECT_EQ(strict.status, inside && anatomical ? 0 : kInputError) << range << ": " << strict.output;
    if (!inside) {
      EXPECT_NE(strict.output.find("outside the limits"), std::string::npos) << strict.output;
    } else if (!anatomical) {
      EXPECT_NE(strict.output.find("humerothoracic"), std::string::npos) << strict.output;
    }
  }
}

}  // namespace
}  // namespace sinew
