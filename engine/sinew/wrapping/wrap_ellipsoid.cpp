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
#include "sinew/wrapping/wrap_kernels.hpp"

namespace sinew {

namespace {

WrapResult straight(const Vec3& o, const Vec3& i, WrapStatus status) {
  WrapResult w;
  w.status = status;
  w.entry = o;
  w.exit = i;
  w.length = (i - o).norm();
  return w;
}

// A planar circle wrap in y: circle of `radius` about `centre` in the plane spanned by the
// line's direction `along` and the unit `toward` (⟂ along), the path bulging towards
// `toward`. Gives the entry point and an estimate of the geodesic's length in x.
struct StartPath {
  Vec3 entry = Vec3::Zero();  // x
  double length = 0.0;        // m, x
  bool valid = false;
};

StartPath planar_start(const Vec3& radii, const Vec3& oy, const Vec3& iy, const Vec3& centre, double radius,
                       const Vec3& along, const Vec3& toward) {
  StartPath s;
  const Vec3 po = oy - centre, pi = iy - centre;
  const double ao = std::atan2(po.dot(toward), po.dot(along)), ai = std::atan2(pi.dot(toward), pi.dot(along));
  const double ro = std::hypot(po.dot(along), po.dot(toward)), ri = std::hypot(pi.dot(along), pi.dot(toward));
  if (!(ro > radius && ri > radius)) return s;
  // Tangent points: the angle at the centre between a point and its tangent point has
  // cos = radius/distance; the path turns clockwise (towards `toward` = +90°) from O to I.
  const double tp = ao - std::acos(radius / ro), tq = ai + std::acos(radius / ri);
  double arc = tp - tq;
  arc -= 2.0 * std::numbers::pi * std::floor(arc / (2.0 * std::numbers::pi));
  auto point = [&](double a) { return Vec3(radii.cwiseProduct(centre + radius * (std::cos(a) * along + std::sin(a) * toward))); };
  s.entry = point(tp);
  constexpr int kSegments = 8;  // a starting estimate only
  Vec3 prev = s.entry;
  for (int k = 1; k <= kSegments; ++k) {
    const Vec3 p = point(tp - arc * k / kSegments);
    s.length += (p - prev).norm();
    prev = p;
  }
  s.valid = true;
  return s;
}

// Cold starting planes about the line; the shortest converged path is kept.
constexpr int kColdStarts = 8;

// Which side of the ellipsoid the contact lies on: the middle of entry and exit.
double side_of(const WrapResult& w, const Vec3& side) { return (w.entry + w.exit).dot(side); }

}  // namespace

WrapResult wrap_ellipsoid(const Vec3& o, const Vec3& i, const Vec3& radii, const Vec3& side, const WrapResult* warm) {
  const SmoothSurface surface = SmoothSurface::ellipsoid(radii);
  if (surface.level(o) <= 0.0 || surface.level(i) <= 0.0) return straight(o, i, WrapStatus::endpoint_inside);
  const Vec3 oy = o.cwiseQuotient(radii), iy = i.cwiseQuotient(radii);
  const Vec3 d = iy - oy;
  const double dd = d.squaredNorm();
  if (!(dd > 0.0)) return straight(o, i, WrapStatus::straight);
  const Vec3 along = d / std::sqrt(dd);
  // Closest point of the segment to the centre in y: the segment enters iff it is inside.
  const double t = std::clamp(-oy.dot(d) / dd, 0.0, 1.0);
  const Vec3 c = oy + t * d;
  const bool enters = c.squaredNorm() < 1.0;
  Vec3 near = c - c.dot(along) * along;  // the side the straight line passes the centre on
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
  // With a side, a line passing the centre on the other side must wrap round the permitted
  // one (as the cylinder's rule); without, only a line entering the ellipsoid wraps.
  const bool wrong_side = has_side && toward.dot(side_y) < 0.0;
  if (!enters && !wrong_side) return straight(o, i, WrapStatus::straight);

  auto allowed = [&](const WrapResult& w) { return !has_side || side_of(w, side) >= 0.0; };
  WrapResult best;
  bool found = false;
  auto consider = [&](const Vec3& entry, double length) {
    WrapResult w;
    if (!solve_surface_wrap(surface, o, i, entry, length, w) || !allowed(w)) return;
    if (!found || w.length < best.length) {
      best = w;
      found = true;
    }
  };
  // The warm start continues the previous path (continuity along a motion); it is used alone
  // when it converges on the permitted side, else the cold starts are tried.
  if (warm != nullptr && warm->wrapped() && warm->surface_length > 0.0) consider(warm->entry, warm->surface_length);
  if (!found) {
    // Cold starts in y: planes through the line at eight angles about it, from the plane
    // through the centre round the near side (the sphere's path; the far side when the line
    // is on the wrong side) round to the far side. A long ellipsoid can have its shortest
    // path well away from the plane through the centre (round its waist).
    const Vec3 sideways = along.cross(toward);
    const Vec3 first = wrong_side ? Vec3(-toward) : toward;
    for (int k = 0; k < kColdStarts; ++k) {
      const double gamma = 2.0 * std::numbers::pi * k / kColdStarts;
      const Vec3 dir = std::cos(gamma) * first + std::sin(gamma) * sideways;
      const Vec3 normal = along.cross(dir);
      const double offset = oy.dot(normal);  // the plane's distance from the centre
      if (offset * offset >= 1.0 - 1e-6) continue;
      const StartPath st = planar_start(radii, oy, iy, offset * normal, std::sqrt(1.0 - offset * offset), along, dir);
      if (st.valid) consider(st.entry, st.length);
    }
  }
  if (!found) return straight(o, i, WrapStatus::not_converged);
  best.status = degenerate ? WrapStatus::degenerate : WrapStatus::wrapped;
  return best;
}

}  // namespace sinew
