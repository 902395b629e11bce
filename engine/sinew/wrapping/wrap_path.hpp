#pragma once
// Sub-paths over several obstacles in order, between two fixed points (origin, via point or
// insertion). Each obstacle is wrapped by its kernel between its neighbours' contacts; the
// contacts are iterated until no contact a kernel read moves by more than kTangentTolerance,
// warm-started from the previous solution: Gauss–Seidel sweeps settle which obstacles are
// touched, then quasi-Newton steps on the entries a forward sweep carries (the fixed point
// y = S(y)) converge superlinearly where plain sweeps converge only linearly (the seed's
// up-to-8-frame lag). The inverse Jacobian is made by finite differences of the sweep once,
// then kept up to date by Broyden updates across evaluations (SubpathJacobian), so a warm
// evaluation costs a few kernel calls per obstacle (docs/wrapping.md).
#include <array>
#include <span>
#include <vector>

#include <Eigen/Core>

#include "sinew/math/spatial.hpp"
#include "sinew/model/model.hpp"
#include "sinew/wrapping/wrap_kernels.hpp"

namespace sinew {

// Converged when a full sweep moves no tangent point by more than this and changes no
// obstacle's contact/no-contact state. 1e-10 m is far below any anatomical length and
// above the rounding of tangent points (~1e-16 × coordinates of ~1 m).
inline constexpr double kTangentTolerance = 1e-10;  // m
// Sweeps allowed before reporting not_converged (one sweep = one kernel call per obstacle,
// plus a Newton step when the touched set is unchanged).
inline constexpr int kMaxSweeps = 50;
// If the sweeps have not converged, sub-paths of up to this many obstacles search the
// touched sets (2^n fixed-set solves, each verified over all obstacles) before reporting
// not_converged.
inline constexpr int kMaxSetSearchObstacles = 4;
// Largest motion of an entry in one solve, in obstacle scales, that the next solve
// extrapolates: along a motion sampled at 60 Hz an entry moves ~0.02 r per frame; postures
// further apart are not a smooth motion and start from the previous solution itself.
inline constexpr double kPredictorLimit = 0.1;
// Most obstacles between two fixed points (sizes the Newton system; no heap).
inline constexpr int kMaxSubpathObstacles = 8;
// Unknowns of the Newton system: the 3-D entry of each touched obstacle after the first.
inline constexpr int kMaxSubpathUnknowns = 3 * (kMaxSubpathObstacles - 1);

// An obstacle placed in the world for this evaluation.
struct PlacedObstacle {
  ObstacleShape shape = ObstacleShape::sphere;
  double radius = 0.0;              // m; tori: tube radius
  double length = 0.0;              // m, cylinders
  Vec3 side = Vec3::Zero();         // obstacle frame, cylinders, ellipsoids, tori
  Transform world_T_obstacle;
  Vec3 radii = Vec3::Zero();        // m, ellipsoids
  double ring_radius = 0.0;         // m, tori
};

// The kernel for one placed obstacle between two world points; the result is in its frame.
// `warm`: the obstacle's previous result on this line, which the iterative kernels
// (ellipsoid, torus) start from; the closed-form ones ignore it.
WrapResult wrap_placed(const PlacedObstacle& obstacle, const Vec3& from_world, const Vec3& to_world,
                       const WrapResult* warm = nullptr);

// Length scale of an obstacle (m): its radius, or an ellipsoid's smallest semi-axis.
double obstacle_scale(const PlacedObstacle& obstacle);

// Appends `count` (>= 2) points of the surface part of a wrapped result, entry to exit, in
// the obstacle's frame; drawing only (the ellipsoid's and torus's geodesics re-integrated).
void sample_wrap(const PlacedObstacle& obstacle, const WrapResult& result, int count, std::vector<Vec3>& out);

// side_rules_relaxed: no touched set is consistent with every obstacle's side rule, and the
// shortest one consistent with all but the rules of some obstacles it passes, straight and
// outside them, on their wrong side, is returned (wrap_path.cpp, solve_by_sets).
enum class PathStatus { converged, side_rules_relaxed, not_converged };

struct SubpathSolve {
  PathStatus status = PathStatus::converged;
  int sweeps = 0;
};

// Ellipsoid kernel calls that returned not_converged during the current solve, with what
// decided them (wrap_path.cpp, `call_kernel`): a failing call costs ~100× a converging one
// (every start of the search tried), and a sub-path that cycles or searches its touched sets
// repeats the same calls. Workspace of one solve: placements change between evaluations.
struct FailedEllipsoidCall {
  PlacedObstacle obstacle;
  Vec3 from = Vec3::Zero(), to = Vec3::Zero();  // world
  bool warm_used = false;                       // the call's warm start was one the kernel tries
  WrapResult warm, result;
};
inline constexpr int kMaxFailedCalls = 8;

// The quasi-Newton state of a sub-path, kept with the warm start between evaluations: the
// inverse Jacobian of S(y) − y (S a forward sweep, y the entries it carries, world) for one
// touched set. Fixed capacity: no heap.
struct SubpathJacobian {
  using Matrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxSubpathUnknowns, kMaxSubpathUnknowns>;
  unsigned touched = 0;  // bit k set: obstacle k touched; 0: no valid inverse
  Matrix inverse;
  // How far each touched obstacle's entry moved in the last solve (obstacle frame), and the
  // touched set it moved with (0: none): the predictor of the next solve's start.
  std::array<Vec3, kMaxSubpathObstacles> entry_motion;
  unsigned motion_touched = 0;
  // Workspace, not state, kept here so that a solve constructs no results of its own: the
  // sweep the last quasi-Newton step started from (to undo the step), the results of a
  // pass that switched touch states (applied at the end of the pass), and the pass a cycle
  // of the iteration is recognised by (pass_cycle.hpp).
  std::array<WrapResult, kMaxSubpathObstacles> step_start, switched, cycle_start;
  std::array<FailedEllipsoidCall, kMaxFailedCalls> failed;
  int failed_count = 0;  // of `failed`, this solve
};

// Solves start → obstacles[0..n) → end, n <= kMaxSubpathObstacles. `results` holds the
// previous solution on entry (the warm start; default-constructed results mean a cold start)
// and the solution on return; `jacobian` likewise (default-constructed: made when needed).
// Along a smooth motion (every entry moved less than kPredictorLimit obstacle scales in the
// last solve, the touched set unchanged) the passes start from the warm start moved on by
// the last solve's motion, a linear predictor.
SubpathSolve solve_subpath(const Vec3& start, const Vec3& end, std::span<const PlacedObstacle> obstacles,
                           std::span<WrapResult> results, SubpathJacobian& jacobian);

// As above with no Jacobian kept between calls.
SubpathSolve solve_subpath(const Vec3& start, const Vec3& end, std::span<const PlacedObstacle> obstacles,
                           std::span<WrapResult> results);

// Total length of a solved sub-path: free segments plus surface geodesics.
double subpath_length(const Vec3& start, const Vec3& end, std::span<const PlacedObstacle> obstacles,
                      std::span<const WrapResult> results);

}  // namespace sinew
