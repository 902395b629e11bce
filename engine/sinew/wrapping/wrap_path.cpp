#include "sinew/wrapping/wrap_path.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>

#include <Eigen/LU>

#include "sinew/wrapping/pass_cycle.hpp"
#include "sinew/wrapping/surface_geodesic.hpp"

namespace sinew {

WrapResult wrap_placed(const PlacedObstacle& ob, const Vec3& from, const Vec3& to, const WrapResult* warm) {
  const Mat3& rot = ob.world_T_obstacle.rotation;
  const Vec3& t = ob.world_T_obstacle.translation;
  const Vec3 a = rot.transpose() * (from - t), b = rot.transpose() * (to - t);  // obstacle frame
  switch (ob.shape) {
    case ObstacleShape::sphere: return wrap_sphere(a, b, ob.radius);
    case ObstacleShape::cylinder: return wrap_cylinder(a, b, ob.radius, ob.length, ob.side);
    case ObstacleShape::ellipsoid: return wrap_ellipsoid(a, b, ob.radii, ob.side, warm);
    case ObstacleShape::torus: return wrap_torus(a, b, ob.ring_radius, ob.radius, ob.side, warm);
  }
  return {};
}

double obstacle_scale(const PlacedObstacle& ob) {
  return ob.shape == ObstacleShape::ellipsoid ? ob.radii.minCoeff() : ob.radius;
}

void sample_wrap(const PlacedObstacle& ob, const WrapResult& w, int count, std::vector<Vec3>& out) {
  if (!w.wrapped()) return;
  if (ob.shape == ObstacleShape::sphere || ob.shape == ObstacleShape::cylinder) return sample_wrap(w, count, out);
  const SmoothSurface surface = ob.shape == ObstacleShape::ellipsoid ? SmoothSurface::ellipsoid(ob.radii)
                                                                    : SmoothSurface::torus(ob.ring_radius, ob.radius);
  if (w.first_surface_length > 0.0) {  // two contacts: each geodesic, the hole crossed between
    const int first = std::max(2, count / 2);
    sample_geodesic(surface, w.entry, w.tangent, w.first_surface_length, first, out);
    sample_geodesic(surface, w.second_entry, w.second_tangent, w.second_surface_length, std::max(2, count - first), out);
    return;
  }
  sample_geodesic(surface, w.entry, w.tangent, w.surface_length, count, out);
}

namespace {

bool same_placement(const PlacedObstacle& a, const PlacedObstacle& b) {
  return a.shape == b.shape && a.radius == b.radius && a.length == b.length && a.side == b.side &&
         a.radii == b.radii && a.ring_radius == b.ring_radius && a.world_T_obstacle.rotation == b.world_T_obstacle.rotation &&
         a.world_T_obstacle.translation == b.world_T_obstacle.translation;
}

// Whether wrap_ellipsoid starts from `warm` (it tries a wrapped previous result first).
bool ellipsoid_uses(const WrapResult* warm) { return warm != nullptr && warm->wrapped() && warm->surface_length > 0.0; }

// wrap_placed, remembering the ellipsoid calls that fail in this solve. wrap_ellipsoid is a
// pure function of its inputs, and a call that fails has tried its warm start (if it uses
// one) and then its whole cold search, which does not depend on the warm start: so a later
// call on the same placement and end points fails alike, with the same result, when its warm
// start is not one the kernel uses or is the same one. Such a call returns the remembered
// result, bit for bit what the kernel would return.
WrapResult call_kernel(const PlacedObstacle& ob, const Vec3& from, const Vec3& to, const WrapResult* warm,
                       SubpathJacobian* memo) {
  if (memo == nullptr || ob.shape != ObstacleShape::ellipsoid) return wrap_placed(ob, from, to, warm);
  const bool uses = ellipsoid_uses(warm);
  for (int k = 0; k < memo->failed_count; ++k) {
    const FailedEllipsoidCall& c = memo->failed[k];
    if (c.from == from && c.to == to && same_placement(c.obstacle, ob) && (!uses || (c.warm_used && same_result(c.warm, *warm))))
      return c.result;
  }
  WrapResult w = wrap_placed(ob, from, to, warm);
  if (w.status == WrapStatus::not_converged && memo->failed_count < kMaxFailedCalls) {
    FailedEllipsoidCall& c = memo->failed[memo->failed_count++];
    c.obstacle = ob;
    c.from = from;
    c.to = to;
    c.warm_used = uses;
    if (uses) c.warm = *warm;
    c.result = w;
  }
  return w;
}

// The world point the path reaches just before obstacle k: the exit of the nearest earlier
// wrapped obstacle, or the start.
Vec3 point_before(int k, const Vec3& start, std::span<const PlacedObstacle> obs, std::span<const WrapResult> res) {
  for (int j = k - 1; j >= 0; --j)
    if (res[j].wrapped()) return obs[j].world_T_obstacle * res[j].exit;
  return start;
}

Vec3 point_after(int k, const Vec3& end, std::span<const PlacedObstacle> obs, std::span<const WrapResult> res) {
  for (int j = k + 1; j < static_cast<int>(obs.size()); ++j)
    if (res[j].wrapped()) return obs[j].world_T_obstacle * res[j].entry;
  return end;
}

using Vector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxSubpathUnknowns, 1>;
using Matrix = SubpathJacobian::Matrix;
// Finite-difference step for the kernel Jacobians, relative to the obstacle radius: the
// kernels are smooth at this scale (curvature ~1/r), and rounding stays ~1e-10 relative.
constexpr double kJacobianStep = 1e-7;
// A quasi-Newton step must shrink the residual at least this much, else the inverse is
// remade by finite differences (a fresh Newton step shrinks it by far more near a solution).
constexpr double kContraction = 0.5;
// Broyden updates only from steps longer than this (m): shorter secants are dominated by
// the kernels' rounding (~1e-17 m) and would spoil the inverse.
constexpr double kMinSecantStep = 1e-9;
// Passes allowed per candidate touched set in the set search; a fixed set settles in a few.
constexpr int kSetPasses = 25;
// Shortest fraction of a fresh Newton step tried in the line search before giving it up.
constexpr double kMinStepFraction = 1.0 / 16.0;
// Newton steps with a fresh Jacobian that may fail in one solve before only sweeps are used.
constexpr int kNewtonFailures = 2;

// The touched obstacles a[0..p) and their bit mask.
unsigned touched_set(std::span<const WrapResult> res, int* a, int& p) {
  unsigned mask = 0;
  p = 0;
  for (int k = 0; k < static_cast<int>(res.size()); ++k)
    if (res[k].wrapped()) {
      a[p++] = k;
      mask |= 1u << k;
    }
  return mask;
}

// y_j = entry of a_{j+1}, world, j = 0 .. p−2: what a forward sweep carries from one pass to
// the next (each exit is recomputed in the sweep before the next kernel reads it).
void gather_entries(std::span<const PlacedObstacle> obs, std::span<const WrapResult> res, const int* a, int p,
                    Vector& y) {
  y.resize(3 * (p - 1));
  for (int j = 1; j < p; ++j) y.segment<3>(3 * (j - 1)) = obs[a[j]].world_T_obstacle * res[a[j]].entry;
}

void scatter_entries(std::span<const PlacedObstacle> obs, std::span<WrapResult> res, const int* a, int p,
                     const Vector& y) {
  for (int j = 1; j < p; ++j) {
    const Transform& t = obs[a[j]].world_T_obstacle;
    res[a[j]].entry = t.rotation.transpose() * (Vec3(y.segment<3>(3 * (j - 1))) - t.translation);
  }
}

// Jacobian of S(y) − y at y, S the forward sweep over the touched obstacles, by finite
// differences: entry j+1 is read only by kernel a_j, so a column of block j re-runs the sweep
// from a_j on, from the exit of a_{j−1} that `base` (the sweep at y) holds. False if a kernel's
// touch state flips inside the difference step.
bool difference_jacobian(const Vec3& start, const Vec3& end, std::span<const PlacedObstacle> obs,
                         std::span<const WrapResult> base, const int* a, int p, const Vector& y, Matrix& jac) {
  const int nu = 3 * (p - 1);
  jac = -Matrix::Identity(nu, nu);
  for (int j = 0; j + 1 < p; ++j) {
    const Vec3 before = j > 0 ? Vec3(obs[a[j - 1]].world_T_obstacle * base[a[j - 1]].exit) : start;
    const double h = kJacobianStep * obstacle_scale(obs[a[j]]);
    for (int c = 0; c < 3; ++c) {
      Vec3 prev = before;
      for (int i = j; i < p; ++i) {
        const PlacedObstacle& ob = obs[a[i]];
        Vec3 next = i + 1 < p ? Vec3(y.segment<3>(3 * i)) : end;
        if (i == j) next[c] += h;
        const WrapResult w = wrap_placed(ob, prev, next, &base[a[i]]);
        if (!w.wrapped()) return false;
        if (i > 0) jac.block<3, 1>(3 * (i - 1), 3 * j + c) += ob.world_T_obstacle.rotation * (w.entry - base[a[i]].entry) / h;
        prev = ob.world_T_obstacle * w.exit;
      }
    }
  }
  return jac.allFinite();
}

// Good Broyden update of the inverse H from the secant dy, df (f = S(y) − y):
// H += (dy − H df) (dyᵀ H) / (dyᵀ H df). Skipped when the denominator is ill-conditioned.
void broyden_update(Matrix& h, const Vector& dy, const Vector& df) {
  const Vector h_df = h * df;
  const Eigen::Matrix<double, 1, Eigen::Dynamic, Eigen::RowMajor, 1, kMaxSubpathUnknowns> dy_h = dy.transpose() * h;
  const double denom = dy.dot(h_df);
  if (!(std::abs(denom) > 1e-3 * dy.squaredNorm())) return;  // near-orthogonal secant: keep H
  h.noalias() += (dy - h_df) * (dy_h / denom);
}

// No neighbours to iterate with: one kernel call is exact.
SubpathSolve solve_single(const Vec3& start, const Vec3& end, std::span<const PlacedObstacle> obs,
                          std::span<WrapResult> res, SubpathJacobian* memo = nullptr) {
  SubpathSolve solve;
  if (obs.empty()) return solve;
  res[0] = call_kernel(obs[0], start, end, &res[0], memo);
  solve.sweeps = 1;
  return solve;
}

// Sweeps and quasi-Newton passes from the warm start, at most `max_passes`.
SubpathSolve iterate(const Vec3& start, const Vec3& end, std::span<const PlacedObstacle> obs,
                     std::span<WrapResult> res, SubpathJacobian& jacobian, int max_passes, SubpathJacobian& memo) {
  const int n = static_cast<int>(obs.size());
  assert(n >= 2 && n <= kMaxSubpathObstacles);
  SubpathSolve solve;
  int active[kMaxSubpathObstacles];
  int p = 0;
  WrapResult* saved = jacobian.step_start.data();
  Vector y, f, y_old, f_old, step;
  double f_norm = 0.0, f_old_norm = 0.0;
  double alpha = 1.0;  // fraction of the last Newton step taken
  int active_old[kMaxSubpathObstacles];
  int p_old = 0;
  bool have_old = false, stepped = false, step_fresh = false;
  int failures = 0;
  // A pass is a Gauss–Seidel sweep: each kernel between the latest contact before it (from
  // this sweep) and the contact after it (from the last one). While the touched set is
  // settling the sweeps alternate direction; once it holds, every pass is a forward sweep, a
  // map y → S(y) of the entries of the touched obstacles after the first (the only contacts
  // a forward sweep reads from the pass before), followed by a quasi-Newton step on y = S(y).
  // A warm start begins with the latter.
  bool newton = touched_set(res, active, p) != 0;
  PassCycle cycle;
  long jacobian_version = 0;  // counts changes of jacobian.touched and jacobian.inverse
  int stop_at = max_passes;   // a cycle found: the pass at which the full count's phase is reached
  for (int pass = 0, gs = 0; pass < max_passes; ++pass) {
    // Between quasi-Newton steps the state recurring exactly is a cycle (pass_cycle.hpp).
    if (!stepped && !have_old && stop_at == max_passes)
      stop_at = cycle.observe(pass, max_passes, res.first(n), std::span(jacobian.cycle_start).first(n),
                              {newton, gs % 2, failures, jacobian.touched, jacobian_version});
    if (pass == stop_at) {
      solve.sweeps = max_passes;
      break;
    }
    solve.sweeps = pass + 1;
    const bool forward = newton || gs % 2 == 0;
    const unsigned mask = touched_set(res, active, p);
    if (newton && p >= 2) gather_entries(obs, res, active, p, y);
    // Converged when no contact that a kernel read from the last pass (forward: the entries
    // after it, backward: the exits before it) moved by more than the tolerance in this one:
    // every kernel then saw its neighbours where they are, to the tolerance.
    // In a quasi-Newton pass a touch state that changes takes effect at the end of the pass:
    // the other kernels still see the set the step was made for, as if evaluated together.
    double moved = 0.0;  // m²
    bool switched = false;
    unsigned late = 0;
    for (int i = 0; i < n; ++i) {
      const int k = forward ? i : n - 1 - i;
      const WrapResult w =
          call_kernel(obs[k], point_before(k, start, obs, res), point_after(k, end, obs, res), &res[k], &memo);
      if (w.wrapped() != res[k].wrapped()) {
        switched = true;
        if (newton) {
          jacobian.switched[k] = w;
          late |= 1u << k;
          continue;
        }
      } else if (w.wrapped() && i > 0) {  // squared: no square roots in the pass
        moved = std::max(moved, forward ? (w.entry - res[k].entry).squaredNorm() : (w.exit - res[k].exit).squaredNorm());
      }
      res[k] = w;
    }
    for (int k = 0; k < n; ++k)
      if (late & (1u << k)) res[k] = jacobian.switched[k];
    if (!newton) ++gs;
    if (!switched && moved <= kTangentTolerance * kTangentTolerance) return solve;
    if (!newton) {  // sweep on; once the set holds, take Newton steps
      newton = !switched && failures < kNewtonFailures;
      continue;
    }
    // f = S(y) − y. A quasi-Newton step that switched a touch state or did not shrink f
    // enough is undone (back to the sweep it started from); a stale inverse is then remade,
    // and after kNewtonFailures fresh ones fail, only the sweeps go on (they converge, if
    // slowly, where Newton keeps overshooting).
    bool failed = stepped && switched;
    if (!switched && p >= 2) {
      gather_entries(obs, res, active, p, f);
      f -= y;
      // Sufficient decrease: by kContraction for a full step, proportionally less for a
      // shortened one (a backtracking line search on |f|).
      f_norm = f.norm();
      failed = failed || (stepped && f_norm > (1.0 - (1.0 - kContraction) * alpha) * f_old_norm);
    }
    if (failed && step_fresh && alpha > kMinStepFraction) {  // backtrack along the Newton step
      alpha *= 0.5;
      std::copy(saved, saved + n, res.begin());
      y = y_old + alpha * step;
      scatter_entries(obs, res, active_old, p_old, y);
      continue;
    }
    if (failed) {
      std::copy(saved, saved + n, res.begin());
      if (step_fresh) ++failures;
      else jacobian.touched = 0;
      ++jacobian_version;
      stepped = have_old = false;
      newton = failures < kNewtonFailures;
      continue;
    }
    stepped = false;
    if (switched || p < 2) {  // p < 2: a single touched obstacle between fixed points is exact
      newton = !switched;
      have_old = false;
      continue;
    }
    const bool fresh = jacobian.touched != mask;
    if (fresh) {
      Matrix jac;
      if (!difference_jacobian(start, end, obs, res, active, p, y, jac)) {
        jacobian.touched = 0;  // a touch state flips within the step: sweep on
        ++jacobian_version;
        newton = false;
        have_old = false;
        continue;
      }
      jacobian.inverse = jac.partialPivLu().inverse();
      jacobian.touched = mask;
      ++jacobian_version;
    } else if (have_old && (y - y_old).norm() > kMinSecantStep) {
      broyden_update(jacobian.inverse, y - y_old, f - f_old);
      ++jacobian_version;
    }
    y_old = y;
    f_old = f;
    f_old_norm = f_norm;
    have_old = true;
    step.noalias() = -(jacobian.inverse * f);
    y += step;
    alpha = 1.0;
    p_old = p;
    std::copy(active, active + p, active_old);
    if (!y.allFinite()) {
      jacobian.touched = 0;
      ++jacobian_version;
      newton = false;
      have_old = false;
      continue;
    }
    std::copy(res.begin(), res.begin() + n, saved);
    scatter_entries(obs, res, active, p, y);
    stepped = true;
    step_fresh = fresh;
  }
  solve.status = PathStatus::not_converged;
  return solve;
}

// Whether a left-out obstacle that its kernel would wrap between `from` and `to` is asked to
// only by its side rule: the segment passes it on the wrong side (docs/wrapping.md, Side rule)
// without entering it, so that the same kernel without the side leaves it straight.
bool wrapped_only_by_side(const PlacedObstacle& ob, const Vec3& from, const Vec3& to, SubpathJacobian& memo) {
  if (ob.side.squaredNorm() == 0.0) return false;
  PlacedObstacle sideless = ob;
  sideless.side = Vec3::Zero();
  return call_kernel(sideless, from, to, nullptr, &memo).status == WrapStatus::straight;
}

enum class Verdict { holds, holds_without_sides, fails };

// One Jacobi pass over all obstacles: `holds` (and res = the kernels' results) when it changes
// no touch state and moves no tangent point by more than kTangentTolerance, i.e. res is a
// converged solution by the same test as the iteration's; `holds_without_sides` when, besides,
// some left-out obstacles would be wrapped, each only by its side rule (wrapped_only_by_side):
// they are left straight.
Verdict verified(const Vec3& start, const Vec3& end, std::span<const PlacedObstacle> obs, std::span<WrapResult> res,
                 SubpathJacobian& memo) {
  const int n = static_cast<int>(obs.size());
  WrapResult next[kMaxSubpathObstacles];
  bool sides_relaxed = false;
  for (int k = 0; k < n; ++k) {
    const Vec3 from = point_before(k, start, obs, res), to = point_after(k, end, obs, res);
    next[k] = call_kernel(obs[k], from, to, &res[k], &memo);
    if (next[k].wrapped() != res[k].wrapped()) {
      if (res[k].wrapped() || !wrapped_only_by_side(obs[k], from, to, memo)) return Verdict::fails;
      next[k] = res[k];
      sides_relaxed = true;
      continue;
    }
    if (next[k].wrapped() && std::max((next[k].entry - res[k].entry).norm(), (next[k].exit - res[k].exit).norm()) >
                                 kTangentTolerance)
      return Verdict::fails;
  }
  std::copy(next, next + n, res.begin());
  return sides_relaxed ? Verdict::holds_without_sides : Verdict::holds;
}

// When the iteration cycles (the side and end rules switch touch states and senses
// discontinuously), solve each candidate touched set with the other obstacles left out and
// keep the shortest solution that the full pass verifies: the touched obstacles still wrap
// and the left-out ones are not touched (the lift-off / touch-down conditions).
// With random sides (and in the reference models' shoulders) no set may hold: wrapping one
// obstacle puts the next segment on another's wrong side, whose wrap the long way round lifts
// the path off the first, and so on round a cycle. Then the shortest set that holds with those
// side rules set aside, no free segment entering any obstacle (verified, holds_without_sides),
// is taken: status side_rules_relaxed. not_converged if neither exists.
PathStatus solve_by_sets(const Vec3& start, const Vec3& end, std::span<const PlacedObstacle> obs,
                         std::span<WrapResult> res, SubpathSolve& solve, SubpathJacobian& memo) {
  const int n = static_cast<int>(obs.size());
  if (n > kMaxSetSearchObstacles) return PathStatus::not_converged;
  constexpr double kNone = std::numeric_limits<double>::infinity();
  double best = kNone, best_relaxed = kNone;
  WrapResult best_res[kMaxSubpathObstacles], best_relaxed_res[kMaxSubpathObstacles];
  for (unsigned mask = 0; mask < (1u << n); ++mask) {
    PlacedObstacle chosen[kMaxSubpathObstacles];
    WrapResult chosen_res[kMaxSubpathObstacles];
    int m = 0;
    for (int k = 0; k < n; ++k)
      if (mask & (1u << k)) chosen[m++] = obs[k];
    SubpathJacobian jacobian;
    const SubpathSolve part =
        m <= 1 ? solve_single(start, end, std::span(chosen, m), std::span(chosen_res, m), &memo)
               : iterate(start, end, std::span(chosen, m), std::span(chosen_res, m), jacobian, kSetPasses, memo);
    solve.sweeps += part.sweeps + 1;
    if (part.status != PathStatus::converged) continue;
    WrapResult trial[kMaxSubpathObstacles];  // left-out obstacles: straight
    for (int k = 0, j = 0; k < n; ++k)
      if (mask & (1u << k)) trial[k] = chosen_res[j++];
    const Verdict verdict = verified(start, end, obs, std::span(trial, n), memo);
    if (verdict == Verdict::fails) continue;
    const double length = subpath_length(start, end, obs, std::span<const WrapResult>(trial, n));
    const bool holds = verdict == Verdict::holds;
    if (length < (holds ? best : best_relaxed)) {
      (holds ? best : best_relaxed) = length;
      std::copy(trial, trial + n, holds ? best_res : best_relaxed_res);
    }
  }
  if (best < kNone) {
    std::copy(best_res, best_res + n, res.begin());
    return PathStatus::converged;
  }
  if (best_relaxed < kNone) {
    std::copy(best_relaxed_res, best_relaxed_res + n, res.begin());
    return PathStatus::side_rules_relaxed;
  }
  return PathStatus::not_converged;
}

}  // namespace

SubpathSolve solve_subpath(const Vec3& start, const Vec3& end, std::span<const PlacedObstacle> obs,
                           std::span<WrapResult> res, SubpathJacobian& jacobian) {
  if (obs.size() <= 1) return solve_single(start, end, obs, res);
  int active[kMaxSubpathObstacles];
  int p = 0;
  const unsigned warm = touched_set(res, active, p);
  Vec3 warm_entry[kMaxSubpathObstacles];
  for (int j = 0; j < p; ++j) warm_entry[j] = res[active[j]].entry;
  if (warm != 0 && warm == jacobian.motion_touched)
    for (int j = 0; j < p; ++j) res[active[j]].entry += jacobian.entry_motion[active[j]];
  jacobian.failed_count = 0;  // placements are this evaluation's
  SubpathSolve solve = iterate(start, end, obs, res, jacobian, kMaxSweeps, jacobian);
  jacobian.motion_touched = 0;
  if (solve.status == PathStatus::converged) {
    int now[kMaxSubpathObstacles];
    int q = 0;
    if (touched_set(res, now, q) != warm || warm == 0) return solve;
    bool smooth = true;
    for (int j = 0; j < p; ++j) {
      const int k = active[j];
      jacobian.entry_motion[k] = res[k].entry - warm_entry[j];
      smooth = smooth && jacobian.entry_motion[k].norm() <= kPredictorLimit * obstacle_scale(obs[k]);
    }
    if (smooth) jacobian.motion_touched = warm;
    return solve;
  }
  jacobian.touched = 0;  // made for a set that did not hold
  solve.status = solve_by_sets(start, end, obs, res, solve, jacobian);
  return solve;
}

SubpathSolve solve_subpath(const Vec3& start, const Vec3& end, std::span<const PlacedObstacle> obs,
                           std::span<WrapResult> res) {
  if (obs.size() <= 1) return solve_single(start, end, obs, res);
  SubpathJacobian jacobian;
  return solve_subpath(start, end, obs, res, jacobian);
}

double subpath_length(const Vec3& start, const Vec3& end, std::span<const PlacedObstacle> obs,
                      std::span<const WrapResult> res) {
  double length = 0.0;
  Vec3 at = start;
  for (std::size_t k = 0; k < obs.size(); ++k) {
    if (!res[k].wrapped()) continue;
    length += (obs[k].world_T_obstacle * res[k].entry - at).norm() + res[k].surface_length;
    at = obs[k].world_T_obstacle * res[k].exit;
  }
  return length + (end - at).norm();
}

}  // namespace sinew
