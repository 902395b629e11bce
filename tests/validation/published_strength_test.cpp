// The published strength table (validation/published_strength.hpp) read back by hand, and the
// strength factors the model file records against a rerun of the fit (validation/strength.hpp).
#include <cmath>
#include <fstream>
#include <map>
#include <stdexcept>
#include <random>
#include <regex>
#include <string>

#include <gtest/gtest.h>

#include "sinew/error.hpp"
#include "sinew/model/load_model.hpp"
#include "sinew/validation/strength.hpp"

namespace sinew::validation {
namespace {

// Each fit is some 70 evaluations of the strength LPs (4 s; 30 s under the sanitizers).
#ifdef __SANITIZE_ADDRESS__
constexpr int kMovedStarts = 1;
#else
constexpr int kMovedStarts = 4;
#endif

const StrengthTest* find(const std::vector<StrengthTest>& tests, StrengthDirection d, double angle) {
  for (const StrengthTest& t : tests)
    if (t.direction == d && t.angle == angle) return &t;
  return nullptr;
}

TEST(PublishedStrength, InterpolatesAndSpreadsByHand) {
  const std::vector<StrengthTest> tests = strength_tests();
  // Shoulder flexion at 45 deg: Otis 80.6 ± 3.1; Garner & Pandy between 40 (80) and 60 (85):
  // 81.25; Winters 70 ± 9. Mean 77.283; spread: mean ± 41.8 % (44.98..109.59) covers every
  // source's ± (61..83.7).
  const StrengthTest* t = find(tests, StrengthDirection::shoulder_flexion, 45);
  ASSERT_NE(t, nullptr);
  const PublishedStrength p = published_at(*t);
  ASSERT_EQ(p.sources.size(), 3u);
  EXPECT_NEAR(p.moments[1], 81.25, 1e-12);
  EXPECT_NEAR(p.mean, (80.6 + 81.25 + 70.0) / 3.0, 1e-12);
  EXPECT_NEAR(p.low, p.mean * (1.0 - 28.4 / 67.9), 1e-12);
  EXPECT_NEAR(p.high, p.mean * (1.0 + 28.4 / 67.9), 1e-12);
  // Adduction at the side: Holzbaur 2007 alone, 67.9 ± 28.4, which is the spread itself.
  const StrengthTest* side = find(tests, StrengthDirection::shoulder_adduction, 0);
  ASSERT_NE(side, nullptr);
  const PublishedStrength h = published_at(*side);
  ASSERT_EQ(h.sources.size(), 1u);
  EXPECT_EQ(h.sources[0], StrengthSource::holzbaur_2007);
  EXPECT_NEAR(h.low, 67.9 - 28.4, 1e-9);
  EXPECT_NEAR(h.high, 67.9 + 28.4, 1e-9);
  // A source's own SD widens the spread where it reaches beyond 41.8 % of the mean: elbow
  // extension at 30 deg, Buchanan 22 ± 9 and Amis 41: mean 31.5, 41.8 % gives 18.33..44.67,
  // Buchanan's low is 13.
  const PublishedStrength e = published_at(*find(tests, StrengthDirection::elbow_extension, 30));
  EXPECT_NEAR(e.mean, 31.5, 1e-12);
  EXPECT_NEAR(e.low, 13.0, 1e-12);
  EXPECT_NEAR(e.high, 31.5 * (1.0 + 28.4 / 67.9), 1e-12);
  // Abduction at 0 deg: Garner & Pandy's curve starts at 10 deg, so Otis alone.
  EXPECT_EQ(published_at(*find(tests, StrengthDirection::shoulder_abduction, 0)).sources.size(), 1u);
}

TEST(PublishedStrength, EveryDirectionIsTested) {
  int count[10] = {};
  for (const StrengthTest& t : strength_tests()) ++count[static_cast<int>(t.direction)];
  for (int d = 0; d < 10; ++d) EXPECT_GE(count[d], 3) << to_string(static_cast<StrengthDirection>(d));
}

TEST(StrengthCalibration, TheModelFileRecordsTheFitAndNearStartsEndThere) {
  // models/default_arm.yaml records, under each fitted muscle's pcsa, the fit's σ_max
  // ("# max_stress: 735.3   # strength fit, ...": not applied yet, the file says why); the fit,
  // rerun from 600 kPa, must give them. The objective is flat near its minimum: the search ends
  // within 0.5 % of a factor when its start moves by 1e-4 (measured), so 1 % is the tolerance.
  std::ifstream file(std::string(SINEW_SOURCE_DIR) + "/models/default_arm.yaml");
  ASSERT_TRUE(file) << "models/default_arm.yaml";
  std::map<std::string, double> recorded;  // muscle -> kPa
  const std::regex muscle(R"(^  - name: (\w+)$)"), fitted(R"(^    # max_stress: ([0-9.]+)   # strength fit)");
  std::string line, current;
  std::smatch m;
  while (std::getline(file, line)) {
    if (std::regex_match(line, m, muscle)) current = m[1];
    else if (std::regex_search(line, m, fitted)) recorded[current] = std::stod(m[1]);
  }
  const Model model = load_default_model();
  const StrengthCalibration c = calibrate_strength(model, default_strength_groups());
  size_t checked = 0;
  for (size_t g = 0; g < c.groups.size(); ++g)
    for (const std::string& name : c.groups[g].muscles) {
      ASSERT_TRUE(recorded.count(name)) << name << " has no recorded fit";
      EXPECT_NEAR(recorded[name], 600.0 * c.factors[g], 0.01 * 600.0 * c.factors[g]) << name;
      ++checked;
    }
  EXPECT_EQ(checked, recorded.size());
  EXPECT_LT(c.objective_after, c.objective_before);
  int before = 0, after = 0;
  for (const StrengthResult& r : c.before) before += r.inside;
  for (const StrengthResult& r : c.after) after += r.inside;
  EXPECT_GE(after, before);

  // Gauss–Newton alone stopped where a step first failed, 6 % away in the scapular group's
  // factor after a start moved by 1e-4; with the compass search after it, starts drawn up to
  // 15 % off in every factor must end within 2 % of the fit from DAS3's forces, at an
  // objective within 0.1 % (measured: 0.07 % lower at most; the objective is that flat).
  const std::vector<StrengthGroup> groups = default_strength_groups();
  std::mt19937 random(20261222);
  for (int trial = 0; trial < kMovedStarts; ++trial) {
    std::vector<double> start(groups.size());
    for (size_t g = 0; g < groups.size(); ++g)
      start[g] = c.factors[g] * (1.0 + 0.15 * (2.0 * static_cast<double>(random()) / random.max() - 1.0));
    const StrengthCalibration moved = calibrate_strength(model, groups, 12, start);
    for (size_t g = 0; g < groups.size(); ++g)  // measured: 1.3 % at most (forearm rotators)
      EXPECT_NEAR(moved.factors[g], c.factors[g], 0.02 * c.factors[g]) << groups[g].name << ", start " << trial;
    EXPECT_NEAR(moved.objective_after, c.objective_after, 1e-3 * c.objective_after) << "start " << trial;
  }
#ifndef __SANITIZE_ADDRESS__
  // The fit is not the only minimum: a start 10 % off in alternating directions ends in a second
  // one, the scapular factor near 0.89 instead of 1.20 (docs/validation.md "Calibration"). The
  // fit the file records must be the lower.
  std::vector<double> alternating(groups.size());
  for (size_t g = 0; g < groups.size(); ++g) alternating[g] = c.factors[g] * (g % 2 ? 0.9 : 1.1);
  EXPECT_GE(calibrate_strength(model, groups, 12, alternating).objective_after, c.objective_after * (1.0 - 1e-4));
#endif
  EXPECT_THROW(calibrate_strength(model, groups, 12, {1.0}), std::invalid_argument);
}

TEST(StrengthCalibration, ScalingNamesAMissingMuscle) {
  const Model model = load_default_model();
  EXPECT_THROW(scale_strength(model, {{"x", {"no_such_muscle"}, {}}}, {2.0}), InputError);
}

}  // namespace
}  // namespace sinew::validation
