// Model file loader: YAML text -> validated Model in SI units (docs/model_file.md).
#include "sinew/model/load_model.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <stdexcept>

#include "sinew/input_limits.hpp"
#include "sinew/io/text_file.hpp"
#include "sinew/kinematics/scapulothoracic.hpp"
#include "sinew/math/angles.hpp"
#include "sinew/model/name_index.hpp"
#include "sinew/model/near_names.hpp"
#include "sinew/model/osim_import.hpp"
#include "sinew/model/yaml_reader.hpp"
#include "sinew/wrapping/wrap_path.hpp"

namespace sinew {

extern const char* const kDefaultModelText;  // generated from models/default_arm.yaml

namespace {

// A glenoid centre closer than this to the joint centre gives no usable normal, m.
constexpr double kGlenoidMinimumDepth = 1e-4;
// A humerus shorter than this (GH centre to elbow centre) has no usable long axis, m.
constexpr double kShortestHumerus = 1e-4;
// A direction whose part perpendicular to another is shorter than this (relative) is parallel to it.
constexpr double kParallelTolerance = 1e-9;
// A direction whose length is within this of 1 is a unit vector written to full precision.
constexpr double kUnitRounding = 4 * std::numeric_limits<double>::epsilon();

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
    r_.allow_only(root_, {"sinew_model", "name", "units", "gravity", "max_stress", "functions", "bodies", "joints",
                          "scapulothoracic", "glenoid", "limits", "hand", "obstacles", "muscles", "import_notes"}, "");
    const double version = r_.number(r_.require(root_, "sinew_model", ""), "sinew_model");
    if (version != 1.0) r_.fail(root_["sinew_model"], "sinew_model", "unsupported format version (this sinew reads 1)");
    m_.name = r_.text(r_.require(root_, "name", ""), "name");
    m_.source_file = r_.file();
    u_ = read_units(r_, root_);
    if (root_["gravity"]) m_.gravity = r_.vec3(root_["gravity"], "gravity", 1.0, limits::kGravity);
    if (root_["max_stress"]) m_.default_max_stress = r_.number(root_["max_stress"], "max_stress", u_.stress, limits::kMaxStress);
    if (root_["functions"]) read_functions();
    read_bodies();
    read_joints();
    resolve_couplers();
    if (root_["scapulothoracic"]) read_scapulothoracic();
    if (root_["glenoid"]) read_glenoid();
    if (root_["limits"]) read_limits();
    read_hand();
    if (root_["obstacles"]) read_obstacles();
    if (root_["muscles"]) read_muscles();
    if (root_["import_notes"]) read_import_notes();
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

  // ---- Functions (docs/model_file.md, "Functions") ---------------------------------------
  // Numbers in SI (rad, m) whatever `units` says: one function may map an angle to a length.
  void read_functions() {
    const YAML::Node list = root_["functions"];
    r_.expect_sequence(list, "functions");
    for (size_t i = 0; i < list.size(); ++i) {
      const YAML::Node n = list[i];
      std::string field = "functions[" + std::to_string(i) + "]";
      r_.allow_only(n, {"name", "kind", "value", "slope", "intercept", "coefficients", "x", "y", "scale"}, field);
      const std::string name = r_.text(r_.require(n, "name", field), field + ".name");
      field = "functions." + name;
      if (!functions_.add(name)) r_.fail(n["name"], field, "duplicate function name");
      const YAML::Node kind = r_.require(n, "kind", field);
      const std::string k = r_.text(kind, field + ".kind");
      auto only = [&](std::initializer_list<const char*> keys) {
        for (const char* key : {"value", "slope", "intercept", "coefficients", "x", "y"}) {
          bool allowed = false;
          for (const char* a : keys) allowed = allowed || std::string(a) == key;
          if (n[key] && !allowed) r_.fail(n[key], field + "." + key, "a " + k + " function has no such field");
        }
      };
      auto value = [&](const char* key) { return r_.number(r_.require(n, key, field), field + "." + key, 1.0, limits::kFunctionValue); };
      ScalarFunction f;
      try {
        if (k == "constant") {
          only({"value"});
          f = make_constant(value("value"));
        } else if (k == "linear") {
          only({"slope", "intercept"});
          const double slope = value("slope");
          f = make_linear(slope, value("intercept"));
        } else if (k == "polynomial") {
          only({"coefficients"});
          f = make_polynomial(numbers(r_.require(n, "coefficients", field), field + ".coefficients"));
        } else if (k == "piecewise_linear" || k == "simm_spline") {
          only({"x", "y"});
          std::vector<double> x = numbers(r_.require(n, "x", field), field + ".x");
          std::vector<double> y = numbers(r_.require(n, "y", field), field + ".y");
          f = k == "simm_spline" ? make_spline(std::move(x), std::move(y)) : make_piecewise_linear(std::move(x), std::move(y));
        } else {
          r_.fail(kind, field + ".kind", "unknown function kind '" + k + "'" +
                  suggest(k, {"constant", "linear", "polynomial", "piecewise_linear", "simm_spline"}));
        }
      } catch (const std::invalid_argument& e) {
        r_.fail(n, field, e.what());
      }
      if (n["scale"]) f.scale = r_.number(n["scale"], field + ".scale", 1.0, limits::kFunctionValue);
      // Knots closer than the values' rounding give slopes and spline terms that overflow.
      for (const std::vector<double>* terms : {&f.b, &f.c, &f.d})
        for (double t : *terms)
          if (!std::isfinite(t)) r_.fail(n, field, "knots too close for their values: the segment slopes overflow");
      m_.functions.push_back(std::move(f));
    }
  }

  // A non-empty list of numbers within limits::kFunctionValue.
  std::vector<double> numbers(const YAML::Node& node, const std::string& field) const {
    if (!node.IsSequence() || node.size() == 0) r_.fail(node, field, "expected a non-empty list of numbers");
    std::vector<double> out;
    out.reserve(node.size());
    for (size_t i = 0; i < node.size(); ++i)
      out.push_back(r_.number(node[i], field + "[" + std::to_string(i) + "]", 1.0, limits::kFunctionValue));
    return out;
  }

  int function(const YAML::Node& node, const std::string& field) const {
    const std::string name = r_.text(node, field);
    const int i = functions_.find(name);
    if (i < 0) r_.fail(node, field, "unknown function '" + name + "'" + suggest(name, functions_.names()));
    return i;
  }

  int coordinate(const YAML::Node& node, const std::string& field) const {
    const std::string name = r_.text(node, field);
    const int i = coordinates_.find(name);
    if (i < 0) r_.fail(node, field, "unknown coordinate '" + name + "'" + suggest(name, coordinates_.names()));
    return i;
  }

  // ---- Joints and coordinates -------------------------------------------------------------
  // A coordinate of `joint`: range and default in the angle unit (rotational) or the length
  // unit (translational); who drives it. `listed`: an entry of a general joint's list, which
  // names itself and says what it measures.
  void read_coordinate(const YAML::Node& n, std::string name, int joint, bool listed) {
    std::string field = "joints." + m_.joints[joint].name + ".coordinates" + (listed ? "" : ".") + name;
    if (listed) {
      r_.allow_only(n, {"name", "motion", "range", "default", "clamped", "driver", "coupled_to", "function"}, field);
      name = r_.text(r_.require(n, "name", field), field + ".name");
      field = "joints." + m_.joints[joint].name + ".coordinates." + name;
    } else {
      r_.allow_only(n, {"range", "default", "clamped", "driver", "coupled_to", "function"}, field);
    }
    Coordinate c;
    c.name = name;
    c.joint = joint;
    if (!coordinates_.add(name)) r_.fail(listed ? n["name"] : n, field, "duplicate coordinate name");
    if (listed && n["motion"]) {
      const std::string motion = r_.text(n["motion"], field + ".motion");
      if (motion == "translational") c.motion = CoordinateMotion::translational;
      else if (motion != "rotational")
        r_.fail(n["motion"], field + ".motion", "unknown motion '" + motion + "'" + suggest(motion, {"rotational", "translational"}));
    }
    const bool angle = c.motion == CoordinateMotion::rotational;
    const double unit = angle ? u_.angle : u_.length;
    const limits::Bounds& bounds = angle ? limits::kAngle : limits::kPosition;
    const YAML::Node range = r_.require(n, "range", field);
    if (!range.IsSequence() || range.size() != 2) r_.fail(range, field + ".range", "expected [lower, upper]");
    c.lower = r_.number(range[0], field + ".range[0]", unit, limits::kCoordinateRange);
    c.upper = r_.number(range[1], field + ".range[1]", unit, limits::kCoordinateRange);
    if (!(c.lower < c.upper)) r_.fail(range, field + ".range", "lower limit must be below the upper limit");
    c.default_value = n["default"] ? r_.number(n["default"], field + ".default", unit, bounds) : 0.0;
    if (c.default_value < c.lower || c.default_value > c.upper)
      r_.fail(n["default"], field + ".default", "default lies outside the range");
    if (n["clamped"]) c.clamped = flag(n["clamped"], field + ".clamped");
    if (n["driver"]) {
      const std::string d = r_.text(n["driver"], field + ".driver");
      if (d == "locked") c.driver = CoordinateDriver::locked;
      else if (d == "coupled") c.driver = CoordinateDriver::coupled;
      else if (d != "user")
        r_.fail(n["driver"], field + ".driver", "unknown driver '" + d + "'" + suggest(d, {"user", "locked", "coupled"}) +
                (d == "scapulothoracic" ? " (the scapulothoracic section sets it)" : ""));
    }
    const int index = static_cast<int>(m_.coordinates.size());
    if (c.driver == CoordinateDriver::coupled) {
      const YAML::Node to = r_.require(n, "coupled_to", field);
      pending_couplers_.push_back({index, to, r_.require(n, "function", field), field});
    } else {
      for (const char* key : {"coupled_to", "function"})
        if (n[key]) r_.fail(n[key], field + "." + key, "only a coordinate with 'driver: coupled' has this field");
    }
    m_.coordinates.push_back(c);
  }

  bool flag(const YAML::Node& node, const std::string& field) const {
    const std::string v = r_.text(node, field);
    if (v == "true") return true;
    if (v == "false") return false;
    r_.fail(node, field, "expected true or false, got '" + v + "'");
  }

  // One elementary motion of a general joint (model.hpp, JointAxis).
  JointAxis read_axis(const YAML::Node& n, const std::string& field, const Joint& j) {
    r_.allow_only(n, {"motion", "axis", "coordinate", "constant", "function"}, field);
    JointAxis a;
    const std::string motion = r_.text(r_.require(n, "motion", field), field + ".motion");
    if (motion == "translation") a.motion = JointAxis::Motion::translation;
    else if (motion != "rotation")
      r_.fail(n["motion"], field + ".motion", "unknown motion '" + motion + "'" + suggest(motion, {"rotation", "translation"}));
    a.axis = unit_direction(r_.require(n, "axis", field), field + ".axis");
    if (n["coordinate"] && !n["constant"]) {
      a.coordinate = coordinate(n["coordinate"], field + ".coordinate");
      if (a.coordinate < j.first_coordinate || a.coordinate >= j.first_coordinate + j.coordinate_count)
        r_.fail(n["coordinate"], field + ".coordinate", "not a coordinate of joint '" + j.name + "'");
      if (n["function"]) a.function = function(n["function"], field + ".function");
    } else if (n["constant"] && !n["coordinate"]) {
      const bool rotation = a.motion == JointAxis::Motion::rotation;
      a.constant = r_.number(n["constant"], field + ".constant", rotation ? u_.angle : u_.length,
                             rotation ? limits::kAngle : limits::kPosition);
      if (n["function"]) r_.fail(n["function"], field + ".function", "a constant axis has no function");
    } else {
      r_.fail(n, field, "expected either a coordinate (with an optional function) or a constant");
    }
    return a;
  }

  void read_joints() {
    const YAML::Node list = r_.require(root_, "joints", "");
    r_.expect_sequence(list, "joints");
    for (size_t i = 0; i < list.size(); ++i) {
      const YAML::Node n = list[i];
      std::string field = "joints[" + std::to_string(i) + "]";
      r_.allow_only(n, {"name", "type", "parent", "child", "reference", "local", "coordinates", "axes"}, field);
      Joint j;
      j.name = r_.text(r_.require(n, "name", field), field + ".name");
      field = "joints." + j.name;
      if (!joints_.add(j.name)) r_.fail(n["name"], field, "duplicate joint name");
      const YAML::Node type = r_.require(n, "type", field);
      const std::string t = r_.text(type, field + ".type");
      if (t == "ball") j.type = JointType::ball;
      else if (t == "hinge") j.type = JointType::hinge;
      else if (t == "weld") j.type = JointType::weld;
      else if (t == "custom") j.type = JointType::custom;
      else r_.fail(type, field + ".type", "unknown joint type '" + t + "'" + suggest(t, {"ball", "hinge", "weld", "custom"}));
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
      if (n["axes"]) {
        read_general_joint(n, field, index);
        continue;
      }
      if (j.type == JointType::custom) r_.require(n, "axes", field);
      if (j.type == JointType::weld) {
        if (n["coordinates"]) r_.fail(n["coordinates"], field + ".coordinates", "a weld joint has no coordinates");
        continue;
      }
      // The short forms: a ball turns about z, y, x (θ, φ, ψ; SPEC §1), a hinge about z.
      const YAML::Node coords = r_.require(n, "coordinates", field);
      if (j.type == JointType::ball) {
        r_.allow_only(coords, {"z", "y", "x"}, field + ".coordinates");
        const char* axes[3] = {"z", "y", "x"};
        const Vec3 units[3] = {Vec3::UnitZ(), Vec3::UnitY(), Vec3::UnitX()};
        for (int k = 0; k < 3; ++k) {
          JointAxis a;
          a.axis = units[k];
          a.coordinate = static_cast<int>(m_.coordinates.size());
          m_.joints[index].axes.push_back(a);
          read_coordinate(r_.require(coords, axes[k], field + ".coordinates"), j.name + "." + axes[k], index, false);
        }
        m_.joints[index].coordinate_count = 3;
      } else {
        r_.allow_only(coords, {j.name.c_str()}, field + ".coordinates");
        JointAxis a;
        a.coordinate = static_cast<int>(m_.coordinates.size());
        m_.joints[index].axes.push_back(a);
        read_coordinate(r_.require(coords, j.name, field + ".coordinates"), j.name, index, false);
        m_.joints[index].coordinate_count = 1;
      }
    }
    for (size_t b = 0; b < m_.bodies.size(); ++b)
      if (m_.bodies[b].parent >= 0 && m_.bodies[b].joint < 0)
        r_.fail(list, "joints", "body '" + m_.bodies[b].name + "' has no joint to its parent '" +
                m_.bodies[m_.bodies[b].parent].name + "'");
  }

  // The general form: a list of coordinates and the axes they move (OpenSim's CustomJoint).
  // `type` is then the joint's label; ball, hinge and weld still hold 3, 1 and 0 coordinates.
  void read_general_joint(const YAML::Node& n, const std::string& field, int index) {
    Joint& j = m_.joints[index];
    if (n["coordinates"]) {
      const YAML::Node coords = n["coordinates"];
      if (!coords.IsSequence())
        r_.fail(coords, field + ".coordinates", "with 'axes', expected a list of coordinates [{name: ..., range: ...}]");
      for (size_t k = 0; k < coords.size(); ++k) {
        std::string label = "[";
        label += std::to_string(k);
        label += "]";
        read_coordinate(coords[k], label, index, true);
      }
      m_.joints[index].coordinate_count = static_cast<int>(coords.size());
    }
    const int expected = j.type == JointType::ball ? 3 : j.type == JointType::hinge ? 1 : j.type == JointType::weld ? 0 : -1;
    if (expected >= 0 && j.coordinate_count != expected)
      r_.fail(n["type"], field + ".type", "a " + r_.text(n["type"], field + ".type") + " joint has " + std::to_string(expected) +
              " coordinate" + (expected == 1 ? "" : "s") + ", not " + std::to_string(j.coordinate_count));
    const YAML::Node axes = n["axes"];
    r_.expect_sequence(axes, field + ".axes");
    bool translated = false;
    for (size_t k = 0; k < axes.size(); ++k) {
      const std::string af = field + ".axes[" + std::to_string(k) + "]";
      const JointAxis a = read_axis(axes[k], af, m_.joints[index]);
      // forward_kinematics composes the rotations in sequence and adds the translations in the
      // reference frame: rotations first, as OpenSim's SpatialTransform orders them.
      if (a.motion == JointAxis::Motion::translation) translated = true;
      else if (translated) r_.fail(axes[k], af + ".motion", "rotations come before translations");
      m_.joints[index].axes.push_back(a);
    }
  }

  // Couplers in an order that computes every independent coordinate before it is used
  // (model.hpp, CoordinateCoupler): coordinate order, a coupler waiting for the one that
  // sets its independent coordinate.
  void resolve_couplers() {
    std::vector<int> coupled_by(m_.coordinates.size(), -1);  // pending index
    std::vector<int> independent(pending_couplers_.size());
    for (size_t i = 0; i < pending_couplers_.size(); ++i) {
      const PendingCoupler& p = pending_couplers_[i];
      independent[i] = coordinate(p.coupled_to, p.field + ".coupled_to");
      if (independent[i] == p.dependent) r_.fail(p.coupled_to, p.field + ".coupled_to", "a coordinate cannot follow itself");
      coupled_by[p.dependent] = static_cast<int>(i);
    }
    if (pending_couplers_.size() > static_cast<size_t>(kMaxCouplers))
      r_.fail(pending_couplers_[kMaxCouplers].coupled_to, pending_couplers_[kMaxCouplers].field,
              "more than " + std::to_string(kMaxCouplers) + " coupled coordinates");
    std::vector<bool> done(pending_couplers_.size(), false);
    for (size_t placed = 0; placed < pending_couplers_.size();) {
      bool progress = false;
      for (size_t i = 0; i < pending_couplers_.size(); ++i) {
        if (done[i]) continue;
        const int waits_for = coupled_by[independent[i]];
        if (waits_for >= 0 && !done[waits_for]) continue;
        const PendingCoupler& p = pending_couplers_[i];
        m_.couplers.push_back({p.dependent, independent[i], function(p.function, p.field + ".function")});
        done[i] = true;
        ++placed;
        progress = true;
      }
      if (!progress) {
        size_t first = 0;
        while (done[first]) ++first;
        r_.fail(pending_couplers_[first].coupled_to, pending_couplers_[first].field + ".coupled_to",
                "the couplings form a cycle");
      }
    }
  }

  // The regression driving the clavicle too (model.hpp, ScapularRhythm):
  //   clavicle: {protraction: {offset, elevation, plane}, elevation: {offset, elevation, plane}}
  void read_clavicle_rhythm(const YAML::Node& n, const std::string& field) {
    Scapulothoracic& s = m_.scapulothoracic;
    if (!s.rhythm.regression)
      r_.fail(n, field, "the clavicle follows the regression form only: give the rhythm's elevation and plane too");
    r_.allow_only(n, {"protraction", "elevation", "scapula_protraction"}, field);
    s.clavicle_joint = m_.bodies[m_.joints[s.joint].parent].joint;
    s.rhythm.clavicle = true;
    auto terms = [&](const char* key) {
      const std::string f = field + "." + key;
      const YAML::Node t = r_.require(n, key, field);
      r_.allow_only(t, {"offset", "elevation", "plane"}, f);
      RhythmTerms out;
      out.offset = r_.number(r_.require(t, "offset", f), f + ".offset", u_.angle, limits::kAngle);
      if (t["elevation"]) out.elevation = r_.number(t["elevation"], f + ".elevation", 1.0, limits::kRhythmRatio);
      if (t["plane"]) out.plane = r_.number(t["plane"], f + ".plane", 1.0, limits::kRhythmRatio);
      return out;
    };
    s.rhythm.clavicle_protraction = terms("protraction");
    s.rhythm.clavicle_elevation = terms("elevation");
    if (n["scapula_protraction"]) {
      s.rhythm.protraction = true;
      s.rhythm.scapula_protraction = terms("scapula_protraction");
    }
  }

  void read_scapulothoracic() {
    const YAML::Node n = root_["scapulothoracic"];
    const std::string field = "scapulothoracic";
    r_.allow_only(n, {"joint", "scapula", "humerus", "thorax", "guide_points", "rhythm", "conoid"}, field);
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
      r_.allow_only(rh, {"offset", "ratio", "elevation", "plane", "clavicle"}, field + ".rhythm");
      if (rh["offset"]) s.rhythm.offset = r_.number(rh["offset"], field + ".rhythm.offset", u_.angle, limits::kAngle);
      if (rh["ratio"]) s.rhythm.ratio = r_.number(rh["ratio"], field + ".rhythm.ratio", 1.0, limits::kRhythmRatio);
      // The regression form (model.hpp, ScapularRhythm): elevation and plane coefficients.
      s.rhythm.regression = rh["elevation"] || rh["plane"];
      if (s.rhythm.regression && rh["ratio"])
        r_.fail(rh["ratio"], field + ".rhythm.ratio",
                "a rhythm is either {offset, ratio} (AC.z) or {offset, elevation, plane} (the regression), not both");
      if (rh["elevation"])
        s.rhythm.elevation = r_.number(rh["elevation"], field + ".rhythm.elevation", 1.0, limits::kRhythmRatio);
      if (rh["plane"]) s.rhythm.plane = r_.number(rh["plane"], field + ".rhythm.plane", 1.0, limits::kRhythmRatio);
      if (rh["clavicle"]) read_clavicle_rhythm(rh["clavicle"], field + ".rhythm.clavicle");
    }
    if (n["conoid"]) {
      const YAML::Node c = n["conoid"];
      const std::string cf = field + ".conoid";
      r_.allow_only(c, {"origin", "insertion"}, cf);
      s.conoid.enabled = true;
      s.conoid.origin_body = m_.joints[s.joint].parent;
      s.conoid.origin = r_.vec3(r_.require(c, "origin", cf), cf + ".origin", u_.length, limits::kPosition);
      s.conoid.insertion = r_.vec3(r_.require(c, "insertion", cf), cf + ".insertion", u_.length, limits::kPosition);
    }
    const Joint& j = m_.joints[s.joint];
    for (int k = 0; k < j.coordinate_count; ++k) {
      Coordinate& c = m_.coordinates[j.first_coordinate + k];
      if (c.driver != CoordinateDriver::user)
        r_.fail(joint, field + ".joint", "coordinate '" + c.name + "' of joint '" + jn + "' is " + to_string(c.driver) +
                ": the scapulothoracic contact sets all of the joint's coordinates");
      c.driver = CoordinateDriver::scapulothoracic;
    }
    if (s.rhythm.clavicle) {
      const std::string problem = clavicle_rhythm_problem(m_);
      if (!problem.empty()) r_.fail(n["rhythm"]["clavicle"], field + ".rhythm.clavicle", problem);
      set_scapular_rhythm(m_, s.rhythm);
    }
    // Couplings are applied before the contact is solved (evaluate.cpp): none may follow it.
    for (const CoordinateCoupler& k : m_.couplers)
      if (m_.coordinates[k.independent].driver == CoordinateDriver::scapulothoracic)
        r_.fail(joint, field + ".joint", "coordinate '" + m_.coordinates[k.dependent].name + "' is coupled to '" +
                m_.coordinates[k.independent].name + "', which the scapulothoracic contact solves after the couplings are applied");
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

  // Humerothoracic range of motion (model.hpp, HumerothoracicLimits).
  void read_limits() {
    const YAML::Node n = root_["limits"];
    r_.expect_map(n, "limits");
    r_.allow_only(n, {"humerothoracic"}, "limits");
    if (!n["humerothoracic"]) return;
    const std::string field = "limits.humerothoracic";
    const YAML::Node h = n["humerothoracic"];
    r_.expect_map(h, field);
    r_.allow_only(h, {"humerus", "elbow", "max_elevation", "rotation", "clear_of_thorax"}, field);
    HumerothoracicLimits& l = m_.limits.humerothoracic;
    l.humerus = body(r_.require(h, "humerus", field), field + ".humerus");
    const YAML::Node elbow = r_.require(h, "elbow", field);
    const std::string en = r_.text(elbow, field + ".elbow");
    l.elbow = m_.joint_index(en);
    if (l.elbow < 0) {
      std::vector<std::string> names;
      for (auto& j : m_.joints) names.push_back(j.name);
      r_.fail(elbow, field + ".elbow", "unknown joint '" + en + "'" + suggest(en, names));
    }
    if (m_.joints[l.elbow].parent != l.humerus)
      r_.fail(elbow, field + ".elbow", "joint '" + en + "' is not on body '" + m_.bodies[l.humerus].name +
              "' (its centre ends the humeral long axis)");
    const Vec3 axis = m_.joints[l.elbow].parent_T_reference.translation;
    if (axis.norm() < kShortestHumerus)
      r_.fail(elbow, field + ".elbow", "the centre of joint '" + en + "' coincides with the origin of body '" +
              m_.bodies[l.humerus].name + "': the humerus has no long axis");
    l.length = axis.norm();
    l.long_axis = axis / l.length;

    // [plane, max elevation] vertices.
    const std::string ef = field + ".max_elevation";
    const YAML::Node e = r_.require(h, "max_elevation", field);
    r_.expect_sequence(e, ef);
    if (e.size() == 0) r_.fail(e, ef, "needs at least one [plane, max elevation] vertex");
    for (std::size_t k = 0; k < e.size(); ++k) {
      const std::string vf = ef + "[" + std::to_string(k) + "]";
      if (!e[k].IsSequence() || e[k].size() != 2) r_.fail(e[k], vf, "expected [plane, max elevation]");
      const double plane = r_.number(e[k][0], vf + "[0]", u_.angle, limits::kAngle);
      const double top = r_.number(e[k][1], vf + "[1]", u_.angle, limits::kAngle);
      if (!(top > 0.0 && top < kPi))
        r_.fail(e[k][1], vf + "[1]", "the maximum elevation must lie in (0, 180) degrees (the hanging arm is allowed, "
                "straight up has no axial rotation)");
      if (k > 0 && !(plane > l.planes.back()))
        r_.fail(e[k][0], vf + "[0]", "planes must increase from one vertex to the next");
      if (k > 0 && !(plane - l.planes.front() < 2.0 * kPi))
        r_.fail(e[k][0], vf + "[0]", "the vertices' planes must span less than a turn (the last joins the first)");
      l.planes.push_back(plane);
      l.max_elevations.push_back(top);
    }

    // [elevation, max internal, max external] rows.
    const std::string rf = field + ".rotation";
    const YAML::Node rot = r_.require(h, "rotation", field);
    r_.expect_sequence(rot, rf);
    if (rot.size() == 0) r_.fail(rot, rf, "needs at least one [elevation, internal, external] row");
    for (std::size_t k = 0; k < rot.size(); ++k) {
      const std::string vf = rf + "[" + std::to_string(k) + "]";
      if (!rot[k].IsSequence() || rot[k].size() != 3) r_.fail(rot[k], vf, "expected [elevation, internal, external]");
      const double elevation = r_.number(rot[k][0], vf + "[0]", u_.angle, limits::kAngle);
      if (!(elevation >= 0.0 && elevation <= kPi)) r_.fail(rot[k][0], vf + "[0]", "the elevation must lie in [0, 180] degrees");
      if (k > 0 && !(elevation > l.rotation_elevations.back()))
        r_.fail(rot[k][0], vf + "[0]", "elevations must increase from one row to the next");
      double range[2];
      for (int j = 0; j < 2; ++j) {
        range[j] = r_.number(rot[k][j + 1], vf + "[" + std::to_string(j + 1) + "]", u_.angle, limits::kAngle);
        if (!(range[j] >= 0.0 && range[j] < kPi))
          r_.fail(rot[k][j + 1], vf + "[" + std::to_string(j + 1) + "]",
                  std::string("the largest ") + (j == 0 ? "internal" : "external") +
                      " rotation is a magnitude in [0, 180) degrees");
      }
      l.rotation_elevations.push_back(elevation);
      l.max_internal.push_back(range[0]);
      l.max_external.push_back(range[1]);
    }

    if (h["clear_of_thorax"]) {
      l.clear_of_thorax = flag(h["clear_of_thorax"], field + ".clear_of_thorax");
      if (l.clear_of_thorax && !m_.scapulothoracic.enabled)
        r_.fail(h["clear_of_thorax"], field + ".clear_of_thorax",
                "needs the scapulothoracic section: the thorax is its ellipsoid");
    }
    l.enabled = true;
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
      r_.allow_only(n, {"name", "body", "shape", "centre", "rotation", "radius", "axis", "length", "side", "radii",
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
      // The obstacle frame given whole (as a written model gives it), or, for the shapes with an
      // axis, built from it.
      const bool rotated = static_cast<bool>(n["rotation"]);
      if (rotated) {
        if (n["axis"]) r_.fail(n["axis"], field + ".axis", "give either 'rotation' or 'axis', not both");
        o.body_T_obstacle.rotation = r_.rotation(n["rotation"], field + ".rotation");
      }
      // Fields each shape takes besides name, body, shape, centre and rotation.
      auto only = [&](std::initializer_list<const char*> own) {
        for (const char* k : {"radius", "axis", "length", "side", "radii", "ring_radius", "tube_radius"})
          if (n[k] && std::find_if(own.begin(), own.end(), [&](const char* o) { return std::string(o) == k; }) == own.end())
            r_.fail(n[k], field + "." + k, "a " + s + " has no such field");
      };
      auto size = [&](const char* key) {
        return r_.number(r_.require(n, key, field), field + "." + key, u_.length, limits::kSize);
      };
      // Cylinder and torus: with `rotation`, the axis is the frame's z and `side` a direction in
      // the obstacle frame square to it; else z along `axis` and x towards `side` (body frame;
      // its component square to the axis), or any perpendicular.
      auto axial_frame = [&]() {
        if (rotated) {
          if (n["side"]) {
            const Vec3 side = unit_direction(n["side"], field + ".side");
            if (std::abs(side.z()) > kParallelTolerance)
              r_.fail(n["side"], field + ".side", "with 'rotation', the side is in the obstacle frame: perpendicular to its z axis");
            o.side = side;
          }
          return;
        }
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
        axial_frame();
      } else if (s == "ellipsoid") {
        only({"radii", "side"});
        o.shape = ObstacleShape::ellipsoid;
        o.radii = r_.vec3(r_.require(n, "radii", field), field + ".radii", u_.length, limits::kSize);
        // The side in the obstacle frame (the body frame when no rotation is given).
        if (n["side"]) o.side = unit_direction(n["side"], field + ".side");
      } else if (s == "torus") {
        only({"ring_radius", "tube_radius", "axis", "side"});
        o.shape = ObstacleShape::torus;
        o.ring_radius = size("ring_radius");
        o.radius = size("tube_radius");
        if (!(o.radius < o.ring_radius))
          r_.fail(n["tube_radius"], field + ".tube_radius", "must be smaller than ring_radius (the torus needs a hole)");
        axial_frame();
      } else {
        r_.fail(shape, field + ".shape",
                "unknown shape '" + s + "'" + suggest(s, {"sphere", "cylinder", "ellipsoid", "torus"}));
      }
      m_.obstacles.push_back(o);
    }
  }

  // A path point: fixed, moving (OpenSim's MovingPathPoint) and, between the ends, conditional
  // (ConditionalPathPoint). The moving functions give the point in `frame`; `point` holds the
  // components no function gives.
  PathPoint point(const YAML::Node& n, const std::string& field, bool end) {
    r_.allow_only(n, {"body", "point", "moving", "active"}, field);
    PathPoint p;
    p.body = body(r_.require(n, "body", field), field + ".body");
    p.position = r_.vec3(r_.require(n, "point", field), field + ".point", u_.length, limits::kPosition);
    if (n["moving"]) {
      const YAML::Node mv = n["moving"];
      const std::string mf = field + ".moving";
      r_.allow_only(mv, {"coordinate", "frame", "x", "y", "z"}, mf);
      p.moving_coordinate = coordinate(r_.require(mv, "coordinate", mf), mf + ".coordinate");
      if (mv["frame"]) p.body_T_frame = frame(mv["frame"], mf + ".frame");
      bool any = false;
      for (int k = 0; k < 3; ++k) {
        const char key[2] = {"xyz"[k], '\0'};
        if (!mv[key]) continue;
        p.moving_function[k] = function(mv[key], mf + "." + key);
        any = true;
      }
      if (!any) r_.fail(mv, mf, "a moving point needs a function for at least one of x, y, z");
    }
    if (n["active"]) {
      const YAML::Node ac = n["active"];
      const std::string af = field + ".active";
      if (end) r_.fail(ac, af, "an origin or insertion is always on the path (only via points may be conditional)");
      r_.allow_only(ac, {"coordinate", "range"}, af);
      p.active_coordinate = coordinate(r_.require(ac, "coordinate", af), af + ".coordinate");
      const bool angle = m_.coordinates[p.active_coordinate].motion == CoordinateMotion::rotational;
      const YAML::Node range = r_.require(ac, "range", af);
      if (!range.IsSequence() || range.size() != 2) r_.fail(range, af + ".range", "expected [lower, upper]");
      p.active_lower = r_.number(range[0], af + ".range[0]", angle ? u_.angle : u_.length, limits::kCoordinateRange);
      p.active_upper = r_.number(range[1], af + ".range[1]", angle ? u_.angle : u_.length, limits::kCoordinateRange);
      if (!(p.active_lower <= p.active_upper)) r_.fail(range, af + ".range", "lower limit must not exceed the upper limit");
    }
    return p;
  }

  void read_muscles() {
    const YAML::Node list = root_["muscles"];
    r_.expect_sequence(list, "muscles");
    for (size_t i = 0; i < list.size(); ++i) {
      const YAML::Node n = list[i];
      std::string field = "muscles[" + std::to_string(i) + "]";
      r_.allow_only(n, {"name", "pcsa", "max_stress", "optimal_fibre_length", "tendon_slack_length", "pennation_angle", "lines"},
                    field);
      Muscle mu;
      mu.name = r_.text(r_.require(n, "name", field), field + ".name");
      field = "muscles." + mu.name;
      if (!muscles_.add(mu.name)) r_.fail(n["name"], field, "duplicate muscle name");
      mu.pcsa = r_.number(r_.require(n, "pcsa", field), field + ".pcsa", u_.area, limits::kPcsa);
      mu.max_stress = n["max_stress"] ? r_.number(n["max_stress"], field + ".max_stress", u_.stress, limits::kMaxStress)
                                      : m_.default_max_stress;
      // Fibre and tendon properties, kept for fibre dynamics (model.hpp, Muscle).
      if (n["optimal_fibre_length"])
        mu.optimal_fibre_length = r_.number(n["optimal_fibre_length"], field + ".optimal_fibre_length", u_.length, limits::kMuscleLength);
      if (n["tendon_slack_length"])
        mu.tendon_slack_length = r_.number(n["tendon_slack_length"], field + ".tendon_slack_length", u_.length, limits::kMuscleLength);
      if (n["pennation_angle"])
        mu.pennation_angle = r_.number(n["pennation_angle"], field + ".pennation_angle", u_.angle, limits::kPennation);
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
        line.origin = point(r_.require(ln, "origin", lf), lf + ".origin", true);
        line.insertion = point(r_.require(ln, "insertion", lf), lf + ".insertion", true);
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
    int in_stretch = 0;  // obstacles since the last point always on the path (wrap_path.hpp)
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
        if (++in_stretch > kMaxSubpathObstacles)
          r_.fail(pe, ef, "more than " + std::to_string(kMaxSubpathObstacles) +
                  " obstacles between two points that are always on the path");
      } else if (pe["via"] && !pe["obstacle"]) {
        element.kind = PathElement::Kind::via;
        element.via = point(pe["via"], ef + ".via", false);
        if (element.via.active_coordinate < 0) in_stretch = 0;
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

  // A coupled coordinate, resolved once every coordinate is known.
  struct PendingCoupler {
    int dependent;
    YAML::Node coupled_to, function;
    std::string field;
  };

  // A direction as written when it is a unit vector to within rounding (so a written model
  // reads back bit for bit), else normalised.
  Vec3 unit_direction(const YAML::Node& node, const std::string& field) const {
    const Vec3 v = r_.vec3(node, field);
    const double length = v.stableNorm();
    if (!(length >= 1e-9)) r_.fail(node, field, "zero-length direction");
    return std::abs(length - 1.0) <= kUnitRounding ? v : Vec3(v / length);
  }

  void read_import_notes() {
    const YAML::Node list = root_["import_notes"];
    r_.expect_sequence(list, "import_notes");
    for (size_t i = 0; i < list.size(); ++i) m_.import_notes.push_back(r_.text(list[i], "import_notes[" + std::to_string(i) + "]"));
  }

  const YamlReader& r_;
  const YAML::Node root_;
  Units u_;
  Model m_;
  NameIndex bodies_, joints_, coordinates_, functions_, obstacles_, muscles_, lines_;  // in Model order
  std::vector<PendingCoupler> pending_couplers_;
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
