#include "sinew/wrapping/wrap_kernels.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "sinew/wrapping/straight_wrap.hpp"

namespace sinew {

namespace {

// √(a² + b²) without std::hypot's overflow guard, which costs several times the square root:
// kernel inputs are obstacle-frame coordinates bounded by the model limits (±10 m,
// input_limits.hpp), far from where a² could overflow or underflow to lose b.
double norm2(double a, double b) { return std::sqrt(a * a + b * b); }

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

}  // namespace

WrapResult wrap_sphere(const Vec3& o, const Vec3& i, double r) {
  const double no = o.norm(), ni = i.norm();
  if (no <= r || ni <= r) return straight_wrap(o, i, WrapStatus::endpoint_inside);
  const Vec3 c = o.cross(i);
  const double s = c.norm();
  const double theta = std::atan2(s, o.dot(i));  // angle O–centre–I (atan2, not seed 5.8's asin)
  const double lo = std::sqrt(no * no - r * r);  // seed eq. 5.1
  const double li = std::sqrt(ni * ni - r * r);  // seed eq. 5.2
  // Angle at the centre between O and its tangent point: cos = r/|O| (complement of 5.3/5.4).
  const double phi = theta - std::atan2(lo, r) - std::atan2(li, r);
  // phi > 0 exactly when the segment O–I meets the sphere: the tangents from O and I
  // bound what each can see of it.
  if (phi <= 0.0) return straight_wrap(o, i, WrapStatus::straight);

  WrapResult w;
  const Vec3 eo = o / no, ei = i / ni;
  if (s <= kCollinearTolerance * no * ni) {
    w.status = WrapStatus::degenerate;
    w.axis = fixed_normal(eo);
  } else {
    w.status = WrapStatus::wrapped;
    w.axis = c / s;
  }
  // In the wrapping plane, angles turn about axis n; n × ê points from ê towards I.
  w.entry = (r / no) * (r * eo + lo * w.axis.cross(eo));  // seed eq. 5.6
  w.exit = (r / ni) * (r * ei - li * w.axis.cross(ei));   // seed eq. 5.5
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
  // An end above or below a cap, within the radius: no tangent in the cross-section.
  if (ro <= r || ri <= r) return straight_wrap(o, i, no_wrap);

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
  if (!enters && !wrong_side) return straight_wrap(o, i, no_wrap);

  double theta = sense * std::atan2(cross, dot);  // angle turned from O to I in `sense`
  if (theta < 0.0) theta += 2.0 * std::numbers::pi;
  const double lo = std::sqrt(ro * ro - r * r);  // seed eq. 5.9
  const double li = std::sqrt(ri * ri - r * r);  // seed eq. 5.10
  const double phi = std::max(0.0, theta - std::atan2(lo, r) - std::atan2(li, r));
  const double s_len = lo + r * phi + li;        // unrolled horizontal length
  const double h = i.z() - o.z();
  const double zo = o.z() + h * lo / s_len;              // seed eqs. 5.17, 5.18, 5.20
  const double zi = o.z() + h * (lo + r * phi) / s_len;  // seed eqs. 5.18, 5.19
  // No wrap when the whole contact lies beyond one end (the seed wraps if either tangent
  // point is within the length; the helix between them is tested here).
  if (std::max(zo, zi) <= -half || std::min(zo, zi) >= half) return straight_wrap(o, i, no_wrap);

  WrapResult w;
  w.status = degenerate ? WrapStatus::degenerate : WrapStatus::wrapped;
  w.axis = Vec3(0.0, 0.0, sense);
  const double eox = o.x() / ro, eoy = o.y() / ro, eix = i.x() / ri, eiy = i.y() / ri;
  // Tangent points in the cross-section (seed eqs. 5.13, 5.14); sense × ê = sense·(−ê_y, ê_x).
  w.entry = Vec3((r / ro) * (r * eox - sense * lo * eoy), (r / ro) * (r * eoy + sense * lo * eox), zo);
  w.exit = Vec3((r / ri) * (r * eix + sense * li * eiy), (r / ri) * (r * eiy - sense * li * eix), zi);
  w.arc_angle = phi;
  w.surface_length = norm2(r * phi, zi - zo);  // helix: straight when unrolled
  w.length = norm2(s_len, h);
  return w;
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
