#include "scene.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>

#include "joint_loads.hpp"
#include "sinew/io/ascii.hpp"

namespace sinew::studio {

namespace {

// Radii of the generated bone shapes, m: about the size of the real shafts, so the
// picture reads as an arm without claiming anatomical surfaces.
constexpr double kShaftRadius = 0.011;
constexpr double kJointRadius = 0.016;
constexpr double kHumeralHeadRadius = 0.024;
constexpr double kScapulaEdgeRadius = 0.006;
constexpr double kLineRadius = 0.0025;
constexpr double kFrameAxisLength = 0.04;
constexpr double kFrameAxisRadius = 0.0016;
// Frames of joints whose centres sit closer than this to the previous one are still drawn;
// shapes shorter than this are skipped (a capsule of zero length has no direction).
constexpr double kMinSegment = 1e-6;

Eigen::Matrix4f to_matrix(const Mat3& r, const Vec3& t, const Vec3& scale) {
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.block<3, 3>(0, 0) = r * scale.asDiagonal();
  m.block<3, 1>(0, 3) = t;
  return m.cast<float>();
}

void sphere(Scene& s, const Vec3& c, double r, const Eigen::Vector4f& colour) {
  s.solids.push_back({Shape::sphere, to_matrix(Mat3::Identity(), c, Vec3::Constant(r)), colour});
}

// A cylinder from a to b.
void rod(Scene& s, const Vec3& a, const Vec3& b, double r, const Eigen::Vector4f& colour) {
  const Vec3 d = b - a;
  const double len = d.norm();
  if (len < kMinSegment) return;
  const Mat3 rot = Eigen::Quaterniond::FromTwoVectors(Vec3::UnitZ(), d / len).toRotationMatrix();
  s.solids.push_back({Shape::cylinder, to_matrix(rot, a, Vec3(r, r, len)), colour});
}

void capsule(Scene& s, const Vec3& a, const Vec3& b, double r, const Eigen::Vector4f& colour) {
  rod(s, a, b, r, colour);
  sphere(s, a, r, colour);
  sphere(s, b, r, colour);
}

Eigen::Matrix4f to_matrix(const Transform& t) {
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.block<3, 3>(0, 0) = t.rotation;
  m.block<3, 1>(0, 3) = t.translation;
  return m.cast<float>();
}

// A simple hand in the hand frame (origin at the wrist): a flat palm and five fingers, sized
// for an adult hand (palm about 9 cm long and 8 cm wide). Not anatomy: it shows where the
// hand is and which way the palm faces.
void add_hand(const Document& doc, const BoneMeshSet* bones, Scene& s) {
  const Model& m = doc.model;
  const int hand = m.body_index("hand");
  if (hand < 0) return;
  const Transform& w = doc.data.world_T_body[hand];
  const Vec3 com = m.bodies[hand].centre_of_mass;
  if (com.norm() < 1e-3) return;  // no direction to lay the hand along
  const Vec3 along = com.normalized();
  const Vec3 normal0 = bones ? bones->palm_normal : Vec3::UnitX(), side0 = bones ? bones->thumb_side : -Vec3::UnitZ();
  const Vec3 normal = (normal0 - along * along.dot(normal0)).normalized();
  const Vec3 side = normal.cross(along).dot(side0) >= 0 ? normal.cross(along) : along.cross(normal);
  const auto world = [&](double l, double a, double n) { return Vec3(w * (l * along + a * side + n * normal)); };
  Mat3 palm_axes;
  palm_axes.col(0) = w.rotation * side;
  palm_axes.col(1) = w.rotation * along;
  palm_axes.col(2) = w.rotation * normal;
  // The palm from just short of the wrist (the carpus) to the knuckles, 8.5 cm on.
  s.solids.push_back({Shape::sphere, to_matrix(palm_axes, world(0.04, 0, 0), Vec3(0.04, 0.048, 0.014)), kBoneColour});
  const double finger_at[4] = {0.028, 0.009, -0.01, -0.028}, finger_length[4] = {0.07, 0.078, 0.073, 0.058};
  for (int f = 0; f < 4; ++f)
    capsule(s, world(0.08, finger_at[f], 0), world(0.08 + finger_length[f], finger_at[f] * 1.1, 0.012), 0.0075, kBoneColour);
  capsule(s, world(0.012, 0.028, 0.005), world(0.042, 0.053, 0.02), 0.01, kBoneColour);  // the thumb's metacarpal
  capsule(s, world(0.042, 0.053, 0.02), world(0.077, 0.068, 0.03), 0.0085, kBoneColour);
}

void add_bones(const Document& doc, const BoneMeshSet* bones, Scene& s) {
  const Model& m = doc.model;
  const Data& d = doc.data;
  const auto has_mesh = [&](int body) { return bones && bones->has(body); };
  for (int b = 0; b < int(m.bodies.size()); ++b) {
    if (!has_mesh(b)) continue;
    if (b == m.scapulothoracic.thorax.body && !doc.settings.show_thorax) continue;
    if (b == 0 && !doc.settings.show_thorax) continue;
    s.bones.push_back({bones->body_mesh[b], to_matrix(d.world_T_body[b]), kBoneColour});
  }
  const auto origin = [&](int body) { return Vec3(d.world_T_body[body].translation); };
  // Each body without a mesh: a shaft from its own origin (its proximal joint centre) to every
  // child joint.
  for (const Joint& j : m.joints) {
    if (j.parent < 0 || j.child < 0 || j.parent == 0 || has_mesh(j.parent)) continue;  // thorax: its surface
    const Vec3 a = origin(j.parent), b = d.world_T_body[j.parent] * j.parent_T_reference.translation;
    capsule(s, a, b, kShaftRadius, kBoneColour);
  }
  for (const Joint& j : m.joints)
    if (j.type != JointType::weld && !(has_mesh(j.parent) && has_mesh(j.child)) && j.child >= 0)
      sphere(s, d.world_T_reference[&j - &m.joints[0]].translation, kJointRadius, kBoneColour);

  // The scapula as the triangle of AC, the two medial-border guide points and the glenoid.
  const auto& st = m.scapulothoracic;
  if (st.enabled && st.scapula >= 0 && !has_mesh(st.scapula)) {
    const Transform& w = d.world_T_body[st.scapula];
    const Vec3 ts = w * st.guide_points[0], ai = w * st.guide_points[1], ac = origin(st.scapula);
    capsule(s, ac, ts, kScapulaEdgeRadius, kBoneColour);
    capsule(s, ts, ai, kScapulaEdgeRadius, kBoneColour);
    capsule(s, ai, ac, kScapulaEdgeRadius, kBoneColour);
    if (st.humerus >= 0) capsule(s, ai, origin(st.humerus), kScapulaEdgeRadius, kBoneColour);
  }
  if (st.enabled && st.humerus >= 0 && !has_mesh(st.humerus))
    sphere(s, origin(st.humerus), kHumeralHeadRadius, kBoneColour);

  // Forearm: the ulna's shaft runs along the pronation axis (radial head to distal ulna);
  // the radius from its head to the wrist.
  const int ulna = m.body_index("ulna"), radius = m.body_index("radius"), hand = m.body_index("hand");
  if (ulna >= 0 && radius >= 0 && hand >= 0 && m.bodies[radius].joint >= 0) {
    const Joint& ur = m.joints[m.bodies[radius].joint];
    const Vec3 head = origin(radius), wrist = origin(hand);
    if (ur.coordinate_count == 1 && !has_mesh(ulna)) {
      const Vec3 axis = d.coordinate_motion[ur.first_coordinate].angular.normalized();
      const Vec3 distal_ulna = head + axis * axis.dot(wrist - head);
      capsule(s, origin(ulna), distal_ulna, kShaftRadius, kBoneColour);
    }
    if (!has_mesh(radius)) capsule(s, head, wrist, kShaftRadius, kBoneColour);
  }
  if (hand >= 0 && !has_mesh(hand)) add_hand(doc, bones, s);

  if (st.enabled && doc.settings.show_thorax && !has_mesh(st.thorax.body)) {
    const Transform& w = d.world_T_body[st.thorax.body];
    s.solids.push_back({Shape::sphere, to_matrix(w.rotation, w * st.thorax.centre, st.thorax.radii),
                        kThoraxColour});
  }
}

void add_frames(const Document& doc, Scene& s) {
  const Eigen::Vector4f colours[3] = {{0.9f, 0.15f, 0.15f, 1}, {0.15f, 0.8f, 0.2f, 1}, {0.2f, 0.35f, 0.95f, 1}};
  for (const Transform& f : doc.data.world_T_reference)
    for (int k = 0; k < 3; ++k)
      rod(s, f.translation, f.translation + kFrameAxisLength * f.rotation.col(k), kFrameAxisRadius, colours[k]);
}

void add_obstacles(const Document& doc, Scene& s) {
  const Model& m = doc.model;
  for (std::size_t i = 0; i < m.obstacles.size(); ++i) {
    if (!doc.settings.show_obstacles || !doc.settings.obstacle_visible[i] || i >= doc.data.world_T_obstacle.size()) continue;
    const Obstacle& o = m.obstacles[i];
    const Transform& w = doc.data.world_T_obstacle[i];
    if (o.shape == ObstacleShape::sphere) {
      s.wire_solids.push_back({Shape::sphere, to_matrix(w.rotation, w.translation, Vec3::Constant(o.radius)), kObstacleColour});
    } else {
      const Vec3 half = w.rotation.col(2) * (o.length / 2);
      s.wire_solids.push_back({Shape::cylinder, to_matrix(w.rotation, w.translation - half, Vec3(o.radius, o.radius, o.length)),
                               kObstacleColour});
    }
  }
}

void add_lines(const Document& doc, const SceneOptions& o, Scene& s) {
  const Model& m = doc.model;
  const int nl = int(m.lines.size());
  s.line_values = Eigen::VectorXd::Zero(nl);
  const bool per_coordinate = o.colouring != LineColouring::activation && o.coordinate >= 0 &&
                              o.coordinate < int(m.coordinates.size());
  if (o.colouring == LineColouring::activation) {
    if (o.shown.from_result) {
      s.values_known = o.shown.values != nullptr;
      if (s.values_known) s.line_values = Eigen::Map<const Eigen::VectorXd>(o.shown.values, nl);
    } else {
      s.values_known = doc.solve.status == SolveStatus::optimal && doc.solve.activation.size() == nl;
      if (s.values_known) s.line_values = doc.solve.activation;
    }
    s.value_scale = 1;
  } else if (per_coordinate) {
    const Eigen::MatrixXd& all = o.colouring == LineColouring::moment_arm ? doc.data.moment_arms : doc.data.max_torques;
    s.values_known = all.rows() == Eigen::Index(m.coordinates.size()) && all.cols() == nl;
    if (s.values_known) s.line_values = all.row(o.coordinate).transpose();
    double largest = 0;
    for (int i = 0; i < nl; ++i)
      if (doc.settings.line_visible[i]) largest = std::max(largest, std::abs(s.line_values[i]));
    s.value_scale = std::max(largest, o.colouring == LineColouring::moment_arm ? 1e-3 : 1e-2);
  }
  std::vector<Vec3> pts;
  for (int i = 0; i < nl; ++i) {
    if (!doc.settings.line_visible[i]) continue;
    // Without values there is nothing to show: grey, not the colour of zero.
    Eigen::Vector4f c = kUnsolvedLineColour;
    if (s.values_known)
      c = o.colouring == LineColouring::activation ? activation_colour(s.line_values[i]) : signed_colour(s.line_values[i] / s.value_scale);
    const int muscle = m.lines[i].muscle;
    double radius = tube_radius(muscle >= 0 ? m.muscles[muscle].pcsa * m.lines[i].pcsa_fraction : 0.0);
    if (i == o.selected_line) c = kSelectedLineColour, radius = std::max(1.5 * radius, kMinTubeRadius * 3);
    line_path(m, doc.data, i, pts);
    append_tube(s.tubes, pts, radius, c, i);
  }
}

}  // namespace

Eigen::Vector4f activation_colour(double a) {
  // Blue at 0 to red at 1 (SPEC §5) through cyan, green and orange, so that moderate
  // activations differ from each other and from zero at a glance; the straight blue–red
  // blend went through dark purples that the dark background swallowed.
  static const Eigen::Vector3f stops[] = {
      {0.20f, 0.35f, 1.00f}, {0.10f, 0.80f, 0.95f}, {0.45f, 0.90f, 0.25f}, {1.00f, 0.62f, 0.10f}, {0.95f, 0.15f, 0.10f}};
  constexpr int kIntervals = 4;
  const float t = static_cast<float>(std::clamp(a, 0.0, 1.0)) * kIntervals;
  const int k = std::min(static_cast<int>(t), kIntervals - 1);
  const Eigen::Vector3f c = stops[k] + (t - k) * (stops[k + 1] - stops[k]);
  return {c.x(), c.y(), c.z(), 1.0f};
}

Eigen::Vector4f signed_colour(double v) {
  const Eigen::Vector3f zero(0.78f, 0.78f, 0.76f), negative(0.20f, 0.40f, 1.00f), positive(0.95f, 0.25f, 0.12f);
  const float t = static_cast<float>(std::clamp(v, -1.0, 1.0));
  const Eigen::Vector3f c = t < 0 ? zero + (-t) * (negative - zero) : zero + t * (positive - zero);
  return {c.x(), c.y(), c.z(), 1.0f};
}

const char* line_colouring_name(LineColouring c) {
  switch (c) {
    case LineColouring::activation: return "activation";
    case LineColouring::moment_arm: return "moment arm";
    case LineColouring::max_torque: return "max torque";
  }
  return "?";
}

Scene build_scene(const Document& doc, const SceneOptions& options) {
  static std::atomic<std::uint64_t> builds{0};
  Scene s;
  s.serial = ++builds;
  add_bones(doc, options.bones, s);
  const std::size_t n_bone_solids = s.solids.size();
  if (doc.settings.show_frames) add_frames(doc, s);
  add_lines(doc, options, s);
  add_obstacles(doc, s);
  if (doc.settings.show_joint_loads) s.arrow_count = append_joint_loads(doc, s.loads);
  for (std::size_t i = 0; i < n_bone_solids; ++i)
    s.bounds.extend(s.solids[i].world_T_shape.block<3, 1>(0, 3).cast<double>());
  for (const MeshInstance& b : s.bones) {
    const Eigen::AlignedBox3f box = options.bones->meshes[b.mesh].bounds();
    for (int k = 0; k < 8; ++k)
      s.bounds.extend((b.world_T_mesh * box.corner(Eigen::AlignedBox3f::CornerType(k)).homogeneous()).head<3>().cast<double>());
  }
  const auto& st = doc.model.scapulothoracic;
  if (st.enabled) {
    const Vec3 c = doc.data.world_T_body[st.thorax.body] * st.thorax.centre;
    s.bounds.extend(c + st.thorax.radii);
    s.bounds.extend(c - st.thorax.radii);
  }
  return s;
}

std::vector<Eigen::Vector3d> framing_points(const Scene& s, const BoneMeshSet* bones) {
  std::vector<Eigen::Vector3d> out;
  for (const MeshInstance& b : s.bones) {
    if (!bones || b.mesh < 0 || b.mesh >= int(bones->meshes.size())) continue;
    const Eigen::Affine3f w(b.world_T_mesh);
    for (const Eigen::Vector3f& p : bones->meshes[b.mesh].positions) out.push_back((w * p).cast<double>());
  }
  // The unit sphere's poles and diagonals; the unit cylinder's rims at both ends.
  static const std::vector<Eigen::Vector3f> sphere_points = [] {
    std::vector<Eigen::Vector3f> v;
    for (int k = 0; k < 3; ++k) v.push_back(Eigen::Vector3f::Unit(k)), v.push_back(-Eigen::Vector3f::Unit(k));
    for (int k = 0; k < 8; ++k) v.push_back(Eigen::Vector3f(k & 1 ? 1 : -1, k & 2 ? 1 : -1, k & 4 ? 1 : -1).normalized());
    return v;
  }();
  static const std::vector<Eigen::Vector3f> cylinder_points = [] {
    std::vector<Eigen::Vector3f> v;
    for (int z = 0; z < 2; ++z)
      for (int k = 0; k < 8; ++k) v.emplace_back(std::cos(k * 0.7853982f), std::sin(k * 0.7853982f), float(z));
    return v;
  }();
  for (const Solid& solid : s.solids) {
    const Eigen::Affine3f w(solid.world_T_shape);
    for (const Eigen::Vector3f& p : solid.shape == Shape::sphere ? sphere_points : cylinder_points)
      out.push_back((w * p).cast<double>());
  }
  for (std::size_t k = 0; k + 2 < s.tubes.vertices.size(); k += kTubeVertexFloats)
    out.emplace_back(s.tubes.vertices[k], s.tubes.vertices[k + 1], s.tubes.vertices[k + 2]);
  return out;
}

double facing_yaw(const Document& doc) {
  constexpr double kPi = 3.14159265358979323846;
  const Model& model = doc.model;
  int humerus = model.scapulothoracic.enabled ? model.scapulothoracic.humerus : -1;
  for (int b = 0; humerus < 0 && b < static_cast<int>(model.bodies.size()); ++b)
    if (ascii_lower(model.bodies[b].name).find("humerus") != std::string::npos) humerus = b;
  if (humerus < 0) return 0.0;
  const Vec3 d = doc.data.world_T_body[humerus].translation - doc.data.world_T_body[0].translation;
  if (std::max(std::abs(d.x()), std::abs(d.z())) < 1e-6) return 0.0;  // no horizontal offset: keep sinew's
  // yaw_about_y(θ) x = (cos θ, 0, −sin θ).
  if (std::abs(d.x()) >= std::abs(d.z())) return d.x() > 0 ? 0.0 : kPi;
  return d.z() > 0 ? -kPi / 2 : kPi / 2;
}

}  // namespace sinew::studio
