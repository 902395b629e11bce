#pragma once
// Single-obstacle wrapping kernels (SPEC §2, seed ch. 5). Pure functions of values, in the
// obstacle's frame: centre at the origin, a cylinder's axis along z, its length centred on 0,
// an ellipsoid's semi-axes along x, y, z, a torus's axis along z with its ring in z = 0.
// The line is a frictionless string: the result is the shortest path from origin to
// insertion that does not enter the obstacle (tangent segment, surface geodesic, tangent
// segment), with exact geometry kept for derivatives and sampled only for drawing.
#include <vector>

#include "sinew/math/spatial.hpp"

namespace sinew {

enum class WrapStatus {
  straight,         // no contact: the straight segment does not enter the obstacle
  wrapped,          // tangent-geodesic-tangent path
  degenerate,       // wrapped, but the wrapping plane / sense was not unique: a fixed rule chose it
  beyond_ends,      // cylinder: the segment cuts the cylinder but neither the mantle-only wrap
                    // nor a path over one rim applies (docs/wrapping.md, End rule); left
                    // straight, cutting the end region
  endpoint_inside,  // origin or insertion inside the obstacle: no tangent exists; left straight
  not_converged,    // ellipsoid, torus: no valid geodesic path was found (the solve failed, or
                    // a torus's tangent segment would cut another part of the tube, which needs
                    // a second contact); left straight and reported, never returned half-solved
};

// Ellipsoid, torus: the geodesic a one-contact solve ended with and its Jacobi pair at the
// exit (surface_geodesic.hpp), kept with the result so that the next solve from it predicts
// its end point to first order instead of integrating the guess. Zero length: none.
struct GeodesicShot {
  Vec3 entry = Vec3::Zero(), direction = Vec3::Zero();  // obstacle frame; unit direction
  Vec3 exit = Vec3::Zero(), exit_tangent = Vec3::Zero();
  double length = 0.0;                                  // m
  double jacobi[4] = {0.0, 0.0, 0.0, 0.0};              // J₁, J₁', J₂, J₂' at the exit
  // The solve's first step from the extension (its size in m, 0: none taken) and how far the
  // solution lay from where that step led (entry, obstacle frame; length): the extension's
  // second-order error, which the next solve along a smooth motion subtracts in advance.
  double extension_step = 0.0;
  Vec3 entry_correction = Vec3::Zero();
  double length_correction = 0.0;
};

struct WrapResult {
  WrapStatus status = WrapStatus::straight;
  Vec3 entry = Vec3::Zero();    // m, obstacle frame: first contact T_o (= origin if not wrapped)
  Vec3 exit = Vec3::Zero();     // m, obstacle frame: last contact T_i (= insertion if not wrapped)
  Vec3 axis = Vec3::UnitZ();    // unit, obstacle frame: the surface path turns right-handed
                                // about it from entry to exit (sphere: plane normal; cylinder ±z;
                                // ellipsoid, torus: normal of the entry and exit directions, the
                                // sense only: the geodesic does not turn about a fixed axis)
  double arc_angle = 0.0;       // rad >= 0, turned about `axis` from entry to exit (ellipsoid,
                                // torus: the geodesic's turning ∫ κₙ ds)
  Vec3 tangent = Vec3::Zero();  // unit, obstacle frame: direction of the path at the entry
                                // (ellipsoid, torus: the geodesic's initial direction)
  double surface_length = 0.0;  // m, great-circle arc or helix length (a torus's two contacts:
                                // entry to exit, both geodesics and the segment between them)
  double length = 0.0;          // m, origin to insertion along the path
  // Torus only, a line threaded through the hole from one side of the tube to the other: a
  // second contact. The first geodesic runs `first_surface_length` from the entry to
  // `first_exit`, the path crosses the hole straight to `second_entry` and the second geodesic
  // leaves it along `second_tangent` for `second_surface_length` to the exit. Zero
  // first_surface_length: one contact.
  double first_surface_length = 0.0, second_surface_length = 0.0;  // m
  Vec3 first_exit = Vec3::Zero(), second_entry = Vec3::Zero(), second_tangent = Vec3::Zero();
  GeodesicShot shot;  // ellipsoid, torus with one contact: the warm start's prediction data

  bool wrapped() const { return status == WrapStatus::wrapped || status == WrapStatus::degenerate; }
};

// Origin and insertion collinear with the centre (and the segment through the sphere):
// |O × I| below this fraction of |O||I| counts as collinear (a fixed plane is chosen).
inline constexpr double kCollinearTolerance = 1e-12;

// Sphere of `radius` at the origin (seed eqs. 5.1–5.8, arc angle by atan2).
WrapResult wrap_sphere(const Vec3& origin, const Vec3& insertion, double radius);

// Cylinder of `radius` and `length` along z, centred at the origin (seed eqs. 5.9–5.20), a
// solid with flat ends: where the mantle contact would run past an end, or an end point lies
// beyond a cap within the radius, the path crosses that end's rim (a kink over the edge, with
// the helix on one side of it). `side`: unit vector in the x-y plane, the side of the axis the
// line must pass on, or zero for no preference. The exact rules are in docs/wrapping.md.
WrapResult wrap_cylinder(const Vec3& origin, const Vec3& insertion, double radius, double length,
                         const Vec3& side);

// Ellipsoid with semi-axes `radii` along x, y, z (docs/wrapping.md). The surface path is the
// geodesic between two tangent segments, solved by Newton's method on a shooting problem,
// started from `warm` when it is a wrapped result of the same line (the previous evaluation)
// and otherwise from the planar wrap through the centre. Only a segment that enters the
// ellipsoid wraps. `side`: unit vector, the side of the centre such a segment's path must pass
// on (OpenSim's quadrant), or zero for none.
WrapResult wrap_ellipsoid(const Vec3& origin, const Vec3& insertion, const Vec3& radii, const Vec3& side,
                          const WrapResult* warm = nullptr);

// Torus about z with its tube's centre circle of radius `ring_radius` in z = 0 and tube radius
// `tube_radius` < ring_radius (OpenSim's WrapTorus outer_radius and inner_radius). The line
// passes through the hole and bears on the inner side of the tube (docs/wrapping.md).
// `side`: unit vector in the x-y plane, the half of the ring the line bears on, or zero.
WrapResult wrap_torus(const Vec3& origin, const Vec3& insertion, double ring_radius, double tube_radius,
                      const Vec3& side, const WrapResult* warm = nullptr);

// Appends `count` (>= 2) points of the surface part of a wrapped result, entry to exit,
// obstacle frame. For drawing only; nothing is appended when the result is not wrapped.
// Sphere and cylinder only: the ellipsoid's and torus's geodesics need the surface
// (sample_wrap(PlacedObstacle, ...) in wrap_path.hpp).
void sample_wrap(const WrapResult& result, int count, std::vector<Vec3>& out);

// The surface point a fraction t in [0, 1] along the wrapped result (seed eqs. 5.9, 5.22);
// sphere and cylinder only.
Vec3 wrap_point_at(const WrapResult& result, double t);

}  // namespace sinew
