// `sinew run`: a whole motion through the engine, written as an OpenSim .sto or CSV table
// (docs/batch.md). Output goes to a temporary file renamed into place at the end.
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <thread>

#include "checked_options.hpp"
#include "commands.hpp"
#include "exit_codes.hpp"
#include "load_options.hpp"
#include "output_files.hpp"
#include "posture_options.hpp"
#include "sinew/batch/motion.hpp"
#include "sinew/batch/run_motion.hpp"
#include "sinew/error.hpp"
#include "sinew/io/atomic_file.hpp"
#include "sinew/io/read_table.hpp"
#include "sinew/io/text_file.hpp"
#include "sinew/io/write_table.hpp"
#include "sinew/model/load_model.hpp"
#include "sinew/optimisation/problem_file.hpp"  // to_string(Cost)

namespace sinew::cli {

namespace {

struct RunOptions {
  std::string motion, torques, hand_load, out, angles = "deg";
  const CLI::Option* angles_option = nullptr;
  LoadOptions criterion;  // --axes, --cost, --exponent: parsed and checked as in `sinew pose`
  bool moment_arms = false, lengths = false, reactions = false;
  bool rhythm = false;  // --rhythm (posture_options.hpp)
  const CLI::Option* rhythm_option = nullptr;
  int threads = 0;  // 0 = every core
};

std::atomic<bool> interrupted{false};
std::atomic<int> interrupt_signal{0};
extern "C" void on_interrupt(int signal) {
  interrupt_signal = signal;
  interrupted = true;
}
// More threads than this many per core only share the cores, and far more would exhaust them.
constexpr int kThreadsPerCore = 4;

int cores() { return static_cast<int>(std::max(1u, std::thread::hardware_concurrency())); }

class Progress {
 public:
  explicit Progress(long total) : total_(total), shown_(isatty(STDERR_FILENO) == 1) {}
  void update(long done) {
    if (!shown_) return;
    const auto now = std::chrono::steady_clock::now();
    if (done < total_ && now - last_ < std::chrono::milliseconds(100)) return;
    last_ = now;
    const double seconds = std::chrono::duration<double>(now - start_).count();
    const int width = 30, filled = static_cast<int>(width * done / std::max(1L, total_));
    std::fprintf(stderr, "\r[%.*s%*s] %3d%%  %ld/%ld frames  %.0f frames/s ", filled,
                 "##############################", width - filled, "", static_cast<int>(100 * done / std::max(1L, total_)),
                 done, total_, seconds > 0 ? done / seconds : 0.0);
    std::fflush(stderr);
  }
  void finish() {
    if (shown_) std::fprintf(stderr, "\r%*s\r", 90, "");
  }

 private:
  long total_;
  bool shown_;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now(), last_{};
};

std::string cost_description(const ActivationProblem& p, bool solved) {
  if (!solved) return "none (no loads)";
  std::string s = to_string(p.cost);
  if (p.cost == Cost::sum_power || p.cost == Cost::stress) {
    char e[32];
    std::snprintf(e, sizeof e, " exponent %g", p.exponent);
    s += e;
  }
  return s;
}

std::string at_frame(const Motion& m, long f) {
  char s[96];
  std::snprintf(s, sizeof s, "t = %.6g s, %s line %d", m.time[f], m.source.c_str(), m.lines[f]);
  return s;
}

void run(const GlobalOptions& global, const RunOptions& o) {
  const auto start = std::chrono::steady_clock::now();
  if (o.angles != "deg" && o.angles != "rad") throw InputError("", 0, "--angles", "must be deg or rad");
  check_output_file(o.out, "--out");
  refuse_overwriting_inputs(o.out, {{"--motion", o.motion}, {"--torques", o.torques}, {"--hand-load", o.hand_load},
                                    {"--model", global.model_file}});
  const TableFormat format = table_format_for_path(o.out, "--out");
  if (!o.hand_load.empty() && !o.torques.empty())
    throw InputError("", 0, "--hand-load", "give either --torques or --hand-load, not both");
  ActivationProblem criterion;  // checked before any file is read
  o.criterion.set_cost(criterion);
  Model model = load_model_or_default(global.model_file);
  if (o.rhythm) use_regression_rhythm(model);
  o.criterion.require_loads_for_criterion(model, !o.torques.empty() || !o.hand_load.empty(), "--torques or --hand-load");
  LoadOptions::check_cost_magnitudes(model, criterion);
  if (!o.hand_load.empty()) LoadOptions::require_hand(model, "--hand-load");
  const Table motion_table = read_table(o.motion, "--motion");
  // --angles is for tables that do not say; one that says otherwise would be overruled unseen.
  if (given(o.angles_option) && motion_table.in_degrees && *motion_table.in_degrees != (o.angles == "deg"))
    throw InputError(o.motion, 0, "--angles " + o.angles,
                     std::string("the motion declares inDegrees=") + (*motion_table.in_degrees ? "yes" : "no") +
                         ": leave --angles out, or correct the table's header");
  const Motion motion =
      motion_from_table(model, motion_table, o.angles == "deg" ? AngleUnit::degrees : AngleUnit::radians);
  RunLoads loads;
  loads.axes = o.criterion.constrained_axes(model);
  std::unique_ptr<TorqueSeries> torques;
  std::unique_ptr<HandLoadSeries> hand;
  if (!o.torques.empty()) {
    torques = std::make_unique<TorqueSeries>(torques_from_table(model, read_table(o.torques, "--torques"), loads.axes, motion));
    for (const auto& c : torques->ignored)
      std::fprintf(stderr, "sinew run: note: %s: column '%s' is not a constrained axis; ignored\n", o.torques.c_str(), c.c_str());
    loads.torques = torques.get();
  }
  if (!o.hand_load.empty()) {
    hand = std::make_unique<HandLoadSeries>(hand_loads_from_table(read_table(o.hand_load, "--hand-load"), motion));
    loads.hand = hand.get();
  }

  if (o.reactions && !loads.any())
    throw InputError("", 0, "--reactions", "needs --torques or --hand-load: the reactions are those of the solved forces");

  RunSettings settings;
  settings.cost = criterion.cost;
  settings.exponent = criterion.exponent;
  // As `sinew pose`: the girdle in equilibrium (with a hand load) and stability by default.
  settings.girdle = o.criterion.girdle_equilibrium(model, torques != nullptr);
  settings.conoid = !o.criterion.no_conoid;
  settings.balance_sc_y = o.criterion.balance_sc_y;
  settings.stability = !o.criterion.no_stability;
  settings.lengths = o.lengths;
  settings.moment_arms = o.moment_arms;
  settings.reactions = o.reactions;
  settings.threads = o.threads > 0 ? o.threads : cores();
  if (settings.threads > cores())
    std::fprintf(stderr, "sinew run: note: %d threads on %d cores: the threads beyond %d only share the cores\n",
                 settings.threads, cores(), cores());
  settings.cancel = &interrupted;

  TableHeader header;
  header.name = "sinew run " + o.motion;
  header.columns = make_run_layout(model, settings, loads).columns;
  header.rows = motion.frames();
  header.metadata = {{"model", model.name},
                     {"cost", cost_description(criterion, loads.any())},
                     {"status", "0 optimal, 1 infeasible, 2 not_converged, 3 invalid_posture"},
                     {"units", "angles rad; torque N.m; activation 0..1; force N; length m; moment_arm m; "
                               "reaction N and N.m, thorax frame"}};
  AtomicFile file(o.out);
  file.write(format_header(format, header));
  Progress progress(motion.frames());
  interrupted = false;
  auto previous_int = std::signal(SIGINT, on_interrupt);
  auto previous_term = std::signal(SIGTERM, on_interrupt);
  RunSummary s;
  try {
    s = run_motion(model, motion, loads, settings, format, [&](const std::string& rows, long done) {
      file.write(rows);
      progress.update(done);
    });
  } catch (...) {
    std::signal(SIGINT, previous_int);
    std::signal(SIGTERM, previous_term);
    progress.finish();
    if (!interrupted) throw;
    // The temporary output is removed when `file` goes out of scope: nothing is written.
    std::fprintf(stderr, "sinew run: interrupted; %s not written\n", o.out.c_str());
    throw CLI::RuntimeError(kExitSignalBase + interrupt_signal.load());
  }
  std::signal(SIGINT, previous_int);
  std::signal(SIGTERM, previous_term);
  file.commit();
  progress.finish();

  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("sinew run: %ld frames in %.3f s (%.0f frames/s end to end, %d thread%s) -> %s\n", s.frames, seconds,
              s.frames / seconds, s.threads, s.threads > 1 ? "s" : "", o.out.c_str());
  std::printf("  infeasible frames: %ld%s\n", s.infeasible,
              s.first_infeasible >= 0 ? (" (first at " + at_frame(motion, s.first_infeasible) + ")").c_str() : "");
  if (s.not_converged) std::printf("  solver not converged: %ld frames\n", s.not_converged);
  std::printf("  invalid postures (no scapulothoracic contact): %ld%s\n", s.invalid_postures,
              s.first_invalid >= 0 ? (" (first at " + at_frame(motion, s.first_invalid) + ")").c_str() : "");
  if (s.clamped_frames)
    std::printf("  frames with coordinates clamped to their limits: %ld (first at %s)\n", s.clamped_frames,
                at_frame(motion, s.first_clamped).c_str());
  // As `sinew pose`: the results are written, but frames without a solution make the status 2.
  if (s.infeasible || s.not_converged || s.invalid_postures) {
    std::fflush(stdout);
    throw CLI::RuntimeError(kExitUnsolved);
  }
}

}  // namespace

void add_run_command(CLI::App& app, GlobalOptions& global) {
  auto o = std::make_shared<RunOptions>();
  CLI::App* cmd = app.add_subcommand("run", "Run a whole motion: activations, forces and status per frame (.sto or .csv)");
  cmd->add_option("--motion", o->motion, "Coordinates over time (.mot, .sto or .csv)")->required();
  cmd->add_option("--torques", o->torques, "Joint torques over time, N·m, at the motion's times (.sto, .mot or .csv)");
  cmd->add_option("--hand-load", o->hand_load, "Hand force (and moment) over time, thorax frame, instead of torques; segment weights are added");
  cmd->add_option("--out", o->out, "Results table; .sto (OpenSim) or .csv by extension")->required();
  o->criterion.add_axes_to(*cmd);
  o->criterion.add_cost_to(*cmd);
  o->criterion.add_equilibrium_to(*cmd);
  cmd->add_flag("--moment-arms", o->moment_arms, "Also write every line's moment arms, m");
  cmd->add_flag("--lengths", o->lengths, "Also write every line's length, m");
  cmd->add_flag("--reactions", o->reactions,
                "With loads: also write every joint's reaction force and moment (thorax frame) and the GH force's glenoid angle");
  add_rhythm_flag(*cmd, o->rhythm, &o->rhythm_option);
  add_whole_number(*cmd, "--threads", o->threads, "Threads (default 0: every core)", 0, kThreadsPerCore * cores());
  o->angles_option = cmd->add_option("--angles", o->angles, "Angle unit of motion tables that do not declare one (CSV): deg or rad")
      ->capture_default_str();
  cmd->callback([&global, o] { run(global, *o); });
}

}  // namespace sinew::cli
