// Ellipsoid kernel: tangent segment, surface geodesic, tangent segment (docs/wrapping.md).
//
// In normalised coordinates y = x ./ radii the ellipsoid is the unit sphere; tangency and
// planes are preserved by that linear map (lengths are not), so planar circle wraps in y give
// exact tangent points from O and I in x and serve as starting paths for Newton's method on
// the geodesic (surface_geodesic.hpp). Several starting planes are solved and the shortest
// solution on the permitted side is kept.
#include <algorithm>
#include <cmath>
#include <numbers>

#include "sinew/wrapping/surface_geodesic.hpp"
#include "sinew/wrapping/straight_wrap.hpp"
#include "sinew/wrapping/wrap_kernels.hpp"

namespace sinew {

namespace {

// A planar path: the section of the ellipsoid by a plane through O and I, which in y is a
// circle of `radius` about `centre` in the plane spanned by the line's direction `along`
// and the unit `toward` (⟂ along), wrapped on the side of `toward`. Its tangent points are
// exact in x (tangency survives the linear map); its length is integrated in x.
struct PlanarPath {
  Vec3 entry = Vec3::Zero(), exit = Vec3::Zero();  // x
  double surface_length = 0.0;                     // m, x
  double length = INFINITY;                        // m, x: O to I
};

PlanarPath planar_path(const Vec3& radii, const Vec3& o, const Vec3& i, const Vec3& oy, const Vec3& iy,
                       const Vec3& along, const Vec3& toward) {
  PlanarPath path;
  const Vec3 normal = along.cross(toward);
  const double offset = oy.dot(normal);  // the plane's distance from the centre
  if (offset * offset >= 1.0) return path;
  const double radius = std::sqrt(1.0 - offset * offset);
  const Vec3 centre = offset * normal;
  const Vec3 po = oy - centre, pi = iy - centre;
  const double ao = std::atan2(po.dot(toward), po.dot(along)), ai = std::atan2(pi.dot(toward), pi.dot(along));
  const double ro = std::hypot(po.dot(along), po.dot(toward)), ri = std::hypot(pi.dot(along), pi.dot(toward));
  if (!(ro > radius && ri > radius)) return path;
  // The angle at the centre between a point and its tangent point has cos = radius/distance;
  // the path turns clockwise (from `toward` = +90° towards 0) from O to I.
  const double tp = ao - std::acos(radius / ro), tq = ai + std::acos(radius / ri);
  double arc = tp - tq;
  arc -= 2.0 * std::numbers::pi * std::floor(arc / (2.0 * std::numbers::pi));
  const Vec3 u = radius * radii.cwiseProduct(along), v = radius * radii.cwiseProduct(toward);
  const Vec3 c = radii.cwiseProduct(centre);
  path.entry = c + std::cos(tp) * u + std::sin(tp) * v;
  path.exit = c + std::cos(tp - arc) * u + std::sin(tp - arc) * v;
  // Arc length in x by composite Simpson's rule over kArcIntervals (a starting estimate
  // and a bound to compare with; the cosines by rotation).
  constexpr int kArcIntervals = 8;
  const double h = arc / kArcIntervals, ch = std::cos(h), sh = std::sin(h);
  double ca = std::cos(tp), sa = std::sin(tp), sum = 0.0;
  for (int k = 0; k <= kArcIntervals; ++k) {
    const double speed = (-sa * u + ca * v).norm();
    sum += (k == 0 || k == kArcIntervals ? 1.0 : (k % 2 ? 4.0 : 2.0)) * speed;
    const double c2 = ca * ch + sa * sh;  // angle − h
    sa = sa * ch - ca * sh;
    ca = c2;
  }
  path.surface_length = sum * h / 3.0;
  path.length = (path.entry - o).norm() + path.surface_length + (i - path.exit).norm();
  return path;
}

// Planes through the line swept round it for the cold start (each wrapping its own side):
// the local minima of the planar length, refined by a parabola, start Newton's method.
// A long ellipsoid has several (round its waist either way, over an end); the sweep also
// contains the plane through the centre (the sphere's path) and OpenSim's midpoint plane
// family, so the geodesic found is never longer than the best of those planar paths.
constexpr int kSweepPlanes = 16;
constexpr int kMaxCandidates = 4;


}  // namespace

WrapResult wrap_ellipsoid(const Vec3& o, const Vec3& i, const Vec3& radii, const Vec3& side, const WrapResult* warm) {
  const SmoothSurface surface = SmoothSurface::ellipsoid(radii);
  if (surface.level(o) <= 0.0 || surface.level(i) <= 0.0) return straight_wrap(o, i, WrapStatus::endpoint_inside);
  const Vec3 oy = o.cwiseQuotient(radii), iy = i.cwiseQuotient(radii);
  const Vec3 d = iy - oy;
  const double dd = d.squaredNorm();
  if (!(dd > 0.0)) return straight_wrap(o, i, WrapStatus::straight);
  const Vec3 along = d / std::sqrt(dd);
  // Closest point of the segment to the centre in y: the segment enters iff it is inside.
  const double t = std::clamp(-oy.dot(d) / dd, 0.0, 1.0);
  const Vec3 c = oy + t * d;
  const bool enters = c.squaredNorm() < 1.0;
  Vec3 near = c - c.dot(along) * along;  // the side the straight line passes the centre on
  const Vec3 line_closest = near;          // y: the line's point closest to the centre
  const bool has_side = side.squaredNorm() > 0.0;
  const Vec3 side_y = side.cwiseQuotient(radii);  // the side as a direction in y
  bool degenerate = false;
  if (near.norm() <= kCollinearTolerance * std::max(oy.norm(), iy.norm())) {
    // Through the centre: no natural side. The permitted side decides, or a fixed rule (the
    // plane containing the obstacle's z axis, as the sphere) chooses.
    Vec3 rule = has_side ? Vec3(side_y - side_y.dot(along) * along) : Vec3::Zero();
    degenerate = rule.norm() <= 1e-9 * side_y.norm();  // no side, or a side along the line
    if (degenerate) rule = along.cross(Vec3::UnitZ()).cross(along);
    if (rule.norm() < 0.5) rule = along.cross(Vec3::UnitX()).cross(along);  // the line along z
    near = rule;
  }
  const Vec3 toward = near.normalized();
  // Only a segment entering the ellipsoid wraps, side or none (OpenSim's WrapEllipsoid returns
  // noWrap unless the segment meets it, WrapEllipsoid::wrapLine); the side then chooses the
  // way round, so a segment entering on the other side goes round the permitted one.
  if (!enters) return straight_wrap(o, i, WrapStatus::straight);
  const bool wrong_side = has_side && toward.dot(side_y) < 0.0;
  // A path passes on the s side when the middle of its surface part lies on the s side of
  // the straight line (in y, across the line: s's component square to it). The same test as
  // the line's own side above, so a line on the permitted side keeps its natural path.
  const Vec3 side_across = side_y - side_y.dot(along) * along;

  WrapResult best, fallback, far;
  bool found = false, fallback_found = false, far_found = false;
  auto consider = [&](const Vec3& entry, double length, const GeodesicShot* previous = nullptr) {
    WrapResult w;
    Vec3 middle;
    // A line on the wrong side is held round the permitted side by the rule: that path is
    // stationary but need not be a minimum (it would slide off sideways without the rule).
    if (!solve_surface_wrap(surface, o, i, entry, length, w, !wrong_side, &middle, previous)) return;
    const Vec3 offset = middle.cwiseQuotient(radii) - line_closest;
    if (has_side && offset.dot(side_across) < 0.0) {
      // On the other side. A line on the permitted side keeps its own path even when the
      // path's middle falls just across (the side nearly along the line): kept as a fallback.
      if (!wrong_side && (!fallback_found || w.length < fallback.length)) {
        fallback = w;
        fallback_found = true;
      }
      // A line on the wrong side goes round the far side, past the centre from the line, as
      // the cylinder's turns the other way (wrap_kernels.cpp): its path's middle lies beyond
      // the centre, opposite the line's own side. With the side nearly square to that (along
      // the line's sideways direction) the geodesic's sideways drift can put the middle on
      // the other side of the line by the test above, though the path goes round the far
      // side: kept, the shortest, for when no path meets that test.
      if (wrong_side && offset.dot(toward) < 0.0 && (!far_found || w.length < far.length)) {
        far = w;
        far_found = true;
      }
      return;
    }
    if (!found || w.length < best.length) {
      best = w;
      found = true;
    }
  };
  // The warm start continues the previous path (continuity along a motion: a string resting
  // in a local minimum stays in it); it is used alone while it converges to a local minimum
  // on the permitted side, else the cold starts are tried.
  if (warm != nullptr && warm->wrapped() && warm->surface_length > 0.0) consider(warm->entry, warm->surface_length, &warm->shot);
  // A warm start round the far side continues along a smooth motion (the previous posture's
  // path, found by the cold search below when nothing met the side test), i.e. when Newton's
  // method started from its extension (surface_geodesic.cpp, kExtensionLimit). From a distant
  // posture the warm start can lead to any stationary path, one winding round the ellipsoid
  // too, where the cold search finds the shortest.
  if (!found && far_found && far.shot.extension_step > 0.0) {
    best = far;
    found = true;
  }
  if (!found) {
    // Cold: the planes through the line at kSweepPlanes angles about it, from the plane
    // through the centre on the near side (the far side when the line is on the wrong side).
    const Vec3 sideways = along.cross(toward);
    const Vec3 first = wrong_side ? Vec3(-toward) : toward;
    auto toward_at = [&](double gamma) { return Vec3(std::cos(gamma) * first + std::sin(gamma) * sideways); };
    double lengths[kSweepPlanes];
    for (int k = 0; k < kSweepPlanes; ++k) {
      const PlanarPath p = planar_path(radii, o, i, oy, iy, along, toward_at(2.0 * std::numbers::pi * k / kSweepPlanes));
      lengths[k] = p.length;
    }
    PlanarPath candidates[kMaxCandidates];
    int count = 0;
    for (int k = 0; k < kSweepPlanes; ++k) {
      const double before = lengths[(k + kSweepPlanes - 1) % kSweepPlanes], at = lengths[k],
                   after = lengths[(k + 1) % kSweepPlanes];
      if (!std::isfinite(at) || at > before || at >= after) continue;  // a local minimum (first of ties)
      double shift = 0.0;  // parabola through the three, in grid steps
      const double curvature = before - 2.0 * at + after;
      if (std::isfinite(curvature) && curvature > 0.0) shift = std::clamp(0.5 * (before - after) / curvature, -0.5, 0.5);
      PlanarPath p = planar_path(radii, o, i, oy, iy, along, toward_at(2.0 * std::numbers::pi * (k + shift) / kSweepPlanes));
      if (!(p.length <= at))
        p = planar_path(radii, o, i, oy, iy, along, toward_at(2.0 * std::numbers::pi * k / kSweepPlanes));
      // Keep the kMaxCandidates shortest, in order.
      int at_slot = std::min(count, kMaxCandidates - 1);
      if (count == kMaxCandidates && p.length >= candidates[at_slot].length) continue;
      while (at_slot > 0 && candidates[at_slot - 1].length > p.length) {
        candidates[at_slot] = candidates[at_slot - 1];
        --at_slot;
      }
      candidates[at_slot] = p;
      count = std::min(count + 1, kMaxCandidates);
    }
    for (int k = 0; k < count; ++k) consider(candidates[k].entry, candidates[k].surface_length);
    // None converged on the permitted side (a line held on its wrong side: the planar
    // minima lie on the natural side): every plane of the sweep, from the plane through the
    // centre on the permitted side round.
    for (int k = 0; k < kSweepPlanes && !found; ++k) {
      if (!std::isfinite(lengths[k])) continue;
      const PlanarPath p = planar_path(radii, o, i, oy, iy, along, toward_at(2.0 * std::numbers::pi * k / kSweepPlanes));
      consider(p.entry, p.surface_length);
    }
  }
  if (!found && far_found) {
    best = far;
    found = true;
  }
  if (!found && fallback_found) {
    best = fallback;
    found = true;
  }
  if (!found) return straight_wrap(o, i, WrapStatus::not_converged);
  best.status = degenerate ? WrapStatus::degenerate : WrapStatus::wrapped;
  return best;
}

}  // namespace sinew
