#include "sinew/wrapping/wrap_path.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>

#include <Eigen/LU>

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

// x_j = (exit of a_j, entry of a_{j+1}), world.
void gather(std::span<const PlacedObstacle> obs, std::span<const WrapResult> res, const int* a, int p, Vector& x) {
  x.resize(6 * (p - 1));
  for (int j = 0; j + 1 < p; ++j) {
    x.segment<3>(6 * j) = obs[a[j]].world_T_obstacle * res[a[j]].exit;
    x.segment<3>(6 * j + 3) = obs[a[j + 1]].world_T_obstacle * res[a[j + 1]].entry;
  }
}

void scatter(std::span<const PlacedObstacle> obs, std::span<WrapResult> res, const int* a, int p, const Vector& x) {
  for (int j = 0; j + 1 < p; ++j) {
    const Transform& ta = obs[a[j]].world_T_obstacle;
    const Transform& tb = obs[a[j + 1]].world_T_obstacle;
    res[a[j]].exit = ta.rotation.transpose() * (Vec3(x.segment<3>(6 * j)) - ta.translation);
    res[a[j + 1]].entry = tb.rotation.transpose() * (Vec3(x.segment<3>(6 * j + 3)) - tb.translation);
  }
}

// Jacobian of G(x) − x at x by finite differences of the kernels, G(x) = gathered `base`.
// Returns false if a kernel's touch state flips inside the difference step.
bool difference_jacobian(const Vec3& start, const Vec3& end, std::span<const PlacedObstacle> obs,
                         std::span<const WrapResult> base, const int* a, int p, const Vector& x, Matrix& jac) {
  const int nu = 6 * (p - 1);
  jac = -Matrix::Identity(nu, nu);
  for (int j = 0; j < p; ++j) {
    const PlacedObstacle& ob = obs[a[j]];
    const Vec3 prev = j > 0 ? Vec3(x.segment<3>(6 * (j - 1))) : start;
    const Vec3 next = j + 1 < p ? Vec3(x.segment<3>(6 * j + 3)) : end;
    const Vec3 entry = ob.world_T_obstacle * base[a[j]].entry, exit = ob.world_T_obstacle * base[a[j]].exit;
    const double h = kJacobianStep * obstacle_scale(ob);
    for (int side = 0; side < 2; ++side) {  // 0: vary prev, 1: vary next
      if ((side == 0 && j == 0) || (side == 1 && j + 1 == p)) continue;
      const int col = side == 0 ? 6 * (j - 1) : 6 * j + 3;
      for (int c = 0; c < 3; ++c) {
        const Vec3 d = Vec3::Unit(c) * h;
        const WrapResult* warm = &base[a[j]];
        const WrapResult w = side == 0 ? wrap_placed(ob, prev + d, next, warm) : wrap_placed(ob, prev, next + d, warm);
        if (!w.wrapped()) return false;
        if (j > 0) jac.block<3, 1>(6 * (j - 1) + 3, col + c) += (ob.world_T_obstacle * w.entry - entry) / h;
        if (j + 1 < p) jac.block<3, 1>(6 * j, col + c) += (ob.world_T_obstacle * w.exit - exit) / h;
      }
    }
  }
  return jac.allFinite();
}

// Good Broyden update of the inverse H from the secant dx, df (f = G(x) − x):
// H += (dx − H df) (dxᵀ H) / (dxᵀ H df). Skipped when the denominator is ill-conditioned.
void broyden_update(Matrix& h, const Vector& dx, const Vector& df) {
  const Vector h_df = h * df;
  const Eigen::Matrix<double, 1, Eigen::Dynamic, Eigen::RowMajor, 1, kMaxSubpathUnknowns> dx_h = dx.transpose() * h;
  const double denom = dx.dot(h_df);
  if (!(std::abs(denom) > 1e-3 * dx.squaredNorm())) return;  // near-orthogonal secant: keep H
  h.noalias() += (dx - h_df) * (dx_h / denom);
}

// Sweeps and quasi-Newton passes from the warm start, at most `max_passes`.
SubpathSolve iterate(const Vec3& start, const Vec3& end, std::span<const PlacedObstacle> obs,
                     std::span<WrapResult> res, SubpathJacobian& jacobian, int max_passes) {
  const int n = static_cast<int>(obs.size());
  assert(n <= kMaxSubpathObstacles);
  SubpathSolve solve;
  if (n == 0) return solve;
  if (n == 1) {  // no neighbours to iterate with: the kernel is exact in one call
    res[0] = wrap_placed(obs[0], start, end, &res[0]);
    solve.sweeps = 1;
    return solve;
  }
  WrapResult next[kMaxSubpathObstacles];
  int active[kMaxSubpathObstacles];
  int p = 0;
  WrapResult saved[kMaxSubpathObstacles];  // G at the start of the last step, to undo it
  Vector x, f, x_old, f_old, step;
  double alpha = 1.0;  // fraction of the last Newton step taken
  int active_old[kMaxSubpathObstacles];
  int p_old = 0;
  bool have_old = false, stepped = false, step_fresh = false;
  int failures = 0;
  // A pass is either a Gauss–Seidel sweep (alternating direction, while the touched set is
  // settling) or a Jacobi evaluation of every kernel at the current contacts (x, G(x)),
  // followed by a quasi-Newton step while the set stays the same. A warm start begins with
  // the latter.
  bool jacobi = touched_set(res, active, p) != 0;
  for (int sweep = 0, gs = 0; sweep < max_passes; ++sweep) {
    solve.sweeps = sweep + 1;
    double moved = 0.0;
    bool switched = false;
    for (int step = 0; step < n; ++step) {
      const int k = jacobi || gs % 2 == 0 ? step : n - 1 - step;
      // Jacobi: res is not updated within the pass, so every kernel sees the same x.
      const WrapResult w = wrap_placed(obs[k], point_before(k, start, obs, res), point_after(k, end, obs, res), &res[k]);
      if (w.wrapped() != res[k].wrapped()) switched = true;
      else if (w.wrapped()) moved = std::max({moved, (w.entry - res[k].entry).norm(), (w.exit - res[k].exit).norm()});
      if (jacobi) next[k] = w;
      else res[k] = w;
    }
    if (!jacobi) ++gs;
    if (!switched && moved <= kTangentTolerance) {
      if (jacobi) std::copy(next, next + n, res.begin());
      return solve;
    }
    if (!jacobi) {  // sweep on; once the set holds, evaluate at a consistent x
      jacobi = !switched && failures < kNewtonFailures;
      continue;
    }
    // Jacobi evaluation at x: f = G(x) − x. A quasi-Newton step that switched a touch state
    // or did not shrink f enough is undone (back to G of the point it started from); a
    // stale inverse is then remade, and after kNewtonFailures fresh ones fail, only the
    // sweeps go on (they converge, if slowly, where Newton keeps overshooting).
    const unsigned mask = touched_set(res, active, p);
    bool failed = stepped && switched;
    if (!switched && p >= 2) {
      gather(obs, res, active, p, x);
      gather(obs, std::span<const WrapResult>(next, n), active, p, f);
      f -= x;
      // Sufficient decrease: by kContraction for a full step, proportionally less for a
      // shortened one (a backtracking line search on |f|).
      failed = failed || (stepped && f.norm() > (1.0 - (1.0 - kContraction) * alpha) * f_old.norm());
    }
    if (failed && step_fresh && alpha > kMinStepFraction) {  // backtrack along the Newton step
      alpha *= 0.5;
      std::copy(saved, saved + n, res.begin());
      x = x_old + alpha * step;
      scatter(obs, res, active_old, p_old, x);
      continue;
    }
    if (failed) {
      std::copy(saved, saved + n, res.begin());
      if (step_fresh) ++failures;
      else jacobian.touched = 0;
      stepped = have_old = false;
      jacobi = failures < kNewtonFailures;
      continue;
    }
    std::copy(next, next + n, res.begin());  // status, axis, lengths; contacts from the step
    stepped = false;
    if (switched || p < 2) {  // p < 2: a single touched obstacle between fixed points is exact
      jacobi = !switched;
      have_old = false;
      continue;
    }
    const bool fresh = jacobian.touched != mask;
    if (fresh) {
      Matrix jac;
      if (!difference_jacobian(start, end, obs, std::span<const WrapResult>(next, n), active, p, x, jac)) {
        jacobian.touched = 0;  // a touch state flips within the step: sweep on
        jacobi = false;
        have_old = false;
        continue;
      }
      jacobian.inverse = jac.partialPivLu().inverse();
      jacobian.touched = mask;
    } else if (have_old && (x - x_old).norm() > kMinSecantStep) {
      broyden_update(jacobian.inverse, x - x_old, f - f_old);
    }
    x_old = x;
    f_old = f;
    have_old = true;
    step.noalias() = -(jacobian.inverse * f);
    x += step;
    alpha = 1.0;
    p_old = p;
    std::copy(active, active + p, active_old);
    if (!x.allFinite()) {
      jacobian.touched = 0;
      jacobi = false;
      have_old = false;
      continue;
    }
    std::copy(next, next + n, saved);
    scatter(obs, res, active, p, x);
    stepped = true;
    step_fresh = fresh;
  }
  solve.status = PathStatus::not_converged;
  return solve;
}

// One Jacobi pass over all obstacles: true (and res = the kernels' results) when it changes
// no touch state and moves no tangent point by more than kTangentTolerance, i.e. res is a
// converged solution by the same test as the iteration's.
bool verified(const Vec3& start, const Vec3& end, std::span<const PlacedObstacle> obs, std::span<WrapResult> res) {
  const int n = static_cast<int>(obs.size());
  WrapResult next[kMaxSubpathObstacles];
  for (int k = 0; k < n; ++k) {
    next[k] = wrap_placed(obs[k], point_before(k, start, obs, res), point_after(k, end, obs, res), &res[k]);
    if (next[k].wrapped() != res[k].wrapped()) return false;
    if (next[k].wrapped() && std::max((next[k].entry - res[k].entry).norm(), (next[k].exit - res[k].exit).norm()) >
                                 kTangentTolerance)
      return false;
  }
  std::copy(next, next + n, res.begin());
  return true;
}

// When the iteration cycles (the side and end rules switch touch states and senses
// discontinuously), solve each candidate touched set with the other obstacles left out and
// keep the shortest solution that the full pass verifies: the touched obstacles still wrap
// and the left-out ones are not touched (the lift-off / touch-down conditions). False if no
// set gives one.
bool solve_by_sets(const Vec3& start, const Vec3& end, std::span<const PlacedObstacle> obs, std::span<WrapResult> res,
                   SubpathSolve& solve) {
  const int n = static_cast<int>(obs.size());
  if (n > kMaxSetSearchObstacles) return false;
  double best = std::numeric_limits<double>::infinity();
  WrapResult best_res[kMaxSubpathObstacles];
  for (unsigned mask = 0; mask < (1u << n); ++mask) {
    PlacedObstacle chosen[kMaxSubpathObstacles];
    WrapResult chosen_res[kMaxSubpathObstacles];
    int m = 0;
    for (int k = 0; k < n; ++k)
      if (mask & (1u << k)) chosen[m++] = obs[k];
    SubpathJacobian jacobian;
    const SubpathSolve part = iterate(start, end, std::span(chosen, m), std::span(chosen_res, m), jacobian, kSetPasses);
    solve.sweeps += part.sweeps + 1;
    if (part.status != PathStatus::converged) continue;
    WrapResult trial[kMaxSubpathObstacles];  // left-out obstacles: straight
    for (int k = 0, j = 0; k < n; ++k)
      if (mask & (1u << k)) trial[k] = chosen_res[j++];
    if (!verified(start, end, obs, std::span(trial, n))) continue;
    const double length = subpath_length(start, end, obs, std::span<const WrapResult>(trial, n));
    if (length < best) {
      best = length;
      std::copy(trial, trial + n, best_res);
    }
  }
  if (!(best < std::numeric_limits<double>::infinity())) return false;
  std::copy(best_res, best_res + n, res.begin());
  return true;
}

}  // namespace

SubpathSolve solve_subpath(const Vec3& start, const Vec3& end, std::span<const PlacedObstacle> obs,
                           std::span<WrapResult> res, SubpathJacobian& jacobian) {
  SubpathSolve solve = iterate(start, end, obs, res, jacobian, kMaxSweeps);
  if (solve.status == PathStatus::converged) return solve;
  jacobian.touched = 0;  // made for a set that did not hold
  if (solve_by_sets(start, end, obs, res, solve)) solve.status = PathStatus::converged;
  return solve;
}

SubpathSolve solve_subpath(const Vec3& start, const Vec3& end, std::span<const PlacedObstacle> obs,
                           std::span<WrapResult> res) {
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
