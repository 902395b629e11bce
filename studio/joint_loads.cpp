#include "joint_loads.hpp"

#include <algorithm>
#include <cmath>

namespace sinew::studio {

namespace {

constexpr double kNoForce = 1e-3;  // N
constexpr int kHeadSides = 12;

void push_vertex(TubeBatch& b, const Vec3& p, const Vec3& n, const Eigen::Vector4f& c) {
  const float v[kTubeVertexFloats] = {float(p.x()), float(p.y()), float(p.z()), float(n.x()), float(n.y()),
                                      float(n.z()), c.x(),        c.y(),        c.z(),        c.w()};
  b.vertices.insert(b.vertices.end(), v, v + kTubeVertexFloats);
}

// Two unit vectors completing `axis` (unit) to a right-handed frame.
void perpendiculars(const Vec3& axis, Vec3& u, Vec3& v) {
  const Vec3 other = std::abs(axis.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY();
  u = axis.cross(other).normalized();
  v = axis.cross(u);
}

}  // namespace

double arrow_length(double newtons) { return std::min(std::abs(newtons) * kArrowMetresPerNewton, kMaxArrowLength); }

void append_arrow(TubeBatch& batch, const Vec3& point, const Vec3& force, const Eigen::Vector4f& colour) {
  const double magnitude = force.norm();
  if (magnitude < kNoForce) return;
  const Vec3 d = force / magnitude;
  const double length = arrow_length(magnitude);
  const double head = std::min(kArrowHeadLength, 0.5 * length);
  const Vec3 tail = point - length * d, base = point - head * d;
  if (length - head > 1e-6) append_tube(batch, {tail, base}, kArrowRadius, colour, -1);
  // The head: a cone from a ring at `base` to the tip at `point`, closed by a disc.
  Vec3 u, v;
  perpendiculars(d, u, v);
  const double slope = kArrowHeadRadius / head;  // the side's normal tilts towards the tip
  const auto first = static_cast<std::uint32_t>(batch.vertex_count());
  for (int k = 0; k < kHeadSides; ++k) {
    const double a = 2 * M_PI * k / kHeadSides;
    const Vec3 radial = std::cos(a) * u + std::sin(a) * v;
    const Vec3 normal = (radial + slope * d).normalized();
    push_vertex(batch, base + kArrowHeadRadius * radial, normal, colour);
    push_vertex(batch, point, normal, colour);
    push_vertex(batch, base + kArrowHeadRadius * radial, -d, colour);
  }
  push_vertex(batch, base, -d, colour);
  const std::uint32_t centre = first + 3 * kHeadSides;
  for (int k = 0; k < kHeadSides; ++k) {
    const std::uint32_t r = first + 3 * k, r1 = first + 3 * ((k + 1) % kHeadSides);
    // Side (counter-clockwise seen from outside: u, v, d right-handed), then the base disc.
    batch.indices.insert(batch.indices.end(), {r, r1, r + 1});
    batch.indices.insert(batch.indices.end(), {centre, r1 + 2, r + 2});
  }
}

std::vector<Vec3> glenoid_cone_rim(const Glenoid& g, int n) {
  std::vector<Vec3> rim(n);
  for (int k = 0; k < n; ++k) {
    const double t = 2 * M_PI * k / n;
    const double theta = g.half_angle_y * std::sin(t), phi = g.half_angle_z * std::cos(t);
    rim[k] = Vec3(std::cos(theta) * std::cos(phi), std::sin(theta), std::cos(theta) * std::sin(phi));
  }
  return rim;
}

Mat3 world_R_glenoid(const Model& model, const Data& data) {
  const int scapula = model.joints[model.glenoid.joint].parent;
  return data.world_T_body[scapula].rotation * model.glenoid.parent_T_glenoid.rotation;
}

Vec3 glenoid_centre(const Model& model, const Data& data) {
  const int scapula = model.joints[model.glenoid.joint].parent;
  return data.world_T_body[scapula] * model.glenoid.centre;
}

void append_glenoid_cone(TubeBatch& batch, const Model& model, const Data& data, const Eigen::Vector4f& colour) {
  const Mat3 R = world_R_glenoid(model, data);
  const Vec3 apex = glenoid_centre(model, data);
  const std::vector<Vec3> rim = glenoid_cone_rim(model.glenoid, kGlenoidConeRimPoints);
  constexpr double kWire = 0.0006;  // m
  std::vector<Vec3> loop;
  for (const Vec3& r : rim) loop.push_back(apex - kGlenoidConeLength * (R * r));
  loop.push_back(loop.front());
  append_tube(batch, loop, kWire, colour, -1);
  for (int k = 0; k < kGlenoidConeGenerators; ++k)
    append_tube(batch, {apex, loop[k * kGlenoidConeRimPoints / kGlenoidConeGenerators]}, kWire, colour, -1);
  append_tube(batch, {apex, apex - kGlenoidConeLength * (R * Vec3::UnitX())}, kWire, colour, -1);  // the normal
}

int append_joint_loads(const Document& doc, TubeBatch& batch) {
  const auto& s = doc.solve;
  const Model& m = doc.model;
  if (s.status != SolveStatus::optimal || !s.reacted) return 0;
  int arrows = 0;
  if (m.glenoid.enabled && s.glenoid.evaluated) {
    append_glenoid_cone(batch, m, doc.data, kGlenoidConeColour);
    const Vec3 force = world_R_glenoid(m, doc.data) * s.glenoid.force;
    if (force.norm() >= kNoForce) {
      append_arrow(batch, glenoid_centre(m, doc.data), force, s.glenoid.inside ? kInsideConeColour : kOutsideConeColour);
      ++arrows;
    }
  }
  if (s.has_contact)
    for (int k = 0; k < 2; ++k)
      if (s.contact.forces[k].norm() >= kNoForce) {
        append_arrow(batch, s.contact.points[k], s.contact.forces[k], kThoraxContactColour);
        ++arrows;
      }
  const LigamentPull& conoid = s.contact.conoid;
  if (s.has_contact && conoid.insertion_body >= 0 && conoid.tension >= kNoForce) {
    append_tube(batch, {conoid.insertion, conoid.origin}, kLigamentRadius, kConoidColour, -1);
    append_arrow(batch, conoid.insertion + arrow_length(conoid.tension) * conoid.direction,
                 conoid.tension * conoid.direction, kConoidColour);
    ++arrows;
  }
  return arrows;
}

}  // namespace sinew::studio
