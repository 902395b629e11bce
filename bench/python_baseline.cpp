// The C++ side of the Python binding's overhead benchmark (bench/python_overhead.py): the same
// engine calls the binding makes for Model.evaluate_many and sinew.run, made from C++ on the
// same postures, with their results copied into preallocated arrays as the binding copies
// them. The motion (degrees) is read from $SINEW_BENCH_MOTION, written by the Python script;
// without it, a sweep of 10 000 postures. One thread: the figure is the per-core cost.
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <memory>
#include <vector>

#include "sinew/batch/evaluate_postures.hpp"
#include "sinew/batch/motion.hpp"
#include "sinew/batch/run_motion.hpp"
#include "sinew/batch/sweep.hpp"
#include "sinew/io/read_table.hpp"
#include "sinew/model/load_model.hpp"

namespace {

using namespace sinew;

const Model& model() {
  static const Model m = load_default_model();
  return m;
}

// The motion as a table in degrees, as the binding receives it.
const Table& motion_table() {
  static const Table t = [] {
    if (const char* path = std::getenv("SINEW_BENCH_MOTION")) return read_table(path, "SINEW_BENCH_MOTION");
    const Motion m = sweep_motion(model(), 10000);
    Table table;
    table.in_degrees = true;
    for (int c : m.coordinates) table.columns.push_back(model().coordinates[c].name);
    table.time = m.time;
    for (double v : m.q) table.values.push_back(v * 180.0 / 3.14159265358979323846);
    for (int r = 0; r < m.frames(); ++r) table.lines.push_back(r + 2);
    return table;
  }();
  return t;
}

// A 20 N downward hand load at every frame (bench/python_overhead.py uses the same).
Table hand_table(const Table& motion) {
  Table t;
  t.source = "hand";
  t.columns = {"force.x", "force.y", "force.z"};
  t.time = motion.time;
  t.lines = motion.lines;
  for (size_t r = 0; r < motion.time.size(); ++r) t.values.insert(t.values.end(), {0.0, -20.0, 0.0});
  return t;
}

// Arg 1: new result arrays per batch, as evaluate_many returns new NumPy arrays (their first
// touch, 61 MB for 10 000 postures, is part of the cost); Arg 0: the same arrays reused.
void BM_EvaluatePostures(benchmark::State& state) {
  const Model& m = model();
  const Motion motion = motion_from_table(m, motion_table(), AngleUnit::degrees);
  const size_t nq = m.coordinates.size(), nl = m.lines.size(), n = static_cast<size_t>(motion.frames());
  const bool fresh = state.range(0) == 1;
  auto q = std::make_unique<double[]>(n * nq), lengths = std::make_unique<double[]>(n * nl),
       arms = std::make_unique<double[]>(n * nq * nl), torques = std::make_unique<double[]>(n * nq * nl);
  for (auto _ : state) {
    if (fresh) {  // uninitialised, as the binding's arrays
      q.reset(new double[n * nq]);
      lengths.reset(new double[n * nl]);
      arms.reset(new double[n * nq * nl]);
      torques.reset(new double[n * nq * nl]);
    }
    evaluate_postures(m, motion, 1, [&](int f, const Data& d) {
      for (size_t i = 0; i < nq; ++i) q[f * nq + i] = d.q[i];
      for (size_t l = 0; l < nl; ++l) lengths[f * nl + l] = d.lines[l].length;
      for (size_t i = 0; i < nq; ++i)
        for (size_t l = 0; l < nl; ++l) {
          arms[(f * nq + i) * nl + l] = d.moment_arms(i, l);
          torques[(f * nq + i) * nl + l] = d.max_torques(i, l);
        }
    });
    benchmark::DoNotOptimize(torques.get());
  }
  state.SetItemsProcessed(state.iterations() * motion.frames());
}
BENCHMARK(BM_EvaluatePostures)->Arg(1)->Arg(0)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_RunValues(benchmark::State& state) {
  const Model& m = model();
  const Table hand = hand_table(motion_table());
  RunSettings settings;
  settings.threads = 1;
  for (auto _ : state) {
    const Motion motion = motion_from_table(m, motion_table(), AngleUnit::degrees);
    RunLoads loads;
    loads.axes = default_constrained_axes(m);
    const HandLoadSeries series = hand_loads_from_table(hand, motion);
    loads.hand = &series;
    const size_t width = make_run_layout(m, settings, loads).columns.size() + 1;
    std::unique_ptr<double[]> out(new double[static_cast<size_t>(motion.frames()) * width]);  // as the binding's
    size_t written = 0;
    run_motion_values(m, motion, loads, settings, [&](const double* rows, long frames, long) {
      std::copy(rows, rows + frames * width, out.get() + written * width);
      written += static_cast<size_t>(frames);
    });
    benchmark::DoNotOptimize(out.get());
  }
  state.SetItemsProcessed(state.iterations() * motion_table().rows());
}
BENCHMARK(BM_RunValues)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
