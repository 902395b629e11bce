// The .osim reader: the document, bodies (with meshes and wrap objects) and joints; forces and
// constraints are in osim_forces.cpp. docs/opensim.md says what is read and the conventions.
#include "sinew/model/osim_document.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <set>
#include <sstream>

#include "sinew/error.hpp"
#include "sinew/model/near_names.hpp"
#include "sinew/model/osim_parse.hpp"

namespace sinew {
namespace osim {

Mat3 body_fixed_xyz(const Vec3& a) { return rotation_x(a[0]) * rotation_y(a[1]) * rotation_z(a[2]); }

Transform to_transform(const Offset& o) { return {body_fixed_xyz(o.orientation), o.translation}; }

Offset to_offset(const Transform& t) {
  // R = Rx(a) Ry(b) Rz(c): R02 = sin b, R12 = −sin a cos b, R22 = cos a cos b, R01 = −cos b sin c,
  // R00 = cos b cos c. At cos b = 0 only a ± c is defined; c = 0 is chosen.
  const Mat3& r = t.rotation;
  const double sb = std::clamp(r(0, 2), -1.0, 1.0);
  Vec3 angles(0.0, std::asin(sb), 0.0);
  if (std::abs(sb) < 1.0 - 1e-12) {
    angles[0] = std::atan2(-r(1, 2), r(2, 2));
    angles[2] = std::atan2(-r(0, 1), r(0, 0));
  } else {
    angles[0] = std::atan2(r(2, 1), r(1, 1));
  }
  return {t.translation, angles};
}

namespace {

// Nested offset frames deeper than this are taken as a cycle.
constexpr int kMaxFrameDepth = 32;
// OpenSim's test for collinear SpatialTransform axes (CustomJoint::extendFinalizeFromProperties).
constexpr double kCollinearAxes = 1e-5;

const char* const kAxisNames[6] = {"rotation1", "rotation2", "rotation3", "translation1", "translation2", "translation3"};

// "/a/b/../c" → "/a/c"; empty when ".." climbs above the root.
std::string normalise(const std::string& path) {
  std::vector<std::string> parts;
  std::stringstream in(path);
  std::string part;
  while (std::getline(in, part, '/')) {
    if (part.empty() || part == ".") continue;
    if (part == "..") {
      if (parts.empty()) return "";
      parts.pop_back();
    } else {
      parts.push_back(part);
    }
  }
  std::string out;
  for (const std::string& s : parts) out += "/" + s;
  return out.empty() ? "/" : out;
}

// body_T_frame · frame_T_child, kept as written when the frame is the body itself.
Offset compose(const Offset& body_T_frame, const Offset& frame_T_child) {
  if (body_T_frame.translation.isZero(0.0) && body_T_frame.orientation.isZero(0.0)) return frame_T_child;
  if (frame_T_child.translation.isZero(0.0) && frame_T_child.orientation.isZero(0.0)) return body_T_frame;
  return to_offset(to_transform(body_T_frame) * to_transform(frame_T_child));
}

std::vector<std::string> keys(const auto& map) {
  std::vector<std::string> out;
  for (const auto& [k, v] : map) out.push_back(k);
  return out;
}

}  // namespace

FrameOnBody Parse::resolve_frame(const std::string& socket, const std::string& owner_path, const Element* at,
                                 const std::string& field) const {
  return resolve_at(socket, owner_path, at, field, 0);
}

FrameOnBody Parse::resolve_at(const std::string& socket, const std::string& owner_path, const Element* at,
                              const std::string& field, int depth) const {
  if (socket.empty()) xml.fail(at, field, "the socket names no frame");
  if (depth > kMaxFrameDepth) xml.fail(at, field, "offset frames form a cycle through '" + owner_path + "'");
  std::string path = normalise(socket[0] == '/' ? socket : owner_path + "/" + socket);
  if (path.empty()) xml.fail(at, field, "frame path '" + socket + "' climbs above the model");
  if (!frames.count(path) && socket.find('/') == std::string::npos) {  // OpenSim 4.0 files may name a body alone
    if (frames.count("/bodyset/" + socket)) path = "/bodyset/" + socket;
    else if (socket == doc.bodies[0].name) path = "/ground";
  }
  const auto it = frames.find(path);
  if (it == frames.end()) {
    const std::vector<std::string> near = near_names(path, keys(frames));
    const std::string hint = near.empty() ? "; frames are /ground, /bodyset/<body> and each joint's <frames> as /jointset/<joint>/<frame>"
                                          : ", did you mean '" + near[0] + "'?";
    xml.fail(at, field, "unknown body or frame '" + socket + "'" + hint);
  }
  const FrameNode& node = it->second;
  if (node.body >= 0) return {node.body, {}};
  // An offset frame: its socket_parent is relative to the frame itself ("..": its owner).
  const FrameOnBody parent = resolve_at(node.parent_socket, path, node.at, Xml::field(node.at, "socket_parent"), depth + 1);
  return {parent.body, compose(parent.offset, node.offset)};
}

int Parse::body_named(const std::string& name, const Element* at, const std::string& field) const {
  const auto it = bodies.find(name);
  if (it == bodies.end()) xml.fail(at, field, "unknown body '" + name + "'" + suggest(name, body_names()));
  return it->second;
}

std::string Parse::coordinate(const std::string& name_or_path, const Element* at, const std::string& field) const {
  std::vector<std::string> parts;
  std::stringstream in(name_or_path);
  for (std::string s; std::getline(in, s, '/');)
    if (!s.empty()) parts.push_back(s);
  if (parts.empty()) xml.fail(at, field, "names no coordinate");
  const std::string& name = parts.back();
  const auto it = coordinates.find(name);
  if (it == coordinates.end())
    xml.fail(at, field, "unknown coordinate '" + name_or_path + "'" + suggest(name, coordinate_names()));
  if (parts.size() >= 3 && parts[parts.size() - 3] == "jointset") {
    const std::string& joint = doc.joints[static_cast<std::size_t>(it->second.first)].name;
    if (joint != parts[parts.size() - 2])
      xml.fail(at, field, "coordinate '" + name + "' belongs to joint '" + joint + "', not '" + parts[parts.size() - 2] + "'");
  }
  return name;
}

std::vector<std::string> Parse::body_names() const { return keys(bodies); }
std::vector<std::string> Parse::coordinate_names() const { return keys(coordinates); }
std::vector<std::string> Parse::wrap_names() const { return keys(wraps); }

void Parse::ignore(const Element* e, const std::string& set) {
  const char* n = e->Attribute("name");
  doc.ignored.push_back({e->Name(), n ? n : "", set, e->GetLineNum()});
}

namespace {

// ---------------------------------------------------------------------------------------------
// Bodies

struct PendingMesh {  // 4.x attached geometry: placed once every frame is known
  Mesh mesh;          // offset relative to the frame it is attached to
  std::string socket, owner_path;
  const Element* at = nullptr;
};

Offset frame_offset(const Xml& xml, const Element* frame) {
  return {xml.vec3_or(frame, "translation", Vec3::Zero()), xml.vec3_or(frame, "orientation", Vec3::Zero())};
}

void reject_wrap_objects_on(const Xml& xml, const Element* frame) {
  const Element* set = frame->FirstChildElement("WrapObjectSet");
  const Element* objects = set ? set->FirstChildElement("objects") : nullptr;
  if (objects && objects->FirstChildElement())
    xml.fail(objects->FirstChildElement(), Xml::label(frame),
             "wrap objects on an offset frame are not supported; sinew reads them on bodies (supporting "
             "them takes composing the frame's offset into the wrap object's)");
}

// 4.x <attached_geometry> of the frame at `frame_path`.
void read_attached_geometry(Parse& p, const Element* owner, const std::string& frame_path,
                            std::vector<PendingMesh>& pending) {
  const Element* list = owner->FirstChildElement("attached_geometry");
  if (!list) return;
  for (const Element* g = list->FirstChildElement(); g; g = g->NextSiblingElement()) {
    if (std::strcmp(g->Name(), "Mesh") != 0) {
      p.ignore(g, "attached_geometry");
      continue;
    }
    PendingMesh m;
    m.socket = "..";
    const char* mesh_name = g->Attribute("name");  // unnamed geometry is fine: nothing refers to it
    m.owner_path = frame_path + "/" + (mesh_name && *mesh_name ? mesh_name : "mesh");
    m.at = g;
    m.mesh.file = Xml::text(p.xml.require(g, "mesh_file"));
    if (m.mesh.file.empty()) p.xml.fail(g, Xml::field(g, "mesh_file"), "names no file");
    m.mesh.scale_factors = p.xml.vec3_or(g, "scale_factors", Vec3::Ones());
    m.mesh.line = g->GetLineNum();
    if (const Element* s = g->FirstChildElement("socket_frame"); s && !Xml::text(s).empty()) m.socket = Xml::text(s);
    pending.push_back(std::move(m));
  }
}

// 3.x <VisibleObject>: meshes with a transform of three body-fixed X-Y-Z angles, then a translation.
void read_visible_object(Parse& p, const Element* body_element, Body& body) {
  const Element* visible = body_element->FirstChildElement("VisibleObject");
  if (!visible) return;
  const auto six = [&](const Element* owner) {
    const Element* t = owner->FirstChildElement("transform");
    if (!t) return Offset{};
    const std::vector<double> v = p.xml.numbers(t, Xml::field(owner, "transform"), 6);
    return Offset{Vec3(v[3], v[4], v[5]), Vec3(v[0], v[1], v[2])};
  };
  const Offset outer = six(visible);
  const Vec3 outer_scale = p.xml.vec3_or(visible, "scale_factors", Vec3::Ones());
  if (const Element* files = visible->FirstChildElement("geometry_files"))
    for (const std::string& f : Xml::words(files)) body.meshes.push_back({f, outer_scale, outer, files->GetLineNum()});
  const Element* set = visible->FirstChildElement("GeometrySet");
  const Element* objects = set ? set->FirstChildElement("objects") : nullptr;
  for (const Element* g = objects ? objects->FirstChildElement() : nullptr; g; g = g->NextSiblingElement()) {
    if (std::strcmp(g->Name(), "DisplayGeometry") != 0) {
      p.ignore(g, "GeometrySet");
      continue;
    }
    Mesh m;
    m.file = Xml::text(p.xml.require(g, "geometry_file"));
    m.scale_factors = outer_scale.cwiseProduct(p.xml.vec3_or(g, "scale_factors", Vec3::Ones()));
    m.offset = compose(outer, six(g));
    m.line = g->GetLineNum();
    body.meshes.push_back(m);
  }
}

osim::Quadrant quadrant_of(const Xml& xml, const Element* w) {
  const Element* q = w->FirstChildElement("quadrant");
  const std::string t = q ? Xml::text(q) : "Unassigned";
  if (t == "all" || t == "All" || t == "ALL" || t == "Unassigned") return Quadrant::all;
  if (t == "x" || t == "+x" || t == "X" || t == "+X") return Quadrant::positive_x;
  if (t == "-x" || t == "-X") return Quadrant::negative_x;
  if (t == "y" || t == "+y" || t == "Y" || t == "+Y") return Quadrant::positive_y;
  if (t == "-y" || t == "-Y") return Quadrant::negative_y;
  if (t == "z" || t == "+z" || t == "Z" || t == "+Z") return Quadrant::positive_z;
  if (t == "-z" || t == "-Z") return Quadrant::negative_z;
  xml.fail(q, Xml::field(w, "quadrant"), "'" + t + "' is not a quadrant (all, x, +x, -x, y, +y, -y, z, +z, -z)");
}

double positive(const Xml& xml, const Element* owner, const char* tag) {
  const double v = xml.number(xml.require(owner, tag), Xml::field(owner, tag));
  if (!(v > 0.0)) xml.fail(owner->FirstChildElement(tag), Xml::field(owner, tag), "must be positive, is " + std::to_string(v));
  return v;
}

void read_wrap_objects(Parse& p, const Element* body_element, int body) {
  const Element* set = body_element->FirstChildElement("WrapObjectSet");
  const Element* objects = set ? set->FirstChildElement("objects") : nullptr;
  for (const Element* w = objects ? objects->FirstChildElement() : nullptr; w; w = w->NextSiblingElement()) {
    WrapObject o;
    o.type = w->Name();
    o.name = p.xml.name(w);
    o.body = body;
    o.line = w->GetLineNum();
    o.offset = {p.xml.vec3_or(w, "translation", Vec3::Zero()), p.xml.vec3_or(w, "xyz_body_rotation", Vec3::Zero())};
    o.active = p.xml.boolean_or(w, "active", true);
    o.quadrant = quadrant_of(p.xml, w);
    if (o.type == "WrapSphere") {
      o.shape = WrapShape::sphere;
      o.radius = positive(p.xml, w, "radius");
    } else if (o.type == "WrapCylinder") {
      o.shape = WrapShape::cylinder;
      o.radius = positive(p.xml, w, "radius");
      o.length = positive(p.xml, w, "length");
    } else if (o.type == "WrapEllipsoid") {
      o.shape = WrapShape::ellipsoid;
      o.dimensions = p.xml.vec3(p.xml.require(w, "dimensions"), Xml::field(w, "dimensions"));
      if (!(o.dimensions.minCoeff() > 0.0))
        p.xml.fail(w->FirstChildElement("dimensions"), Xml::field(w, "dimensions"), "the three radii must be positive");
    } else if (o.type == "WrapTorus") {
      o.shape = WrapShape::torus;
      o.inner_radius = positive(p.xml, w, "inner_radius");
      o.outer_radius = positive(p.xml, w, "outer_radius");
      // outer_radius is the radius of the tube's centre circle, inner_radius the tube's
      // (WrapTorus::wrapLine); OpenSim refuses outer <= inner (connectToModelAndBody).
      if (!(o.outer_radius > o.inner_radius))
        p.xml.fail(w->FirstChildElement("outer_radius"), Xml::field(w, "outer_radius"),
                   "must exceed inner_radius (the ring's radius must leave a hole through the tube)");
    } else {
      p.xml.fail(w, Xml::label(w),
                 "unsupported wrap object type <" + o.type +
                     ">; sinew reads WrapSphere, WrapCylinder, WrapEllipsoid and WrapTorus (supporting it takes "
                     "its own wrapping kernel)");
    }
    if (const auto [it, fresh] = p.wraps.emplace(o.name, static_cast<int>(p.doc.wrap_objects.size())); !fresh)
      p.xml.fail(w, Xml::label(w),
                 "wrap object name used twice (first at line " + std::to_string(p.doc.wrap_objects[it->second].line) +
                     "): a PathWrap could not tell them apart");
    p.doc.wrap_objects.push_back(std::move(o));
  }
}

// A body (or ground) element: its properties, geometry, component frames and wrap objects.
void read_body(Parse& p, const Element* b, bool is_ground, std::vector<PendingMesh>& pending) {
  Body body;
  body.name = p.xml.name(b);
  body.line = b->GetLineNum();
  const int index = static_cast<int>(p.doc.bodies.size());
  if (!is_ground) {
    body.mass = p.xml.number(p.xml.require(b, "mass"), Xml::field(b, "mass"));
    if (body.mass < 0.0) p.xml.fail(b->FirstChildElement("mass"), Xml::field(b, "mass"), "must not be negative");
    body.mass_center = p.xml.vec3_or(b, "mass_center", Vec3::Zero());
  }
  if (const auto [it, fresh] = p.bodies.emplace(body.name, index); !fresh)
    p.xml.fail(b, Xml::label(b), "body name used twice (first at line " +
                                      std::to_string(p.doc.bodies[static_cast<std::size_t>(it->second)].line) + ")");
  const std::string path = is_ground && std::strcmp(b->Name(), "Ground") == 0 ? "/ground" : "/bodyset/" + body.name;
  p.frames[path] = FrameNode{index, "", {}, b};
  if (is_ground) p.frames["/ground"] = FrameNode{index, "", {}, b};
  read_attached_geometry(p, b, path, pending);
  read_visible_object(p, b, body);
  if (const Element* components = b->FirstChildElement("components")) {
    for (const Element* c = components->FirstChildElement(); c; c = c->NextSiblingElement()) {
      if (std::strcmp(c->Name(), "PhysicalOffsetFrame") != 0) {
        p.ignore(c, "components");
        continue;
      }
      const std::string frame_path = path + "/" + p.xml.name(c);
      const Element* parent = p.xml.require(c, "socket_parent");
      p.frames[frame_path] = FrameNode{-1, Xml::text(parent), frame_offset(p.xml, c), c};
      reject_wrap_objects_on(p.xml, c);
      read_attached_geometry(p, c, frame_path, pending);
    }
  }
  p.doc.bodies.push_back(std::move(body));
  read_wrap_objects(p, b, index);
}

void read_bodies(Parse& p, std::vector<PendingMesh>& pending) {
  const Element* set = p.model->FirstChildElement("BodySet");
  const Element* objects = set ? set->FirstChildElement("objects") : nullptr;
  const Element* ground = p.model->FirstChildElement("Ground");  // 4.x
  if (!ground) {                                                   // 3.x: the body named ground
    for (const Element* b = objects ? objects->FirstChildElement("Body") : nullptr; b && !ground;
         b = b->NextSiblingElement("Body"))
      if (const char* n = b->Attribute("name"); n && std::strcmp(n, "ground") == 0) ground = b;
  }
  if (!ground) p.xml.fail(p.model, "Model", "no ground: expected <Ground> (4.x) or a Body named 'ground' (3.x)");
  read_body(p, ground, true, pending);
  for (const Element* b = objects ? objects->FirstChildElement() : nullptr; b; b = b->NextSiblingElement()) {
    if (b == ground) continue;
    if (std::strcmp(b->Name(), "Body") != 0)
      p.xml.fail(b, Xml::label(b), "unexpected <" + std::string(b->Name()) + "> in the BodySet");
    read_body(p, b, false, pending);
  }
}

// ---------------------------------------------------------------------------------------------
// Joints

Coordinate read_coordinate(const Xml& xml, const Element* c) {
  Coordinate out;
  out.name = xml.name(c);
  out.line = c->GetLineNum();
  out.default_value = xml.number_or(c, "default_value", 0.0);
  if (const Element* r = c->FirstChildElement("range")) {
    const std::vector<double> v = xml.numbers(r, Xml::field(c, "range"), 2);
    if (v[0] > v[1]) xml.fail(r, Xml::field(c, "range"), "minimum above maximum");
    out.range_min = v[0];
    out.range_max = v[1];
  }
  out.clamped = xml.boolean_or(c, "clamped", false);
  out.locked = xml.boolean_or(c, "locked", false);
  out.prescribed = xml.boolean_or(c, "prescribed", false);
  if (const Element* m = c->FirstChildElement("motion_type")) {  // 3.x
    const std::string t = Xml::text(m);
    if (t == "rotational") out.motion_type = MotionType::rotational;
    else if (t == "translational") out.motion_type = MotionType::translational;
    else if (t == "coupled") out.motion_type = MotionType::coupled;
    else xml.fail(m, Xml::field(c, "motion_type"), "'" + t + "' is not rotational, translational or coupled");
  }
  return out;
}

std::array<TransformAxis, 6> fixed_axes() {
  const Vec3 rotation_axes[3] = {Vec3::UnitZ(), Vec3::UnitX(), Vec3::UnitY()};
  std::array<TransformAxis, 6> axes;
  for (int i = 0; i < 6; ++i) {
    axes[i].name = kAxisNames[i];
    axes[i].axis = i < 3 ? rotation_axes[i] : Vec3::Unit(i - 3);
    axes[i].function = {"Constant", make_constant(0.0), 0};
  }
  return axes;
}

// The function of a TransformAxis: 4.x <Type name="function">, 3.x <function><Type/></function>,
// or OpenSim's default when absent (identity of its coordinate, else the constant 0).
Function axis_function(const Xml& xml, const Element* a, std::size_t coordinates) {
  if (const Element* wrapper = a->FirstChildElement("function")) return xml.wrapped_function(wrapper, Xml::field(a, "function"));
  for (const Element* c = a->FirstChildElement(); c; c = c->NextSiblingElement())
    if (const char* n = c->Attribute("name"); n && std::strcmp(n, "function") == 0) return xml.function(c, Xml::field(a, "function"));
  if (coordinates == 1) return {"LinearFunction", make_linear(1.0, 0.0), a->GetLineNum()};
  return {"Constant", make_constant(0.0), a->GetLineNum()};
}

std::array<TransformAxis, 6> read_spatial_transform(const Xml& xml, const Element* joint, const Joint& j) {
  const Element* st = xml.require(joint, "SpatialTransform");
  std::array<TransformAxis, 6> axes;
  std::array<bool, 6> seen{};
  for (const Element* a = st->FirstChildElement(); a; a = a->NextSiblingElement()) {
    if (std::strcmp(a->Name(), "TransformAxis") != 0) xml.fail(a, Xml::label(st), "unexpected <" + std::string(a->Name()) + ">");
    const std::string name = xml.name(a);
    int i = 0;
    while (i < 6 && name != kAxisNames[i]) ++i;
    if (i == 6) xml.fail(a, Xml::label(a), "not one of rotation1-3, translation1-3");
    if (seen[i]) xml.fail(a, Xml::label(a), "given twice in joint '" + j.name + "'");
    seen[i] = true;
    TransformAxis& t = axes[i];
    t.name = name;
    t.line = a->GetLineNum();
    t.axis = xml.vec3(xml.require(a, "axis"), Xml::field(a, "axis"));
    if (t.axis.norm() == 0.0) xml.fail(a->FirstChildElement("axis"), Xml::field(a, "axis"), "is the zero vector");
    std::vector<std::string> names;
    if (const Element* c = a->FirstChildElement("coordinates")) names = Xml::words(c);
    if (names.size() > 1)
      xml.fail(a, Xml::field(a, "coordinates"),
               "a function of " + std::to_string(names.size()) +
                   " coordinates is not supported (supporting it takes multi-argument functions)");
    if (names.size() == 1) {
      t.coordinate = names[0];
      std::vector<std::string> declared;
      for (const Coordinate& c : j.coordinates) declared.push_back(c.name);
      if (std::find(declared.begin(), declared.end(), t.coordinate) == declared.end())
        xml.fail(a->FirstChildElement("coordinates"), Xml::field(a, "coordinates"),
                 "coordinate '" + t.coordinate + "' is not one of joint '" + j.name + "''s coordinates" +
                     suggest(t.coordinate, declared));
    }
    t.function = axis_function(xml, a, names.size());
    if (t.coordinate.empty() && t.function.value.kind != FunctionKind::constant)
      xml.fail(a, Xml::field(a, "function"), "a " + t.function.type + " needs a coordinate to be a function of");
  }
  for (int i = 0; i < 6; ++i)
    if (!seen[i]) xml.fail(st, Xml::label(st), std::string("missing TransformAxis '") + kAxisNames[i] + "'");
  for (int start = 0; start <= 3; start += 3)
    for (int m = 0; m < 3; ++m)
      for (int n = m + 1; n < 3; ++n)
        if (axes[start + m].axis.cross(axes[start + n].axis).norm() < kCollinearAxes)
          xml.fail(st, Xml::field(joint, "SpatialTransform"),
                   axes[start + m].name + " and " + axes[start + n].name + " have collinear axes (OpenSim refuses them too)");
  return axes;
}

// 4.x: a coordinate is rotational (translational) when some rotation (translation) axis is a
// LinearFunction of it with slope 1, the coordinate being that axis's displacement; otherwise
// coupled (OpenSim's CustomJoint::constructCoordinates makes the same test).
MotionType derived_motion_type(const Joint& j, const std::string& name) {
  for (int i = 0; i < 6; ++i) {
    const TransformAxis& a = j.spatial_transform[i];
    if (a.coordinate == name && a.function.type == "LinearFunction" && a.function.value.coefficients[0] == 1.0)
      return i < 3 ? MotionType::rotational : MotionType::translational;
  }
  return MotionType::coupled;
}

Joint read_joint(const Xml& xml, const Element* e, const FrameOnBody& parent, const FrameOnBody& child) {
  Joint j;
  j.type = e->Name();
  j.name = xml.name(e);
  j.line = e->GetLineNum();
  j.parent_body = parent.body;
  j.child_body = child.body;
  j.parent_offset = parent.offset;
  j.child_offset = child.offset;
  if (xml.boolean_or(e, "reverse", false))
    xml.fail(e->FirstChildElement("reverse"), Xml::field(e, "reverse"),
             "reversed joints are not supported (supporting them takes inverting the joint transform)");
  const Element* list = e->FirstChildElement("coordinates");  // 4.x
  bool explicit_motion = false;
  if (const Element* set = e->FirstChildElement("CoordinateSet")) list = set->FirstChildElement("objects");  // 3.x
  for (const Element* c = list ? list->FirstChildElement() : nullptr; c; c = c->NextSiblingElement()) {
    if (std::strcmp(c->Name(), "Coordinate") != 0) xml.fail(c, Xml::label(e), "unexpected <" + std::string(c->Name()) + "> among coordinates");
    j.coordinates.push_back(read_coordinate(xml, c));
    explicit_motion = explicit_motion || c->FirstChildElement("motion_type");
  }
  const auto expect_coordinates = [&](std::size_t n) {
    if (j.coordinates.size() != n)
      xml.fail(e, Xml::label(e), "a " + j.type + " has " + std::to_string(n) + " coordinate" + (n == 1 ? "" : "s") +
                                     ", this one " + std::to_string(j.coordinates.size()));
  };
  if (j.type == "CustomJoint") {
    j.spatial_transform = read_spatial_transform(xml, e, j);
  } else if (j.type == "WeldJoint") {
    expect_coordinates(0);
    j.spatial_transform = fixed_axes();
  } else if (j.type == "PinJoint" || j.type == "SliderJoint") {  // rotation about z / translation along x
    expect_coordinates(1);
    j.spatial_transform = fixed_axes();
    TransformAxis& a = j.spatial_transform[j.type == "PinJoint" ? 0 : 3];
    a.coordinate = j.coordinates[0].name;
    a.function = {"LinearFunction", make_linear(1.0, 0.0), j.line};
  } else {
    xml.fail(e, Xml::label(e),
             "unsupported joint type <" + j.type +
                 ">; sinew reads CustomJoint, PinJoint, SliderJoint and WeldJoint (supporting it takes writing its "
                 "motion as the six SpatialTransform axes of an equivalent CustomJoint, as PinJoint's is)");
  }
  if (!explicit_motion)
    for (Coordinate& c : j.coordinates) c.motion_type = derived_motion_type(j, c.name);
  return j;
}

// 4.x: the JointSet, each joint's <frames> registered first so sockets may name any of them.
void read_joint_set(Parse& p) {
  const Element* set = p.model->FirstChildElement("JointSet");
  const Element* objects = set ? set->FirstChildElement("objects") : nullptr;
  if (!objects) return;
  for (const Element* e = objects->FirstChildElement(); e; e = e->NextSiblingElement()) {
    const std::string path = "/jointset/" + p.xml.name(e);
    const Element* frames = e->FirstChildElement("frames");
    for (const Element* f = frames ? frames->FirstChildElement() : nullptr; f; f = f->NextSiblingElement()) {
      if (std::strcmp(f->Name(), "PhysicalOffsetFrame") != 0)
        p.xml.fail(f, Xml::label(e), "unsupported frame type <" + std::string(f->Name()) + "> (sinew reads PhysicalOffsetFrame)");
      reject_wrap_objects_on(p.xml, f);
      p.frames[path + "/" + p.xml.name(f)] = FrameNode{-1, Xml::text(p.xml.require(f, "socket_parent")), frame_offset(p.xml, f), f};
    }
  }
  for (const Element* e = objects->FirstChildElement(); e; e = e->NextSiblingElement()) {
    const std::string path = "/jointset/" + p.xml.name(e);
    const Element* ps = p.xml.require(e, "socket_parent_frame");
    const Element* cs = p.xml.require(e, "socket_child_frame");
    const FrameOnBody parent = p.resolve_frame(Xml::text(ps), path, ps, Xml::field(e, "socket_parent_frame"));
    const FrameOnBody child = p.resolve_frame(Xml::text(cs), path, cs, Xml::field(e, "socket_child_frame"));
    p.doc.joints.push_back(read_joint(p.xml, e, parent, child));
  }
}

// 3.x: each body's <Joint> holds the joint that connects it to its parent_body.
void read_body_joints(Parse& p) {
  const Element* set = p.model->FirstChildElement("BodySet");
  const Element* objects = set ? set->FirstChildElement("objects") : nullptr;
  for (const Element* b = objects ? objects->FirstChildElement("Body") : nullptr; b; b = b->NextSiblingElement("Body")) {
    const Element* holder = b->FirstChildElement("Joint");
    const Element* e = holder ? holder->FirstChildElement() : nullptr;
    if (!e) continue;
    if (e->NextSiblingElement()) p.xml.fail(e->NextSiblingElement(), Xml::label(b), "a body's <Joint> holds one joint");
    const int child = p.bodies.at(p.xml.name(b));
    const Element* pb = p.xml.require(e, "parent_body");
    const FrameOnBody parent{p.body_named(Xml::text(pb), pb, Xml::field(e, "parent_body")),
                             {p.xml.vec3_or(e, "location_in_parent", Vec3::Zero()),
                              p.xml.vec3_or(e, "orientation_in_parent", Vec3::Zero())}};
    const FrameOnBody on_child{child, {p.xml.vec3_or(e, "location", Vec3::Zero()), p.xml.vec3_or(e, "orientation", Vec3::Zero())}};
    p.doc.joints.push_back(read_joint(p.xml, e, parent, on_child));
  }
}

// One joint into every body but ground, and every body reachable from ground.
void check_tree(Parse& p) {
  const std::size_t nb = p.doc.bodies.size();
  std::vector<int> joint_into(nb, -1);
  for (std::size_t k = 0; k < p.doc.joints.size(); ++k) {
    const Joint& j = p.doc.joints[k];
    const std::string& child = p.doc.bodies[static_cast<std::size_t>(j.child_body)].name;
    const auto where = [&](const Joint& other) { return other.name + "' (line " + std::to_string(other.line) + ")"; };
    if (j.child_body == 0)
      throw InputError(p.xml.file(), j.line, "joint '" + j.name + "'", "ground cannot be a joint's child");
    if (j.child_body == j.parent_body)
      throw InputError(p.xml.file(), j.line, "joint '" + j.name + "'", "joins body '" + child + "' to itself");
    int& into = joint_into[static_cast<std::size_t>(j.child_body)];
    if (into >= 0)
      throw InputError(p.xml.file(), j.line, "joint '" + j.name + "'",
                       "body '" + child + "' has two parent joints: '" + where(p.doc.joints[static_cast<std::size_t>(into)]) +
                           " and this one");
    into = static_cast<int>(k);
  }
  for (std::size_t b = 1; b < nb; ++b)
    if (joint_into[b] < 0)
      throw InputError(p.xml.file(), p.doc.bodies[b].line, "Body '" + p.doc.bodies[b].name + "'",
                       "no joint connects this body to its parent (OpenSim would add a free joint; sinew needs "
                       "every body jointed)");
  for (std::size_t b = 1; b < nb; ++b) {  // walk towards ground; more steps than bodies is a cycle
    std::size_t at = b;
    std::string chain;
    for (std::size_t steps = 0; at != 0; ++steps) {
      const Joint& j = p.doc.joints[static_cast<std::size_t>(joint_into[at])];
      chain += (chain.empty() ? "'" : " → '") + j.name + "'";
      if (steps > nb)
        throw InputError(p.xml.file(), j.line, "joint '" + j.name + "'", "joints form a cycle, not a tree: " + chain);
      at = static_cast<std::size_t>(j.parent_body);
    }
  }
  std::vector<int> stack = {0};  // parents before children
  while (!stack.empty()) {
    const int body = stack.back();
    stack.pop_back();
    for (std::size_t k = p.doc.joints.size(); k-- > 0;)
      if (p.doc.joints[k].parent_body == body) {
        p.doc.joint_order.push_back(static_cast<int>(k));
        stack.push_back(p.doc.joints[k].child_body);
      }
  }
}

void index_coordinates(Parse& p) {
  for (std::size_t k = 0; k < p.doc.joints.size(); ++k)
    for (std::size_t c = 0; c < p.doc.joints[k].coordinates.size(); ++c) {
      const Coordinate& coordinate = p.doc.joints[k].coordinates[c];
      const auto [it, fresh] = p.coordinates.emplace(coordinate.name, std::pair<int, int>(static_cast<int>(k), static_cast<int>(c)));
      if (!fresh)
        throw InputError(p.xml.file(), coordinate.line, "Coordinate '" + coordinate.name + "'",
                         "coordinate name used twice (also in joint '" +
                             p.doc.joints[static_cast<std::size_t>(it->second.first)].name + "')");
    }
}

void place_meshes(Parse& p, const std::vector<PendingMesh>& pending) {
  for (const PendingMesh& m : pending) {
    const FrameOnBody frame = p.resolve_frame(m.socket, m.owner_path, m.at, Xml::field(m.at, "socket_frame"));
    Mesh mesh = m.mesh;
    mesh.offset = compose(frame.offset, m.mesh.offset);
    p.doc.bodies[static_cast<std::size_t>(frame.body)].meshes.push_back(std::move(mesh));
  }
}

// The smallest OpenSim document version read: 3.x (30000) onwards.
constexpr int kOldestVersion = 30000;

}  // namespace
}  // namespace osim

OsimDocument parse_osim(const std::string& text, const std::string& file) {
  using namespace osim;
  OsimDocument doc;
  doc.file = file;
  const Xml xml(file);
  tinyxml2::XMLDocument xdoc;
  if (text.find_first_not_of(" \t\r\n") == std::string::npos) throw InputError(file, 0, "", "the file is empty");
  if (const tinyxml2::XMLError e = xdoc.Parse(text.data(), text.size()); e != tinyxml2::XML_SUCCESS)
    throw InputError(file, xdoc.ErrorLineNum(), "",
                     std::string("not well-formed XML (") + tinyxml2::XMLDocument::ErrorIDToName(e) +
                         "): the file may be truncated or not an .osim file");
  const Element* root = xdoc.RootElement();
  if (!root || std::strcmp(root->Name(), "OpenSimDocument") != 0)
    throw InputError(file, root ? root->GetLineNum() : 0, "", "not an OpenSim document: the root element must be <OpenSimDocument>");
  if (root->NextSiblingElement()) xml.fail(root->NextSiblingElement(), "", "a second root element after <OpenSimDocument>");
  if (root->QueryIntAttribute("Version", &doc.version) != tinyxml2::XML_SUCCESS)
    xml.fail(root, "OpenSimDocument.Version", "missing or not an integer");
  if (doc.version < kOldestVersion)
    xml.fail(root, "OpenSimDocument.Version",
             std::to_string(doc.version) + " predates OpenSim 3 (30000); sinew reads 3.x and 4.x documents");
  Parse p(xml, doc);
  p.model = xml.require(root, "Model");
  p.defaults = root->FirstChildElement("defaults");
  if (!p.defaults) p.defaults = p.model->FirstChildElement("defaults");
  if (const char* n = p.model->Attribute("name")) doc.model_name = n;
  doc.gravity = xml.vec3_or(p.model, "gravity", doc.gravity);
  if (const Element* u = p.model->FirstChildElement("length_units")) doc.length_units = Xml::text(u);
  if (const Element* u = p.model->FirstChildElement("force_units")) doc.force_units = Xml::text(u);

  std::vector<PendingMesh> pending;
  read_bodies(p, pending);
  read_joint_set(p);
  read_body_joints(p);
  check_tree(p);
  index_coordinates(p);
  place_meshes(p, pending);
  read_constraints(p);
  read_forces(p);
  list_ignored_sets(p);
  return doc;
}

OsimDocument read_osim(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, 0, "", std::string("cannot open: ") + std::strerror(errno));
  std::stringstream text;
  text << in.rdbuf();
  if (in.bad()) throw InputError(path, 0, "", "cannot read the file");
  return parse_osim(text.str(), path);
}

}  // namespace sinew
