// sinew beside MuJoCo (Debian's libmujoco-dev) in one program, so that both are timed in the
// same run on the same machine state (SPEC §7 and §10 targets; figures in docs/benchmarks.md).
//
//   MyoArm / MoBL-ARMS, per posture:  BM_MuJoCo_MyoArm_Posture (mj_kinematics + mj_comPos +
//     mj_tendon; MyoArm with all 67 tendons, or only MoBL-ARMS's 50 muscles), the same with
//     mj_fwdPosition for reference, and BM_Sinew_MoBL_Posture (sinew::evaluate on the .osim).
//   Sphere–cylinder–sphere tendon (peer/sphere_cylinder_sphere.hpp), per posture: MuJoCo's
//     tendon with its via sites; sinew's line over the three obstacles converged without vias,
//     warm-started along the motion (and in shuffled order); sinew through MuJoCo's vias.
//
// Postures: 1000 frames of a smooth pseudo-random motion inside the joint ranges
// (peer/smooth_motion.hpp), one posture per benchmark iteration, visited in order.
//
//   bench_mujoco_peer [--model=FILE.osim] [--myoarm=DIR] [Google Benchmark flags]
// Defaults: $SINEW_SHARED_DIR/reference/mobl_arms/MOBL_ARMS_41.osim and .../reference/myoarm.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <exception>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "peer/myoarm_mjcf.hpp"
#include "peer/smooth_motion.hpp"
#include "peer/sphere_cylinder_sphere.hpp"
#include "sinew/evaluate.hpp"
#include "sinew/model/load_model.hpp"

namespace {

using namespace sinew;
using namespace sinew::peer;

constexpr int kFrames = 1000;
// Sited sinew and MuJoCo compute the same path with different code: they agree to rounding.
constexpr double kSameLengthTolerance = 1e-9;  // m

std::string g_model_path = SINEW_SHARED_DIR "/reference/mobl_arms/MOBL_ARMS_41.osim";
std::string g_myoarm_dir = SINEW_SHARED_DIR "/reference/myoarm";

// ---------------------------------------------------------------- MyoArm in MuJoCo

struct MyoArm {
  MjModelPtr model;
  std::vector<mjtNum> postures;  // [kFrames x nq]
  std::string error;
};

MyoArm load_myoarm(MyoArmTendons tendons) {
  MyoArm arm;
  try {
    MyoArmStripReport report;
    arm.model = load_myoarm_without_meshes(g_myoarm_dir, tendons, report);
    std::printf("MyoArm (%s) from %s: %s\n  %s\n", tendons == MyoArmTendons::all ? "all tendons" : "MoBL-ARMS muscles",
                g_myoarm_dir.c_str(), report.summary().c_str(), check_myoarm(arm.model.get()).summary().c_str());
    const int nq = arm.model->nq;
    arm.postures.resize(static_cast<std::size_t>(kFrames) * nq);
    for (int f = 0; f < kFrames; ++f) myoarm_posture(arm.model.get(), f, kFrames, arm.postures.data() + f * nq);
  } catch (const std::exception& e) {
    arm.model.reset();
    arm.error = std::string("MyoArm not loaded (") + e.what() + ")";
  }
  return arm;
}

MyoArm& myoarm(MyoArmTendons tendons) {
  static MyoArm all = load_myoarm(MyoArmTendons::all);
  static MyoArm mobl = load_myoarm(MyoArmTendons::mobl_muscles);
  return tendons == MyoArmTendons::all ? all : mobl;
}

template <class Stage>
void run_myoarm(benchmark::State& state, Stage stage) {
  const MyoArm& arm = myoarm(state.range(0) == 0 ? MyoArmTendons::all : MyoArmTendons::mobl_muscles);
  if (!arm.model) {
    state.SkipWithError(arm.error.c_str());
    return;
  }
  const mjModel* m = arm.model.get();
  MjDataPtr d(mj_makeData(m));
  int k = 0;
  for (auto _ : state) {
    mju_copy(d->qpos, arm.postures.data() + k * m->nq, m->nq);
    stage(m, d.get());
    benchmark::DoNotOptimize(d->ten_length[m->ntendon - 1]);
    k = (k + 1) % kFrames;
  }
  state.counters["tendons"] = m->ntendon;
  state.SetLabel(state.range(0) == 0 ? "MyoArm, 67 tendons" : "MyoArm, MoBL-ARMS's 50 muscles");
}

void BM_MuJoCo_MyoArm_Posture(benchmark::State& state) {
  run_myoarm(state, [](const mjModel* m, mjData* d) {
    mj_kinematics(m, d);
    mj_comPos(m, d);
    mj_tendon(m, d);
  });
}
BENCHMARK(BM_MuJoCo_MyoArm_Posture)->Arg(0)->Arg(1);

// For reference: the whole position stage (also inertia, collision, constraints, actuation).
void BM_MuJoCo_MyoArm_FwdPosition(benchmark::State& state) {
  run_myoarm(state, [](const mjModel* m, mjData* d) { mj_fwdPosition(m, d); });
}
BENCHMARK(BM_MuJoCo_MyoArm_FwdPosition)->Arg(0);

// ---------------------------------------------------------------- MoBL-ARMS in sinew

struct SinewMoBL {
  std::optional<Model> model;
  std::vector<Eigen::VectorXd> postures;  // [kFrames] of data.q
  std::string error;
};

SinewMoBL& sinew_mobl() {
  static SinewMoBL s = [] {
    SinewMoBL r;
    try {
      r.model = load_model(g_model_path);
      const Data data = make_data(*r.model);
      r.postures.assign(kFrames, data.q);
      for (int f = 0; f < kFrames; ++f)
        for (std::size_t c = 0; c < r.model->coordinates.size(); ++c) {
          const Coordinate& coordinate = r.model->coordinates[c];
          if (coordinate.driver == CoordinateDriver::user && coordinate.upper > coordinate.lower)
            r.postures[f][static_cast<Eigen::Index>(c)] =
                motion_value(coordinate.name, f, kFrames, coordinate.lower, coordinate.upper);
        }
      std::printf("sinew: %s: %zu coordinates, %zu lines\n", g_model_path.c_str(), r.model->coordinates.size(),
                  r.model->lines.size());
    } catch (const std::exception& e) {
      r.model.reset();
      r.error = "sinew cannot load " + g_model_path + ": " + e.what();
    }
    return r;
  }();
  return s;
}

void BM_Sinew_MoBL_Posture(benchmark::State& state) {
  SinewMoBL& s = sinew_mobl();
  if (!s.model) {
    state.SkipWithError(s.error.c_str());
    return;
  }
  Data data = make_data(*s.model);
  int k = 0;
  for (auto _ : state) {
    data.q = s.postures[k];
    evaluate(*s.model, data);
    benchmark::DoNotOptimize(data.moment_arms.data());
    k = (k + 1) % kFrames;
  }
  state.counters["lines"] = static_cast<double>(s.model->lines.size());
}
BENCHMARK(BM_Sinew_MoBL_Posture);

// ---------------------------------------------------------------- sphere–cylinder–sphere

struct Scs {
  SphereCylinderSphere geometry = make_sphere_cylinder_sphere();
  MjModelPtr model = load_mjcf_text(sphere_cylinder_sphere_mjcf(geometry));
  std::vector<std::array<double, 3>> postures;
  // What mj_tendon reads of the kinematics, per posture, for the tendon-only benchmark.
  std::vector<mjtNum> site_xpos, geom_xpos, geom_xmat, subtree_com, cdof;

  Scs() {
    for (int f = 0; f < kFrames; ++f) postures.push_back(sphere_cylinder_sphere_posture(geometry, f, kFrames));
    const mjModel* m = model.get();
    MjDataPtr d(mj_makeData(m));
    for (const auto& q : postures) {
      std::copy(q.begin(), q.end(), d->qpos);
      mj_kinematics(m, d.get());
      mj_comPos(m, d.get());
      site_xpos.insert(site_xpos.end(), d->site_xpos, d->site_xpos + 3 * m->nsite);
      geom_xpos.insert(geom_xpos.end(), d->geom_xpos, d->geom_xpos + 3 * m->ngeom);
      geom_xmat.insert(geom_xmat.end(), d->geom_xmat, d->geom_xmat + 9 * m->ngeom);
      subtree_com.insert(subtree_com.end(), d->subtree_com, d->subtree_com + 3 * m->nbody);
      cdof.insert(cdof.end(), d->cdof, d->cdof + 6 * m->nv);
    }
  }

  // Restores posture k's kinematics into d (as mj_kinematics + mj_comPos left them).
  void restore(int k, mjData* d) const {
    const mjModel* m = model.get();
    std::memcpy(d->site_xpos, &site_xpos[3 * m->nsite * k], sizeof(mjtNum) * 3 * m->nsite);
    std::memcpy(d->geom_xpos, &geom_xpos[3 * m->ngeom * k], sizeof(mjtNum) * 3 * m->ngeom);
    std::memcpy(d->geom_xmat, &geom_xmat[9 * m->ngeom * k], sizeof(mjtNum) * 9 * m->ngeom);
    std::memcpy(d->subtree_com, &subtree_com[3 * m->nbody * k], sizeof(mjtNum) * 3 * m->nbody);
    std::memcpy(d->cdof, &cdof[6 * m->nv * k], sizeof(mjtNum) * 6 * m->nv);
  }
};

const Scs& scs() {
  static const Scs s;
  return s;
}

void BM_MuJoCo_SphereCylinderSphere(benchmark::State& state) {
  const mjModel* m = scs().model.get();
  MjDataPtr d(mj_makeData(m));
  int k = 0;
  for (auto _ : state) {
    std::copy(scs().postures[k].begin(), scs().postures[k].end(), d->qpos);
    mj_kinematics(m, d.get());
    mj_comPos(m, d.get());
    mj_tendon(m, d.get());
    benchmark::DoNotOptimize(d->ten_length[0]);
    k = (k + 1) % kFrames;
  }
}
BENCHMARK(BM_MuJoCo_SphereCylinderSphere);

// mj_tendon alone (length and moment arms), on kinematics computed beforehand; the copy of
// the five arrays it reads (~0.5 kB) is inside the timing.
void BM_MuJoCo_SphereCylinderSphere_Tendon(benchmark::State& state) {
  const mjModel* m = scs().model.get();
  MjDataPtr d(mj_makeData(m));
  int k = 0;
  for (auto _ : state) {
    scs().restore(k, d.get());
    mj_tendon(m, d.get());
    benchmark::DoNotOptimize(d->ten_length[0]);
    k = (k + 1) % kFrames;
  }
}
BENCHMARK(BM_MuJoCo_SphereCylinderSphere_Tendon);

// sinew's line over the three obstacles, converged (kTangentTolerance) without vias: the
// chain placed from the posture, then solve_subpath warm-started from the previous frame.
// Arg 1 visits the same postures in a shuffled order, so every warm start is from an
// unrelated posture.
void BM_Sinew_SphereCylinderSphere(benchmark::State& state) {
  std::vector<std::array<double, 3>> postures = scs().postures;
  if (state.range(0) == 1) std::shuffle(postures.begin(), postures.end(), std::mt19937(20261216));
  PlacedSphereCylinderSphere placed;
  std::array<WrapResult, 3> results{};
  SubpathJacobian jacobian;
  place(scs().geometry, postures.back(), placed);
  solve_subpath(placed.start, placed.end, placed.obstacles, results, jacobian);
  long sweeps = 0, not_converged = 0, all_three = 0;
  int k = 0;
  for (auto _ : state) {
    place(scs().geometry, postures[k], placed);
    const SubpathSolve solve = solve_subpath(placed.start, placed.end, placed.obstacles, results, jacobian);
    benchmark::DoNotOptimize(subpath_length(placed.start, placed.end, placed.obstacles, results));
    sweeps += solve.sweeps;
    not_converged += solve.status == PathStatus::not_converged;
    all_three += results[0].wrapped() && results[1].wrapped() && results[2].wrapped();
    k = (k + 1) % kFrames;
  }
  state.counters["sweeps"] = benchmark::Counter(static_cast<double>(sweeps), benchmark::Counter::kAvgIterations);
  state.counters["all_three"] = benchmark::Counter(static_cast<double>(all_three), benchmark::Counter::kAvgIterations);
  state.counters["not_converged"] = static_cast<double>(not_converged);
  state.SetLabel(state.range(0) == 0 ? "motion order" : "shuffled");
}
BENCHMARK(BM_Sinew_SphereCylinderSphere)->Arg(0)->Arg(1);

// solve_subpath alone, on obstacles placed beforehand (motion order).
void BM_Sinew_SphereCylinderSphere_Path(benchmark::State& state) {
  std::vector<PlacedSphereCylinderSphere> placed(kFrames);
  for (int f = 0; f < kFrames; ++f) place(scs().geometry, scs().postures[f], placed[f]);
  std::array<WrapResult, 3> results{};
  SubpathJacobian jacobian;
  solve_subpath(placed.back().start, placed.back().end, placed.back().obstacles, results, jacobian);
  int k = 0;
  for (auto _ : state) {
    const PlacedSphereCylinderSphere& p = placed[k];
    benchmark::DoNotOptimize(solve_subpath(p.start, p.end, p.obstacles, results, jacobian));
    benchmark::DoNotOptimize(subpath_length(p.start, p.end, p.obstacles, results));
    k = (k + 1) % kFrames;
  }
}
BENCHMARK(BM_Sinew_SphereCylinderSphere_Path);

// MuJoCo's problem in sinew: the chain placed, then one kernel per obstacle between the vias.
void BM_Sinew_SphereCylinderSphere_Sited(benchmark::State& state) {
  PlacedSphereCylinderSphere placed;
  std::array<WrapResult, 3> results;
  int k = 0;
  for (auto _ : state) {
    place(scs().geometry, scs().postures[k], placed);
    benchmark::DoNotOptimize(sited_length(placed, results));
    k = (k + 1) % kFrames;
  }
}
BENCHMARK(BM_Sinew_SphereCylinderSphere_Sited);

// Before timing: both engines describe the same sphere–cylinder–sphere geometry. Over every
// posture, sinew through the vias = MuJoCo's tendon (same touched geoms, same length), and the
// tendon-only benchmark's restored kinematics give MuJoCo's own length. Reports how much
// longer MuJoCo's via-bound tendon is than sinew's converged line. False on a mismatch.
bool check_same_geometry() {
  const Scs& s = scs();
  const mjModel* m = s.model.get();
  MjDataPtr d(mj_makeData(m)), restored(mj_makeData(m));
  double worst = 0.0, worst_restored = 0.0, longer_min = INFINITY, longer_max = 0.0;
  int touch_mismatch = 0, all_three = 0, not_converged = 0;
  std::array<WrapResult, 3> converged{};
  SubpathJacobian jacobian;
  for (int f = 0; f < kFrames; ++f) {
    std::copy(s.postures[f].begin(), s.postures[f].end(), d->qpos);
    mj_kinematics(m, d.get());
    mj_comPos(m, d.get());
    mj_tendon(m, d.get());
    s.restore(f, restored.get());
    mj_tendon(m, restored.get());
    worst_restored = std::max(worst_restored, std::abs(restored->ten_length[0] - d->ten_length[0]));
    PlacedSphereCylinderSphere placed;
    place(s.geometry, s.postures[f], placed);
    std::array<WrapResult, 3> sited;
    const double length = sited_length(placed, sited);
    unsigned sinew_mask = 0;
    for (int k = 0; k < 3; ++k) sinew_mask |= sited[k].wrapped() ? 1u << k : 0u;
    const unsigned mujoco_mask = mujoco_wrapped_geoms(m, d.get());
    if (sinew_mask != mujoco_mask) {
      ++touch_mismatch;
      continue;
    }
    all_three += mujoco_mask == 7u;
    worst = std::max(worst, std::abs(length - d->ten_length[0]));
    not_converged += solve_subpath(placed.start, placed.end, placed.obstacles, converged, jacobian).status ==
                     PathStatus::not_converged;
    const double longer = d->ten_length[0] - subpath_length(placed.start, placed.end, placed.obstacles, converged);
    longer_min = std::min(longer_min, longer);
    longer_max = std::max(longer_max, longer);
  }
  std::printf("sphere-cylinder-sphere, %d postures: MuJoCo and sinew through the same vias touch the same "
              "obstacles in %d (all three in %d) and differ by at most %.3g m; MuJoCo's tendon is %.3g-%.3g m "
              "longer than sinew's converged line (%d not converged); tendon-only kinematics restore to %.3g m\n",
              kFrames, kFrames - touch_mismatch, all_three, worst, longer_min, longer_max, not_converged,
              worst_restored);
  return touch_mismatch == 0 && worst <= kSameLengthTolerance && worst_restored == 0.0 && not_converged == 0;
}

// Takes --name=value or --name value out of argv.
bool take_flag(int& argc, char** argv, const char* name, std::string& value) {
  const std::size_t n = std::strlen(name);
  for (int i = 1; i < argc; ++i) {
    if (std::strncmp(argv[i], name, n) != 0) continue;
    int used = 0;
    if (argv[i][n] == '=') {
      value = argv[i] + n + 1;
      used = 1;
    } else if (argv[i][n] == '\0' && i + 1 < argc) {
      value = argv[i + 1];
      used = 2;
    } else {
      continue;
    }
    std::copy(argv + i + used, argv + argc, argv + i);
    argc -= used;
    return true;
  }
  return false;
}

}  // namespace

int main(int argc, char** argv) {
  take_flag(argc, argv, "--model", g_model_path);
  take_flag(argc, argv, "--myoarm", g_myoarm_dir);
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::AddCustomContext("mujoco", mj_versionString());
  benchmark::AddCustomContext("model", g_model_path);
  benchmark::AddCustomContext("myoarm", g_myoarm_dir);
  if (!check_same_geometry()) {
    std::fprintf(stderr, "bench_mujoco_peer: sinew and MuJoCo do not describe the same sphere-cylinder-sphere "
                         "tendon; not timing them\n");
    return 1;
  }
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
