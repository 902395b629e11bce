// The whole model per posture (SPEC §7 target ≤ 15 µs): kinematics, scapula solve, every line
// wrapped, every moment arm and maximum torque. Postures change every iteration (a slow elbow
// and shoulder motion), so warm starts see realistic, not identical, inputs.
// BM_WholeModel_OpenSim does the same for the reference .osim models (couplings included),
// each user coordinate on its own slow sinusoid across its range; skipped where absent.
#include <cmath>
#include <exception>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>

#include "sinew/evaluate.hpp"
#include "sinew/kinematics/rhythm.hpp"
#include "sinew/kinematics/scapulothoracic.hpp"
#include "sinew/model/load_model.hpp"

namespace {

// The default model, or (first argument 1) the same with the regression form of the rhythm, whose
// scapula solve has three unknowns (models/default_arm.yaml gives its numbers), or (2) with the
// rhythm that drives the clavicle too (`--rhythm`), whose girdle solve has six.
void BM_WholeModel(benchmark::State& state) {
  sinew::Model model = sinew::load_default_model();
  if (state.range(0) == 1) {
    model.scapulothoracic.rhythm = sinew::ScapularRhythm{};
    model.scapulothoracic.rhythm.regression = true;
    model.scapulothoracic.rhythm.offset = 30.8686254 * M_PI / 180.0;
    model.scapulothoracic.rhythm.elevation = 0.396;
    model.scapulothoracic.rhythm.plane = -0.079;
  }
  if (state.range(0) == 2) sinew::set_scapular_rhythm(model, sinew::default_regression_rhythm(model));
  sinew::Data data = sinew::make_data(model);
  const int uh = model.coordinate_index("UH"), ghz = model.coordinate_index("GH.z"),
            ghx = model.coordinate_index("GH.x"), ur = model.coordinate_index("UR");
  constexpr double kDeg = M_PI / 180.0;
  // 1000 postures of a smooth motion: elbow 10-130 deg, abduction 0-60 (0-40 along the regression,
  // which has no contact pose much beyond), flexion 0-40, forearm ±40.
  const double abduction = state.range(0) == 1 ? 20.0 : 30.0;
  constexpr int kFrames = 1000;
  std::vector<Eigen::VectorXd> motion(kFrames, data.q);
  for (int k = 0; k < kFrames; ++k) {
    const double t = 2.0 * M_PI * k / kFrames;
    motion[k][uh] = (70.0 + 60.0 * std::sin(t)) * kDeg;
    motion[k][ghz] = abduction * (1.0 + std::sin(2.0 * t)) * kDeg;
    motion[k][ghx] = (20.0 + 20.0 * std::cos(t)) * kDeg;
    motion[k][ur] = 40.0 * std::sin(3.0 * t) * kDeg;
  }
  int k = 0;
  const bool kinematics_only = state.range(1) == 1;
  for (auto _ : state) {
    const Eigen::VectorXd& q = motion[k];
    for (int c = 0; c < q.size(); ++c)
      if (model.coordinates[c].driver == sinew::CoordinateDriver::user) data.q[c] = q[c];
    if (kinematics_only)
      sinew::evaluate_kinematics(model, data);
    else
      sinew::evaluate(model, data);
    benchmark::DoNotOptimize(data.max_torques.data());
    k = (k + 1) % kFrames;
  }
  state.counters["lines"] = static_cast<double>(model.lines.size());
  const char* labels[] = {"default", "regression rhythm", "rhythm driving the clavicle"};
  state.SetLabel(std::string(labels[state.range(0)]) + (kinematics_only ? ", kinematics only" : ""));
}
// Second argument 1: the kinematics alone (limits, couplings, girdle solve, bodies), to tell the
// girdle solve's cost from the wrapping's.
BENCHMARK(BM_WholeModel)->ArgsProduct({{0, 1, 2}, {0, 1}});

const char* const kOpenSimModels[] = {"arm26/arm26.osim", "mobl_arms/MOBL_ARMS_41.osim", "das3/das3_original.osim",
                                      "das4/das4_v4.osim"};

void BM_WholeModel_OpenSim(benchmark::State& state) {
  const std::string path = std::string(SINEW_SHARED_DIR) + "/reference/" + kOpenSimModels[state.range(0)];
  sinew::Model model;
  try {
    model = sinew::load_model(path);
  } catch (const std::exception& e) {
    state.SkipWithError(("cannot load " + path + ": " + e.what()).c_str());
    return;
  }
  sinew::Data data = sinew::make_data(model);
  constexpr int kFrames = 1000;
  std::vector<Eigen::VectorXd> motion(kFrames, data.q);
  for (int k = 0; k < kFrames; ++k)
    for (int c = 0; c < static_cast<int>(model.coordinates.size()); ++c) {
      const sinew::Coordinate& co = model.coordinates[c];
      if (co.driver != sinew::CoordinateDriver::user || !(co.upper > co.lower)) continue;
      // One period over the motion, phase by coordinate, between 10 % and 90 % of the range.
      const double s = std::sin(2.0 * M_PI * k / kFrames + 0.7 * c);
      motion[k][c] = co.lower + (0.5 + 0.4 * s) * (co.upper - co.lower);
    }
  int k = 0;
  for (auto _ : state) {
    data.q = motion[k];
    sinew::evaluate(model, data);
    benchmark::DoNotOptimize(data.max_torques.data());
    k = (k + 1) % kFrames;
  }
  state.SetLabel(kOpenSimModels[state.range(0)]);
  state.counters["coordinates"] = static_cast<double>(model.coordinates.size());
  state.counters["lines"] = static_cast<double>(model.lines.size());
}
BENCHMARK(BM_WholeModel_OpenSim)->DenseRange(0, 3);

}  // namespace
