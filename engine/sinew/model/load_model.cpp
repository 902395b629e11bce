// Model file loader: YAML text -> validated Model in SI units (docs/model_file.md).
#include "sinew/model/load_model.hpp"

#include <algorithm>
#include <map>

#include "sinew/input_limits.hpp"
#include "sinew/io/text_file.hpp"
#include "sinew/model/name_index.hpp"
#include "sinew/model/near_names.hpp"
#include "sinew/model/osim_import.hpp"
#include "sinew/model/yaml_reader.hpp"

namespace sinew {

extern const char* const kDefaultModelText;  // generated from models/default_arm.yaml

namespace {

constexpr double kPi = 3.14159265358979323846;
// A glenoid centre closer than this to the joint centre gives no usable normal, m.
constexpr double kGlenoidMinimumDepth = 1e-4;
// A direction whose part perpendicular to another is shorter than this (relative) is parallel to it.
constexpr double kParallelTolerance = 1e-9;

struct Units {
  double length = 1.0, angle = 1.0, area = 1.0, stress = 1.0, mass = 1.0;  // file unit -> SI
};

double unit_factor(const YamlReader& r, const YAML::Node& node, const std::string& field,
                   const std::map<std::string, double>& table) {
  const std::string name = r.text(node, field);
  auto it = table.find(name);
  if (it == table.end()) {
    std::vector<std::string> valid;
    for (auto& [k, v] : table) valid.push_back(k);
    r.fail(node, field, "unknown unit '" + name + "'" + suggest(name, valid));
  }
  return it->second;
}

Units read_units(const YamlReader& r, const YAML::Node& root) {
  const YAML::Node u = r.require(root, "units", "");
  r.allow_only(u, {"length", "angle", "area", "stress", "mass"}, "units");
  Units units;
  units.length = unit_factor(r, r.require(u, "length", "units"), "units.length", {{"m", 1.0}, {"cm", 1e-2}, {"mm", 1e-3}});
  units.angle = unit_factor(r, r.require(u, "angle", "units"), "units.angle", {{"rad", 1.0}, {"deg", kPi / 180.0}});
  units.area = unit_factor(r, r.require(u, "area", "units"), "units.area", {{"m2", 1.0}, {"cm2", 1e-4}, {"mm2", 1e-6}});
  units.stress = unit_factor(r, r.require(u, "stress", "units"), "units.stress",
                             {{"Pa", 1.0}, {"kPa", 1e3}, {"MPa", 1e6}, {"N/cm2", 1e4}});
  units.mass = unit_factor(r, r.require(u, "mass", "units"), "units.mass", {{"kg", 1.0}, {"g", 1e-3}});
  return units;
}

class Loader {
 public:
  Loader(const YamlReader& reader, const YAML::Node& root) : r_(reader), root_(root) {}

  Model load() {
    r_.expect_map(root_, "");
    r_.allow_only(root_, {"sinew_model", "name", "units", "gravity", "max_stress", "bodies", "joints",
                          "scapulothoracic", "glenoid", "hand", "obstacles", "muscles"}, "");
    const double version = r_.number(r_.require(root_, "sinew_model", ""), "sinew_model");
    if (version != 1.0) r_.fail(root_["sinew_model"], "sinew_model", "unsupported format version (this sinew reads 1)");
    m_.name = r_.text(r_.require(root_, "name", ""), "name");
    m_.source_file = r_.file();
    u_ = read_units(r_, root_);
    if (root_["gravity"]) m_.gravity = r_.vec3(root_["gravity"], "gravity", 1.0, limits::kGravity);
    if (root_["max_stress"]) m_.default_max_stress = r_.number(root_["max_stress"], "max_stress", u_.stress, limits::kMaxStress);
    read_bodies();
    read_joints();
    if (root_["scapulothoracic"]) read_scapulothoracic();
    if (root_["glenoid"]) read_glenoid();
    read_hand();
    if (root_["obstacles"]) read_obstacles();
    if (root_["muscles"]) read_muscles();
    return std::move(m_);
  }

 private:
  int body(const YAML::Node& node, const std::string& field) const {
    const std::string name = r_.text(node, field);
    const int i = bodies_.find(name);
    if (i < 0) r_.fail(node, field, "unknown body '" + name + "'" + suggest(name, bodies_.names()));
    return i;
  }

  // Bodies are read in file order, then re-ordered so that every parent precedes its children.
  void read_bodies() {
    const YAML::Node list = r_.require(root_, "bodies", "");
    r_.expect_sequence(list, "bodies");
    std::vector<Body> raw;
    std::vector<std::string> parent_names;
    std::vector<YAML::Node> nodes;
    NameIndex names;  // file order
    for (size_t i = 0; i < list.size(); ++i) {
      const YAML::Node n = list[i];
      std::string field = "bodies[" + std::to_string(i) + "]";
      r_.allow_only(n, {"name", "parent", "mass", "centre_of_mass"}, field);
      Body b;
      b.name = r_.text(r_.require(n, "name", field), field + ".name");
      field = "bodies." + b.name;
      if (!names.add(b.name)) r_.fail(n["name"], field, "duplicate body name");
      if (n["mass"]) b.mass = r_.number(n["mass"], field + ".mass", u_.mass, limits::kMass);
      if (n["centre_of_mass"])
        b.centre_of_mass = r_.vec3(n["centre_of_mass"], field + ".centre_of_mass", u_.length, limits::kPosition);
      parent_names.push_back(n["parent"] ? r_.text(n["parent"], field + ".parent") : "");
      raw.push_back(b);
      nodes.push_back(n);
    }
    int root = -1;
    std::vector<int> parent(raw.size(), -1);
    for (size_t i = 0; i < raw.size(); ++i) {
      if (parent_names[i].empty()) {
        if (root >= 0)
          r_.fail(nodes[i], "bodies." + raw[i].name + ".parent",
                  "missing: only the root body ('" + raw[root].name + "') may have no parent");
        root = static_cast<int>(i);
        continue;
      }
      parent[i] = names.find(parent_names[i]);
      if (parent[i] < 0)
        r_.fail(nodes[i]["parent"], "bodies." + raw[i].name + ".parent",
                "unknown body '" + parent_names[i] + "'" + suggest(parent_names[i], names.names()));
    }
    if (root < 0) r_.fail(list, "bodies", "no root body: exactly one body (the thorax) must have no parent");
    // Parent-first order, in one pass: each body in file order is placed after its chain of
    // not yet placed ancestors. A chain that comes back to a body on it is a cyclic hierarchy.
    enum class Mark { unseen, on_chain, placed };
    std::vector<Mark> mark(raw.size(), Mark::unseen);
    std::vector<int> order, chain, new_index(raw.size(), -1);
    order.reserve(raw.size());
    for (size_t start = 0; start < raw.size(); ++start) {
      chain.clear();
      for (int at = static_cast<int>(start); at >= 0 && mark[at] != Mark::placed; at = parent[at]) {
        if (mark[at] == Mark::on_chain) {
          std::string text = raw[at].name;
          for (int b = parent[at]; b != at; b = parent[b]) text += " -> " + raw[b].name;
          r_.fail(nodes[at]["parent"], "bodies." + raw[at].name + ".parent",
                  "cyclic hierarchy: " + text + " -> " + raw[at].name);
        }
        mark[at] = Mark::on_chain;
        chain.push_back(at);
      }
      for (auto it = chain.rbegin(); it != chain.rend(); ++it) {
        mark[*it] = Mark::placed;
        new_index[*it] = static_cast<int>(order.size());
        order.push_back(*it);
      }
    }
    for (int old : order) {
      Body b = raw[old];
      b.parent = parent[old] < 0 ? -1 : new_index[parent[old]];
      bodies_.add(b.name);
      m_.bodies.push_back(b);
    }
  }

  Transform frame(const YAML::Node& n, const std::string& field) {
    r_.allow_only(n, {"origin", "rotation"}, field);
    Transform t;
    t.translation = r_.vec3(r_.require(n, "origin", field), field + ".origin", u_.length, limits::kPosition);
    if (n["rotation"]) t.rotation = r_.rotation(n["rotation"], field + ".rotation");
    return t;
  }

  // A coordinate and the joint axis it turns (identity amount).
  void read_coordinate(const YAML::Node& n, const std::string& name, int joint, const Vec3& axis) {
    const std::string field = "joints." + m_.joints[joint].name + ".coordinates." + name;
    r_.allow_only(n, {"range", "default"}, field);
    Coordinate c;
    c.name = name;
    c.joint = joint;
    const YAML::Node range = r_.require(n, "range", field);
    if (!range.IsSequence() || range.size() != 2) r_.fail(range, field + ".range", "expected [lower, upper]");
    c.lower = r_.number(range[0], field + ".range[0]", u_.angle, limits::kAngle);
    c.upper = r_.number(range[1], field + ".range[1]", u_.angle, limits::kAngle);
    if (!(c.lower < c.upper)) r_.fail(range, field + ".range", "lower limit must be below the upper limit");
    c.default_value = n["default"] ? r_.number(n["default"], field + ".default", u_.angle, limits::kAngle) : 0.0;
    if (c.default_value < c.lower || c.default_value > c.upper)
      r_.fail(n["default"], field + ".default", "default lies outside the range");
    JointAxis a;
    a.axis = axis;
    a.coordinate = static_cast<int>(m_.coordinates.size());
    m_.joints[joint].axes.push_back(a);
    m_.coordinates.push_back(c);
  }

  void read_joints() {
    const YAML::Node list = r_.require(root_, "joints", "");
    r_.expect_sequence(list, "joints");
    for (size_t i = 0; i < list.size(); ++i) {
      const YAML::Node n = list[i];
      std::string field = "joints[" + std::to_string(i) + "]";
      r_.allow_only(n, {"name", "type", "parent", "child", "reference", "local", "coordinates"}, field);
      Joint j;
      j.name = r_.text(r_.require(n, "name", field), field + ".name");
      field = "joints." + j.name;
      if (!joints_.add(j.name)) r_.fail(n["name"], field, "duplicate joint name");
      const YAML::Node type = r_.require(n, "type", field);
      const std::string t = r_.text(type, field + ".type");
      if (t == "ball") j.type = JointType::ball;
      else if (t == "hinge") j.type = JointType::hinge;
      else if (t == "weld") j.type = JointType::weld;
      else r_.fail(type, field + ".type", "unknown joint type '" + t + "'" + suggest(t, {"ball", "hinge", "weld"}));
      j.parent = body(r_.require(n, "parent", field), field + ".parent");
      j.child = body(r_.require(n, "child", field), field + ".child");
      if (m_.bodies[j.child].parent != j.parent)
        r_.fail(n["child"], field + ".child", "body '" + m_.bodies[j.child].name + "' has parent '" +
                (m_.bodies[j.child].parent < 0 ? std::string("none") : m_.bodies[m_.bodies[j.child].parent].name) +
                "' in bodies, not '" + m_.bodies[j.parent].name + "'");
      if (m_.bodies[j.child].joint >= 0)
        r_.fail(n["child"], field + ".child", "body '" + m_.bodies[j.child].name + "' already has a joint");
      j.parent_T_reference = frame(r_.require(n, "reference", field), field + ".reference");
      if (n["local"]) j.child_T_local = frame(n["local"], field + ".local");
      const int index = static_cast<int>(m_.joints.size());
      m_.bodies[j.child].joint = index;
      j.first_coordinate = static_cast<int>(m_.coordinates.size());
      m_.joints.push_back(j);
      if (j.type == JointType::weld) {
        if (n["coordinates"]) r_.fail(n["coordinates"], field + ".coordinates", "a weld joint has no coordinates");
        continue;
      }
      const YAML::Node coords = r_.require(n, "coordinates", field);
      if (j.type == JointType::ball) {
        r_.allow_only(coords, {"z", "y", "x"}, field + ".coordinates");
        // Euler order θ about z, φ about y, ψ about x (SPEC §1): coordinates stored in that order.
        const char* axes[3] = {"z", "y", "x"};
        const Vec3 units[3] = {Vec3::UnitZ(), Vec3::UnitY(), Vec3::UnitX()};
        for (int k = 0; k < 3; ++k)
          read_coordinate(r_.require(coords, axes[k], field + ".coordinates"), j.name + "." + axes[k], index, units[k]);
        m_.joints[index].coordinate_count = 3;
      } else {
        r_.allow_only(coords, {j.name.c_str()}, field + ".coordinates");
        read_coordinate(r_.require(coords, j.name, field + ".coordinates"), j.name, index, Vec3::UnitZ());
        m_.joints[index].coordinate_count = 1;
      }
    }
    for (size_t b = 0; b < m_.bodies.size(); ++b)
      if (m_.bodies[b].parent >= 0 && m_.bodies[b].joint < 0)
        r_.fail(list, "joints", "body '" + m_.bodies[b].name + "' has no joint to its parent '" +
                m_.bodies[m_.bodies[b].parent].name + "'");
  }

  void read_scapulothoracic() {
    const YAML::Node n = root_["scapulothoracic"];
    const std::string field = "scapulothoracic";
    r_.allow_only(n, {"joint", "scapula", "humerus", "thorax", "guide_points", "rhythm"}, field);
    Scapulothoracic& s = m_.scapulothoracic;
    s.enabled = true;
    const YAML::Node joint = r_.require(n, "joint", field);
    const std::string jn = r_.text(joint, field + ".joint");
    s.joint = joints_.find(jn);
    if (s.joint < 0) r_.fail(joint, field + ".joint", "unknown joint '" + jn + "'" + suggest(jn, joints_.names()));
    if (m_.joints[s.joint].type != JointType::ball) r_.fail(joint, field + ".joint", "must be a ball joint");
    s.scapula = body(r_.require(n, "scapula", field), field + ".scapula");
    if (m_.joints[s.joint].child != s.scapula)
      r_.fail(n["scapula"], field + ".scapula", "must be the child body of joint '" + jn + "'");
    s.humerus = body(r_.require(n, "humerus", field), field + ".humerus");
    if (m_.bodies[s.humerus].parent != s.scapula)
      r_.fail(n["humerus"], field + ".humerus", "must be a child body of the scapula");
    const YAML::Node thorax = r_.require(n, "thorax", field);
    r_.allow_only(thorax, {"body", "centre", "radii"}, field + ".thorax");
    s.thorax.body = body(r_.require(thorax, "body", field + ".thorax"), field + ".thorax.body");
    s.thorax.centre = r_.vec3(r_.require(thorax, "centre", field + ".thorax"), field + ".thorax.centre", u_.length,
                              limits::kPosition);
    s.thorax.radii = r_.vec3(r_.require(thorax, "radii", field + ".thorax"), field + ".thorax.radii", u_.length, limits::kSize);
    const YAML::Node guides = r_.require(n, "guide_points", field);
    if (!guides.IsSequence() || guides.size() != 2)
      r_.fail(guides, field + ".guide_points", "expected two points [[x,y,z], [x,y,z]] (TS, AI)");
    for (int k = 0; k < 2; ++k)
      s.guide_points[k] = r_.vec3(guides[k], field + ".guide_points[" + std::to_string(k) + "]", u_.length, limits::kPosition);
    if (n["rhythm"]) {
      const YAML::Node rh = n["rhythm"];
      r_.allow_only(rh, {"offset", "ratio"}, field + ".rhythm");
      if (rh["offset"]) s.rhythm.offset = r_.number(rh["offset"], field + ".rhythm.offset", u_.angle, limits::kAngle);
      if (rh["ratio"]) s.rhythm.ratio = r_.number(rh["ratio"], field + ".rhythm.ratio", 1.0, limits::kRhythmRatio);
    }
    const Joint& j = m_.joints[s.joint];
    for (int k = 0; k < j.coordinate_count; ++k)
      m_.coordinates[j.first_coordinate + k].driver = CoordinateDriver::scapulothoracic;
  }

  // The glenoid frame (model.hpp, Glenoid): x from the joint centre to the glenoid centre,
  // y the given superior direction made perpendicular to x, z = x × y.
  void read_glenoid() {
    const YAML::Node n = root_["glenoid"];
    const std::string field = "glenoid";
    r_.allow_only(n, {"joint", "centre", "superior", "half_angles"}, field);
    Glenoid& g = m_.glenoid;
    const YAML::Node joint = r_.require(n, "joint", field);
    const std::string jn = r_.text(joint, field + ".joint");
    g.joint = m_.joint_index(jn);
    if (g.joint < 0) {
      std::vector<std::string> names;
      for (auto& j : m_.joints) names.push_back(j.name);
      r_.fail(joint, field + ".joint", "unknown joint '" + jn + "'" + suggest(jn, names));
    }
    const Vec3 joint_centre = m_.joints[g.joint].parent_T_reference.translation;
    const YAML::Node centre = r_.require(n, "centre", field);
    g.centre = r_.vec3(centre, field + ".centre") * u_.length;
    const Vec3 normal = g.centre - joint_centre;
    if (normal.norm() < kGlenoidMinimumDepth)
      r_.fail(centre, field + ".centre", "coincides with the centre of joint '" + jn +
              "' (the glenoid normal runs from the joint centre to the glenoid centre)");
    const YAML::Node superior = r_.require(n, "superior", field);
    Vec3 up = r_.vec3(superior, field + ".superior");
    const double given = up.norm();
    const Vec3 x = normal.normalized();
    up -= up.dot(x) * x;
    if (!(up.norm() > kParallelTolerance * given))
      r_.fail(superior, field + ".superior", "must not be parallel to the glenoid normal (joint centre to glenoid centre)");
    g.parent_T_glenoid.translation = joint_centre;
    g.parent_T_glenoid.rotation.col(0) = x;
    g.parent_T_glenoid.rotation.col(1) = up.normalized();
    g.parent_T_glenoid.rotation.col(2) = x.cross(up.normalized());
    const YAML::Node half = r_.require(n, "half_angles", field);
    if (!half.IsSequence() || half.size() != 2)
      r_.fail(half, field + ".half_angles", "expected [superior-inferior, anterior-posterior] half-angles");
    double* angles[2] = {&g.half_angle_y, &g.half_angle_z};
    for (int k = 0; k < 2; ++k) {
      const std::string hf = field + ".half_angles[" + std::to_string(k) + "]";
      *angles[k] = r_.positive(half[k], hf) * u_.angle;
      if (*angles[k] >= kPi / 2) r_.fail(half[k], hf, "must be below 90 degrees (a cone about the glenoid normal)");
    }
    g.enabled = true;
  }

  void read_hand() {
    if (!root_["hand"]) return;
    const YAML::Node n = root_["hand"];
    r_.allow_only(n, {"body", "point"}, "hand");
    m_.hand_body = body(r_.require(n, "body", "hand"), "hand.body");
    m_.hand_point = r_.vec3(r_.require(n, "point", "hand"), "hand.point", u_.length, limits::kPosition);
  }

  void read_obstacles() {
    const YAML::Node list = root_["obstacles"];
    r_.expect_sequence(list, "obstacles");
    for (size_t i = 0; i < list.size(); ++i) {
      const YAML::Node n = list[i];
      std::string field = "obstacles[" + std::to_string(i) + "]";
      r_.allow_only(n, {"name", "body", "shape", "centre", "radius", "axis", "length", "side", "radii", "rotation",
                        "ring_radius", "tube_radius"},
                    field);
      Obstacle o;
      o.name = r_.text(r_.require(n, "name", field), field + ".name");
      field = "obstacles." + o.name;
      if (!obstacles_.add(o.name)) r_.fail(n["name"], field, "duplicate obstacle name");
      o.body = body(r_.require(n, "body", field), field + ".body");
      const YAML::Node shape = r_.require(n, "shape", field);
      const std::string s = r_.text(shape, field + ".shape");
      o.body_T_obstacle.translation = r_.vec3(r_.require(n, "centre", field), field + ".centre", u_.length, limits::kPosition);
      // Fields each shape takes besides name, body, shape and centre.
      auto only = [&](std::initializer_list<const char*> own) {
        for (const char* k : {"radius", "axis", "length", "side", "radii", "rotation", "ring_radius", "tube_radius"})
          if (n[k] && std::find_if(own.begin(), own.end(), [&](const char* o) { return std::string(o) == k; }) == own.end())
            r_.fail(n[k], field + "." + k, "a " + s + " has no such field");
      };
      auto size = [&](const char* key) {
        return r_.number(r_.require(n, key, field), field + "." + key, u_.length, limits::kSize);
      };
      // Frame with z along `axis` and x towards the side (or any perpendicular): cylinder, torus.
      auto axis_frame = [&]() {
        const YAML::Node axis_node = r_.require(n, "axis", field);
        Vec3 axis = direction(axis_node, field + ".axis");
        Vec3 x = axis.unitOrthogonal();
        if (n["side"]) {
          Vec3 side = direction(n["side"], field + ".side");
          side -= side.dot(axis) * axis;
          if (side.norm() < 1e-9) r_.fail(n["side"], field + ".side", "must not be parallel to the axis");
          x = side.normalized();
          o.side = Vec3::UnitX();
        }
        o.body_T_obstacle.rotation.col(0) = x;
        o.body_T_obstacle.rotation.col(1) = axis.cross(x);
        o.body_T_obstacle.rotation.col(2) = axis;
      };
      if (s == "sphere") {
        only({"radius"});
        o.shape = ObstacleShape::sphere;
        o.radius = size("radius");
      } else if (s == "cylinder") {
        only({"radius", "axis", "length", "side"});
        o.shape = ObstacleShape::cylinder;
        o.radius = size("radius");
        o.length = size("length");
        axis_frame();
      } else if (s == "ellipsoid") {
        only({"radii", "rotation", "side"});
        o.shape = ObstacleShape::ellipsoid;
        o.radii = r_.vec3(r_.require(n, "radii", field), field + ".radii", u_.length, limits::kSize);
        if (n["rotation"]) o.body_T_obstacle.rotation = r_.rotation(n["rotation"], field + ".rotation");
        if (n["side"]) o.side = o.body_T_obstacle.rotation.transpose() * direction(n["side"], field + ".side");  // obstacle frame
      } else if (s == "torus") {
        only({"ring_radius", "tube_radius", "axis", "side"});
        o.shape = ObstacleShape::torus;
        o.ring_radius = size("ring_radius");
        o.radius = size("tube_radius");
        if (!(o.radius < o.ring_radius))
          r_.fail(n["tube_radius"], field + ".tube_radius", "must be smaller than ring_radius (the torus needs a hole)");
        axis_frame();
      } else {
        r_.fail(shape, field + ".shape",
                "unknown shape '" + s + "'" + suggest(s, {"sphere", "cylinder", "ellipsoid", "torus"}));
      }
      m_.obstacles.push_back(o);
    }
  }

  PathPoint point(const YAML::Node& n, const std::string& field) {
    r_.allow_only(n, {"body", "point"}, field);
    PathPoint p;
    p.body = body(r_.require(n, "body", field), field + ".body");
    p.position = r_.vec3(r_.require(n, "point", field), field + ".point", u_.length, limits::kPosition);
    return p;
  }

  void read_muscles() {
    const YAML::Node list = root_["muscles"];
    r_.expect_sequence(list, "muscles");
    for (size_t i = 0; i < list.size(); ++i) {
      const YAML::Node n = list[i];
      std::string field = "muscles[" + std::to_string(i) + "]";
      r_.allow_only(n, {"name", "pcsa", "max_stress", "lines"}, field);
      Muscle mu;
      mu.name = r_.text(r_.require(n, "name", field), field + ".name");
      field = "muscles." + mu.name;
      if (!muscles_.add(mu.name)) r_.fail(n["name"], field, "duplicate muscle name");
      mu.pcsa = r_.number(r_.require(n, "pcsa", field), field + ".pcsa", u_.area, limits::kPcsa);
      mu.max_stress = n["max_stress"] ? r_.number(n["max_stress"], field + ".max_stress", u_.stress, limits::kMaxStress)
                                      : m_.default_max_stress;
      const int muscle_index = static_cast<int>(m_.muscles.size());
      const YAML::Node lines = r_.require(n, "lines", field);
      r_.expect_sequence(lines, field + ".lines");
      if (lines.size() == 0) r_.fail(lines, field + ".lines", "a muscle needs at least one line");
      double fraction_sum = 0.0;
      int given = 0;
      for (size_t k = 0; k < lines.size(); ++k) {
        const YAML::Node ln = lines[k];
        std::string lf = field + ".lines[" + std::to_string(k) + "]";
        r_.allow_only(ln, {"name", "pcsa_fraction", "origin", "insertion", "path"}, lf);
        ActionLine line;
        line.name = r_.text(r_.require(ln, "name", lf), lf + ".name");
        lf = "lines." + line.name;
        if (!lines_.add(line.name)) r_.fail(ln["name"], lf, "duplicate line name");
        line.muscle = muscle_index;
        line.origin = point(r_.require(ln, "origin", lf), lf + ".origin");
        line.insertion = point(r_.require(ln, "insertion", lf), lf + ".insertion");
        line.pcsa_fraction = 1.0 / static_cast<double>(lines.size());
        if (ln["pcsa_fraction"]) {
          line.pcsa_fraction = r_.positive(ln["pcsa_fraction"], lf + ".pcsa_fraction");
          fraction_sum += line.pcsa_fraction;
          ++given;
        }
        if (ln["path"]) read_path(ln["path"], lf + ".path", line);
        // Derived: F_max = fraction · PCSA · σ_max (seed eq. 6.3) must be a force a muscle has.
        const std::string force = limits::check(line.pcsa_fraction * mu.pcsa * mu.max_stress, limits::kMuscleForce);
        if (!force.empty()) r_.fail(n["pcsa"], field + ".pcsa", "F_max of line " + line.name + " = pcsa_fraction · pcsa · max_stress " + force);
        mu.lines.push_back(static_cast<int>(m_.lines.size()));
        m_.lines.push_back(line);
      }
      if (given != 0 && (given != static_cast<int>(lines.size()) || std::abs(fraction_sum - 1.0) > 1e-6))
        r_.fail(lines, field + ".lines", "pcsa_fraction must be given for every line and add up to 1 (sum " +
                std::to_string(fraction_sum) + ")");
      m_.muscles.push_back(mu);
    }
  }

  void read_path(const YAML::Node& path, const std::string& field, ActionLine& line) {
    r_.expect_sequence(path, field);
    for (size_t e = 0; e < path.size(); ++e) {
      const YAML::Node pe = path[e];
      const std::string ef = field + "[" + std::to_string(e) + "]";
      r_.allow_only(pe, {"obstacle", "via"}, ef);
      PathElement element;
      if (pe["obstacle"] && !pe["via"]) {
        const std::string name = r_.text(pe["obstacle"], ef + ".obstacle");
        element.obstacle = obstacles_.find(name);
        if (element.obstacle < 0)
          r_.fail(pe["obstacle"], ef + ".obstacle", "unknown obstacle '" + name + "'" + suggest(name, obstacles_.names()));
        element.kind = PathElement::Kind::obstacle;
      } else if (pe["via"] && !pe["obstacle"]) {
        element.kind = PathElement::Kind::via;
        element.via = point(pe["via"], ef + ".via");
      } else {
        r_.fail(pe, ef, "expected either {obstacle: NAME} or {via: {body: B, point: [x, y, z]}}");
      }
      line.path.push_back(element);
    }
  }

  // A direction: three finite numbers, not all (nearly) zero, made unit length without
  // overflow (stableNorm), so [1e300, 1e300, 0] is the direction it says.
  Vec3 direction(const YAML::Node& node, const std::string& field) const {
    const Vec3 v = r_.vec3(node, field);
    const double length = v.stableNorm();
    if (!(length >= 1e-9)) r_.fail(node, field, "zero-length direction");
    return v / length;
  }

  const YamlReader& r_;
  const YAML::Node root_;
  Units u_;
  Model m_;
  NameIndex bodies_, joints_, obstacles_, muscles_, lines_;  // in Model order
};

}  // namespace

Model load_model_text(const std::string& text, const std::string& source_name) {
  const YamlReader reader(source_name);
  const YAML::Node root = reader.parse(text);
  try {
    return Loader(reader, root).load();
  } catch (const YAML::Exception& e) {  // e.g. a scalar where a map is expected, deep inside
    throw InputError(source_name, e.mark.line + 1, "", e.msg);
  }
}

Model load_model(const std::string& path) {
  // OpenSim models by their extension (model/osim_import.hpp); sinew's own YAML otherwise.
  if (path.size() > 5 && path.compare(path.size() - 5, 5, ".osim") == 0) return import_osim(path);
  return load_model_text(read_text_file(path, "", kLargestYamlFile), path);
}

Model load_default_model() { return load_model_text(kDefaultModelText, SINEW_DEFAULT_MODEL " (built in)"); }

Model load_model_or_default(const std::string& path) {
  return path.empty() ? load_default_model() : load_model(path);
}

}  // namespace sinew
