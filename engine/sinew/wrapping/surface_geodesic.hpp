#pragma once
// Geodesics on the smooth obstacle surfaces (ellipsoid, torus) and the tangent–geodesic–
// tangent path over them, shared by wrap_ellipsoid.cpp and wrap_torus.cpp.
//
// A surface is the zero set of F (F < 0 inside). A unit-speed curve x(s) on it is a geodesic
// when its acceleration is normal to the surface; differentiating ∇F·x' = 0 once gives
//   x'' = −(x'ᵀ ∇²F x') ∇F / |∇F|²      (geodesic equation of an implicit surface; do Carmo 1976, §4-4)
// which is integrated by Gragg–Bulirsch–Stoer extrapolation of the modified midpoint rule
// over a fixed number of macro steps (Hairer, Nørsett & Wanner 1993, §II.9): order 10, no
// step-size control, so the end point is a smooth function of the start, direction and
// length (what Newton's method and finite differences of the path need).
#include <vector>

#include "sinew/math/spatial.hpp"
#include "sinew/wrapping/wrap_kernels.hpp"

namespace sinew {

struct SmoothSurface {
  enum class Kind { ellipsoid, torus };
  Kind kind = Kind::ellipsoid;
  Vec3 inverse_square = Vec3::Ones();  // 1/m², ellipsoid: 1/a², 1/b², 1/c²
  double ring = 0.0;                   // m, torus: radius of the tube's centre circle (z = 0)
  double tube = 0.0;                   // m, torus: tube radius

  static SmoothSurface ellipsoid(const Vec3& radii);
  static SmoothSurface torus(double ring_radius, double tube_radius);

  // Ellipsoid Σ xᵢ²/aᵢ² − 1; torus (ρ − R)² + z² − r², ρ = √(x² + y²). Both are < 0 inside.
  double level(const Vec3& x) const;
  Vec3 gradient(const Vec3& x) const;
  double hessian_form(const Vec3& x, const Vec3& v) const;  // vᵀ ∇²F(x) v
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

// Macro steps for a geodesic of `length` on the surface (turning at most ~0.35 rad each).
int geodesic_steps(const SmoothSurface& surface, double length);

// The geodesic from `start` with unit tangent `direction` followed for arc length `length`.
GeodesicState shoot_geodesic(const SmoothSurface& surface, const Vec3& start, const Vec3& direction, double length,
                             int steps);

// Appends `count` >= 2 points of the geodesic from `start` (drawing only).
void sample_geodesic(const SmoothSurface& surface, const Vec3& start, const Vec3& direction, double length, int count,
                     std::vector<Vec3>& out);

// The shortest tangent–geodesic–tangent path from O to I over the surface, by Newton's method
// from the surface point `entry_guess` (near O's horizon) and the geodesic length
// `length_guess`. Unknowns: the entry point (two tangent coordinates) and the length;
// equations: O→entry tangent at the entry, exit→I tangent at the exit and along the
// geodesic's direction there. Returns false (result untouched) if it does not converge or
// the solution is not a forward path (I behind the exit, or a non-positive length).
bool solve_surface_wrap(const SmoothSurface& surface, const Vec3& origin, const Vec3& insertion,
                        const Vec3& entry_guess, double length_guess, WrapResult& result);

}  // namespace sinew
