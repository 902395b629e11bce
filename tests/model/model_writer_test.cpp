// The model writer: a written model loads back to the same Model, field by field (the default
// model and the four reference OpenSim models), and evaluates to the same body transforms,
// path lengths and moment arms at random postures. Skips the OpenSim models where ../shared is
// absent.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <random>
#include <sstream>

#include "sinew/evaluate.hpp"
#include "sinew/model/data.hpp"
#include "sinew/kinematics/rhythm.hpp"
#include "sinew/kinematics/scapulothoracic.hpp"
#include "sinew/model/load_model.hpp"
#include "sinew/model/model_writer.hpp"
#include "support/model_differences.hpp"

namespace sinew {
namespace {

// Random postures compared after the round trip; a tenth under the sanitizers (~10x slower).
#ifdef __SANITIZE_ADDRESS__
constexpr int kPostures = 100;
#else
constexpr int kPostures = 1000;
#endif

using test::differences;

std::string reference(const std::string& relative) { return std::string(SINEW_SHARED_DIR) + "/reference/" + relative; }

const char* kReferenceModels[] = {"arm26/arm26.osim", "mobl_arms/MOBL_ARMS_41.osim", "das3/das3_original.osim",
                                  "das4/das4_v4.osim"};

// The largest relative difference between two evaluations of the two models at `postures`
// random postures (every user coordinate uniform in its range), over every body transform
// entry, line length and moment arm, and how many of those values were not bit-identical.
// Relative to max(|a|, |b|, 1 mm): lengths and moment arms below a millimetre count as that.
struct Agreement {
  double largest_relative = 0.0;
  long values = 0, not_identical = 0;
};

Agreement compare_evaluations(const Model& a, const Model& b, int postures) {
  Data da = make_data(a), db = make_data(b);
  std::mt19937 rng(20261216);
  Agreement out;
  auto compare = [&](double x, double y) {
    ++out.values;
    if (x == y) return;
    ++out.not_identical;
    const double scale = std::max({std::abs(x), std::abs(y), 1e-3});
    out.largest_relative = std::max(out.largest_relative, std::isfinite(x - y) ? std::abs(x - y) / scale : INFINITY);
  };
  for (int p = 0; p < postures; ++p) {
    for (std::size_t c = 0; c < a.coordinates.size(); ++c) {
      const Coordinate& co = a.coordinates[c];
      const double q = co.driver == CoordinateDriver::user ? std::uniform_real_distribution<double>(co.lower, co.upper)(rng)
                                                           : co.default_value;
      da.q[c] = q;
      db.q[c] = q;
    }
    evaluate(a, da);
    evaluate(b, db);
    for (std::size_t i = 0; i < a.bodies.size(); ++i) {
      for (int r = 0; r < 3; ++r) {
        compare(da.world_T_body[i].translation[r], db.world_T_body[i].translation[r]);
        for (int c = 0; c < 3; ++c) compare(da.world_T_body[i].rotation(r, c), db.world_T_body[i].rotation(r, c));
      }
    }
    for (std::size_t l = 0; l < a.lines.size(); ++l) compare(da.lines[l].length, db.lines[l].length);
    for (Eigen::Index i = 0; i < da.moment_arms.size(); ++i) compare(da.moment_arms.data()[i], db.moment_arms.data()[i]);
  }
  return out;
}

TEST(ModelWriter, DefaultModelReadsBackEqual) {
  const Model original = load_default_model();
  const std::string text = model_yaml(original);
  const Model again = load_model_text(text, "written.yaml");
  EXPECT_EQ(differences(original, again), "");
  // Written and read once more, still the same: nothing drifts on further rounds.
  EXPECT_EQ(differences(original, load_model_text(model_yaml(again), "again.yaml")), "");
  const Agreement agreement = compare_evaluations(original, again, kPostures);
  EXPECT_LE(agreement.largest_relative, 1e-12);
  std::printf("default model: %ld values at %d postures, %ld not bit-identical, largest relative difference %.3g\n",
              agreement.values, kPostures, agreement.not_identical, agreement.largest_relative);
}

TEST(ModelWriter, RegressionRhythmReadsBackEqual) {
  Model original = load_default_model();
  original.scapulothoracic.rhythm = ScapularRhythm{};
  original.scapulothoracic.rhythm.regression = true;
  original.scapulothoracic.rhythm.offset = 0.5387591487947516;
  original.scapulothoracic.rhythm.elevation = 0.396;
  original.scapulothoracic.rhythm.plane = -0.079;
  const Model again = load_model_text(model_yaml(original), "written.yaml");
  EXPECT_EQ(differences(original, again), "");
}

// The rhythm that drives the clavicle (`--rhythm`), and its variant with the scapula's protraction
// imposed: the coefficients, and the SC coordinates as driven, read back.
TEST(ModelWriter, ClavicleRhythmReadsBackEqual) {
  Model original = load_default_model();
  ScapularRhythm r = default_regression_rhythm(original);
  set_scapular_rhythm(original, r);
  Model again = load_model_text(model_yaml(original), "written.yaml");
  EXPECT_EQ(differences(original, again), "");
  EXPECT_EQ(again.coordinates[again.coordinate_index("SC.x")].driver, CoordinateDriver::scapulothoracic);
  r.protraction = true;
  set_scapular_rhythm(original, r);
  again = load_model_text(model_yaml(original), "written.yaml");
  EXPECT_EQ(differences(original, again), "");
  EXPECT_TRUE(again.scapulothoracic.rhythm.protraction);
}

// Names and notes are any text: each is written plain only when YAML reads it back as the same
// text, else double-quoted and escaped.
TEST(ModelWriter, AnyTextReadsBackAsWritten) {
  Model m = load_default_model();
  const std::vector<std::string> texts = {"true", "null", "~", "1.5", "0x10", "y", "a: b", "x #y", "tab\there", "quote\"d",
                                          "back\\slash", "\xc3\xbcn\xc3\xaf" "code", "", " leading space", "[bracket",
                                          "-dash", "line\nbreak", "bell\x07", "'single'", "{brace}", "a,b", "*star", "&amp",
                                          "!tag", "%percent", "@at", "`tick", "trailing "};
  m.import_notes = texts;
  m.name = "name: with \"everything\"";
  m.muscles[0].name = "true";
  m.lines[0].name = "null";
  m.bodies[6].name = "~";  // the hand
  const Model again = load_model_text(model_yaml(m), "written.yaml");
  EXPECT_EQ(again.import_notes, texts);
  EXPECT_EQ(again.name, m.name);
  EXPECT_EQ(again.muscles[0].name, "true");
  EXPECT_EQ(again.lines[0].name, "null");
  EXPECT_EQ(again.bodies[6].name, "~");
  EXPECT_EQ(again.hand_body, 6);
}

TEST(ModelWriter, ReferenceModelsReadBackEqualAndEvaluateTheSame) {
  for (const char* name : kReferenceModels) {
    const std::string path = reference(name);
    if (!std::filesystem::exists(path)) GTEST_SKIP() << path << " is absent (the shared reference models)";
    SCOPED_TRACE(name);
    const Model original = load_model(path);
    const std::string text = model_yaml(original);
    Model again;
    try {
      again = load_model_text(text, "written.yaml");
    } catch (const std::exception& e) {
      ADD_FAILURE() << e.what();
      continue;
    }
    EXPECT_EQ(differences(original, again), "");
    const auto start = std::chrono::steady_clock::now();
    const Agreement agreement = compare_evaluations(original, again, kPostures);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    EXPECT_LE(agreement.largest_relative, 1e-12);
    std::printf("%s: %zu bytes of YAML; %ld values at %d postures, %ld not bit-identical, largest relative "
                "difference %.3g (%.1f s)\n",
                name, text.size(), agreement.values, kPostures, agreement.not_identical, agreement.largest_relative, seconds);
  }
}

}  // namespace
}  // namespace sinew
