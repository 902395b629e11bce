// Model -> sinew model file (docs/model_file.md), read back by load_model_text to the same Model.
#include "sinew/model/model_writer.hpp"

#include <cctype>
#include <charconv>
#include <ostream>
#include <sstream>
#include <unordered_set>
#include <vector>

namespace sinew {

namespace {

// The shortest decimal that reads back to the same double (std::to_chars' guarantee).
std::string num(double v) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, v);
  return std::string(buffer, result.ptr);
}

std::string vec(const Vec3& v) {
  std::string s = "[";
  for (int k = 0; k < 3; ++k) s.append(k ? ", " : "").append(num(v[k]));
  return s.append("]");
}

std::string numbers(const std::vector<double>& values) {
  std::string s = "[";
  for (std::size_t i = 0; i < values.size(); ++i) s.append(i ? ", " : "").append(num(values[i]));
  return s.append("]");
}

std::string rotation(const Mat3& r) {
  std::string s = "[";
  for (int k = 0; k < 3; ++k) s.append(k ? ", " : "").append(vec(r.row(k).transpose()));
  return s.append("]");
}

// A plain YAML scalar when that reads back as the same text (no indicator characters, not a
// word YAML takes for null or a boolean, not a number); otherwise double-quoted and escaped
// (YAML 1.2 §7.3.1).
std::string quoted(const std::string& s) {
  bool plain = !s.empty() && (std::isalpha(static_cast<unsigned char>(s[0])) || s[0] == '_');
  for (char c : s) plain = plain && (std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '.' || c == '-');
  static const std::unordered_set<std::string> words = {"null", "Null", "NULL", "true", "True", "TRUE", "false", "False",
                                                        "FALSE", "yes", "Yes", "YES", "no", "No", "NO", "on", "On",
                                                        "ON", "off", "Off", "OFF", "y", "Y", "n", "N"};
  if (plain && !words.count(s)) return s;
  std::string out = "\"";
  for (unsigned char c : s) {
    if (c == '"') out += "\\\"";
    else if (c == '\\') out += "\\\\";
    else if (c == '\n') out += "\\n";
    else if (c == '\t') out += "\\t";
    else if (c < 0x20 || c == 0x7f) {
      static const char* hex = "0123456789abcdef";
      out += "\\x";
      out += hex[c >> 4];
      out += hex[c & 15];
    } else {
      out += static_cast<char>(c);
    }
  }
  return out + "\"";
}

bool is_identity(const Transform& t) { return t.rotation == Mat3::Identity() && t.translation == Vec3::Zero(); }

std::string frame(const Transform& t) {
  std::string s = "{origin: " + vec(t.translation);
  if (t.rotation != Mat3::Identity()) s += ", rotation: " + rotation(t.rotation);
  return s + "}";
}

const char* joint_type(JointType t) {
  switch (t) {
    case JointType::ball: return "ball";
    case JointType::hinge: return "hinge";
    case JointType::weld: return "weld";
    case JointType::custom: return "custom";
  }
  return "custom";
}

const char* function_kind(FunctionKind k) {
  switch (k) {
    case FunctionKind::constant: return "constant";
    case FunctionKind::linear: return "linear";
    case FunctionKind::polynomial: return "polynomial";
    case FunctionKind::piecewise_linear: return "piecewise_linear";
    case FunctionKind::simm_spline: return "simm_spline";
  }
  return "constant";
}

class Writer {
 public:
  Writer(const Model& m, std::ostream& out) : m_(m), out_(out) {}

  void write() {
    if (!m_.source_file.empty()) {
      std::string source = m_.source_file;
      for (char& c : source)
        if (c == '\n' || c == '\r') c = ' ';
      out_ << "# Written by sinew from " << source << ".\n";
    }
    out_ << "# SI units throughout, every number to full precision: it reads back to the same model.\n";
    out_ << "sinew_model: 1\n";
    out_ << "name: " << quoted(m_.name) << "\n";
    out_ << "units: {length: m, angle: rad, area: m2, stress: Pa, mass: kg}\n";
    out_ << "gravity: " << vec(m_.gravity) << "\n";
    out_ << "max_stress: " << num(m_.default_max_stress) << "\n";
    name_functions();
    write_functions();
    write_bodies();
    write_joints();
    write_scapulothoracic();
    write_glenoid();
    write_limits();
    if (m_.hand_body >= 0)
      out_ << "hand: {body: " << quoted(m_.bodies[m_.hand_body].name) << ", point: " << vec(m_.hand_point) << "}\n";
    write_obstacles();
    write_muscles();
    if (!m_.import_notes.empty()) {
      out_ << "import_notes:\n";
      for (const std::string& note : m_.import_notes) out_ << "  - " << quoted(note) << "\n";
    }
  }

 private:
  // Each function is named after its first use ("r_elbow.rotation1", "TRIlong.path[2].x").
  void name_functions() {
    names_.assign(m_.functions.size(), "");
    std::unordered_set<std::string> taken;
    auto use = [&](int f, const std::string& name) {
      if (f < 0 || !names_[f].empty()) return;
      std::string n = name;
      for (int k = 2; taken.count(n); ++k) n = name + "_" + std::to_string(k);
      taken.insert(n);
      names_[f] = n;
    };
    for (const Joint& j : m_.joints) {
      int rotations = 0, translations = 0;
      for (const JointAxis& a : j.axes) {
        const bool rotation = a.motion == JointAxis::Motion::rotation;
        const int k = rotation ? ++rotations : ++translations;
        use(a.function, j.name + (rotation ? ".rotation" : ".translation") + std::to_string(k));
      }
    }
    for (const CoordinateCoupler& k : m_.couplers) use(k.function, m_.coordinates[k.dependent].name + ".coupling");
    for (const ActionLine& l : m_.lines) {
      auto point = [&](const PathPoint& p, const std::string& where) {
        for (int k = 0; k < 3; ++k) use(p.moving_function[k], l.name + "." + where + "." + "xyz"[k]);
      };
      point(l.origin, "origin");
      for (std::size_t e = 0; e < l.path.size(); ++e)
        if (l.path[e].kind == PathElement::Kind::via) point(l.path[e].via, "path[" + std::to_string(e) + "]");
      point(l.insertion, "insertion");
    }
    for (std::size_t f = 0; f < names_.size(); ++f) use(static_cast<int>(f), "function" + std::to_string(f));
  }

  void write_functions() {
    if (m_.functions.empty()) return;
    out_ << "functions:             # numbers in SI (rad, m)\n";
    for (std::size_t i = 0; i < m_.functions.size(); ++i) {
      const ScalarFunction& f = m_.functions[i];
      out_ << "  - {name: " << quoted(names_[i]) << ", kind: " << function_kind(f.kind);
      switch (f.kind) {
        case FunctionKind::constant: out_ << ", value: " << num(f.coefficients.at(0)); break;
        case FunctionKind::linear: out_ << ", slope: " << num(f.coefficients.at(0)) << ", intercept: " << num(f.coefficients.at(1)); break;
        case FunctionKind::polynomial: out_ << ", coefficients: " << numbers(f.coefficients); break;
        case FunctionKind::piecewise_linear:
        case FunctionKind::simm_spline: out_ << ",\n     x: " << numbers(f.x) << ",\n     y: " << numbers(f.y); break;
      }
      if (f.scale != 1.0) out_ << ", scale: " << num(f.scale);
      out_ << "}\n";
    }
  }

  void write_bodies() {
    out_ << "bodies:\n";
    for (const Body& b : m_.bodies) {
      out_ << "  - {name: " << quoted(b.name);
      if (b.parent >= 0) out_ << ", parent: " << quoted(m_.bodies[b.parent].name);
      out_ << ", mass: " << num(b.mass) << ", centre_of_mass: " << vec(b.centre_of_mass) << "}\n";
    }
  }

  // A ball joint about z, y, x or a hinge about z, coordinates named as the short form names
  // them, is written in the short form; anything else as its list of axes.
  bool short_form(const Joint& j) const {
    if (j.type == JointType::weld) return j.axes.empty() && j.coordinate_count == 0;
    const bool ball = j.type == JointType::ball;
    if (!(ball || j.type == JointType::hinge)) return false;
    const int n = ball ? 3 : 1;
    if (j.coordinate_count != n || static_cast<int>(j.axes.size()) != n) return false;
    const Vec3 units[3] = {Vec3::UnitZ(), Vec3::UnitY(), Vec3::UnitX()};
    const char* suffix[3] = {".z", ".y", ".x"};
    for (int k = 0; k < n; ++k) {
      const JointAxis& a = j.axes[k];
      const Coordinate& c = m_.coordinates[j.first_coordinate + k];
      if (a.motion != JointAxis::Motion::rotation || a.axis != units[k] || a.coordinate != j.first_coordinate + k ||
          a.function >= 0 || a.constant != 0.0 || c.motion != CoordinateMotion::rotational ||
          c.name != (ball ? j.name + suffix[k] : j.name))
        return false;
    }
    return true;
  }

  std::string coordinate_fields(const Coordinate& c, int index) const {
    std::string s = "range: [" + num(c.lower) + ", " + num(c.upper) + "], default: " + num(c.default_value);
    if (!c.clamped) s += ", clamped: false";
    if (c.driver == CoordinateDriver::locked) s += ", driver: locked";
    if (c.driver == CoordinateDriver::coupled)
      for (const CoordinateCoupler& k : m_.couplers)
        if (k.dependent == index)
          s += ", driver: coupled, coupled_to: " + quoted(m_.coordinates[k.independent].name) +
               ", function: " + quoted(names_[k.function]);
    return s;  // scapulothoracic: set by that section
  }

  void write_joints() {
    out_ << "joints:\n";
    for (const Joint& j : m_.joints) {
      out_ << "  - name: " << quoted(j.name) << "\n";
      out_ << "    type: " << joint_type(j.type) << "\n";
      out_ << "    parent: " << quoted(m_.bodies[j.parent].name) << "\n";
      out_ << "    child: " << quoted(m_.bodies[j.child].name) << "\n";
      out_ << "    reference: " << frame(j.parent_T_reference) << "\n";
      if (!is_identity(j.child_T_local)) out_ << "    local: " << frame(j.child_T_local) << "\n";
      if (short_form(j)) {
        if (j.type == JointType::weld) continue;
        out_ << "    coordinates:\n";
        for (int k = 0; k < j.coordinate_count; ++k) {
          const int c = j.first_coordinate + k;
          const std::string key = j.type == JointType::ball ? std::string(1, "zyx"[k]) : j.name;
          out_ << "      " << quoted(key) << ": {" << coordinate_fields(m_.coordinates[c], c) << "}\n";
        }
        continue;
      }
      if (j.coordinate_count > 0) {
        out_ << "    coordinates:\n";
        for (int k = 0; k < j.coordinate_count; ++k) {
          const int c = j.first_coordinate + k;
          const Coordinate& co = m_.coordinates[c];
          out_ << "      - {name: " << quoted(co.name);
          if (co.motion == CoordinateMotion::translational) out_ << ", motion: translational";
          out_ << ", " << coordinate_fields(co, c) << "}\n";
        }
      }
      out_ << "    axes:" << (j.axes.empty() ? " []" : "") << "\n";
      for (const JointAxis& a : j.axes) {
        out_ << "      - {motion: " << (a.motion == JointAxis::Motion::rotation ? "rotation" : "translation")
             << ", axis: " << vec(a.axis);
        if (a.coordinate >= 0) {
          out_ << ", coordinate: " << quoted(m_.coordinates[a.coordinate].name);
          if (a.function >= 0) out_ << ", function: " << quoted(names_[a.function]);
        } else {
          out_ << ", constant: " << num(a.constant);
        }
        out_ << "}\n";
      }
    }
  }

  void write_scapulothoracic() {
    const Scapulothoracic& s = m_.scapulothoracic;
    if (!s.enabled) return;
    out_ << "scapulothoracic:\n";
    out_ << "  joint: " << quoted(m_.joints[s.joint].name) << "\n";
    out_ << "  scapula: " << quoted(m_.bodies[s.scapula].name) << "\n";
    out_ << "  humerus: " << quoted(m_.bodies[s.humerus].name) << "\n";
    out_ << "  thorax: {body: " << quoted(m_.bodies[s.thorax.body].name) << ", centre: " << vec(s.thorax.centre)
         << ", radii: " << vec(s.thorax.radii) << "}\n";
    out_ << "  guide_points: [" << vec(s.guide_points[0]) << ", " << vec(s.guide_points[1]) << "]\n";
    if (s.rhythm.regression) {
      out_ << "  rhythm: {offset: " << num(s.rhythm.offset) << ", elevation: " << num(s.rhythm.elevation)
           << ", plane: " << num(s.rhythm.plane);
      auto terms = [&](const RhythmTerms& t) {
        return "{offset: " + num(t.offset) + ", elevation: " + num(t.elevation) + ", plane: " + num(t.plane) + "}";
      };
      if (s.rhythm.clavicle)
        out_ << ", clavicle: {protraction: " << terms(s.rhythm.clavicle_protraction)
             << ", elevation: " << terms(s.rhythm.clavicle_elevation)
             << (s.rhythm.protraction ? ", scapula_protraction: " + terms(s.rhythm.scapula_protraction) : std::string())
             << "}";
      out_ << "}\n";
    }
    else
      out_ << "  rhythm: {offset: " << num(s.rhythm.offset) << ", ratio: " << num(s.rhythm.ratio) << "}\n";
  }

  // The loader builds the glenoid frame from the centre and the superior direction; its y axis
  // is that direction (model.hpp, Glenoid).
  void write_glenoid() {
    const Glenoid& g = m_.glenoid;
    if (!g.enabled) return;
    out_ << "glenoid:\n";
    out_ << "  joint: " << quoted(m_.joints[g.joint].name) << "\n";
    out_ << "  centre: " << vec(g.centre) << "\n";
    out_ << "  superior: " << vec(g.parent_T_glenoid.rotation.col(1)) << "\n";
    out_ << "  half_angles: [" << num(g.half_angle_y) << ", " << num(g.half_angle_z) << "]\n";
  }

  void write_limits() {
    const HumerothoracicLimits& h = m_.limits.humerothoracic;
    if (!h.enabled) return;
    out_ << "limits:\n  humerothoracic:\n";
    out_ << "    humerus: " << quoted(m_.bodies[h.humerus].name) << "\n";
    out_ << "    elbow: " << quoted(m_.joints[h.elbow].name) << "\n";
    out_ << "    max_elevation:\n";
    for (std::size_t k = 0; k < h.planes.size(); ++k)
      out_ << "      - [" << num(h.planes[k]) << ", " << num(h.max_elevations[k]) << "]\n";
    out_ << "    rotation:\n";
    for (std::size_t k = 0; k < h.rotation_elevations.size(); ++k)
      out_ << "      - [" << num(h.rotation_elevations[k]) << ", " << num(h.max_internal[k]) << ", "
           << num(h.max_external[k]) << "]\n";
    out_ << "    clear_of_thorax: " << (h.clear_of_thorax ? "true" : "false") << "\n";
  }

  void write_obstacles() {
    if (m_.obstacles.empty()) return;
    out_ << "obstacles:\n";
    for (const Obstacle& o : m_.obstacles) {
      out_ << "  - {name: " << quoted(o.name) << ", body: " << quoted(m_.bodies[o.body].name);
      // The frame is written whole, last; a cylinder's or torus's needs it (its axis is the
      // frame's z), and every side is then read in the obstacle frame.
      const char* shape = "sphere";
      switch (o.shape) {
        case ObstacleShape::sphere: shape = "sphere"; break;
        case ObstacleShape::cylinder: shape = "cylinder"; break;
        case ObstacleShape::ellipsoid: shape = "ellipsoid"; break;
        case ObstacleShape::torus: shape = "torus"; break;
      }
      out_ << ", shape: " << shape << ", centre: " << vec(o.body_T_obstacle.translation);
      switch (o.shape) {
        case ObstacleShape::sphere: out_ << ", radius: " << num(o.radius); break;
        case ObstacleShape::cylinder: out_ << ", radius: " << num(o.radius) << ", length: " << num(o.length); break;
        case ObstacleShape::ellipsoid: out_ << ", radii: " << vec(o.radii); break;
        case ObstacleShape::torus: out_ << ", ring_radius: " << num(o.ring_radius) << ", tube_radius: " << num(o.radius); break;
      }
      if (o.shape != ObstacleShape::sphere && o.side != Vec3::Zero()) out_ << ", side: " << vec(o.side);
      const bool axial = o.shape == ObstacleShape::cylinder || o.shape == ObstacleShape::torus;
      if (axial || o.body_T_obstacle.rotation != Mat3::Identity())
        out_ << ",\n     rotation: " << rotation(o.body_T_obstacle.rotation);
      out_ << "}\n";
    }
  }

  std::string point(const PathPoint& p) const {
    std::string s = "{body: " + quoted(m_.bodies[p.body].name) + ", point: " + vec(p.position);
    if (p.moving_coordinate >= 0) {
      s += ", moving: {coordinate: " + quoted(m_.coordinates[p.moving_coordinate].name);
      if (!is_identity(p.body_T_frame)) s += ", frame: " + frame(p.body_T_frame);
      for (int k = 0; k < 3; ++k)
        if (p.moving_function[k] >= 0) s += std::string(", ") + "xyz"[k] + ": " + quoted(names_[p.moving_function[k]]);
      s += "}";
    }
    if (p.active_coordinate >= 0)
      s += ", active: {coordinate: " + quoted(m_.coordinates[p.active_coordinate].name) + ", range: [" +
           num(p.active_lower) + ", " + num(p.active_upper) + "]}";
    return s + "}";
  }

  void write_muscles() {
    if (m_.muscles.empty()) return;
    out_ << "muscles:\n";
    for (const Muscle& mu : m_.muscles) {
      out_ << "  - name: " << quoted(mu.name) << "\n";
      out_ << "    pcsa: " << num(mu.pcsa) << "\n";
      out_ << "    max_stress: " << num(mu.max_stress) << "\n";
      if (mu.optimal_fibre_length != 0.0) out_ << "    optimal_fibre_length: " << num(mu.optimal_fibre_length) << "\n";
      if (mu.tendon_slack_length != 0.0) out_ << "    tendon_slack_length: " << num(mu.tendon_slack_length) << "\n";
      if (mu.pennation_angle != 0.0) out_ << "    pennation_angle: " << num(mu.pennation_angle) << "\n";
      out_ << "    lines:\n";
      for (int li : mu.lines) {
        const ActionLine& l = m_.lines[li];
        out_ << "      - name: " << quoted(l.name) << "\n";
        out_ << "        pcsa_fraction: " << num(l.pcsa_fraction) << "\n";
        out_ << "        origin: " << point(l.origin) << "\n";
        out_ << "        insertion: " << point(l.insertion) << "\n";
        if (l.path.empty()) continue;
        out_ << "        path:\n";
        for (const PathElement& e : l.path) {
          if (e.kind == PathElement::Kind::obstacle) out_ << "          - {obstacle: " << quoted(m_.obstacles[e.obstacle].name) << "}\n";
          else out_ << "          - {via: " << point(e.via) << "}\n";
        }
      }
    }
  }

  const Model& m_;
  std::ostream& out_;
  std::vector<std::string> names_;  // per Model::functions
};

}  // namespace

void write_model_yaml(const Model& model, std::ostream& out) { Writer(model, out).write(); }

std::string model_yaml(const Model& model) {
  std::ostringstream out;
  write_model_yaml(model, out);
  return out.str();
}

}  // namespace sinew
