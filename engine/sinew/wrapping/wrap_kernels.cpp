#include "sinew/wrapping/wrap_kernels.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "sinew/wrapping/straight_wrap.hpp"

namespace sinew {

namespace {

// √(a² + b²) without std::hypot's overflow guard, which costs several times the square root:
// kernel inputs are obstacle-frame coordinates bounded by the model limits (±10 m,
// input_limits.hpp), far from where a² could overflow or underflow to lose b.
double norm2(double a, double b) { return std::sqrt(a * a + b * b); }

// Newton on the rim point stops when a step moves it less than this angle (rad): below the
// rounding of the contact (~1e-16 m) at radii of metres, and far below kTangentTolerance.
constexpr double kRimAngleTolerance = 1e-14;
// The string's pull on a rim point may leave the edge's normal cone by this much (unit
// tension) and still count as pressing: rounding where the path joins the mantle-only wrap
// (zero pull into the cap) or lifts off.
constexpr double kRimPressTolerance = 1e-9;
// First step of the downhill search for the rim point, as a fraction of its range; the steps
// double (at most ~12 slope evaluations to cross the range), so the nearest minimum is found.
constexpr double kRimFirstStep = 1.0 / 4096.0;

// A fixed plane for O, I and the centre in a line: the one containing the obstacle's z axis
// (normal Ô × ẑ), or, when O lies on the z axis, the one containing the x axis.
Vec3 fixed_normal(const Vec3& unit_o) {
  Vec3 n = unit_o.cross(Vec3::UnitZ());
  if (n.squaredNorm() < 0.5) n = unit_o.cross(Vec3::UnitX());  // |Ô × ẑ| < 0.7: use x
  return n.normalized();
}

// Does the segment o→i pass through the interior of the finite cylinder?
bool segment_enters_cylinder(const Vec3& o, const Vec3& i, double r, double half) {
  const Vec3 d = i - o;
  const double a = d.x() * d.x() + d.y() * d.y();
  const double b = o.x() * d.x() + o.y() * d.y();
  const double c = o.x() * o.x() + o.y() * o.y() - r * r;
  const double disc = b * b - a * c;
  if (a <= 0.0 || disc <= 0.0) return false;
  const double root = std::sqrt(disc);
  double lo = std::max(0.0, (-b - root) / a);
  double hi = std::min(1.0, (-b + root) / a);
  if (d.z() != 0.0) {  // the z slab |z| < half
    double t1 = (-half - o.z()) / d.z(), t2 = (half - o.z()) / d.z();
    if (t1 > t2) std::swap(t1, t2);
    lo = std::max(lo, t1);
    hi = std::min(hi, t2);
  } else if (std::abs(o.z()) >= half) {
    return false;
  }
  return lo < hi;
}


// A path that crosses the rim of one end (the circle of radius r at height e·half) at a point
// P: each free side of P is either straight or, when P is hidden behind the mantle from that
// side's endpoint X, the tangent from X and a helix up to P (straight when unrolled, as in the
// mantle-only wrap). Travelling O → P → I with the path's sense, both sides are functions of
// one angle δ: turned from O's azimuth to P's on O's side, from P's to I's on I's side.
struct RimSide {
  double rho = 0.0;        // m, distance of X from the axis
  double rise = 0.0;       // m, height change along this side (sign irrelevant here)
  double beta = 0.0;       // rad, acos(r/ρ): X sees the arc |δ| <= beta of the circle
  double tangent = 0.0;    // m, √(ρ² − r²), tangent length from X in the cross-section
  bool can_wrap = false;   // X outside the radius on the near side of the rim's plane
};

struct RimPiece {
  double d = 0.0, d1 = 0.0, d2 = 0.0;  // length of the side and its first two δ-derivatives
  double phi = 0.0;                    // rad, helix turned (0: straight)
  bool helix = false;
};

RimPiece rim_piece(const RimSide& s, double r, double delta) {
  RimPiece p;
  if (s.can_wrap && delta > s.beta) {  // hidden: tangent, helix, unrolled as one straight line
    p.helix = true;
    p.phi = delta - s.beta;
    const double run = s.tangent + r * p.phi;
    p.d = norm2(run, s.rise);
    p.d1 = r * run / p.d;
    p.d2 = r * r * s.rise * s.rise / (p.d * p.d * p.d);
    return p;
  }
  // Straight: |X − P|² = ρ² + r² − 2ρr cos δ + rise² (law of cosines in the cross-section).
  p.d = std::sqrt(std::max(0.0, s.rho * s.rho + r * r - 2.0 * s.rho * r * std::cos(delta) + s.rise * s.rise));
  if (p.d > 0.0) {
    p.d1 = s.rho * r * std::sin(delta) / p.d;
    p.d2 = (s.rho * r * std::cos(delta) - p.d1 * p.d1) / p.d;
  }
  return p;
}

// A path O → P → I over the rim at height e·half (e = ±1), with δ on O's side as the unknown.
struct RimPath {
  Vec3 o, i;
  double r = 0.0, half = 0.0, e = 1.0, sense = 1.0;
  RimSide so, si;
  double az_o = 0.0;   // rad, O's azimuth
  double theta = 0.0;  // rad, [0, 2π): from O's azimuth to I's in `sense`
  double slope(double u, double* curvature) const {  // df/dδ and d²f/dδ², f = D_O(δ) + D_I(θ − δ)
    const RimPiece a = rim_piece(so, r, u), b = rim_piece(si, r, theta - u);
    if (curvature) *curvature = a.d2 + b.d2;
    return a.d1 - b.d1;
  }
};

// One side of a rim point P at δ = u: P, the path's unit direction at P (travelling O → I),
// and the contact at the side's far end (the end's tangent point if the side is a helix, else
// P); `inside` false if that tangent point lies beyond the other end.
struct RimEnd {
  Vec3 p, direction, contact;
  bool inside = true;
};

RimEnd rim_end(const RimPath& q, bool o_side, double u) {
  const RimSide& side = o_side ? q.so : q.si;
  const RimPiece piece = rim_piece(side, q.r, o_side ? u : q.theta - u);
  const double r = q.r, sense = q.sense, rim_z = q.e * q.half;
  const double az = q.az_o + sense * u, c = std::cos(az), s = std::sin(az);
  RimEnd end;
  end.p = Vec3(r * c, r * s, rim_z);
  const Vec3& x = o_side ? q.o : q.i;
  if (!piece.helix) {
    end.direction = (o_side ? Vec3(end.p - x) : Vec3(x - end.p)) / piece.d;
    end.contact = end.p;
    return end;
  }
  const Vec3 along(-sense * s, sense * c, 0.0);  // horizontal direction of travel at P
  end.direction = ((side.tangent + r * piece.phi) * along + side.rise * Vec3::UnitZ()) / piece.d;
  // The tangent point (seed eqs. 5.13, 5.14) at the height where the unrolled line meets it.
  const double t = side.tangent, ex = x.x() / side.rho, ey = x.y() / side.rho, turn = o_side ? sense : -sense;
  const double z = o_side ? x.z() + side.rise * t / (t + r * piece.phi) : rim_z + side.rise * r * piece.phi / (r * piece.phi + t);
  end.contact = Vec3((r / side.rho) * (r * ex - turn * t * ey), (r / side.rho) * (r * ey + turn * t * ex), z);
  end.inside = std::abs(z) <= q.half;
  return end;
}

// Is the pull a − b of a string arriving along a and leaving along b at the rim point p in
// the edge's normal cone (spanned by the cap's and the mantle's normals),
// i.e. does the string press on the edge? Returns 0 if so, 1 if the cap would have to pull
// the string towards the body (negative along the cap's normal), 2 if the mantle would.
int rim_pull(const Vec3& a, const Vec3& b, double e, const Vec3& p) {
  const Vec3 pull = a - b;
  if (pull.x() * p.x() + pull.y() * p.y() < -kRimPressTolerance * p.head<2>().norm()) return 2;
  return e * pull.z() < -kRimPressTolerance ? 1 : 0;
}

// The path with P at δ = u if it is a contact (rim_pull 0, no helix past the other end; the
// mantle on both sides would be the mantle-only wrap's case). Returns rim_pull's answer, or 1.
int rim_contact(const RimPath& q, double u, WrapResult& w) {
  const RimPiece po = rim_piece(q.so, q.r, u), pi = rim_piece(q.si, q.r, q.theta - u);
  if (po.helix && pi.helix) return 1;
  const RimEnd from = rim_end(q, true, u), to = rim_end(q, false, u);
  const int pull = rim_pull(from.direction, to.direction, q.e, from.p);
  if (pull != 0) return pull;
  if (!from.inside || !to.inside) return 1;
  w.axis = Vec3(0.0, 0.0, q.sense);
  w.entry = from.contact;
  w.exit = to.contact;
  w.arc_angle = po.phi + pi.phi;
  w.surface_length = norm2(q.r * w.arc_angle, w.exit.z() - w.entry.z());
  w.length = po.d + pi.d;
  return 0;
}

// The shortest path O → P → I over the rim at height e·half (e = ±1) turning about z in
// `sense`, P on the rim where the length is stationary: d/dδ of the two sides cancel, which is
// the edge condition of a geodesic crossing an edge (the incoming and outgoing directions
// have equal components along the rim's tangent, i.e. the path unfolds to a straight line
// across the edge: Sharir & Schorr 1986, Mitchell, Mount & Papadimitriou 1987, for shortest
// paths on polyhedral surfaces). False where no such contact exists (rim_contact).
bool over_rim_turning(const Vec3& o, const Vec3& i, double r, double half, double e, double sense, double guess,
                      WrapResult& w) {
  RimPath q;
  q.o = o;
  q.i = i;
  q.r = r;
  q.half = half;
  q.e = e;
  q.sense = sense;
  const double rim_z = e * half;
  q.so.rho = norm2(o.x(), o.y());
  q.si.rho = norm2(i.x(), i.y());
  q.so.rise = rim_z - o.z();
  q.si.rise = i.z() - rim_z;
  // On the near side of the rim's plane an end is outside the radius (else inside or beyond
  // the other cap) and may see P only round the mantle; beyond the plane it sees every P.
  q.so.can_wrap = e * o.z() < half;
  q.si.can_wrap = e * i.z() < half;
  if ((q.so.can_wrap && q.so.rho <= r) || (q.si.can_wrap && q.si.rho <= r)) return false;
  if (!q.so.can_wrap && !q.si.can_wrap) return false;
  for (RimSide* side : {&q.so, &q.si}) {
    if (!side->can_wrap) continue;
    side->tangent = std::sqrt(side->rho * side->rho - r * r);  // seed eqs. 5.9, 5.10
    side->beta = std::atan2(side->tangent, r);
  }
  constexpr double kTurn = 2.0 * std::numbers::pi;
  q.az_o = std::atan2(o.y(), o.x());
  q.theta = sense * (std::atan2(i.y(), i.x()) - q.az_o);
  q.theta -= kTurn * std::floor(q.theta / kTurn);
  // δ ranges where neither side's length jumps (to a side hidden the other way round).
  double lo = -std::numeric_limits<double>::infinity(), hi = std::numeric_limits<double>::infinity();
  if (q.so.can_wrap) {
    lo = -q.so.beta;
    hi = kTurn - q.so.beta;
  }
  if (q.si.can_wrap) {
    lo = std::max(lo, q.theta - kTurn + q.si.beta);
    hi = std::min(hi, q.theta + q.si.beta);
  }
  // f(δ) can have more than one minimum (P reached over the cap, or round the mantle, on
  // either side of the line). The one kept is the minimum `guess` descends into (the first
  // sign change of the slope downhill, in steps doubling from kRimFirstStep of the range),
  // refined by Newton's method safeguarded by bisection: from the point where the mantle-only
  // contact meets the rim, so that the path continues the mantle-only one where it ends.
  double u = std::clamp(std::isnan(guess) ? q.theta : guess, lo, hi);
  const double g0 = q.slope(u, nullptr);
  if (g0 == 0.0) return rim_contact(q, u, w) == 0;
  double step = (g0 < 0.0 ? 1.0 : -1.0) * (hi - lo) * kRimFirstStep;
  double a = u, b = u;
  for (;; step *= 2.0) {  // bracket [a, b] with slope(a) < 0 <= slope(b), steps doubling
    const double next = std::clamp(u + step, lo, hi);
    if (next == u) return false;  // the minimum is at the end of the range: none inside it
    const double g = q.slope(next, nullptr);
    if ((g0 < 0.0) == (g < 0.0)) {
      u = next;
      continue;
    }
    a = std::min(u, next);
    b = std::max(u, next);
    break;
  }
  u = 0.5 * (a + b);
  for (int it = 0; it < 100; ++it) {
    double curvature = 0.0;
    const double g = q.slope(u, &curvature);
    if (g == 0.0) break;
    (g < 0.0 ? a : b) = u;
    double next = u - g / curvature;
    if (!(curvature > 0.0) || !(next > a && next < b)) next = 0.5 * (a + b);
    const bool done = std::abs(next - u) <= kRimAngleTolerance || b - a <= kRimAngleTolerance;
    u = next;
    if (done) break;
  }
  const WrapStatus status = w.status;
  const bool found = rim_contact(q, u, w) == 0;
  w.status = status;
  return found;
}

// The path over the rim turning `sense` about z, or, if `either_way` (a side chose the sense)
// and none exists that way, turning the other way: past an end the side rule holds while a path
// round the permitted side exists. Where that path's minimum reaches the end of its range (its
// side towards I or O leaves the circle tangentially, the other way round) it is also the
// other way's path with no helix on that side, so the length is continuous where it changes.
bool over_rim(const Vec3& o, const Vec3& i, double r, double half, double e, double sense, double guess,
              bool either_way, WrapResult& w) {
  if (over_rim_turning(o, i, r, half, e, sense, guess, w)) return true;
  return either_way && over_rim_turning(o, i, r, half, e, -sense, -guess, w);
}

}  // namespace

WrapResult wrap_sphere(const Vec3& o, const Vec3& i, double r) {
  // Squared distances: |O| and |I| themselves are not needed (fewer square roots on the
  // path every pass of a multi-obstacle solve takes).
  const double no2 = o.squaredNorm(), ni2 = i.squaredNorm(), r2 = r * r;
  if (no2 <= r2 || ni2 <= r2) return straight_wrap(o, i, WrapStatus::endpoint_inside);
  const Vec3 c = o.cross(i);
  const double s = c.norm();
  const double lo = std::sqrt(no2 - r2);  // seed eq. 5.1
  const double li = std::sqrt(ni2 - r2);  // seed eq. 5.2
  // φ = θ − β_o − β_i: θ the angle O–centre–I (atan2, not seed 5.8's asin), β the angle at the
  // centre between O (I) and its tangent point, cos β = r/|O| (complement of 5.3/5.4). One atan2
  // of e^{iθ}·e^{−iβ_o}·e^{−iβ_i}, from (O·I + i|O×I|)(r − i·lo)(r − i·li) unnormalised, instead
  // of three: θ ∈ [0, π] and β ∈ (0, π/2) keep φ inside atan2's range (−π, π].
  const double d = o.dot(i);
  const double a = d * r + s * lo, b = s * r - d * lo;  // (d + i s)(r − i lo)
  const double phi = std::atan2(b * r - a * li, a * r + b * li);
  // phi > 0 exactly when the segment O–I meets the sphere: the tangents from O and I
  // bound what each can see of it.
  if (phi <= 0.0) return straight_wrap(o, i, WrapStatus::straight);

  WrapResult w;
  if (s * s <= kCollinearTolerance * kCollinearTolerance * no2 * ni2) {
    w.status = WrapStatus::degenerate;
    w.axis = fixed_normal(o.normalized());
  } else {
    w.status = WrapStatus::wrapped;
    w.axis = c / s;
  }
  // In the wrapping plane, angles turn about axis n; n × ê points from ê towards I.
  // Seed eqs. 5.6, 5.5 with ê = O/|O|: (r/|O|)(r ê + lo n × ê) = (r/|O|²)(r O + lo n × O).
  w.entry = (r / no2) * (r * o + lo * w.axis.cross(o));
  w.exit = (r / ni2) * (r * i - li * w.axis.cross(i));
  w.arc_angle = phi;
  w.surface_length = r * phi;
  w.length = lo + w.surface_length + li;
  return w;
}

WrapResult wrap_cylinder(const Vec3& o, const Vec3& i, double r, double length, const Vec3& side) {
  const double half = 0.5 * length;
  const double ro = norm2(o.x(), o.y()), ri = norm2(i.x(), i.y());
  const bool o_inside = ro < r && std::abs(o.z()) < half;
  const bool i_inside = ri < r && std::abs(i.z()) < half;
  if (o_inside || i_inside) return straight_wrap(o, i, WrapStatus::endpoint_inside);
  const bool enters = segment_enters_cylinder(o, i, r, half);
  const WrapStatus no_wrap = enters ? WrapStatus::beyond_ends : WrapStatus::straight;

  const double cross = o.x() * i.y() - o.y() * i.x();
  const double dot = o.x() * i.x() + o.y() * i.y();
  const double natural = cross >= 0.0 ? 1.0 : -1.0;  // sense the straight line turns about z
  // With a side s the line must pass the axis on s: travelling along d = I−O, it then turns
  // about z with the sign of (s × d)·ẑ (seed Fig. 5.10, as a direction instead of a sign).
  const double dx = i.x() - o.x(), dy = i.y() - o.y();
  const double side_cross = side.x() * dy - side.y() * dx;
  const bool has_side = side.x() != 0.0 || side.y() != 0.0;
  double sense = natural;
  bool degenerate = false;
  if (has_side) {
    if (std::abs(side_cross) <= kCollinearTolerance * norm2(dx, dy)) degenerate = true;
    else sense = side_cross > 0.0 ? 1.0 : -1.0;
  } else if (std::abs(cross) <= kCollinearTolerance * ro * ri && dot < 0.0) {
    degenerate = true;  // through the axis: both ways are equally short; +z sense chosen
  }
  const bool wrong_side = sense != natural;
  if (!enters && !wrong_side) return straight_wrap(o, i, WrapStatus::straight);
  WrapResult w;  // the path found so far (`found`), or the mantle-only wrap partly past an end
  w.status = degenerate ? WrapStatus::degenerate : WrapStatus::wrapped;
  bool found = false, past_top = false, past_bottom = false, partly_past = false;
  double lo = 0.0, phi = 0.0, s_len = 0.0;
  const double h = i.z() - o.z();
  if (ro > r && ri > r) {  // the mantle-only wrap (an end within the radius has no tangent)
    lo = std::sqrt(ro * ro - r * r);  // seed eq. 5.9
    const double li = std::sqrt(ri * ri - r * r);  // seed eq. 5.10
    // φ = θ − β_o − β_i, θ ∈ [0, 2π) the angle turned from O to I in `sense`, β as for the
    // sphere: one atan2 of (dot + i·sense·cross)(r − i·lo)(r − i·li), as there. That gives φ
    // modulo 2π; φ > θ − π, so where θ > π (sense·cross < 0) φ is positive.
    const double sc = sense * cross;
    const double a = dot * r + sc * lo, b = sc * r - dot * lo;
    phi = std::atan2(b * r - a * li, a * r + b * li);
    if (sc < 0.0 && phi <= 0.0) phi += 2.0 * std::numbers::pi;
    phi = std::max(0.0, phi);
    s_len = lo + r * phi + li;  // unrolled horizontal length
    const double zo = o.z() + h * lo / s_len;              // seed eqs. 5.17, 5.18, 5.20
    const double zi = o.z() + h * (lo + r * phi) / s_len;  // seed eqs. 5.18, 5.19
    past_top = std::max(zo, zi) > half;
    past_bottom = std::min(zo, zi) < -half;
    // A line on the wrong side whose whole contact lies beyond one end passes that end: the
    // side rule does not reach past the ends.
    if (!enters && (std::min(zo, zi) >= half || std::max(zo, zi) <= -half)) return straight_wrap(o, i, WrapStatus::straight);
    // The mantle-only wrap; with a contact partly past an end it is kept only if no path over
    // the rim is found (its helix continued past the end, as before; docs/wrapping.md, End rule).
    partly_past = (past_top || past_bottom) && !(std::min(zo, zi) >= half || std::max(zo, zi) <= -half);
    found = !past_top && !past_bottom;
    if (found || partly_past) {
      w.axis = Vec3(0.0, 0.0, sense);
      const double eox = o.x() / ro, eoy = o.y() / ro, eix = i.x() / ri, eiy = i.y() / ri;
      // Tangent points in the cross-section (seed eqs. 5.13, 5.14); sense × ê = sense·(−ê_y, ê_x).
      w.entry = Vec3((r / ro) * (r * eox - sense * lo * eoy), (r / ro) * (r * eoy + sense * lo * eox), zo);
      w.exit = Vec3((r / ri) * (r * eix + sense * li * eiy), (r / ri) * (r * eiy - sense * li * eix), zi);
      w.arc_angle = phi;
      w.surface_length = norm2(r * phi, zi - zo);  // helix: straight when unrolled
      w.length = norm2(s_len, h);
    }
  } else if (!enters) {
    return straight_wrap(o, i, WrapStatus::straight);  // the side rule needs a tangent
  }
  // Over a rim: at an end the mantle contact runs past, or whose cap an end point lies beyond
  // within the radius (no tangent). The search for P starts where the mantle-only contact
  // meets the rim (the unrolled line clipped at the rim's height), or below that end point.
  for (const double e : {1.0, -1.0}) {
    const bool past = e > 0.0 ? past_top : past_bottom;
    const bool no_tangent = (ro <= r && e * o.z() >= half) || (ri <= r && e * i.z() >= half);
    if (!past && !no_tangent) continue;
    double guess = ro <= r ? 0.0 : std::numeric_limits<double>::quiet_NaN();  // NaN: I's azimuth
    if (ro > r && ri > r) {
      const double at = h != 0.0 ? s_len * (e * half - o.z()) / h : lo;
      guess = std::atan2(lo, r) + std::clamp((at - lo) / r, 0.0, phi);
    }
    WrapResult c;
    c.status = w.status;
    if (over_rim(o, i, r, half, e, sense, guess, has_side && enters, c) && (!found || c.length < w.length)) {
      w = c;
      found = true;
    }
  }
  return found || partly_past ? w : straight_wrap(o, i, no_wrap);
}

Vec3 wrap_point_at(const WrapResult& w, double t) {
  // Rotate the entry's component normal to the axis, move linearly along the axis: a great
  // circle for the sphere (axis component 0), a helix for the cylinder (seed eq. 5.22).
  const double a0 = w.entry.dot(w.axis), a1 = w.exit.dot(w.axis);
  const Vec3 e = w.entry - a0 * w.axis;
  const double angle = t * w.arc_angle;
  return std::cos(angle) * e + std::sin(angle) * w.axis.cross(e) + (a0 + t * (a1 - a0)) * w.axis;
}

void sample_wrap(const WrapResult& w, int count, std::vector<Vec3>& out) {
  if (!w.wrapped()) return;
  count = std::max(count, 2);
  for (int k = 0; k < count; ++k) out.push_back(wrap_point_at(w, static_cast<double>(k) / (count - 1)));
}

}  // namespace sinew
