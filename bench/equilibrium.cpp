// The shoulder in equilibrium on the default model (optimisation/static_optimisation.hpp): a
// warm-started solve per frame of a smooth arm raise with 2.4 kg in the hand, as `sinew run`
// solves it, for the seed's seven axes, with glenohumeral stability, and with stability and the
// girdle balanced on the thorax contact; the feasible ranges of one posture with and without
// the inequality rows, from phase 1; and those with the rows frame by frame, cold and
// warm-started. The postures are evaluated beforehand: only the solve is timed.
#include <benchmark/benchmark.h>

#include <cmath>
#include <vector>

#include "sinew/evaluate.hpp"
#include "sinew/loads/static_torques.hpp"
#include "sinew/model/load_model.hpp"
#include "sinew/optimisation/feasible_range.hpp"
#include "sinew/optimisation/static_optimisation.hpp"

namespace {

using namespace sinew;

constexpr int kFrames = 64;

struct Frames {
  Model model = load_default_model();
  std::vector<Data> data;
  std::vector<Eigen::VectorXd> torques;
  HandLoad hand{Vec3(0.0, -9.81 * 2.4, 0.0), Vec3::Zero()};
  Frames() {
    // Abduction 0-90 deg and back with the elbow at 30 deg: each frame a little from the last.
    Data d = make_data(model);
    const int gh = model.coordinate_index("GH.z"), uh = model.coordinate_index("UH");
    for (int f = 0; f < kFrames; ++f) {
      d.q[gh] = 0.5 * M_PI / 2.0 * (1.0 - std::cos(2.0 * M_PI * f / kFrames));
      d.q[uh] = M_PI / 6.0;
      evaluate(model, d);
      data.push_back(d);
      Eigen::VectorXd tau(static_cast<Eigen::Index>(model.coordinates.size()));
      static_torques(model, d, hand, true, tau);
      torques.push_back(tau);
    }
  }
};

const Frames& frames() {
  static const Frames f;
  return f;
}

void warm_solve(benchmark::State& state, bool stability, bool girdle, bool conoid = false) {
  const Frames& in = frames();
  StaticOptimisationSettings settings;
  settings.stability = stability;
  settings.girdle = girdle;
  settings.conoid = conoid;
  StaticOptimisation so = make_static_optimisation(in.model, in.data[0], settings);
  int f = 0;
  long solves = 0, optimal = 0, iterations = 0;
  for (auto _ : state) {
    const ActivationSolution& s = solve_static_optimisation(in.model, in.data[f], in.torques[f], in.hand, true, so);
    benchmark::DoNotOptimize(s.activations.data());
    optimal += s.status == SolveStatus::optimal;
    iterations += s.iterations;
    ++solves;
    f = (f + 1) % kFrames;
  }
  state.counters["optimal_share"] = static_cast<double>(optimal) / static_cast<double>(solves);
  state.counters["iterations"] = static_cast<double>(iterations) / static_cast<double>(solves);
  state.counters["rows"] = static_cast<double>(so.axes.size());
  state.counters["inequalities"] = static_cast<double>(so.problem.inequality_matrix.rows());
}

void BM_WarmSevenAxes(benchmark::State& state) { warm_solve(state, false, false); }
BENCHMARK(BM_WarmSevenAxes)->Unit(benchmark::kMicrosecond);
void BM_WarmSevenAxesStability(benchmark::State& state) { warm_solve(state, true, false); }
BENCHMARK(BM_WarmSevenAxesStability)->Unit(benchmark::kMicrosecond);
void BM_WarmGirdleStability(benchmark::State& state) { warm_solve(state, true, true); }
BENCHMARK(BM_WarmGirdleStability)->Unit(benchmark::kMicrosecond);
void BM_WarmGirdleConoidStability(benchmark::State& state) { warm_solve(state, true, true, true); }
BENCHMARK(BM_WarmGirdleConoidStability)->Unit(benchmark::kMicrosecond);

void ranges(benchmark::State& state, bool constrained) {
  const Frames& in = frames();
  StaticOptimisationSettings settings;
  settings.stability = constrained;
  settings.girdle = constrained;
  const int f = kFrames / 4;  // 45 deg of abduction
  StaticOptimisation so = make_static_optimisation(in.model, in.data[f], settings);
  solve_static_optimisation(in.model, in.data[f], in.torques[f], in.hand, true, so);
  FeasibleRanges r(static_cast<int>(so.axes.size()), static_cast<int>(in.model.lines.size()),
                   static_cast<int>(so.problem.inequality_matrix.rows()));
  r.warm_start = false;  // each compute from phase 1, as at a posture first seen
  for (auto _ : state) benchmark::DoNotOptimize(r.compute(so.problem).data());
  state.counters["pivots"] = r.iterations();
}

// The studio's load drag at the default posture (arm hanging, no load): a request about SC.x
// stepped between 0.1 N·m and none each frame, as `sinew-studio --measure-change load` steps its
// first constrained axis (SC.z), with the girdle and stability. At no load the answer is a = 0
// and every multiplier is zero, which the next request warm-starts from.
void BM_WarmLoadDragAtRest(benchmark::State& state) {
  const Frames& in = frames();
  Data rest = make_data(in.model);  // the model's default posture, as the studio opens
  evaluate(in.model, rest);
  StaticOptimisation so = make_static_optimisation(in.model, rest, {});
  Eigen::VectorXd torques = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(in.model.coordinates.size()));
  const int sc_x = in.model.coordinate_index("SC.x");
  int f = 0;
  long solves = 0, optimal = 0, iterations = 0;
  for (auto _ : state) {
    torques[sc_x] = f % 2 == 0 ? 0.1 : 0.0;
    const ActivationSolution& s = solve_static_optimisation(in.model, rest, torques, HandLoad{}, false, so);
    benchmark::DoNotOptimize(s.activations.data());
    optimal += s.status == SolveStatus::optimal;
    iterations += s.iterations;
    ++solves;
    ++f;
  }
  state.counters["optimal_share"] = static_cast<double>(optimal) / static_cast<double>(solves);
  state.counters["iterations"] = static_cast<double>(iterations) / static_cast<double>(solves);
}
BENCHMARK(BM_WarmLoadDragAtRest)->Unit(benchmark::kMicrosecond);

void BM_RangesSevenAxes(benchmark::State& state) { ranges(state, false); }
BENCHMARK(BM_RangesSevenAxes)->Unit(benchmark::kMicrosecond);
void BM_RangesGirdleStability(benchmark::State& state) { ranges(state, true); }
BENCHMARK(BM_RangesGirdleStability)->Unit(benchmark::kMicrosecond);

// The ranges with the girdle and stability frame by frame along the arm raise (2.8 deg of
// abduction per frame), each LP from phase 1 (cold) or from its basis at the previous frame
// (warm), as the studio computes them during a drag.
void ranges_along(benchmark::State& state, bool warm) {
  const Frames& in = frames();
  StaticOptimisation so = make_static_optimisation(in.model, in.data[0], {});
  std::vector<ActivationProblem> problems;
  for (int f = 0; f < kFrames; ++f) {
    solve_static_optimisation(in.model, in.data[f], in.torques[f], in.hand, true, so);
    problems.push_back(so.problem);
  }
  FeasibleRanges r(static_cast<int>(so.axes.size()), static_cast<int>(in.model.lines.size()),
                   static_cast<int>(so.problem.inequality_matrix.rows()));
  r.warm_start = warm;
  int f = 0;
  long computes = 0, pivots = 0, warm_lps = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(r.compute(problems[static_cast<std::size_t>(f)]).data());
    pivots += r.iterations();
    warm_lps += r.warm_starts();
    ++computes;
    f = (f + 1) % kFrames;
  }
  state.counters["pivots"] = static_cast<double>(pivots) / static_cast<double>(computes);
  state.counters["warm_share"] =
      static_cast<double>(warm_lps) / (2.0 * static_cast<double>(so.axes.size()) * static_cast<double>(computes));
}
void BM_RangesAlongRaiseCold(benchmark::State& state) { ranges_along(state, false); }
BENCHMARK(BM_RangesAlongRaiseCold)->Unit(benchmark::kMicrosecond);
void BM_RangesAlongRaiseWarm(benchmark::State& state) { ranges_along(state, true); }
BENCHMARK(BM_RangesAlongRaiseWarm)->Unit(benchmark::kMicrosecond);

}  // namespace
