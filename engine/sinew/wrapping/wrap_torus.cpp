// Torus kernel (OpenSim's WrapTorus semantics, docs/wrapping.md): the line passes through the
// hole and bears on the inner side of the tube. OpenSim puts a cylinder of the tube's radius
// tangent to the ring where the line passes nearest it, permitted side towards the axis;
// here the path is the geodesic on the torus itself, started from that circle wrap in the
// meridional plane.
#include <algorithm>
#include <cmath>
#include <numbers>

#include "sinew/wrapping/surface_geodesic.hpp"
#include "sinew/wrapping/straight_wrap.hpp"
#include "sinew/wrapping/wrap_kernels.hpp"

namespace sinew {

namespace {

// Does the segment o→i enter the solid torus by more than `depth` (m²: g < −depth, g = (ρ − R)² +
// z² − r²)? Along x = o + t d the solid is where the quartic
//   Q(t) = (|x|² + R² − r²)² − 4R²ρ²
// is negative (the torus's implicit quartic: (ρ − R)² + z² < r² ⟺ |x|² + R² − r² < 2Rρ, both
// sides positive as R > r), so the segment's deepest points are at the roots of the cubic Q'
// in (0, 1). Those are bracketed between the roots of the quadratic Q'' (where Q' is
// monotone) and found by bisection; g is then evaluated there. Exact where sampling the
// segment missed narrow dips (a line grazing the hole of a fat torus).
// `deepest_at`, if given, receives the segment parameter t of the deepest such point (of the
// local minima of g inside and the ends), where the segment cuts furthest into the tube.
bool segment_enters_torus(const Vec3& o, const Vec3& i, double ring, double tube, double depth = 0.0,
                          double* deepest_at = nullptr) {
  const Vec3 d = i - o;
  const double A = d.squaredNorm(), B = 2.0 * o.dot(d), C = o.squaredNorm() + ring * ring - tube * tube;
  const double a = d.x() * d.x() + d.y() * d.y(), b = 2.0 * (o.x() * d.x() + o.y() * d.y());
  const double four_r2 = 4.0 * ring * ring;
  // Q'(t) = 4A² t³ + 6AB t² + (2B² + 4AC − 8R²a) t + 2BC − 4R²b, Q''(t) = 12A² t² + 12AB t + ...
  const double c3 = 4.0 * A * A, c2 = 6.0 * A * B, c1 = 2.0 * B * B + 4.0 * A * C - 2.0 * four_r2 * a,
               c0 = 2.0 * B * C - four_r2 * b;
  auto slope = [&](double t) { return ((c3 * t + c2) * t + c1) * t + c0; };
  auto g = [&](double t) {
    const Vec3 x = o + t * d;
    const double rho = axis_distance(x);
    return (rho - ring) * (rho - ring) + x.z() * x.z() - tube * tube;
  };
  // Where Q' is monotone: [0, 1] cut at the roots of Q'' = 3c3 t² + 2c2 t + c1.
  double cuts[4] = {0.0, 1.0, 1.0, 1.0};
  int n = 1;
  const double qa = 3.0 * c3, qb = 2.0 * c2, qc = c1, disc = qb * qb - 4.0 * qa * qc;
  if (qa > 0.0 && disc > 0.0) {
    const double root = std::sqrt(disc), q = -0.5 * (qb + std::copysign(root, qb));
    double t1 = q / qa, t2 = q != 0.0 ? qc / q : t1;  // stable quadratic roots (Press et al. 2007, §5.6)
    if (t1 > t2) std::swap(t1, t2);
    for (double t : {t1, t2})
      if (t > 0.0 && t < 1.0) cuts[n++] = t;
  }
  cuts[n] = 1.0;
  double least = INFINITY, least_t = 0.0;  // the deepest point found
  for (int k = 0; k < n; ++k) {
    double lo = cuts[k], hi = cuts[k + 1];
    double slo = slope(lo), shi = slope(hi);
    if (!(slo < 0.0 && shi > 0.0)) continue;  // a minimum of Q inside needs Q' from − to +
    for (int it = 0; it < 60 && hi - lo > 1e-15; ++it) {
      const double mid = 0.5 * (lo + hi);
      (slope(mid) < 0.0 ? lo : hi) = mid;
    }
    const double t = 0.5 * (lo + hi), at = g(t);
    if (deepest_at == nullptr && at < -depth) return true;
    if (at < least) {
      least = at;
      least_t = t;
    }
  }
  // The ends themselves (outside for the kernels' callers, but not assumed).
  for (double t : {0.0, 1.0})
    if (const double at = g(t); at < least) {
      least = at;
      least_t = t;
    }
  if (deepest_at != nullptr) *deepest_at = least_t;
  return least < -depth;
}

// A tangent segment touches the tube at its contact end (g = 0 there, to rounding); one that
// cuts the tube by more than this (m², relative to r²) meets another part of the torus.
constexpr double kSecondContactDepth = 1e-9;

// Length (per m of tube radius) of the start of a second contact where a segment just cuts the
// tube: MoBL-ARMS's EDCR through the change from one contact to two has 0.003–0.025 (frames
// 854–857 of the peer benchmark's motion); Newton's method converges from 0.01–0.3.
constexpr double kShortContact = 0.05;

// Azimuth turns (rad) of the further meridional starts, tried in order when the first fails.
constexpr double kStartTurns[] = {0.4, -0.4, 0.8, -0.8, 1.2, -1.2};
constexpr int kExtraStarts = 6;
// Fractions of the azimuth between the ends by which the helical starts' entry and exit
// planes are turned from the ends' own (wrap_torus, last starts), in order.
constexpr double kHelicalFractions[] = {0.0, 0.05, 0.1, 0.15, 0.2, 0.3};

// Two contacts. A line threaded diagonally through a thick ring (from under the tube on one
// side to over it on the other) bears on the inner side of the tube twice, with a straight
// segment across the hole between: O → geodesic A → hole → geodesic B → I. Each geodesic is
// the one-contact path between its neighbours (A from O to B's entry, B from A's exit to I);
// they are solved in turn, each warm-started from its last solution, until neither contact
// moves (block Gauss–Seidel, as the sub-path solver's sweeps; the length is stationary in the
// contacts, so its gradient is still the unit-tension force at the entry and exit).
constexpr int kMaxContactSweeps = 60;
constexpr double kContactTolerance = 1e-13;  // m per m of tube radius: contact movement in a sweep
// Largest extrapolation of B's entry between sweeps, per m of tube radius (a start for the
// next sweep, kept within the surface's chart).
constexpr double kMaxExtrapolation = 0.1;

// The two contacts A (O → geodesic → A's exit) and B (B's entry → geodesic → I) settled from
// starts `a`, `b` by the block Gauss–Seidel sweeps above, then checked: both local minima on
// the inner side, apart, and no segment cutting the tube. Into `out` when they pass.
bool settle_contacts(const SmoothSurface& surface, const Vec3& o, const Vec3& i, WrapResult a, WrapResult b,
                     Vec3 middle_a, Vec3 middle_b, WrapResult& out) {
  const double ring = surface.ring, tube = surface.tube;
  const double depth = kSecondContactDepth * tube * tube;
  bool settled = false;
  // A sweep is a map x → G(x) of B's entry (A reads only it, B only A's exit). Close contacts
  // couple strongly and the sweeps then contract slowly (~0.6 per sweep on EDCR), so after
  // two sweeps in a row B's entry is moved to the fixed point of the secant through them
  // (Irons & Tuck 1969, Int. J. Numer. Meth. Eng. 1:275: vector Aitken Δ² on the last two
  // moves), and sweeping goes on from there. Settled is still a plain sweep that moves
  // neither contact by more than the tolerance.
  Vec3 last_move = Vec3::Zero();
  int plain = 0;  // sweeps in a row since the start or the last extrapolation
  for (int sweep = 0; sweep < kMaxContactSweeps && !settled; ++sweep) {
    WrapResult next_a = a, next_b = b;
    if (!solve_surface_wrap(surface, o, b.entry, a.entry, a.surface_length, next_a, true, &middle_a, &a.shot)) return false;
    if (!solve_surface_wrap(surface, next_a.exit, i, b.entry, b.surface_length, next_b, true, &middle_b, &b.shot)) return false;
    settled = (next_a.exit - a.exit).norm() + (next_b.entry - b.entry).norm() <= kContactTolerance * tube;
    const Vec3 move = next_b.entry - b.entry;
    a = next_a;
    b = next_b;
    if (settled || ++plain < 2) {
      last_move = move;
      continue;
    }
    const Vec3 change = move - last_move;
    const double denominator = change.squaredNorm();
    last_move = move;
    if (!(denominator > 0.0)) continue;
    const Vec3 jump = -(move.dot(change) / denominator) * move;
    if (!(jump.norm() <= kMaxExtrapolation * tube)) continue;
    b.entry = surface.project(b.entry + jump);
    plain = 0;
  }
  if (!settled) return false;
  // Both on the inner side, apart, and no segment cutting the tube (a third contact).
  if (axis_distance(middle_a) >= ring || axis_distance(middle_b) >= ring) return false;
  const double across = (b.entry - a.exit).norm();
  if (!(across > kContactTolerance * tube)) return false;
  if (segment_enters_torus(o, a.entry, ring, tube, depth) || segment_enters_torus(a.exit, b.entry, ring, tube, depth) ||
      segment_enters_torus(b.exit, i, ring, tube, depth))
    return false;
  out = WrapResult{};
  out.entry = a.entry;
  out.tangent = a.tangent;
  out.exit = b.exit;
  out.first_surface_length = a.surface_length;
  out.first_exit = a.exit;
  out.second_entry = b.entry;
  out.second_tangent = b.tangent;
  out.second_surface_length = b.surface_length;
  out.surface_length = a.surface_length + across + b.surface_length;
  out.length = (a.entry - o).norm() + out.surface_length + (i - b.exit).norm();
  out.arc_angle = a.arc_angle + b.arc_angle;
  const Vec3 turn = a.tangent.cross(b.exit.isApprox(i) ? b.tangent : Vec3((i - b.exit).normalized()));
  out.axis = turn.norm() > 1e-12 ? Vec3(turn.normalized()) : a.axis;
  return true;
}

template <class MeridionalWrap>
bool two_contacts(const SmoothSurface& surface, const Vec3& o, const Vec3& i, const MeridionalWrap& meridional_wrap, const WrapResult* warm, WrapResult& out) {
  const double ring = surface.ring, tube = surface.tube;
  // A bears near O's azimuth, B near I's (opposite sides of the hole); from the axis itself,
  // across from the other end.
  const bool o_on_axis = axis_distance(o) <= kCollinearTolerance * ring, i_on_axis = axis_distance(i) <= kCollinearTolerance * ring;
  if (o_on_axis && i_on_axis) return false;
  double at_a = std::atan2(o.y(), o.x()), at_b = std::atan2(i.y(), i.x());
  if (o_on_axis) at_a = at_b + std::numbers::pi;
  if (i_on_axis) at_b = at_a + std::numbers::pi;
  WrapResult a, b;
  Vec3 middle_a, middle_b;
  bool have_a = false, have_b = false;
  if (warm != nullptr && warm->wrapped() && warm->first_surface_length > 0.0) {
    have_a = solve_surface_wrap(surface, o, warm->second_entry, warm->entry, warm->first_surface_length, a, true, &middle_a);
    if (have_a)
      have_b = solve_surface_wrap(surface, a.exit, i, warm->second_entry, warm->second_surface_length, b, true, &middle_b);
  }
  if (!have_a || !have_b) {
    // Cold: A towards a point of the hole on B's side, then B from A's exit.
    const Vec3 hole = 0.5 * (ring - tube) * Vec3(std::cos(at_b), std::sin(at_b), 0.0);
    Vec3 entry;
    double length = 0.0;
    meridional_wrap(o, hole, at_a, entry, length);
    if (!solve_surface_wrap(surface, o, hole, entry, length, a, true, &middle_a)) return false;
    meridional_wrap(a.exit, i, at_b, entry, length);
    if (!solve_surface_wrap(surface, a.exit, i, entry, length, b, true, &middle_b)) return false;
  }
  return settle_contacts(surface, o, i, a, b, middle_a, middle_b, out);
}

// Nodes at which a stationary path is sampled for where the tube stops bearing on it.
constexpr int kBridgeNodes = 32;

// Two contacts bridging a lift-off. Through the hole of a fat torus the inner side is a
// saddle: along the tube's meridian it curves by 1/r towards the string, along the parallel
// by cos θ/ρ away from it (do Carmo 1976, §3-3), so a path through the hole that also turns
// about the axis can be a geodesic on which the normal curvature dips below zero near the
// hole's narrowest circle: there the string lifts off, and the shortest path is two
// contacts on the same side of the hole, one below that circle and one above, joined by a
// straight segment (MoBL-ARMS's wrist extensors through their 0.5 mm hole: a lift-off of
// tens of nm over ~0.7 mm). `stationary` is that geodesic; A is started from its part before
// the lift-off and aimed at the first node after it where the tube bears again, B from that
// node on.
bool bridged_contacts(const SmoothSurface& surface, const Vec3& o, const Vec3& i, const WrapResult& stationary,
                      WrapResult& out) {
  const double h = stationary.surface_length / kBridgeNodes;
  const int per = geodesic_steps(surface, h);
  GeodesicState g{stationary.entry, stationary.tangent};
  int first_negative = -1, last_negative = -1;
  Vec3 after = Vec3::Zero();  // the first node at which the tube bears again after the last lift-off
  double after_length = 0.0;
  for (int k = 0; k <= kBridgeNodes; ++k) {
    if (k > 0) g = shoot_geodesic(surface, g.point, g.tangent, h, per);
    const double normal_curvature = surface.normal_curvature(g.point, g.tangent);
    if (normal_curvature < 0.0) {
      if (first_negative < 0) first_negative = k;
      last_negative = k;
      after = Vec3::Zero();
    } else if (last_negative >= 0 && after.isZero()) {
      after = g.point;
      after_length = k * h;
    }
  }
  if (first_negative <= 0 || after.isZero()) return false;  // no lift-off inside the geodesic
  WrapResult a, b;
  Vec3 middle_a, middle_b;
  if (!solve_surface_wrap(surface, o, after, stationary.entry, first_negative * h, a, true, &middle_a)) return false;
  if (!solve_surface_wrap(surface, a.exit, i, after, stationary.surface_length - after_length, b, true, &middle_b))
    return false;
  return settle_contacts(surface, o, i, a, b, middle_a, middle_b, out);
}

// The angle (rad) a wrapped result turns round the tube, θ = atan2(z, ρ − R) followed along
// its geodesics (and across the hole between two contacts) at kBridgeNodes nodes each. A path
// through the hole turns less than a full turn; a geodesic that winds round the tube again
// is a stationary path of another kind (longer by a turn of the tube), not this line's.
double tube_turn(const SmoothSurface& surface, const WrapResult& w) {
  auto theta = [&](const Vec3& p) { return std::atan2(p.z(), axis_distance(p) - surface.ring); };
  double turned = 0.0, last = theta(w.entry);
  auto follow = [&](const Vec3& start, const Vec3& direction, double length) {
    const double h = length / kBridgeNodes;
    const int per = geodesic_steps(surface, h);
    GeodesicState g{start, direction};
    for (int k = 0; k < kBridgeNodes; ++k) {
      g = shoot_geodesic(surface, g.point, g.tangent, h, per);
      const double next = theta(g.point);
      turned += std::remainder(next - last, 2.0 * std::numbers::pi);
      last = next;
    }
  };
  if (w.first_surface_length > 0.0) {
    follow(w.entry, w.tangent, w.first_surface_length);
    const double next = theta(w.second_entry);
    turned += std::remainder(next - last, 2.0 * std::numbers::pi);
    last = next;
    follow(w.second_entry, w.second_tangent, w.second_surface_length);
  } else {
    follow(w.entry, w.tangent, w.surface_length);
  }
  return std::abs(turned);
}

// Whether a wrapped result winds round the tube (tube_turn a full turn or more). The winding
// is followed (32 further integration nodes) only for results whose turning ∫ κₙ ds is 2π or
// more, which a full turn round the tube's circle takes; the wound minima of the property
// tests (WrapTorusProperties.WoundWarmStartIsNotKept) and of the census all turn that much.
bool winds_round_tube(const SmoothSurface& surface, const WrapResult& w) {
  return w.arc_angle >= 2.0 * std::numbers::pi && tube_turn(surface, w) >= 2.0 * std::numbers::pi;
}

}  // namespace

WrapResult wrap_torus(const Vec3& o, const Vec3& i, double ring, double tube, const Vec3& side, const WrapResult* warm) {
  const SmoothSurface surface = SmoothSurface::torus(ring, tube);
  if (surface.level(o) <= 0.0 || surface.level(i) <= 0.0) return straight_wrap(o, i, WrapStatus::endpoint_inside);
  const bool enters = segment_enters_torus(o, i, ring, tube);
  // Only a line from one side of the ring's plane to the other can pass through the hole;
  // otherwise the torus does not act (beyond_ends if the segment cuts the tube).
  if ((o.z() >= 0.0) == (i.z() >= 0.0)) return straight_wrap(o, i, enters ? WrapStatus::beyond_ends : WrapStatus::straight);
  const Vec3 cross = o + (o.z() / (o.z() - i.z())) * (i - o);  // where the line meets z = 0
  const double rho = axis_distance(cross);
  const bool has_side = side.x() != 0.0 || side.y() != 0.0;
  // The line bears on the tube at the ring's angle where it crosses the plane (its nearest
  // part of the tube). With a side, the torus acts only on the permitted half of the ring
  // (OpenSim's quadrant picks the half whose centre-circle point is used): a line crossing
  // the other half is left straight, beyond_ends if it cuts the tube there.
  double angle = std::atan2(cross.y(), cross.x());
  bool degenerate = false;
  if (rho <= kCollinearTolerance * ring) {  // through the axis: no nearest part
    angle = has_side ? std::atan2(side.y(), side.x()) : 0.0;
    degenerate = !has_side;
  } else if (has_side && cross.x() * side.x() + cross.y() * side.y() < 0.0) {
    return straight_wrap(o, i, enters ? WrapStatus::beyond_ends : WrapStatus::straight);
  }
  // Straight when it passes through the hole clear of the tube; a line crossing the plane
  // beyond the ring is held through the hole (OpenSim's cylinder with its side to the axis).
  if (!enters && rho < ring) return straight_wrap(o, i, WrapStatus::straight);

  // Start: the circle wrap from `from` to `to` in the meridional plane at azimuth `at`
  // (coordinates u along the ring's radius, v = z), round the inner side of the tube (u < R),
  // as OpenSim's cylinder.
  const double sense = o.z() > 0.0 ? 1.0 : -1.0;  // top → inner side → bottom is +v-ccw
  auto meridional_wrap = [&](const Vec3& from, const Vec3& to, double at, Vec3& entry, double& length) {
    const Vec3 e(std::cos(at), std::sin(at), 0.0);
    const double ou = from.dot(e) - ring, ov = from.z(), iu = to.dot(e) - ring, iv = to.z();
    double ro = std::hypot(ou, ov), ri = std::hypot(iu, iv);
    // A point whose projection falls within the tube's circle has no tangent in this plane:
    // start from a circle point instead (a guess only).
    const double r_min = 1.05 * tube;
    const double eou = ro > 0.0 ? ou / ro : 0.0, eov = ro > 0.0 ? ov / ro : sense;
    const double eiu = ri > 0.0 ? iu / ri : 0.0, eiv = ri > 0.0 ? iv / ri : -sense;
    ro = std::max(ro, r_min);
    ri = std::max(ri, r_min);
    const double lo = std::sqrt(ro * ro - tube * tube), li = std::sqrt(ri * ri - tube * tube);
    const double theta_o = std::atan2(eov, eou), theta_i = std::atan2(eiv, eiu);
    double turned = sense * (theta_i - theta_o);
    turned -= 2.0 * std::numbers::pi * std::floor(turned / (2.0 * std::numbers::pi));
    const double arc = std::max(0.05, turned - std::atan2(lo, tube) - std::atan2(li, tube));
    const double entry_angle = theta_o + sense * std::atan2(lo, tube);
    entry = (ring + tube * std::cos(entry_angle)) * e + tube * std::sin(entry_angle) * Vec3::UnitZ();
    length = tube * arc;
  };
  auto meridional_start = [&](double at, Vec3& entry, double& length) { meridional_wrap(o, i, at, entry, length); };
  // A path is kept when it bears on the inner side (the middle of its surface part inside
  // the ring) and neither tangent segment cuts another part of the torus: that would need a
  // second contact, which one geodesic cannot give (reported, not returned as a path).
  const double depth = kSecondContactDepth * tube * tube;
  WrapResult w;
  bool found = false;
  // The first stationary path through the hole that the string would lift off somewhere.
  WrapResult lifting;
  bool have_lifting = false;
  // The first local minimum through the hole one of whose tangent segments cuts the tube
  // further on (`cut_at_exit`: the segment to I): the first or second of two contacts.
  WrapResult cut;
  Vec3 cut_middle;
  bool have_cut = false, cut_at_exit = false;
  auto consider = [&](const Vec3& entry, double length, const GeodesicShot* previous = nullptr) {
    WrapResult r, lifts;
    Vec3 middle;
    if (!solve_surface_wrap(surface, o, i, entry, length, r, true, &middle, previous, have_lifting ? nullptr : &lifts)) {
      if (!have_lifting && lifts.surface_length > 0.0 && axis_distance(middle) < ring) {
        lifting = lifts;
        have_lifting = true;
      }
      return;
    }
    if (axis_distance(middle) >= ring || winds_round_tube(surface, r)) return;
    const bool entry_cuts = segment_enters_torus(o, r.entry, ring, tube, depth);
    const bool exit_cuts = !entry_cuts && segment_enters_torus(r.exit, i, ring, tube, depth);
    if (entry_cuts || exit_cuts) {
      if (!have_cut && entry_cuts != exit_cuts) {
        cut = r;
        cut_middle = middle;
        cut_at_exit = exit_cuts;
        have_cut = true;
      }
      return;
    }
    if (!found || r.length < w.length) {
      w = r;
      found = true;
    }
  };
  // A warm start continues the previous path: with two contacts while that stays valid.
  const bool warm_two = warm != nullptr && warm->wrapped() && warm->first_surface_length > 0.0;
  if (warm_two) found = two_contacts(surface, o, i, meridional_wrap, warm, w);
  if (!found && !warm_two && warm != nullptr && warm->wrapped() && warm->surface_length > 0.0 &&
      std::cos(std::atan2(warm->entry.y(), warm->entry.x()) - angle) > 0.0)
    consider(warm->entry, warm->surface_length, &warm->shot);
  Vec3 entry;
  double length = 0.0;
  if (!found) {
    meridional_start(angle, entry, length);
    consider(entry, length);
  }
  // Newton's method can miss from the meridional start (a line crossing near the tube, ends
  // at other azimuths): meridional starts at the ends' azimuths (on a fat torus a line
  // crossing beyond the ring bears near the azimuth of the end it comes from), then turned
  // about the axis either way.
  for (const Vec3* end : {&o, &i}) {
    if (found || axis_distance(*end) <= kCollinearTolerance * ring) continue;
    const double at = std::atan2(end->y(), end->x());
    meridional_start(at, entry, length);
    consider(entry, length);
    // and halfway from there to the crossing's azimuth
    if (!found) {
      meridional_start(at + 0.5 * std::remainder(angle - at, 2.0 * std::numbers::pi), entry, length);
      consider(entry, length);
    }
  }
  for (int k = 0; k < kExtraStarts && !found; ++k) {
    meridional_start(angle + kStartTurns[k], entry, length);
    consider(entry, length);
  }
  if (!found) found = two_contacts(surface, o, i, meridional_wrap, nullptr, w);
  // A stationary path the string lifts off: two contacts bridging the lift-off.
  if (!found && have_lifting) found = bridged_contacts(surface, o, i, lifting, w);
  // A minimum whose segment cuts the tube beyond it: that segment's end wrapped too, in the
  // meridional plane of the contact's far end, then both settled.
  auto settle_cut = [&] {
    WrapResult other;
    Vec3 other_middle;
    const Vec3& from = cut_at_exit ? cut.exit : o;
    const Vec3& to = cut_at_exit ? i : cut.entry;
    const Vec3& near = cut_at_exit ? cut.exit : cut.entry;
    auto settle_from = [&](const Vec3& start, double start_length) {
      if (!solve_surface_wrap(surface, from, to, start, start_length, other, true, &other_middle)) return false;
      return cut_at_exit ? settle_contacts(surface, o, i, cut, other, cut_middle, other_middle, w)
                         : settle_contacts(surface, o, i, other, cut, other_middle, cut_middle, w);
    };
    meridional_wrap(from, to, std::atan2(near.y(), near.x()), entry, length);
    if (settle_from(entry, length)) return true;
    // Where the segment only just cuts the tube (the path changing from one contact to two)
    // the second contact is short and lies where the segment cuts deepest, far from the
    // meridional wrap's: started there, with a short geodesic.
    double at = 0.0;
    segment_enters_torus(from, to, ring, tube, depth, &at);
    return settle_from(surface.project(from + at * (to - from)), kShortContact * tube);
  };
  if (!found && have_cut) found = settle_cut();
  // Last, the paths that turn about the axis as they pass through the hole of a fat torus
  // (ends at azimuths far apart, DAS4's and MoBL-ARMS's finger extensors): the geodesic then
  // runs along the throat of the hole as a helix, which no meridional start reaches (Newton's
  // method from one follows the meridian and ends at the wrong azimuth). Helical starts: the
  // entry where the circle wrap in the meridional plane a fraction f of the azimuth between
  // the ends turned from O's leaves it, the length that helix's on the throat, ρ = R − r,
  // unrolled: √((r·ψ)² + ((R − r)(1 − 2f)Δφ)²), ψ the angle the circle wraps between the
  // planes turned by f from either end. Tried after every other start has failed, so the
  // paths found before are unchanged; the stationary paths these find that lift off or whose
  // segment cuts the tube start two contacts as above. A path found so that winds round the
  // tube (tube_turn) is dropped and the next start tried.
  if (!found && axis_distance(o) > kCollinearTolerance * ring && axis_distance(i) > kCollinearTolerance * ring) {
    const double at_o = std::atan2(o.y(), o.x()), at_i = std::atan2(i.y(), i.x());
    const double turn = std::remainder(at_i - at_o, 2.0 * std::numbers::pi);
    // The angle round the tube of p's projection on the meridional plane at azimuth `at`, and
    // the tangent length from there to the tube's circle.
    auto in_plane = [&](const Vec3& p, double at) {
      const double u = p.x() * std::cos(at) + p.y() * std::sin(at) - ring, v = p.z();
      return std::pair{std::atan2(v, u), std::sqrt(std::max(u * u + v * v - tube * tube, 0.0))};
    };
    for (double f : kHelicalFractions) {
      const double at_entry = at_o + f * turn, at_exit = at_i - f * turn;
      const auto [theta_o, lo] = in_plane(o, at_entry);
      const auto [theta_i, li] = in_plane(i, at_exit);
      const double entry_angle = theta_o + sense * std::atan2(lo, tube), exit_angle = theta_i - sense * std::atan2(li, tube);
      double wrapped = sense * (exit_angle - entry_angle);
      wrapped -= 2.0 * std::numbers::pi * std::floor(wrapped / (2.0 * std::numbers::pi));
      entry = (ring + tube * std::cos(entry_angle)) * Vec3(std::cos(at_entry), std::sin(at_entry), 0.0) +
              tube * std::sin(entry_angle) * Vec3::UnitZ();
      length = std::hypot(tube * wrapped, (ring - tube) * (1.0 - 2.0 * f) * turn);
      have_lifting = have_cut = false;
      consider(entry, length);
      if (!found && have_lifting) found = bridged_contacts(surface, o, i, lifting, w);
      if (!found && have_cut) found = settle_cut();
      if (found && winds_round_tube(surface, w)) found = false;
      if (found) break;
    }
  }
  if (!found) return straight_wrap(o, i, WrapStatus::not_converged);
  w.status = degenerate ? WrapStatus::degenerate : WrapStatus::wrapped;
  return w;
}

}  // namespace sinew
