#pragma once
// Geodesics on the smooth obstacle surfaces (ellipsoid, torus) and the tangent–geodesic–
// tangent path over them, shared by wrap_ellipsoid.cpp and wrap_torus.cpp.
//
// A surface is the zero set of F (F < 0 inside). A unit-speed curve x(s) on it is a geodesic
// when its acceleration is normal to the surface; differentiating ∇F·x' = 0 once gives
//   x'' = −(x'ᵀ ∇²F x') ∇F / |∇F|²      (geodesic equation of an implicit surface; do Carmo 1976, §4-4)
// Sideways variations of a geodesic are Jacobi fields J·b (b = n × x', n the unit normal):
//   J'' + K J = 0,  K the Gaussian curvature          (Jacobi equation; do Carmo 1976, §5-5)
// integrated with it, so Newton's method gets its Jacobian analytically and the path's
// second variation (whether it is a local minimum) is known. Both are integrated by
// Gragg–Bulirsch–Stoer extrapolation of the modified midpoint rule over a fixed number of
// macro steps (Hairer, Nørsett & Wanner 1993, §II.9): order 10, no step-size control, so the
// end point is a smooth function of the start, direction and length.
#include <algorithm>
#include <cmath>
#include <vector>

#include "sinew/math/spatial.hpp"
#include "sinew/wrapping/wrap_kernels.hpp"

namespace sinew {

// Distance from the z axis. std::hypot's overflow guard costs ~10x a square root, and
// obstacle coordinates (metres, < 1e150) cannot overflow.
inline double axis_distance(const Vec3& x) { return std::sqrt(x.x() * x.x() + x.y() * x.y()); }

struct SmoothSurface {
  enum class Kind { ellipsoid, torus };
  Kind kind = Kind::ellipsoid;
  Vec3 inverse_square = Vec3::Ones();  // 1/m², ellipsoid: 1/a², 1/b², 1/c²
  double ring = 0.0;                   // m, torus: radius of the tube's centre circle (z = 0)
  double tube = 0.0;                   // m, torus: tube radius

  static SmoothSurface ellipsoid(const Vec3& radii);
  static SmoothSurface torus(double ring_radius, double tube_radius);

  // Ellipsoid Σ xᵢ²/aᵢ² − 1; torus (ρ − R)² + z² − r², ρ = √(x² + y²). Both are < 0 inside.
  double level(const Vec3& x) const {
    if (kind == Kind::ellipsoid) return x.cwiseProduct(x).dot(inverse_square) - 1.0;
    const double rho = axis_distance(x);
    return (rho - ring) * (rho - ring) + x.z() * x.z() - tube * tube;
  }
  Vec3 gradient(const Vec3& x) const {
    if (kind == Kind::ellipsoid) return 2.0 * x.cwiseProduct(inverse_square);
    // ∇[(ρ − R)² + z²] = 2(1 − R/ρ)(x, y, 0) + (0, 0, 2z); ρ ≥ R − r > 0 near the surface.
    const double rho = std::max(axis_distance(x), 1e-300);
    const double k = 2.0 * (1.0 - ring / rho);
    return Vec3(k * x.x(), k * x.y(), 2.0 * x.z());
  }
  // ∇²F(x) v.
  Vec3 hessian_times(const Vec3& x, const Vec3& v) const {
    if (kind == Kind::ellipsoid) return 2.0 * v.cwiseProduct(inverse_square);
    // ∂²/∂xᵢ∂xⱼ of (ρ − R)² in the x-y plane: 2(1 − R/ρ)δᵢⱼ + 2R xᵢxⱼ/ρ³.
    const double rho = std::max(axis_distance(x), 1e-300);
    const double radial = 2.0 * ring * (x.x() * v.x() + x.y() * v.y()) / (rho * rho * rho);
    const double k = 2.0 * (1.0 - ring / rho);
    return Vec3(k * v.x() + radial * x.x(), k * v.y() + radial * x.y(), 2.0 * v.z());
  }
  double hessian_form(const Vec3& x, const Vec3& v) const { return v.dot(hessian_times(x, v)); }  // vᵀ ∇²F v
  // 1/m: normal curvature along unit tangent v at surface point x, > 0 where the surface
  // curves away from its outside (a string along v is pressed onto it), < 0 where it lifts off.
  double normal_curvature(const Vec3& x, const Vec3& v) const { return hessian_form(x, v) / gradient(x).norm(); }
  // Gaussian curvature at a surface point x. Ellipsoid: K = ∇Fᵀ adj(∇²F) ∇F / |∇F|⁴
  // (Goldman 2005, CAGD 22:632, Gaussian curvature of an implicit surface) = 1/(a²b²c² |D x|⁴),
  // D = diag(1/aᵢ²). Torus: cos θ/(r(R + r cos θ)) = (ρ − R)/(r² ρ), θ the angle round the
  // tube (do Carmo 1976, §3-3).
  double gaussian_curvature(const Vec3& x) const {
    if (kind == Kind::ellipsoid) {
      const double q = x.cwiseProduct(inverse_square).squaredNorm();
      return inverse_square.prod() / (q * q);
    }
    const double rho = std::max(axis_distance(x), 1e-300);
    return (rho - ring) / (tube * tube * rho);
  }
  Vec3 unit_normal(const Vec3& x) const { return gradient(x).normalized(); }
  // Signed distance-like measure for penetration checks: m, > 0 outside (exact for the torus;
  // for the ellipsoid a first-order estimate F/|∇F| that is exact on the surface).
  double clearance(const Vec3& x) const;
  // Nearest point of the surface along the gradient line through x (a few Newton steps).
  Vec3 project(const Vec3& x) const;
  double max_curvature() const;  // 1/m: bound on the normal curvature anywhere on the surface
  double size() const;           // m: length scale (smallest radius) for steps and tolerances
};

struct GeodesicState {
  Vec3 point = Vec3::Zero();
  Vec3 tangent = Vec3::Zero();  // unit
};

// Macro steps for a geodesic of `length` on the surface (turning at most ~0.5 rad each by
// the curvature bound).
int geodesic_steps(const SmoothSurface& surface, double length);

// The geodesic from `start` with unit tangent `direction` followed for arc length `length`.
GeodesicState shoot_geodesic(const SmoothSurface& surface, const Vec3& start, const Vec3& direction, double length,
                             int steps);

// Appends `count` >= 2 points of the geodesic from `start` (drawing only).
void sample_geodesic(const SmoothSurface& surface, const Vec3& start, const Vec3& direction, double length, int count,
                     std::vector<Vec3>& out);

// The tangent–geodesic–tangent path from O to I over the surface that is a strict local
// minimum of length, by Newton's method from the surface point `entry_guess` (near O's
// horizon) and the geodesic length `length_guess`, which also sets the integration steps
// (at least those the solution's length needs). The result's arc_angle is the geodesic's
// turning ∫ κₙ ds. Unknowns: the entry point (two tangent
// coordinates) and the length; equations: O→entry tangent at the entry, exit→I tangent at
// the exit and along the geodesic's direction there. Returns false (result untouched) if it
// does not converge, the solution is not a forward path (I behind the exit, a non-positive
// length), or it is not a local minimum: the second variation is indefinite (a conjugate
// point, the Jacobi test in surface_geodesic.cpp) or the surface curves away from the path
// somewhere (the string would lift off: negative normal curvature, torus only). With
// `require_minimum` false a stationary path is accepted (one held on a side by a rule).
// `middle`, if given, receives the geodesic's point at the integration node nearest half its
// length (for the side rules). `previous`, if given with a positive length, is the geodesic
// of the result the guess comes from (a warm start): the first Newton step is then taken
// from its first-order extension to the guess (surface_geodesic.cpp) instead of an
// integration, so a warm solve integrates once or twice instead of three times.
// `lifting_off`, if given, receives a solution rejected only because the surface curves away
// from the path somewhere (a stationary path the string would lift off; `middle` is then
// its middle): the start of a path that bridges the lift-off (wrap_torus.cpp).
bool solve_surface_wrap(const SmoothSurface& surface, const Vec3& origin, const Vec3& insertion,
                        const Vec3& entry_guess, double length_guess, WrapResult& result,
                        bool require_minimum = true, Vec3* middle = nullptr,
                        const GeodesicShot* previous = nullptr, WrapResult* lifting_off = nullptr);

}  // namespace sinew
