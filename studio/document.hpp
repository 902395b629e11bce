#pragma once
// The document the app's panels read: model, data, posture, loads, settings and a version
// number. Panels never write it directly; they call the named actions of Editor (editor.hpp),
// which bump the version. The engine (with its feasible-range LPs) runs when the version
// changes; the scene is rebuilt when it or the view version changes.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "sinew/loads/joint_reactions.hpp"
#include "sinew/model/data.hpp"
#include "sinew/model/model.hpp"
#include "sinew/optimisation/problem.hpp"

namespace sinew::studio {

// The activation criterion of the static optimisation (SPEC §4).
enum class Criterion { sum_squares, sum_cubes, stress_cubed, min_max };
inline constexpr int kCriterionCount = 4;
const char* criterion_name(Criterion c);  // for people
const char* criterion_key(Criterion c);   // for files: sum_squares, sum_cubes, stress_cubed, min_max
// The engine's cost and exponent for the criterion.
void set_cost(Criterion c, ActivationProblem& problem);

// External loads the muscles must balance.
struct Loads {
  Eigen::VectorXd torque;          // [n_coordinates] N·m requested about each coordinate axis
  bool use_hand_load = false;      // true: torques come from hand_force instead of `torque`
  Vec3 hand_force = Vec3::Zero();  // N, world frame, at model.hand_point
};

struct Settings {
  Criterion criterion = Criterion::sum_squares;
  bool stability = true;           // glenohumeral stability where the model has a glenoid (--no-stability: off)
  std::vector<bool> constrained;   // [n_coordinates] axes whose torque the muscles must match
  std::vector<bool> line_visible;  // [n_lines]
  std::vector<bool> obstacle_visible;  // [n_obstacles]
  bool show_frames = true;         // joint frames (x red, y green, z blue)
  bool show_thorax = true;         // the thorax: its ribcage mesh, or the ellipsoid the scapula glides on
  bool show_obstacles = false;     // the wrapping obstacles (wireframes), each as obstacle_visible says
  bool segment_weights = true;     // with the hand load, the torques that hold the arm up against
                                   // gravity as well (as `sinew pose --hand-load`; --no-weights: off)
  bool show_joint_loads = true;    // the GH reaction, the glenoid's cone, the thorax's push on the scapula
};

// What the last activation solve produced, for the charts and the colours of the lines.
enum class SolveStatus { no_lines, optimal, infeasible, not_converged };
const char* solve_status_name(SolveStatus s);

struct SolveResult {
  SolveStatus status = SolveStatus::no_lines;
  Eigen::VectorXd required_torque; // [n_coordinates] N·m the muscles must produce
  Eigen::VectorXd activation;      // [n_lines] 0..1 (zero when not optimal)
  std::vector<int> failing_axes;   // coordinates whose requested torque cannot be met
  Eigen::VectorXd feasible_low;    // [n_coordinates] N·m, others held at their requests
  Eigen::VectorXd feasible_high;   // [n_coordinates] N·m
  std::vector<bool> range_known;   // [n_coordinates] the range of this axis was computed
  bool has_feasible_range = false;
  bool ranges_pending = false;     // solved without them (not shown): computed once they are
  bool ranges_requested = false;   // pending, and handed to Document::ranges_worker
  std::uint64_t ranges_version = 0;  // the document version whose problem the ranges are of (0: none)
  // How the problem was posed (as `sinew pose` does): the girdle in equilibrium on the thorax
  // contact, glenohumeral stability, and the problem's rows (Model::coordinates indices).
  bool girdle = false, stable = false;
  std::vector<int> axes;
  std::string note;                // why it failed: lift-off, dislocation, contact not determined
  // With an optimal solve: the glenoid's load, and the thorax's push on the scapula (has_contact).
  bool reacted = false, has_contact = false;
  GlenoidLoad glenoid;
  ThoraxContact contact;
};

struct Document {
  Model model;                     // PCSA and σ_max are edited live here (muscles only)
  Data data;
  Eigen::VectorXd posture;         // [n_coordinates] rad, requested user coordinates
  Loads loads;
  Settings settings;
  SolveResult solve;
  std::uint64_t version = 0;       // bumped by every change the engine sees
  std::uint64_t view_version = 0;  // bumped by changes of what is shown only (no re-evaluation)
  std::uint64_t evaluated_version = ~std::uint64_t{0};
  double engine_seconds = 0.0;     // wall time of the last evaluation (pipeline + solve)
  // Whether anything shows the feasible ranges (default: yes; the app says when no panel does).
  // Not a change: the ranges are computed when wanted, for the problem already solved.
  bool ranges_wanted = true;
  // The pipeline's inputs besides the model's geometry: the posture and the muscles' strength
  // (PCSA, σ_max: the maximal torques), as they were when it last ran.
  Eigen::VectorXd evaluated_posture;  // (none: empty)
  std::uint64_t muscle_version = 0;   // bumped by every change of a PCSA or σ_max
  std::uint64_t evaluated_muscle_version = ~std::uint64_t{0};
  // The activation solver's warm start, kept between evaluations (activations.cpp).
  std::shared_ptr<struct SolverCache> solver;
  // Set: the feasible ranges of a feasible request are computed on this worker
  // (ranges_worker.hpp) and arrive through collect_ranges; unset: within the evaluation.
  std::shared_ptr<class RangesWorker> ranges_worker;
  double ranges_seconds = 0.0;     // the worker's time for the last ranges collected
};

// A document at the model's default posture, no loads, the seed's axes constrained
// (default_constrained_axes), everything visible.
Document make_document(Model model);

// Brings data (and the activation solve) up to date with the posture, loads and settings,
// if the version changed since the last call, re-running only what the change reaches: the
// pipeline (kinematics, wrapping, moment arms, maximal torques) only when the posture or the
// muscles' strength changed; the solve always;
// the feasible ranges only when wanted (or when pending and now wanted). Returns true when it
// did any of this.
bool evaluate_document(Document& doc);

// The worker's ranges, if it has finished those of the last evaluation: into doc.solve.
// Returns true when they arrived (not a change: the version stays).
bool collect_ranges(Document& doc);

}  // namespace sinew::studio
