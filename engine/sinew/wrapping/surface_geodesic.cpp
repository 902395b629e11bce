#include "sinew/wrapping/surface_geodesic.hpp"

#include <algorithm>
#include <cmath>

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

double SmoothSurface::clearance(const Vec3& x) const {
  if (kind == Kind::torus) return std::hypot(axis_distance(x) - ring, x.z()) - tube;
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

// Point, velocity, and two Jacobi fields with their derivatives: (J₁, J₁') from (1, 0) and
// (J₂, J₂') from (0, 1), the fundamental pair of J'' + K J = 0.
using State = Eigen::Matrix<double, 10, 1>;

// Turning per macro step. With the order-10 extrapolation below this keeps the integration
// error of geodesics turning up to 2.5 rad below ~5e-10 of the smallest radius on
// ellipsoids of axis ratio up to 5 (measured against 600-step integrations; the tests check
// against an independent integrator).
constexpr double kTurnPerStep = 0.5;  // rad
// Substep sequence of the extrapolation (Deuflhard's even harmonic sequence, order 2k).
constexpr int kSubsteps[] = {2, 4, 6, 8, 10};
constexpr int kStages = 5;

// y' = f(y) into d (plain arrays: the compiler keeps them in registers and vectorises the
// midpoint updates, where Eigen's 3- and 10-vectors cost several times more).
inline void derivative(const SmoothSurface& s, const double* y, double* d) {
  const double x0 = y[0], x1 = y[1], x2 = y[2], v0 = y[3], v1 = y[4], v2 = y[5];
  // The geodesic equation (header), with ∇F/2, (vᵀ∇²F v/2)/|∇F/2|² and K written out per
  // shape (the member functions' formulas, sharing their common terms).
  double g0, g1, g2, form, k;
  if (s.kind == SmoothSurface::Kind::ellipsoid) {
    const double a = s.inverse_square[0], b = s.inverse_square[1], c = s.inverse_square[2];
    g0 = a * x0;
    g1 = b * x1;
    g2 = c * x2;
    const double inverse_q = 1.0 / (g0 * g0 + g1 * g1 + g2 * g2);
    form = (a * v0 * v0 + b * v1 * v1 + c * v2 * v2) * inverse_q;
    k = a * b * c * inverse_q * inverse_q;
  } else {
    const double rho2 = x0 * x0 + x1 * x1, rho = std::sqrt(rho2), inverse_rho = 1.0 / rho;
    const double c = 1.0 - s.ring * inverse_rho, radial = x0 * v0 + x1 * v1;
    g0 = c * x0;
    g1 = c * x1;
    g2 = x2;
    form = (c * (v0 * v0 + v1 * v1) + s.ring * radial * radial * inverse_rho * inverse_rho * inverse_rho + v2 * v2) /
           (g0 * g0 + g1 * g1 + g2 * g2);
    k = (rho - s.ring) * inverse_rho / (s.tube * s.tube);
  }
  d[0] = v0;
  d[1] = v1;
  d[2] = v2;
  d[3] = -form * g0;
  d[4] = -form * g1;
  d[5] = -form * g2;
  d[6] = y[7];
  d[7] = -k * y[6];  // Jacobi equation (header)
  d[8] = y[9];
  d[9] = -k * y[8];
}

constexpr int kState = 10;

// One macro step of length h_macro: modified midpoint rule with n substeps (Gragg 1965),
// extrapolated to zero step by Aitken–Neville in (1/n)² (Hairer et al. 1993, eq. II.9.10).
// The five midpoint sequences are independent; they advance together, substep by substep,
// so the processor overlaps their evaluations.
State extrapolated_step(const SmoothSurface& s, const State& start, double h_macro) {
  double y0[kState], f0[kState], f[kState];
  for (int e = 0; e < kState; ++e) y0[e] = start[e];
  derivative(s, y0, f0);
  double z0[kStages][kState], z1[kStages][kState], h[kStages];
  for (int k = 0; k < kStages; ++k) {
    h[k] = h_macro / kSubsteps[k];
    for (int e = 0; e < kState; ++e) {
      z0[k][e] = y0[e];
      z1[k][e] = y0[e] + h[k] * f0[e];
    }
  }
  for (int m = 1; m < kSubsteps[kStages - 1]; ++m)
    for (int k = 0; k < kStages; ++k) {
      if (m >= kSubsteps[k]) continue;
      derivative(s, z1[k], f);
      for (int e = 0; e < kState; ++e) {
        const double z2 = z0[k][e] + 2.0 * h[k] * f[e];
        z0[k][e] = z1[k][e];
        z1[k][e] = z2;
      }
    }
  double table[kStages][kState];
  for (int k = 0; k < kStages; ++k) {
    // Row k of the tableau, overwriting row k−1 in place from its end.
    double t[kState];
    derivative(s, z1[k], f);
    for (int e = 0; e < kState; ++e) t[e] = 0.5 * (z0[k][e] + z1[k][e] + h[k] * f[e]);
    for (int j = 1; j <= k; ++j) {
      const double ratio = static_cast<double>(kSubsteps[k]) / kSubsteps[k - j];
      const double factor = 1.0 / (ratio * ratio - 1.0);
      for (int e = 0; e < kState; ++e) {
        const double next = t[e] + (t[e] - table[j - 1][e]) * factor;
        table[j - 1][e] = t[e];
        t[e] = next;
      }
    }
    for (int e = 0; e < kState; ++e) table[k][e] = t[e];
  }
  State out;
  for (int e = 0; e < kState; ++e) out[e] = table[kStages - 1][e];
  return out;
}

// Back onto the surface with a unit tangent velocity (removes the integration drift, which
// is of the size of the integration error).
void renormalise(const SmoothSurface& s, State& y) {
  Vec3 x = y.head<3>();
  const Vec3 g = s.gradient(x);
  x -= (s.level(x) / g.squaredNorm()) * g;
  const Vec3 n = s.unit_normal(x);
  Vec3 v = y.segment<3>(3);
  v -= v.dot(n) * n;
  y.head<3>() = x;
  y.segment<3>(3) = v.normalized();
}

// The geodesic with its Jacobi pair, and the least values along it (at the macro-step
// nodes) of the Robin Jacobi field J₁ + σ J₂ and of the normal curvature.
struct Shot {
  State end;
  double least_robin = 0.0;
  double least_normal_curvature = 0.0;  // 1/m
  Vec3 middle = Vec3::Zero();           // the point at the node nearest half the length
  double turning = 0.0;                 // rad: ∫ κₙ ds (trapezoidal rule over the nodes)
};

Shot shoot(const SmoothSurface& s, const Vec3& start, const Vec3& direction, double length, int steps, double sigma) {
  Shot shot;
  State& y = shot.end;
  y << start, direction, 1.0, 0.0, 0.0, 1.0;
  shot.least_robin = 1.0;
  double kappa = s.normal_curvature(start, direction);
  shot.least_normal_curvature = kappa;
  const double h = length / steps;
  shot.middle = start;
  for (int k = 0; k < steps; ++k) {
    y = extrapolated_step(s, y, h);
    renormalise(s, y);
    if (k + 1 == (steps + 1) / 2) shot.middle = y.head<3>();
    shot.least_robin = std::min(shot.least_robin, y[6] + sigma * y[8]);
    const double next = s.normal_curvature(y.head<3>(), y.segment<3>(3));
    shot.least_normal_curvature = std::min(shot.least_normal_curvature, next);
    shot.turning += 0.5 * h * std::abs(kappa + next);
    kappa = next;
  }
  return shot;
}

}  // namespace

int geodesic_steps(const SmoothSurface& surface, double length) {
  const double turn = std::abs(length) * surface.max_curvature();
  return std::clamp(static_cast<int>(std::ceil(turn / kTurnPerStep)), 1, 512);
}


GeodesicState shoot_geodesic(const SmoothSurface& s, const Vec3& start, const Vec3& direction, double length,
                             int steps) {
  const Shot shot = shoot(s, start, direction, length, steps, 0.0);
  return {shot.end.head<3>(), shot.end.segment<3>(3)};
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

// Newton iterations allowed; a warm start needs 1–2, a cold one from a planar guess 3–8.
// A start that has not converged by then rarely does (and a failing start costs its
// iterations times the backtracks: these bound the kernels' worst case).
constexpr int kMaxNewton = 20;
constexpr int kMaxBacktracks = 8;  // halvings of a Newton step
// Newton steps in a row that would make the length negative (each halves it instead): the
// path is lifting off the surface (the stationary path has ℓ ≤ 0, no wrap), which Newton
// approaches only linearly; stopped after this many rather than at kMaxNewton.
constexpr int kMaxLengthHalvings = 6;
// Farthest (in the surface's size) a guess may lie from the previous geodesic, and the
// first Newton step taken from its extension, for that step to be used: along a motion
// sampled at 60 Hz a contact moves ~0.02 of the size per frame (as kPredictorLimit,
// wrap_path.hpp); postures further apart start Newton's method from the guess itself.
constexpr double kExtensionLimit = 0.1;
// Largest ratio of this solve's extension step to the last one's for which the last
// solve's second-order error is carried over (scaled by the ratio squared): a step growing
// faster is not a smooth motion.
constexpr double kCorrectionRatio = 2.0;
// Residuals are sines of angles: converged when all are below this (rounding is ~1e-16).
constexpr double kResidualTolerance = 1e-12;
// Below this residual one more Newton step leaves an error of the order of its square
// (~1e-12 in the residual, contacts within ~1e-14 m at the models' obstacle sizes; the
// length, stationary in them, closer still): the step is taken with the end point moved
// along the analytic Jacobian instead of integrating the geodesic again.
constexpr double kLinearFinish = 1e-6;

// One Newton iterate: the path with entry P (on the surface) and geodesic length ℓ, its
// residuals and their Jacobian with respect to (δ₁, δ₂, δℓ), P moving by δ₁e₁ + δ₂e₂.
struct Iterate {
  Vec3 entry, direction, exit, exit_tangent;
  double length = 0.0;
  Vec3 e1, e2;
  Eigen::Vector3d residual;
  Eigen::Matrix3d jacobian;
  Eigen::Matrix3d exit_jacobian;          // ∂Q/∂(δ₁, δ₂, δℓ)
  Eigen::Matrix3d exit_tangent_jacobian;  // ∂t_Q/∂(δ₁, δ₂, δℓ)
  double least_robin = 0.0, end_robin = 0.0, least_normal_curvature = 0.0, turning = 0.0;
  Vec3 middle;
  double jacobi[4] = {0.0, 0.0, 0.0, 0.0};  // J₁, J₁', J₂, J₂' at the exit
};

// The end of the geodesic from p along t0 for `length`, extended to first order from a
// known one (`base`): the start moved by δp (α = t₀·δp along it, β = b₀·δp sideways), the
// direction turned sideways by ω = b₀·δt₀ and the length changed by δℓ move the end by
// (α + δℓ) t + (β J₁ + ω J₂) b and its tangent by (β J₁' + ω J₂') b (the Jacobi fields,
// surface_geodesic.hpp), then back onto the surface. The error is of second order in the
// changes: a start for Newton's method, never a result.
Shot extended_shot(const SmoothSurface& s, const GeodesicShot& base, const Vec3& p, const Vec3& t0, double length) {
  const Vec3 b0 = s.unit_normal(base.entry).cross(base.direction);
  const Vec3 dp = p - base.entry;
  const double along = base.direction.dot(dp) + (length - base.length), beta = b0.dot(dp),
               omega = b0.dot(t0 - base.direction);
  const double* jf = base.jacobi;
  const Vec3 bq = s.unit_normal(base.exit).cross(base.exit_tangent);
  const Vec3 q = s.project(base.exit + along * base.exit_tangent + (beta * jf[0] + omega * jf[2]) * bq);
  const Vec3 nq = s.unit_normal(q);
  Vec3 t = base.exit_tangent + (beta * jf[1] + omega * jf[3]) * bq;
  t = (t - t.dot(nq) * nq).normalized();
  Shot shot;
  shot.end << q, t, jf[0], jf[1], jf[2], jf[3];
  return shot;
}

// With `base`, the geodesic is extended from it (extended_shot) instead of integrated.
Iterate evaluate(const SmoothSurface& s, const Vec3& o, const Vec3& i, const Vec3& p, double len, int steps,
                 const GeodesicShot* base = nullptr) {
  Iterate it;
  it.entry = p;
  it.length = len;
  const Vec3 gp = s.gradient(p);
  const double gp_norm = gp.norm();
  const Vec3 n = gp / gp_norm;
  it.e1 = n.unitOrthogonal();
  it.e2 = n.cross(it.e1);
  const Vec3 w_o = p - o;
  const double l_o = w_o.norm();
  const Vec3 u_o = w_o / l_o;
  Vec3 d = w_o - w_o.dot(n) * n;  // the tangent-plane part of O→P
  const double dn = d.norm();
  it.direction = dn > 0.0 ? Vec3(d / dn) : it.e1;
  const Vec3 t0 = it.direction, b0 = n.cross(t0);
  // The entry's variations: the Jacobi data (α along the geodesic, J(0) = β, J'(0) = ω
  // sideways) and the change of r₀ = n·(P − O)/|P − O|.
  double alpha[2], beta[2], omega[2], dr0[2];
  for (int c = 0; c < 2; ++c) {
    const Vec3 e = c == 0 ? it.e1 : it.e2;
    const Vec3 h = s.hessian_times(p, e);
    const Vec3 dn_e = (h - h.dot(n) * n) / gp_norm;
    const Vec3 du_o = (e - u_o.dot(e) * u_o) / l_o;
    dr0[c] = dn_e.dot(u_o) + n.dot(du_o);
    const Vec3 dd = e - w_o.dot(dn_e) * n - w_o.dot(n) * dn_e;
    const Vec3 dt0 = (dd - t0.dot(dd) * t0) / dn;
    alpha[c] = t0.dot(e);
    beta[c] = b0.dot(e);
    omega[c] = b0.dot(dt0);  // the covariant derivative of the direction, sideways
  }
  const Shot shot = base != nullptr ? extended_shot(s, *base, p, t0, len) : shoot(s, p, t0, len, steps, 1.0 / l_o);
  const State& y = shot.end;
  for (int k = 0; k < 4; ++k) it.jacobi[k] = y[6 + k];
  it.exit = y.head<3>();
  it.exit_tangent = y.segment<3>(3);
  const Vec3 q = it.exit, t = it.exit_tangent;
  const Vec3 gq = s.gradient(q);
  const double gq_norm = gq.norm();
  const Vec3 nq = gq / gq_norm, bq = nq.cross(t);
  const Vec3 w = i - q;
  const double l_i = std::max(w.norm(), 1e-300);
  const Vec3 u = w / l_i;
  it.residual << n.dot(u_o), nq.dot(u), bq.dot(u);
  // Second variation with O and I fixed (surface_geodesic.hpp): the Robin field J with
  // J(0) = 1, J'(0) = 1/l_o must stay positive and end with J'(ℓ) + J(ℓ)/l_i > 0.
  it.least_robin = shot.least_robin;
  it.end_robin = (y[7] + y[9] / l_o) + (y[6] + y[8] / l_o) / l_i;
  it.least_normal_curvature = shot.least_normal_curvature;
  it.middle = shot.middle;
  it.turning = shot.turning;
  // End-point variations: δQ = α t + J b; δt = J' b − (tᵀ∇²F δQ / |∇F|) n.
  for (int c = 0; c < 3; ++c) {
    Vec3 dq, dt;
    if (c < 2) {
      const double j = beta[c] * y[6] + omega[c] * y[8], dj = beta[c] * y[7] + omega[c] * y[9];
      dq = alpha[c] * t + j * bq;
      dt = dj * bq;
    } else {
      dq = t;
      dt = Vec3::Zero();
    }
    const Vec3 h = s.hessian_times(q, dq);
    dt -= (t.dot(h) / gq_norm) * nq;
    const Vec3 dnq = (h - h.dot(nq) * nq) / gq_norm;
    const Vec3 du = -(dq - u.dot(dq) * u) / l_i;
    const Vec3 dbq = dnq.cross(t) + nq.cross(dt);
    it.jacobian(0, c) = c < 2 ? dr0[c] : 0.0;
    it.jacobian(1, c) = dnq.dot(u) + nq.dot(du);
    it.jacobian(2, c) = dbq.dot(u) + bq.dot(du);
    it.exit_jacobian.col(c) = dq;
    it.exit_tangent_jacobian.col(c) = dt;
  }
  return it;
}

double worst(const Eigen::Vector3d& r) { return r.cwiseAbs().maxCoeff(); }

// Newton's method with the analytic Jacobian and a backtracking line search on |r|.
bool newton(const SmoothSurface& s, const Vec3& o, const Vec3& i, Iterate& it, int steps) {
  int towards_zero = 0;  // consecutive steps that would have made the length negative
  for (int iteration = 0; iteration < kMaxNewton; ++iteration) {
    if (!it.residual.allFinite()) return false;
    if (worst(it.residual) <= kResidualTolerance) return true;
    const Eigen::Vector3d step = -it.jacobian.partialPivLu().solve(it.residual);
    if (!step.allFinite()) return false;
    if (worst(it.residual) <= kLinearFinish && std::abs(step[2]) < 0.5 * it.length) {
      const Vec3 dq = it.exit_jacobian * step, dt = it.exit_tangent_jacobian * step;
      it.entry = s.project(it.entry + step[0] * it.e1 + step[1] * it.e2);
      it.length += step[2];
      it.exit = s.project(it.exit + dq);
      it.exit_tangent = (it.exit_tangent + dt).normalized();
      const Vec3 n = s.unit_normal(it.entry), d = it.entry - o;
      it.direction = (d - d.dot(n) * n).normalized();
      return true;
    }
    double alpha = 1.0;
    // Keep the length positive: a tangent path has ℓ > 0 (halve towards 0 instead).
    if (it.length + step[2] <= 0.0) {
      alpha = 0.5 * it.length / -step[2];
      if (++towards_zero == kMaxLengthHalvings) return false;
    } else {
      towards_zero = 0;
    }
    // Keep the entry move within the surface's size (the tangent plane is a local chart).
    const double move = std::hypot(step[0], step[1]);
    if (alpha * move > 0.5 * s.size()) alpha = 0.5 * s.size() / move;
    bool accepted = false;
    for (int back = 0; back < kMaxBacktracks; ++back, alpha *= 0.5) {
      const Vec3 p = s.project(it.entry + alpha * (step[0] * it.e1 + step[1] * it.e2));
      Iterate next = evaluate(s, o, i, p, it.length + alpha * step[2], steps);
      if (next.residual.allFinite() && next.residual.norm() < it.residual.norm()) {
        it = next;
        accepted = true;
        break;
      }
    }
    if (!accepted) return worst(it.residual) <= 1e2 * kResidualTolerance;
  }
  return worst(it.residual) <= kResidualTolerance;
}

}  // namespace

bool solve_surface_wrap(const SmoothSurface& s, const Vec3& o, const Vec3& i, const Vec3& entry_guess,
                        double length_guess, WrapResult& result, bool require_minimum,
                        Vec3* middle, const GeodesicShot* previous, WrapResult* lifting_off) {
  const double len0 = std::max(length_guess, 1e-6 * s.size());
  // The step count is fixed for the whole solve, so the result is a smooth function of O
  // and I for a given start (a warm start's length sets it for every nearby evaluation).
  const bool warm = previous != nullptr && previous->length > 0.0;
  int steps = geodesic_steps(s, len0);
  Vec3 entry = s.project(entry_guess);
  double length = len0;
  double extension_step = 0.0;  // m: the step from the extension, 0 if none was taken
  Vec3 extended_entry = Vec3::Zero();
  double extended_length = 0.0;
  if (warm && (entry - previous->entry).norm() <= kExtensionLimit * s.size() &&
      std::abs(length - previous->length) <= kExtensionLimit * s.size()) {
    // The first Newton step from the previous geodesic extended to the guess (no
    // integration); kept only if it is as small (a smooth motion).
    const Iterate guess = evaluate(s, o, i, entry, length, steps, previous);
    const Eigen::Vector3d step = -guess.jacobian.partialPivLu().solve(guess.residual);
    if (step.allFinite() && std::abs(step[2]) <= kExtensionLimit * s.size() &&
        std::hypot(step[0], step[1]) <= kExtensionLimit * s.size()) {
      entry = s.project(entry + step[0] * guess.e1 + step[1] * guess.e2);
      length += step[2];
      extension_step = step.norm();
      extended_entry = entry;
      extended_length = length;
      // The extension errs to second order in the step (extended_shot). Along a smooth
      // motion the step and that error change little from one solve to the next, so the
      // last solve's error, scaled by the squared ratio of the steps, is subtracted in
      // advance: the integration then starts within the linear finish (kLinearFinish) more
      // often, one integration instead of two. A start, never a result: Newton's method
      // converges from it to the same tolerance.
      if (previous->extension_step > 0.0) {
        const double ratio = std::min(extension_step / previous->extension_step, kCorrectionRatio);
        const Vec3 correction = (ratio * ratio) * previous->entry_correction;
        const double length_correction = (ratio * ratio) * previous->length_correction;
        if (correction.norm() <= kExtensionLimit * s.size() && std::abs(length_correction) <= kExtensionLimit * s.size()) {
          entry = s.project(entry + correction);
          length += length_correction;
        }
      }
    }
  }
  Iterate it = evaluate(s, o, i, entry, length, steps);
  if (!newton(s, o, i, it, steps)) return false;
  // The guess can be far shorter than the solution: solve again with enough steps.
  if (const int need = geodesic_steps(s, it.length); need > steps) {
    steps = need;
    it = evaluate(s, o, i, it.entry, it.length, steps);
    if (!newton(s, o, i, it, steps)) return false;
  }
  if (!(it.length > 0.0) || it.exit_tangent.dot(i - it.exit) <= 0.0) return false;
  // A local minimum only (surface_geodesic.hpp): no conjugate point, and the surface bears
  // on the string all along (on an ellipsoid the normal curvature is always positive).
  if (require_minimum && (!(it.least_robin > 0.0) || !(it.end_robin > 0.0))) return false;
  const bool lifts_off = require_minimum && s.kind == SmoothSurface::Kind::torus && !(it.least_normal_curvature >= 0.0);
  if (lifts_off && lifting_off == nullptr) return false;
  WrapResult& w = lifts_off ? *lifting_off : result;
  w.entry = it.entry;
  w.exit = it.exit;
  w.tangent = it.direction;
  w.surface_length = it.length;
  w.length = (it.entry - o).norm() + it.length + (i - it.exit).norm();
  // The sense of the wrap: the normal of the plane of the entry and exit directions.
  const Vec3 turn = it.direction.cross(it.exit_tangent);
  w.axis = turn.norm() > 1e-12 ? Vec3(turn.normalized()) : Vec3(s.unit_normal(it.entry).cross(it.direction));
  w.arc_angle = it.turning;
  w.shot = {it.entry, it.direction, it.exit, it.exit_tangent, it.length, {it.jacobi[0], it.jacobi[1], it.jacobi[2], it.jacobi[3]},
            extension_step, extension_step > 0.0 ? Vec3(it.entry - extended_entry) : Vec3::Zero(),
            extension_step > 0.0 ? it.length - extended_length : 0.0};
  if (middle != nullptr) *middle = it.middle;
  return !lifts_off;
}

}  // namespace sinew
