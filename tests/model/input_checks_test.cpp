// Model input as a class: nothing in a model file is silently ignored (a key given twice, a
// second document), every numeric field at an extreme magnitude is refused with its field and
// line or gives finite results, a byte-order mark changes nothing, and loading is linear in
// the size of the model.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <random>
#include <sstream>

#include <time.h>
#include <unistd.h>

#include <yaml-cpp/yaml.h>

#include "sinew/error.hpp"
#include "sinew/evaluate.hpp"
#include "sinew/model/load_model.hpp"
#include "sinew/model/yaml_reader.hpp"
#include "support/default_model_text.hpp"

namespace sinew {
namespace {

// ---- Keys given twice, at any depth, are refused with the key's field and line -------------

// A random YAML document of nested maps and lists in block and flow style. Its maps have
// distinct keys, except map number `twice` (in the order they are written), whose first key is
// given a second time; `field` and `line` then say where that second key is.
struct RandomDocument {
  RandomDocument(unsigned seed, int twice) : rng(seed), twice(twice) {}
  std::mt19937 rng;
  int twice;
  std::ostringstream out;
  int line = 1, maps = 0;
  std::string field;
  int twice_line = 0;

  static std::string join(const std::string& field, const std::string& key) { return field.empty() ? key : field + "." + key; }
  void scalar() { out << "v" << rng() % 1000; }
  void flow(int depth, const std::string& at) {  // stays on one line
    if (depth == 0 || rng() % 3 == 0) return scalar();
    const int n = 1 + static_cast<int>(rng() % 3);
    if (rng() % 2) {
      out << "[";
      for (int i = 0; i < n; ++i) {
        out << (i ? ", " : "");
        flow(depth - 1, at + "[" + std::to_string(i) + "]");
      }
      out << "]";
      return;
    }
    const bool repeat = maps++ == twice;
    out << "{";
    for (int i = 0; i < n; ++i) {
      out << (i ? ", " : "") << "k" << i << ": ";
      flow(depth - 1, join(at, "k" + std::to_string(i)));
    }
    if (repeat) {
      out << ", k0: again";
      field = join(at, "k0");
      twice_line = line;
    }
    out << "}";
  }
  void block_map(int depth, int indent, const std::string& at) {
    const bool repeat = maps++ == twice;
    const int n = 1 + static_cast<int>(rng() % 4);
    for (int i = 0; i < n; ++i) {
      const std::string key = "key" + std::to_string(i);
      out << std::string(indent, ' ') << key << ":";
      if (depth > 0 && rng() % 2) {
        out << "\n";
        ++line;
        block_map(depth - 1, indent + 2, join(at, key));
      } else {
        out << " ";
        flow(2, join(at, key));
        out << "\n";
        ++line;
      }
    }
    if (repeat) {
      out << std::string(indent, ' ') << "key0: again\n";
      field = join(at, "key0");
      twice_line = line++;
    }
  }
};

TEST(YamlInput, KeysGivenTwiceAreRefusedAtAnyDepth) {
  const YamlReader reader("random.yaml");
  for (unsigned seed = 1; seed <= 300; ++seed) {
    RandomDocument distinct(seed, -1);
    distinct.block_map(3, 0, "");
    ASSERT_NO_THROW(reader.parse(distinct.out.str())) << distinct.out.str();  // distinct keys: accepted
    RandomDocument twice(seed, static_cast<int>(seed % static_cast<unsigned>(distinct.maps)));
    twice.block_map(3, 0, "");
    const std::string text = twice.out.str();
    try {
      reader.parse(text);
      ADD_FAILURE() << "a key given twice was accepted:\n" << text;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("key given twice"), std::string::npos) << e.what();
      EXPECT_EQ(e.field(), twice.field) << text;
      EXPECT_EQ(e.line(), twice.twice_line) << text;
    }
  }
}

TEST(YamlInput, EveryFormatRefusesTwiceGivenKeysAndSecondDocuments) {
  const std::string text = test::default_model_text();
  try {
    load_model_text(text + "---\nname: another model\n", "two.yaml");
    FAIL() << "a second document was ignored";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("second document"), std::string::npos) << e.what();
    EXPECT_EQ(e.line(), 1 + static_cast<int>(std::count(text.begin(), text.end(), '\n')));  // the '---'
  }
  EXPECT_NO_THROW(load_model_text(text + "---\n", "empty_second.yaml"));  // nothing to ignore
  EXPECT_NO_THROW(load_model_text("---\n# leading marker and comments\n" + text + "...\n", "marked.yaml"));
  for (const std::string rest : {"...\n---\nname: x\n", "...\nname: x\n", "--- {name: x}\n"})
    EXPECT_THROW(load_model_text(text + rest, "second.yaml"), InputError) << rest;
  // Markers are lines that begin with them; inside content they are text.
  EXPECT_NO_THROW(load_model_text(text + "# --- not a marker\n", "comment.yaml"));
  std::string twice = text;
  twice.replace(twice.find("max_stress: 600"), 15, "max_stress: 600\nmax_stress: 300");
  try {
    load_model_text(twice, "twice.yaml");
    FAIL() << "a key given twice was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "max_stress");
    EXPECT_NE(std::string(e.what()).find("first on line"), std::string::npos) << e.what();
  }
}

TEST(YamlInput, ByteOrderMarkChangesNothing) {
  const Model plain = load_model_text(test::default_model_text(), "plain.yaml");
  const Model marked = load_model_text("\xEF\xBB\xBF" + test::default_model_text(), "marked.yaml");
  ASSERT_EQ(plain.lines.size(), marked.lines.size());
  EXPECT_EQ(plain.name, marked.name);
  for (size_t l = 0; l < plain.lines.size(); ++l) EXPECT_EQ(plain.max_force(l), marked.max_force(l));
  // Line numbers are those of the file (the mark sits on line 1).
  try {
    load_model_text("\xEF\xBB\xBFsinew_model: 1\nname: x\nunits: {length: inch}\n", "marked.yaml");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 3);
  }
}

// ---- Every numeric field at an extreme magnitude -------------------------------------------

struct NumericField {
  int pos = 0, size = 0, line = 0;
};

void collect_numbers(const YAML::Node& node, bool is_key, std::vector<NumericField>& out) {
  if (node.IsMap()) {
    for (const auto& kv : node) {
      collect_numbers(kv.first, true, out);
      collect_numbers(kv.second, false, out);
    }
  } else if (node.IsSequence()) {
    for (const auto& e : node) collect_numbers(e, false, out);
  } else if (node.IsScalar() && !is_key) {
    const std::string& s = node.Scalar();
    char* end = nullptr;
    std::strtod(s.c_str(), &end);
    if (!s.empty() && *end == '\0') out.push_back({node.Mark().pos, static_cast<int>(s.size()), node.Mark().line + 1});
  }
}

bool all_finite(const Data& d) {
  bool ok = d.q.allFinite() && d.moment_arms.allFinite() && d.max_torques.allFinite();
  for (const Transform& t : d.world_T_body) ok = ok && t.rotation.allFinite() && t.translation.allFinite();
  for (const LineState& l : d.lines) ok = ok && std::isfinite(l.length);
  return ok;
}

TEST(ModelInput, ExtremeNumbersAreRefusedWithTheirLineOrGiveFiniteResults) {
  const std::string text = test::default_model_text();
  std::vector<NumericField> fields;
  collect_numbers(YAML::Load(text), false, fields);
  ASSERT_GT(fields.size(), 500u);
  std::mt19937 rng(7);
  const char* extremes[] = {"1e300", "-1e300", "1e-300", "1e308", "-4.9e-324", "1e30", "123456789"};
  int refused = 0, accepted = 0;
  for (int trial = 0; trial < 160; ++trial) {
    const NumericField& f = fields[rng() % fields.size()];
    const std::string value = extremes[rng() % std::size(extremes)];
    std::string edited = text;
    edited.replace(static_cast<size_t>(f.pos), static_cast<size_t>(f.size), value);
    try {
      const Model m = load_model_text(edited, "extreme.yaml");
      ++accepted;
      for (size_t l = 0; l < m.lines.size(); ++l) EXPECT_TRUE(std::isfinite(m.max_force(l)));
      Data d = make_data(m);
      evaluate(m, d);
      EXPECT_TRUE(all_finite(d)) << value << " on line " << f.line << " loads but gives non-finite results";
    } catch (const InputError& e) {
      ++refused;
      EXPECT_GT(e.line(), 0) << e.what();
      EXPECT_FALSE(e.field().empty()) << e.what();
      // A value refused for itself is named on its own line (a few are refused through a sum
      // or a product of fields, named where that is declared, or through the order of a list's
      // entries, named at the entry that breaks it).
      if (e.line() != f.line) {
        EXPECT_TRUE(std::string(e.what()).find("pcsa_fraction") != std::string::npos ||
                    std::string(e.what()).find("F_max") != std::string::npos ||
                    std::string(e.what()).find("range") != std::string::npos ||
                    std::string(e.what()).find("default") != std::string::npos ||
                    std::string(e.what()).find("must increase") != std::string::npos)
            << value << " on line " << f.line << ": " << e.what();
      }
    }
  }
  EXPECT_GT(refused, 80);
  EXPECT_GT(accepted, 0);
}

TEST(ModelInput, DerivedForceBeyondItsBoundIsRefusedNamingTheMuscle) {
  std::string text = test::default_model_text();
  // Each value alone is within its bounds (PCSA ≤ 1 m², σ_max ≤ 10 MPa), their product is not.
  text.replace(text.find("pcsa: 3.33"), 10, "pcsa: 5000\n    max_stress: 9000");
  try {
    load_model_text(text, "strong.yaml");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "muscles.levator_scapulae.pcsa");
    EXPECT_NE(std::string(e.what()).find("F_max"), std::string::npos) << e.what();
  }
}

TEST(ModelInput, RhythmIsOneFormOrTheOther) {
  const std::string fixed = "rhythm: {offset: 0.65460403, ratio: 0}";
  std::string text = test::default_model_text();
  const auto at = text.find(fixed);
  ASSERT_NE(at, std::string::npos);
  // The regression form loads, in degrees like every angle of the file.
  const Model m = load_model_text(std::string(text).replace(at, fixed.size(), "rhythm: {offset: 30, elevation: 0.396, plane: -0.079}"),
                                  "regression.yaml");
  EXPECT_TRUE(m.scapulothoracic.rhythm.regression);
  EXPECT_NEAR(m.scapulothoracic.rhythm.offset, 30 * M_PI / 180, 1e-15);
  EXPECT_EQ(m.scapulothoracic.rhythm.elevation, 0.396);
  EXPECT_EQ(m.scapulothoracic.rhythm.plane, -0.079);
  // Both forms at once: refused, naming the line and the field.
  text.replace(at, fixed.size(), "rhythm: {offset: 30, ratio: 0.5, elevation: 0.396}");
  try {
    load_model_text(text, "both.yaml");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "scapulothoracic.rhythm.ratio");
    EXPECT_GT(e.line(), 0);
  }
}

TEST(ModelInput, RhythmMayDriveTheClavicle) {
  const std::string fixed = "rhythm: {offset: 0.65460403, ratio: 0}";
  std::string text = test::default_model_text();
  const auto at = text.find(fixed);
  ASSERT_NE(at, std::string::npos);
  const std::string clavicle =
      "clavicle: {protraction: {offset: -33.5, elevation: -0.242, plane: 0.12}, elevation: {offset: 5, elevation: 0.123, plane: -0.046}}";
  const Model m = load_model_text(
      std::string(text).replace(at, fixed.size(), "rhythm: {offset: 30, elevation: 0.396, plane: -0.079, " + clavicle + "}"),
      "clavicle.yaml");
  EXPECT_TRUE(m.scapulothoracic.rhythm.clavicle);
  EXPECT_EQ(m.scapulothoracic.clavicle_joint, m.joint_index("SC"));
  EXPECT_NEAR(m.scapulothoracic.rhythm.clavicle_protraction.offset, -33.5 * M_PI / 180, 1e-15);
  EXPECT_EQ(m.scapulothoracic.rhythm.clavicle_elevation.plane, -0.046);
  for (const char* name : {"SC.z", "SC.y", "SC.x"})
    EXPECT_EQ(m.coordinates[m.coordinate_index(name)].driver, CoordinateDriver::scapulothoracic) << name;
  // The clavicle follows the regression form only.
  try {
    load_model_text(std::string(text).replace(at, fixed.size(), "rhythm: {offset: 30, ratio: 0, " + clavicle + "}"),
                    "ratio.yaml");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "scapulothoracic.rhythm.clavicle");
    EXPECT_GT(e.line(), 0);
  }
  // An SC coordinate the model locks cannot be driven by the rhythm.
  std::string locked = std::string(text).replace(at, fixed.size(), "rhythm: {offset: 30, elevation: 0.396, plane: -0.079, " + clavicle + "}");
  const std::string scx = "x: {range: [-5, 30], default: 29.61326795}";
  const auto x_at = locked.find(scx);
  ASSERT_NE(x_at, std::string::npos);
  locked.replace(x_at, scx.size(), "x: {range: [-5, 30], default: 29.61326795, driver: locked}");
  try {
    load_model_text(locked, "locked.yaml");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "scapulothoracic.rhythm.clavicle");
    EXPECT_NE(std::string(e.what()).find("SC.x"), std::string::npos) << e.what();
  }
}

TEST(ModelInput, HugeDirectionsAreTheDirectionsTheySay) {
  // A cylinder axis [1e300, 1e300, 0]: its norm overflows a naive sqrt of squares.
  std::string text = test::default_model_text();
  const auto at = text.find("axis: [", text.find("shape: cylinder"));
  ASSERT_NE(at, std::string::npos);
  text.replace(at, text.find(']', at) - at + 1, "axis: [1e300, 1e300, 0]");
  const Model m = load_model_text(text, "huge_axis.yaml");
  for (const Obstacle& o : m.obstacles) EXPECT_TRUE(o.body_T_obstacle.rotation.allFinite());
}

// ---- Loading is linear in the size of the model --------------------------------------------

// The default model plus a chain of `n` welded bodies listed child first (the order a naive
// parent-first sort needs the most passes for), `n` obstacles on them and `n` muscles whose
// lines pass over three obstacles each.
std::string large_model(int n) {
  std::string text = test::default_model_text();
  std::string bodies, joints, obstacles, muscles;
  for (int b = n - 1; b >= 0; --b) {
    const std::string parent = b == 0 ? "humerus" : "link" + std::to_string(b - 1);
    bodies += "  - {name: link" + std::to_string(b) + ", parent: " + parent + ", mass: 0.01}\n";
    joints += "  - {name: weld" + std::to_string(b) + ", type: weld, parent: " + parent + ", child: link" +
              std::to_string(b) + ", reference: {origin: [0, -0.001, 0]}}\n";
  }
  for (int o = 0; o < n; ++o)
    obstacles += "  - {name: extra" + std::to_string(o) + ", body: link" + std::to_string(o) +
                 ", shape: sphere, centre: [0.3, 0, 0], radius: 0.001}\n";
  for (int m = 0; m < n; ++m) {
    muscles += "  - name: extra_muscle" + std::to_string(m) + "\n    pcsa: 1\n    lines:\n      - name: extra_line" +
               std::to_string(m) + "\n        origin: {body: thorax, point: [0.1, 0.1, 0.1]}\n        insertion: {body: link" +
               std::to_string(m) + ", point: [0, -0.1, 0]}\n        path:\n";
    for (int k = 0; k < 3; ++k) muscles += "          - {obstacle: extra" + std::to_string((m * 7 + k * 13) % n) + "}\n";
  }
  auto insert_after = [&](const std::string& heading, const std::string& items) {
    const auto at = text.find(heading);
    text.insert(at + heading.size(), items);
  };
  insert_after("\nbodies:", "\n" + bodies.substr(0, bodies.size() - 1));
  insert_after("\njoints:", "\n" + joints.substr(0, joints.size() - 1));
  insert_after("\nobstacles:", "\n" + obstacles.substr(0, obstacles.size() - 1));
  return text + muscles;
}

// CPU time of this thread, s: unlike the wall clock it does not count the time other processes
// of a shared machine (or of `ctest -j`) hold the core.
double thread_seconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

// CPU seconds of one load of `text`; the model loaded is kept in `model`.
double load_seconds(const std::string& text, Model& model) {
  const double start = thread_seconds();
  model = load_model_text(text, "large.yaml");
  return thread_seconds() - start;
}

TEST(ModelInput, LoadingTimeGrowsLinearlyWithTheModel) {
  constexpr int kSmall = 400, kRatio = 4;
  const std::string small = large_model(kSmall), large = large_model(kRatio * kSmall);
  // The fastest of three loads of each, interleaved so that a slow spell of the machine (cache
  // or frequency) falls on both sizes.
  Model m;
  double t_small = 1e9, t_large = 1e9;
  for (int r = 0; r < 3; ++r) {
    t_small = std::min(t_small, load_seconds(small, m));
    t_large = std::min(t_large, load_seconds(large, m));
  }
  ASSERT_EQ(m.bodies.size(), 7u + kRatio * kSmall);
  for (size_t b = 1; b < m.bodies.size(); ++b) ASSERT_LT(m.bodies[b].parent, static_cast<int>(b));  // parent first
  ASSERT_EQ(m.lines.size(), 35u + kRatio * kSmall);
  // Ratio of the fastest loads: 4 for a linear loader, 16 for
  // a quadratic one; the threshold sits between them on a log scale. (Measured: 3.5-3.7; with
  // the former parent-first sort alone, 9.8.)
  std::printf("load: %d elements %.3f s, %d elements %.3f s, ratio %.2f\n", kSmall, t_small, kRatio * kSmall, t_large,
              t_large / t_small);
  EXPECT_LT(t_large / t_small, 8.0);
}

TEST(ModelInput, FilesBeyondTheSizeLimitAreRefusedUpFront) {
  // Named per process: two test runs at once (two build trees) must not share the file.
  const std::string path = testing::TempDir() + "sinew_huge_model_" + std::to_string(::getpid()) + ".yaml";
  {
    std::ofstream out(path);
    out << test::default_model_text();
    const std::string filler(1 << 20, '#');
    for (size_t mb = 0; mb <= kLargestYamlFile >> 20; ++mb) out << "\n" << filler;
  }
  try {
    load_model(path);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("larger than 8 MiB"), std::string::npos) << e.what();
  }
  std::remove(path.c_str());
}

TEST(ModelInput, AFolderIsNamedAsOne) {
  try {
    load_model(testing::TempDir());
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("is a folder"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace sinew

namespace sinew {
namespace {

// Inputs on which yaml-cpp's LoadAll never returned (found by fuzz_model and fuzz_problem,
// kept in fuzz/seeds/): each must now end in a model or an InputError.
TEST(YamlInput, InputsThatHungTheDocumentSplitEnd) {
  for (const char* name : {"model/load_all_hang.yaml", "problem/load_all_hang.yaml"}) {
    std::ifstream in(std::string(SINEW_SOURCE_DIR "/fuzz/seeds/") + name, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    ASSERT_FALSE(s.str().empty()) << name;
    const YamlReader reader(name);
    try {
      reader.parse(s.str());
    } catch (const InputError&) {
    }
  }
}

}  // namespace
}  // namespace sinew
