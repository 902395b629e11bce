#include "peer/sphere_cylinder_sphere.hpp"

#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>
#include <numbers>
#include <span>
#include <sstream>
#include <stdexcept>

#include "peer/smooth_motion.hpp"

namespace sinew::peer {

namespace {

// A fixed path point (body, position in its frame).
PathPoint path_point(int body, const Vec3& position) {
  PathPoint p;
  p.body = body;
  p.position = position;
  return p;
}

Transform hinge_transform(const HingedBody& b, double q) {
  return {Eigen::AngleAxisd(q, b.axis).toRotationMatrix(), b.offset};
}

// world_T_body for bodies 0..3.
std::array<Transform, 4> body_placements(const SphereCylinderSphere& scs, const std::array<double, 3>& q) {
  std::array<Transform, 4> world_T_body;
  for (int j = 0; j < SphereCylinderSphere::kJoints; ++j)
    world_T_body[j + 1] = world_T_body[j] * hinge_transform(scs.chain[j], q[j]);
  return world_T_body;
}

BodyObstacle sphere(const char* name, int body, const Vec3& centre, double radius) {
  return {name, body, ObstacleShape::sphere, {Mat3::Identity(), centre}, radius, 0.0, Vec3::Zero()};
}

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}
std::string vec(const Vec3& v) { return num(v.x()) + " " + num(v.y()) + " " + num(v.z()); }

}  // namespace

SphereCylinderSphere make_sphere_cylinder_sphere() {
  SphereCylinderSphere scs;
  // Joint axes: −y turns the distal segment forward (+x), i.e. flexion. The wrist axis leans
  // out of the sagittal plane so that the path is not planar.
  // Ranges: mostly flexed, where an extensor presses on its obstacles (the line touches all
  // three in about 90 % of the motion's postures and lifts off A the rest of the time).
  scs.chain[0] = {"upper", "shoulder", Vec3::Zero(), Vec3(0, -1, 0), -0.2, 1.5};
  scs.chain[1] = {"fore", "elbow", Vec3(0, 0, -0.30), Vec3(0, -1, 0), 0.3, 2.2};
  scs.chain[2] = {"hand", "wrist", Vec3(0, 0, -0.25), Vec3(0.3, -1, 0).normalized(), -0.4, 1.0};
  scs.origin = path_point(0, Vec3(-0.02, 0.005, 0.05));
  scs.insertion = path_point(3, Vec3(-0.02, -0.01, -0.035));
  scs.obstacles[0] = sphere("A", 1, Vec3::Zero(), 0.03);
  // B: axis along the elbow's (body y), turned 0.15 rad about x so the helix climbs; the line
  // passes behind the arm (−x of the body, expressed in the obstacle's x-y plane).
  const Mat3 b_rotation = rotation_x(0.15) * rotation_x(-0.5 * std::numbers::pi);
  Vec3 side = b_rotation.transpose() * Vec3(-1, 0, 0);
  side.z() = 0.0;
  scs.obstacles[1] = {"B", 1, ObstacleShape::cylinder, {b_rotation, Vec3(0, 0, -0.30)}, 0.022, 0.10, side.normalized()};
  // On the back of the wrist, so that a flexed hand pulls the line onto it instead of across it.
  scs.obstacles[2] = sphere("C", 2, Vec3(-0.01, 0, -0.25), 0.022);
  scs.reference_posture = {0.5, 1.2, 0.5};

  // The vias: midpoints of the free segments A→B and B→C of the converged line at the
  // reference posture, each fixed to the body of the obstacle after it.
  PlacedSphereCylinderSphere placed;
  place(scs, scs.reference_posture, placed);
  std::array<WrapResult, 3> res{};
  const SubpathSolve solve = solve_subpath(placed.start, placed.end, placed.obstacles, res);
  for (const WrapResult& w : res)
    if (solve.status != PathStatus::converged || !w.wrapped())
      throw std::logic_error("sphere-cylinder-sphere: the reference posture must wrap all three obstacles");
  const std::array<Transform, 4> world_T_body = body_placements(scs, scs.reference_posture);
  for (int k = 0; k < 2; ++k) {
    const Vec3 exit = placed.obstacles[k].world_T_obstacle * res[k].exit;
    const Vec3 entry = placed.obstacles[k + 1].world_T_obstacle * res[k + 1].entry;
    const int body = scs.obstacles[k + 1].body;
    scs.vias[k] = path_point(body, world_T_body[body].inverse() * (0.5 * (exit + entry)));
  }
  return scs;
}

void place(const SphereCylinderSphere& scs, const std::array<double, 3>& q, PlacedSphereCylinderSphere& placed) {
  const std::array<Transform, 4> world_T_body = body_placements(scs, q);
  placed.start = world_T_body[scs.origin.body] * scs.origin.position;
  placed.end = world_T_body[scs.insertion.body] * scs.insertion.position;
  for (int k = 0; k < 3; ++k) {
    const BodyObstacle& o = scs.obstacles[k];
    placed.obstacles[k] = {o.shape, o.radius, o.length, o.side, world_T_body[o.body] * o.body_T_obstacle};
  }
  for (int k = 0; k < 2; ++k) placed.vias[k] = world_T_body[scs.vias[k].body] * scs.vias[k].position;
}

double sited_length(const PlacedSphereCylinderSphere& p, std::array<WrapResult, 3>& results) {
  const Vec3 points[4] = {p.start, p.vias[0], p.vias[1], p.end};
  double length = 0.0;
  for (int k = 0; k < 3; ++k) {
    results[k] = wrap_placed(p.obstacles[k], points[k], points[k + 1]);
    length += results[k].length;
  }
  return length;
}

std::string sphere_cylinder_sphere_mjcf(const SphereCylinderSphere& scs) {
  // Per body: its geoms and sites, then its child body.
  std::ostringstream body_items[4];
  for (const BodyObstacle& o : scs.obstacles) {
    const Mat3& r = o.body_T_obstacle.rotation;
    std::ostringstream& s = body_items[o.body];
    const bool cylinder = o.shape == ObstacleShape::cylinder;
    s << "<geom name=\"" << o.name << "\" type=\"" << (cylinder ? "cylinder" : "sphere") << "\" size=\"" << num(o.radius);
    if (cylinder) s << ' ' << num(0.5 * o.length);  // MuJoCo: radius, half-length
    s << "\" pos=\"" << vec(o.body_T_obstacle.translation) << "\" xyaxes=\"" << vec(r.col(0)) << " " << vec(r.col(1))
      << "\"/>\n";
    if (cylinder)  // MuJoCo takes the side as a site, projected onto the cross-section
      s << "<site name=\"" << o.name << "_side\" pos=\"" << vec(o.body_T_obstacle * (2.0 * o.radius * o.side)) << "\"/>\n";
  }
  auto site = [&](const char* name, const PathPoint& p) {
    body_items[p.body] << "<site name=\"" << name << "\" pos=\"" << vec(p.position) << "\"/>\n";
  };
  site("origin", scs.origin);
  site("via1", scs.vias[0]);
  site("via2", scs.vias[1]);
  site("insertion", scs.insertion);

  std::ostringstream s;
  s << "<mujoco model=\"sphere_cylinder_sphere\">\n<compiler angle=\"radian\"/>\n"
    << "<default><geom contype=\"0\" conaffinity=\"0\"/></default>\n<worldbody>\n"
    << body_items[0].str();
  for (int j = 0; j < SphereCylinderSphere::kJoints; ++j) {
    const HingedBody& b = scs.chain[j];
    s << "<body name=\"" << b.body << "\" pos=\"" << vec(b.offset) << "\">\n"
      << "<inertial pos=\"0 0 0\" mass=\"0.1\" diaginertia=\"1e-4 1e-4 1e-4\"/>\n"
      << "<joint name=\"" << b.joint << "\" type=\"hinge\" pos=\"0 0 0\" axis=\"" << vec(b.axis) << "\" limited=\"true\" range=\""
      << num(b.lower) << " " << num(b.upper) << "\"/>\n"
      << body_items[j + 1].str();
  }
  for (int j = 0; j < SphereCylinderSphere::kJoints; ++j) s << "</body>\n";
  s << "</worldbody>\n<tendon><spatial name=\"line\">\n<site site=\"origin\"/>\n"
    << "<geom geom=\"A\"/>\n<site site=\"via1\"/>\n<geom geom=\"B\" sidesite=\"B_side\"/>\n<site site=\"via2\"/>\n"
    << "<geom geom=\"C\"/>\n<site site=\"insertion\"/>\n</spatial></tendon>\n</mujoco>\n";
  return s.str();
}

MjModelPtr load_mjcf_text(const std::string& text) {
  const auto vfs = std::make_unique<mjVFS>();  // ~2 MB of fixed name tables: not on the stack
  mj_defaultVFS(vfs.get());
  const char* name = "sinew_peer_model.xml";
  if (mj_makeEmptyFileVFS(vfs.get(), name, static_cast<int>(text.size())) != 0)
    throw std::runtime_error("MuJoCo's virtual file system refused " + std::string(name));
  std::memcpy(vfs->filedata[mj_findFileVFS(vfs.get(), name)], text.data(), text.size());
  char error[1000] = "";
  mjModel* m = mj_loadXML(name, vfs.get(), error, sizeof error);
  mj_deleteVFS(vfs.get());
  if (!m) throw std::runtime_error(std::string("MuJoCo could not load the model: ") + error);
  return MjModelPtr(m);
}

std::array<double, 3> sphere_cylinder_sphere_posture(const SphereCylinderSphere& scs, int frame, int frames) {
  std::array<double, 3> q{};
  for (int j = 0; j < SphereCylinderSphere::kJoints; ++j)
    q[j] = motion_value(scs.chain[j].joint, frame, frames, scs.chain[j].lower, scs.chain[j].upper);
  return q;
}

unsigned mujoco_wrapped_geoms(const mjModel* m, const mjData* d) {
  static const char* names[3] = {"A", "B", "C"};
  unsigned mask = 0;
  for (int w = d->ten_wrapadr[0]; w < d->ten_wrapadr[0] + d->ten_wrapnum[0]; ++w) {
    const int geom = d->wrap_obj[w];
    if (geom < 0) continue;
    for (int k = 0; k < 3; ++k)
      if (geom == mj_name2id(m, mjOBJ_GEOM, names[k])) mask |= 1u << k;
  }
  return mask;
}

}  // namespace sinew::peer
