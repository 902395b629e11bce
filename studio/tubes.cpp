#include "tubes.hpp"

#include <algorithm>
#include <cmath>

namespace sinew::studio {

namespace {

constexpr double kMinStep = 1e-6;  // m: shorter path steps are the same point
constexpr double kPi = 3.14159265358979323846;

// Any unit vector perpendicular to unit t.
Vec3 perpendicular(const Vec3& t) {
  const Vec3 other = std::abs(t.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY();
  return t.cross(other).normalized();
}

// Distance between a ray and a segment, and the ray parameter of the closest approach
// (Eberly, "Distance between two line segments", with the ray unbounded forwards).
void ray_segment(const Vec3& o, const Vec3& d, const Vec3& a, const Vec3& b, double& dist, double& s_ray) {
  const Vec3 u = b - a, w = o - a;
  const double uu = u.dot(u), du = d.dot(u), dw = d.dot(w), uw = u.dot(w);
  const double denom = uu - du * du;  // |d| = 1
  double t = denom > 1e-12 ? std::clamp((uw - du * dw) / denom, 0.0, 1.0) : 0.0;  // segment parameter
  double s = std::max(du * t - dw, 0.0);
  // With s clamped to the ray's start, the segment's best point moves too.
  t = uu > 0 ? std::clamp((d * s + w).dot(u) / uu, 0.0, 1.0) : 0.0;
  s = std::max(du * t - dw, 0.0);
  dist = (o + s * d - (a + t * u)).norm();
  s_ray = s;
}

}  // namespace

double tube_radius(double pcsa) {
  return std::clamp(kTubeAreaScale * std::sqrt(std::max(pcsa, 0.0) / kPi), kMinTubeRadius, kMaxTubeRadius);
}

void append_tube(TubeBatch& batch, const std::vector<Vec3>& path, double radius, const Eigen::Vector4f& colour, int line) {
  thread_local std::vector<Vec3> pts;
  pts.clear();
  for (const Vec3& p : path)
    if (pts.empty() || (p - pts.back()).norm() > kMinStep) pts.push_back(p);
  if (pts.size() < 2) return;
  const std::size_t n = pts.size();
  const auto first = std::uint32_t(batch.vertex_count());
  Vec3 normal;
  for (std::size_t i = 0; i < n; ++i) {
    // The ring's plane is perpendicular to the mean of the adjacent steps' directions.
    const Vec3 in = i > 0 ? (pts[i] - pts[i - 1]).normalized() : Vec3::Zero();
    const Vec3 out = i + 1 < n ? (pts[i + 1] - pts[i]).normalized() : Vec3::Zero();
    Vec3 t = in + out;
    t = t.norm() > 1e-9 ? t.normalized() : (out.norm() > 0 ? out : in);
    if (i == 0) {
      normal = perpendicular(t);
    } else {  // parallel transport: the previous normal with its component along t removed
      normal -= t * t.dot(normal);
      normal = normal.norm() > 1e-9 ? normal.normalized() : perpendicular(t);
    }
    const Vec3 binormal = t.cross(normal);
    // At a bend the ring is the cross-section of both neighbours' cylinders: stretch it along
    // the bend by 1 / cos(half the turn), so the tube keeps its radius through the corner.
    const double cos_half = (in.norm() > 0 && out.norm() > 0) ? std::max(t.dot(out), 0.2) : 1.0;
    const Vec3 bend = (out - in).norm() > 1e-9 ? (out - in).normalized() : Vec3::Zero();
    for (int k = 0; k < kTubeSides; ++k) {
      const double th = 2 * kPi * k / kTubeSides;
      const Vec3 radial = std::cos(th) * normal + std::sin(th) * binormal;
      const Vec3 stretched = radial + (1 / cos_half - 1) * bend * bend.dot(radial);
      const Vec3 p = pts[i] + radius * stretched;
      batch.vertices.insert(batch.vertices.end(), {float(p.x()), float(p.y()), float(p.z()), float(radial.x()),
                                                   float(radial.y()), float(radial.z()), colour.x(), colour.y(),
                                                   colour.z(), colour.w()});
    }
  }
  for (std::size_t i = 0; i + 1 < n; ++i) {
    for (int k = 0; k < kTubeSides; ++k) {
      const std::uint32_t a = first + std::uint32_t(i * kTubeSides + k);
      const std::uint32_t b = first + std::uint32_t(i * kTubeSides + (k + 1) % kTubeSides);
      const std::uint32_t c = a + kTubeSides, d = b + kTubeSides;
      batch.indices.insert(batch.indices.end(), {a, b, c, b, d, c});
    }
    batch.segments.push_back({pts[i].cast<float>(), pts[i + 1].cast<float>(), float(radius), line});
  }
}

TubeHit pick_tube(const std::vector<TubeSegment>& segments, const Vec3& origin, const Vec3& direction, double min_radius) {
  TubeHit best;
  const Vec3 d = direction.normalized();
  for (const TubeSegment& s : segments) {
    double dist = 0, along = 0;
    ray_segment(origin, d, s.a.cast<double>(), s.b.cast<double>(), dist, along);
    const double r = std::max(double(s.radius), min_radius);
    if (dist > r) continue;
    const double entry = std::max(along - std::sqrt(r * r - dist * dist), 0.0);  // near the surface
    if (entry < best.distance) best = {s.line, entry};
  }
  return best;
}

}  // namespace sinew::studio
