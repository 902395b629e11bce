// Batch throughput end to end (SPEC §7: >= 20 000 frames/s per core): read the motion and
// torque files, check them against the model, evaluate and solve every frame (Σa², warm
// start), format and write the results through the atomic output file. Per thread count;
// items_per_second = frames/s.
#include <benchmark/benchmark.h>

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "sinew/batch/motion.hpp"
#include "sinew/batch/run_motion.hpp"
#include "sinew/batch/sweep.hpp"
#include "sinew/io/atomic_file.hpp"
#include "sinew/io/read_table.hpp"
#include "sinew/io/write_table.hpp"
#include "sinew/model/load_model.hpp"

namespace {

using namespace sinew;

constexpr int kFrames = 20000;

std::string temp_path(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("sinew_bench_" + std::to_string(::getpid()) + "_" + name)).string();
}

struct Files {
  std::string motion, torques;
};

// A motion (degrees, as motions usually are) and torques the muscles can produce along it
// (F_max × moment arms × a fixed activation pattern), written once.
const Files& files(const Model& model) {
  static const Files f = [&] {
    const Motion m = sweep_motion(model, kFrames);
    Table motion, torques;
    motion.in_degrees = true;
    for (int c : m.coordinates) motion.columns.push_back(model.coordinates[c].name);
    motion.time = torques.time = m.time;
    for (double v : m.q) motion.values.push_back(v * 180.0 / 3.14159265358979323846);
    const std::vector<int> axes = default_constrained_axes(model);
    for (int q : axes) torques.columns.push_back(model.coordinates[q].name + "_moment");
    Data d = make_data(model);
    const Eigen::VectorXd a = Eigen::VectorXd::Constant(static_cast<Eigen::Index>(model.lines.size()), 0.2);
    for (int frame = 0; frame < m.frames(); ++frame) {
      evaluate_frame(model, m, frame, d);
      const Eigen::VectorXd all = d.max_torques * a;
      for (int q : axes) torques.values.push_back(all[q]);
    }
    Files out{temp_path("motion.mot"), temp_path("torques.sto")};
    write_table(out.motion, motion);
    write_table(out.torques, torques);
    std::atexit([] {
      std::filesystem::remove(temp_path("motion.mot"));
      std::filesystem::remove(temp_path("torques.sto"));
    });
    return out;
  }();
  return f;
}

void run(benchmark::State& state, bool solve, bool reactions = false, bool stability = true) {
  const Model model = load_default_model();
  const Files& in = files(model);
  const std::string out = temp_path("out.sto");
  RunSettings settings;
  settings.threads = static_cast<int>(state.range(0));
  settings.reactions = reactions;
  settings.stability = stability;
  long infeasible = 0;
  for (auto _ : state) {
    const Motion motion = motion_from_table(model, read_table(in.motion), AngleUnit::degrees);
    RunLoads loads;
    loads.axes = default_constrained_axes(model);
    TorqueSeries torques;
    if (solve) {
      torques = torques_from_table(model, read_table(in.torques), loads.axes, motion);
      loads.torques = &torques;
    }
    TableHeader header;
    header.columns = make_run_layout(model, settings, loads).columns;
    header.rows = motion.frames();
    AtomicFile file(out);
    file.write(format_header(TableFormat::storage, header));
    infeasible += run_motion(model, motion, loads, settings, TableFormat::storage,
                             [&](const std::string& rows, long) { file.write(rows); })
                      .infeasible;
    file.commit();
  }
  state.SetItemsProcessed(state.iterations() * kFrames);
  state.counters["infeasible"] = static_cast<double>(infeasible);
  std::filesystem::remove(out);
}

// Posture, wrapping, moment arms, torques, Σa² solve with glenohumeral stability, activations and
// forces written.
void BM_RunWithSolve(benchmark::State& state) { run(state, true); }
BENCHMARK(BM_RunWithSolve)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

// The same without glenohumeral stability (the seed's problem): the baseline of the one above.
void BM_RunWithSolveNoStability(benchmark::State& state) { run(state, true, false, false); }
BENCHMARK(BM_RunWithSolveNoStability)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime();

// The same, also computing and writing every joint's reaction (38 more columns).
void BM_RunWithSolveAndReactions(benchmark::State& state) { run(state, true, true); }
BENCHMARK(BM_RunWithSolveAndReactions)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime();

// The same without loads (posture, wrapping, moment arms; status and AC angles written).
void BM_RunKinematicsOnly(benchmark::State& state) { run(state, false); }
BENCHMARK(BM_RunKinematicsOnly)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
