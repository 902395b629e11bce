#include "sinew/wrapping/surface_geodesic.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <Eigen/LU>

namespace sinew {

SmoothSurface SmoothSurface::ellipsoid(const Vec3& radii) {
  SmoothSurface s;
  s.kind = Kind::ellipsoid;
  s.inverse_square = radii.cwiseProduct(radii).cwiseInverse();
  return s;
}

SmoothSurface SmoothSurface::torus(double ring_radius, double tube_radius) {
  SmoothSurface s;
  s.kind = Kind::torus;
  s.ring = ring_radius;
  s.tube = tube_radius;
  return s;
}

double SmoothSurface::level(const Vec3& x) const {
  if (kind == Kind::ellipsoid) return x.cwiseProduct(x).dot(inverse_square) - 1.0;
  const double rho = std::hypot(x.x(), x.y());
  return (rho - ring) * (rho - ring) + x.z() * x.z() - tube * tube;
}

Vec3 SmoothSurface::gradient(const Vec3& x) const {
  if (kind == Kind::ellipsoid) return 2.0 * x.cwiseProduct(inverse_square);
  // ∇[(ρ − R)² + z²] = 2(1 − R/ρ)(x, y, 0) + (0, 0, 2z); ρ ≥ R − r > 0 near the surface.
  const double rho = std::max(std::hypot(x.x(), x.y()), 1e-300);
  const double k = 2.0 * (1.0 - ring / rho);
  return Vec3(k * x.x(), k * x.y(), 2.0 * x.z());
}

double SmoothSurface::hessian_form(const Vec3& x, const Vec3& v) const {
  if (kind == Kind::ellipsoid) return 2.0 * v.cwiseProduct(v).dot(inverse_square);
  // ∂²/∂xᵢ∂xⱼ of (ρ − R)² in the x-y plane: 2(1 − R/ρ)δᵢⱼ + 2R xᵢxⱼ/ρ³.
  const double rho = std::max(std::hypot(x.x(), x.y()), 1e-300);
  const double radial = x.x() * v.x() + x.y() * v.y();
  return 2.0 * (1.0 - ring / rho) * (v.x() * v.x() + v.y() * v.y()) + 2.0 * ring * radial * radial / (rho * rho * rho) +
         2.0 * v.z() * v.z();
}

double SmoothSurface::clearance(const Vec3& x) const {
  if (kind == Kind::torus) return std::hypot(std::hypot(x.x(), x.y()) - ring, x.z()) - tube;
  return level(x) / gradient(x).norm();
}

Vec3 SmoothSurface::project(const Vec3& x) const {
  Vec3 p = x;
  for (int k = 0; k < 4; ++k) {
    const Vec3 g = gradient(p);
    p -= (level(p) / g.squaredNorm()) * g;
  }
  return p;
}

double SmoothSurface::max_curvature() const {
  if (kind == Kind::ellipsoid) {
    // Largest normal curvature of an ellipsoid: a_max / a_min² (at the end of the longest
    // axis, towards the shortest).
    const Vec3 radii = inverse_square.cwiseSqrt().cwiseInverse();
    return radii.maxCoeff() / (radii.minCoeff() * radii.minCoeff());
  }
  // Meridians curve by 1/r; the inner equator's parallel by 1/(R − r).
  return std::max(1.0 / tube, 1.0 / (ring - tube));
}

double SmoothSurface::size() const {
  if (kind == Kind::ellipsoid) return 1.0 / std::sqrt(inverse_square.maxCoeff());
  return tube;
}

namespace {

using State = Eigen::Matrix<double, 6, 1>;  // point, velocity

// Turning per macro step. With the order-10 extrapolation below this keeps the integration
// error of a half-turn geodesic below ~1e-13 of the radius (measured in the tests against
// great circles).
constexpr double kTurnPerStep = 0.35;  // rad
// Substep sequence of the extrapolation (Deuflhard's even harmonic sequence, order 2k).
constexpr int kSubsteps[] = {2, 4, 6, 8, 10};
constexpr int kStages = 5;

State derivative(const SmoothSurface& s, const State& y) {
  const Vec3 x = y.head<3>(), v = y.tail<3>();
  const Vec3 g = s.gradient(x);
  State d;
  d.head<3>() = v;
  d.tail<3>() = -(s.hessian_form(x, v) / g.squaredNorm()) * g;  // geodesic equation (header)
  return d;
}

// One macro step of length h_macro: modified midpoint rule with n substeps (Gragg 1965),
// extrapolated to zero step by Aitken–Neville in (1/n)² (Hairer et al. 1993, eq. II.9.10).
State extrapolated_step(const SmoothSurface& s, const State& y0, double h_macro) {
  const State f0 = derivative(s, y0);
  State prev[kStages], cur[kStages];
  for (int k = 0; k < kStages; ++k) {
    const int n = kSubsteps[k];
    const double h = h_macro / n;
    State z0 = y0, z1 = y0 + h * f0;
    for (int m = 1; m < n; ++m) {
      const State z2 = z0 + 2.0 * h * derivative(s, z1);
      z0 = z1;
      z1 = z2;
    }
    cur[0] = 0.5 * (z0 + z1 + h * derivative(s, z1));
    for (int j = 1; j <= k; ++j) {
      const double ratio = static_cast<double>(n) / kSubsteps[k - j];
      cur[j] = cur[j - 1] + (cur[j - 1] - prev[j - 1]) / (ratio * ratio - 1.0);
    }
    std::copy(cur, cur + k + 1, prev);
  }
  return prev[kStages - 1];
}

// Back onto the surface with a unit tangent velocity (removes the integration drift, which
// is of the size of the integration error).
void renormalise(const SmoothSurface& s, State& y) {
  Vec3 x = y.head<3>();
  const Vec3 g = s.gradient(x);
  x -= (s.level(x) / g.squaredNorm()) * g;
  const Vec3 n = s.unit_normal(x);
  Vec3 v = y.tail<3>();
  v -= v.dot(n) * n;
  y.head<3>() = x;
  y.tail<3>() = v.normalized();
}

}  // namespace

int geodesic_steps(const SmoothSurface& surface, double length) {
  const double turn = std::abs(length) * surface.max_curvature();
  return std::clamp(static_cast<int>(std::ceil(turn / kTurnPerStep)), 1, 512);
}

GeodesicState shoot_geodesic(const SmoothSurface& s, const Vec3& start, const Vec3& direction, double length,
                             int steps) {
  State y;
  y.head<3>() = start;
  y.tail<3>() = direction;
  const double h = length / steps;
  for (int k = 0; k < steps; ++k) {
    y = extrapolated_step(s, y, h);
    renormalise(s, y);
  }
  return {y.head<3>(), y.tail<3>()};
}

void sample_geodesic(const SmoothSurface& s, const Vec3& start, const Vec3& direction, double length, int count,
                     std::vector<Vec3>& out) {
  count = std::max(count, 2);
  const int per = std::max(1, geodesic_steps(s, length / (count - 1)));
  GeodesicState g{start, direction};
  out.push_back(start);
  for (int k = 1; k < count; ++k) {
    g = shoot_geodesic(s, g.point, g.tangent, length / (count - 1), per);
    out.push_back(g.point);
  }
}

namespace {

// Newton iterations allowed; a warm start needs 2–3, a cold one from the planar guess 3–6.
constexpr int kMaxNewton = 40;
// Residuals are sines of angles: converged when all are below this (rounding is ~1e-16).
constexpr double kResidualTolerance = 1e-13;
// Finite-difference step of the Newton Jacobian, relative to the surface's size: far above
// the end point's rounding (~1e-16) and far below its curvature scale.
constexpr double kNewtonStep = 1e-7;

struct Trial {
  Vec3 entry, direction, exit, exit_tangent;
  double length = 0.0;
  Eigen::Vector3d residual;
};

// The path with entry `p` (on the surface) and geodesic length `len`: its three residuals.
Trial evaluate(const SmoothSurface& s, const Vec3& o, const Vec3& i, const Vec3& p, double len, int steps) {
  Trial t;
  t.entry = p;
  t.length = len;
  const Vec3 n = s.unit_normal(p);
  const Vec3 to_entry = p - o;
  Vec3 d = to_entry - to_entry.dot(n) * n;  // the tangent-plane part of O→P
  const double dn = d.norm();
  t.direction = dn > 0.0 ? Vec3(d / dn) : n.unitOrthogonal();
  const GeodesicState end = shoot_geodesic(s, p, t.direction, len, steps);
  t.exit = end.point;
  t.exit_tangent = end.tangent;
  const Vec3 w = i - end.point;
  const double wn = std::max(w.norm(), 1e-300);
  const Vec3 nq = s.unit_normal(end.point);
  t.residual << n.dot(to_entry) / to_entry.norm(),  // O→P tangent at P
      nq.dot(w) / wn,                               // Q→I in the tangent plane at Q
      nq.cross(end.tangent).dot(w) / wn;            // ... and along the geodesic's direction
  return t;
}

// Newton's method with a finite-difference Jacobian and a backtracking line search on |r|.
bool newton(const SmoothSurface& s, const Vec3& o, const Vec3& i, Trial& t, int steps) {
  const double h = kNewtonStep * s.size();
  for (int it = 0; it < kMaxNewton; ++it) {
    if (!t.residual.allFinite()) return false;
    if (t.residual.cwiseAbs().maxCoeff() <= kResidualTolerance) return true;
    const Vec3 n = s.unit_normal(t.entry);
    const Vec3 e1 = n.unitOrthogonal(), e2 = n.cross(e1);
    Eigen::Matrix3d jac;
    jac.col(0) = (evaluate(s, o, i, s.project(t.entry + h * e1), t.length, steps).residual - t.residual) / h;
    jac.col(1) = (evaluate(s, o, i, s.project(t.entry + h * e2), t.length, steps).residual - t.residual) / h;
    jac.col(2) = (evaluate(s, o, i, t.entry, t.length + h, steps).residual - t.residual) / h;
    const Eigen::Vector3d step = -jac.partialPivLu().solve(t.residual);
    if (!step.allFinite()) return false;
    double alpha = 1.0;
    // Keep the length positive: a tangent path has l > 0 (halve towards 0 instead).
    if (t.length + step[2] <= 0.0) alpha = 0.5 * t.length / -step[2];
    bool accepted = false;
    for (int back = 0; back < 12; ++back, alpha *= 0.5) {
      const Vec3 p = s.project(t.entry + alpha * (step[0] * e1 + step[1] * e2));
      Trial next = evaluate(s, o, i, p, t.length + alpha * step[2], steps);
      if (next.residual.allFinite() && next.residual.norm() < t.residual.norm()) {
        t = next;
        accepted = true;
        break;
      }
    }
    if (!accepted) return t.residual.cwiseAbs().maxCoeff() <= 1e3 * kResidualTolerance;
  }
  return t.residual.cwiseAbs().maxCoeff() <= kResidualTolerance;
}

}  // namespace

bool solve_surface_wrap(const SmoothSurface& s, const Vec3& o, const Vec3& i, const Vec3& entry_guess,
                        double length_guess, WrapResult& w) {
  const double len0 = std::max(length_guess, 1e-6 * s.size());
  int steps = geodesic_steps(s, len0);
  Trial t = evaluate(s, o, i, s.project(entry_guess), len0, steps);
  if (!newton(s, o, i, t, steps)) return false;
  // The step count was set from the guess; if the solution is longer, solve again with
  // enough steps (from the solution: one or two iterations).
  if (const int need = geodesic_steps(s, t.length); need > steps) {
    steps = need;
    t = evaluate(s, o, i, t.entry, t.length, steps);
    if (!newton(s, o, i, t, steps)) return false;
  }
  if (!(t.length > 0.0) || t.exit_tangent.dot(i - t.exit) <= 0.0) return false;
  w.entry = t.entry;
  w.exit = t.exit;
  w.tangent = t.direction;
  w.surface_length = t.length;
  w.length = (t.entry - o).norm() + t.length + (i - t.exit).norm();
  // The sense of the wrap: the normal of the plane of the entry and exit directions.
  const Vec3 turn = t.direction.cross(t.exit_tangent);
  w.axis = turn.norm() > 1e-12 ? Vec3(turn.normalized()) : Vec3(s.unit_normal(t.entry).cross(t.direction));
  w.arc_angle = 0.0;
  return true;
}

}  // namespace sinew
