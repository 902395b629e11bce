#pragma once
// Running a whole motion through the engine (SPEC §6): every frame is posed, evaluated and
// (with torques) solved for activations; the results are formatted as table rows and handed
// over in time order, while the frames are computed on several threads.
//
// Results do not depend on the thread count. Each evaluation warm-starts from the frame
// before (the scapulothoracic Newton solve, the wrapping contacts, the activation solver),
// which makes a frame's result depend, to rounding, on the frames before it. So the motion
// is cut into blocks of kColdStartBlock frames at fixed frame numbers; each block starts
// from a freshly made Data and solver, whatever thread runs it, and is warm-started within.
// Threads take whole blocks, so 1 or N threads compute every frame from the same history
// and give the same bits.
#include <atomic>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "sinew/batch/motion.hpp"
#include "sinew/io/table.hpp"
#include "sinew/model/data.hpp"
#include "sinew/model/model.hpp"
#include "sinew/optimisation/model_problem.hpp"  // default_constrained_axes
#include "sinew/optimisation/problem.hpp"
#include "sinew/optimisation/static_optimisation.hpp"

namespace sinew {

// Frames per cold-started block. A cold start costs a few more Newton and solver iterations,
// once per block; larger blocks mean coarser sharing between threads.
inline constexpr int kColdStartBlock = 512;

// The per-frame status column (docs/batch.md).
enum class FrameStatus {
  optimal = 0,          // posture valid; activations meet the torques (or no torques asked)
  infeasible = 1,       // the muscles cannot produce the torques: failing axes are flagged
  not_converged = 2,    // the activation solver stopped before converging
  invalid_posture = 3,  // no scapulothoracic contact pose: nothing else is computed
};

struct RunSettings {
  bool lengths = false;       // write every line's length
  bool moment_arms = false;   // write every line's moment arm about every coordinate it crosses
  bool reactions = false;     // with loads: write every joint's reaction (loads/joint_reactions.hpp)
  int threads = 1;
  Cost cost = Cost::sum_squares;  // the criterion of the activation solve (seed eq. 3.11 by default)
  double exponent = 2.0;          // p of sum_power, n of stress
  // As `sinew pose` (optimisation/static_optimisation.hpp), where the model and the criterion
  // allow: the girdle in equilibrium with the thorax contact (with a hand load; torques from a
  // file keep their own axes), the conoid ligament held unless left out (without it SC.y
  // balanced too if asked), glenohumeral stability.
  bool girdle = true;
  bool conoid = true;                   // the conoid ligament held (where the model has it)
  bool balance_sc_y = false;
  bool stability = true;
  const std::atomic<bool>* cancel = nullptr;  // set (e.g. by SIGINT) to stop early
};

// What the muscles must produce each frame: torques from a file, or a hand load with the
// segment weights (loads/static_torques.hpp); none = kinematics, lengths and moment arms only.
struct RunLoads {
  const TorqueSeries* torques = nullptr;
  const HandLoadSeries* hand = nullptr;
  std::vector<int> axes;  // constrained axes (Model::coordinates indices) where the girdle's do not
                          // apply; the torques' own if given
  bool any() const { return torques || hand; }
};

// The output columns (after time) for a model and settings.
struct RunLayout {
  std::vector<std::string> columns;
  std::vector<int> solved;                       // coordinates solved per frame (AC), rad
  std::vector<int> axes;                         // constrained axes: requested torque columns
  bool contact = false;                          // thorax-contact columns (the girdle in equilibrium)
  bool conoid = false;                           // the conoid's tension column (the ligament held)
  std::vector<std::pair<int, int>> moment_arms;  // (coordinate, line) of each moment-arm column
  bool reactions = false;                        // joint-reaction columns (settings.reactions with loads)
};
RunLayout make_run_layout(const Model& model, const RunSettings& settings, const RunLoads& loads);

// The static optimisation every frame solves (its axes are the layout's), made at the model's
// default posture, where the girdle's pivots are chosen.
StaticOptimisation make_run_optimisation(const Model& model, const RunSettings& settings, const RunLoads& loads);

// Whether a line crosses a coordinate: its path has points on both sides of the joint.
bool line_crosses(const Model& model, int line, int coordinate);

struct RunSummary {
  long frames = 0;
  long infeasible = 0, not_converged = 0, invalid_postures = 0, clamped_frames = 0;
  long first_infeasible = -1, first_invalid = -1, first_clamped = -1;  // frame index
  double seconds = 0.0;
  int threads = 1;
};

// Receives consecutive frames' rows as text, in frame order, and how many frames are done.
using RowSink = std::function<void(const std::string& rows, long frames_done)>;

// Sets the motion's coordinates of frame `f` in data.q and evaluates the model.
void evaluate_frame(const Model& model, const Motion& motion, int f, Data& data);

// Runs the motion. Throws std::runtime_error("interrupted") if settings.cancel is set before
// the end.
RunSummary run_motion(const Model& model, const Motion& motion, const RunLoads& loads, const RunSettings& settings,
                      TableFormat format, const RowSink& sink);

// Receives consecutive frames' values, in frame order: `frames` rows of time followed by the
// layout's columns (make_run_layout), and how many frames are done. The same numbers the
// text rows of run_motion print.
using ValueSink = std::function<void(const double* rows, long frames, long frames_done)>;
RunSummary run_motion_values(const Model& model, const Motion& motion, const RunLoads& loads,
                             const RunSettings& settings, const ValueSink& sink);

}  // namespace sinew
