#pragma once
// Field-by-field comparison of two Models, for the tests that write a model and read it back.
#include <algorithm>
#include <sstream>
#include <string>

#include "sinew/model/model.hpp"

namespace sinew::test {

// Every difference between two models, one line each ("" when equal). Exact (==) throughout:
// numbers are written to round trip. Two things the loader derives are compared otherwise:
// the couplers' order (any order with independent coordinates first computes the same) and the
// glenoid frame, rebuilt from its centre and superior direction (to 1e-15).
class Differences {
 public:
  template <class T>
  void same(const T& a, const T& b, const std::string& what) {
    if (!(a == b)) lines_ << what << " differs\n";
  }
  void same(const Vec3& a, const Vec3& b, const std::string& what) {
    if (a != b) lines_ << what << " differs: " << a.transpose() << " vs " << b.transpose() << "\n";
  }
  void same(const Transform& a, const Transform& b, const std::string& what) {
    same(a.translation, b.translation, what + ".translation");
    if (a.rotation != b.rotation) lines_ << what << ".rotation differs\n";
  }
  void same(const PathPoint& a, const PathPoint& b, const std::string& what) {
    same(a.body, b.body, what + ".body");
    same(a.position, b.position, what + ".position");
    same(a.moving_coordinate, b.moving_coordinate, what + ".moving_coordinate");
    for (int k = 0; k < 3; ++k) same(a.moving_function[k], b.moving_function[k], what + ".moving_function");
    same(a.body_T_frame, b.body_T_frame, what + ".body_T_frame");
    same(a.active_coordinate, b.active_coordinate, what + ".active_coordinate");
    same(a.active_lower, b.active_lower, what + ".active_lower");
    same(a.active_upper, b.active_upper, what + ".active_upper");
  }
  std::string text() const { return lines_.str(); }

 private:
  std::ostringstream lines_;
};

inline std::string differences(const Model& a, const Model& b) {
  Differences d;
  d.same(a.name, b.name, "name");
  d.same(a.gravity, b.gravity, "gravity");
  d.same(a.default_max_stress, b.default_max_stress, "default_max_stress");
  d.same(a.bodies.size(), b.bodies.size(), "bodies.size");
  for (std::size_t i = 0; i < std::min(a.bodies.size(), b.bodies.size()); ++i) {
    const Body &x = a.bodies[i], &y = b.bodies[i];
    const std::string w = "bodies." + x.name;
    d.same(x.name, y.name, w + ".name");
    d.same(x.parent, y.parent, w + ".parent");
    d.same(x.joint, y.joint, w + ".joint");
    d.same(x.mass, y.mass, w + ".mass");
    d.same(x.centre_of_mass, y.centre_of_mass, w + ".centre_of_mass");
  }
  d.same(a.joints.size(), b.joints.size(), "joints.size");
  for (std::size_t i = 0; i < std::min(a.joints.size(), b.joints.size()); ++i) {
    const Joint &x = a.joints[i], &y = b.joints[i];
    const std::string w = "joints." + x.name;
    d.same(x.name, y.name, w + ".name");
    d.same(x.type, y.type, w + ".type");
    d.same(x.parent, y.parent, w + ".parent");
    d.same(x.child, y.child, w + ".child");
    d.same(x.parent_T_reference, y.parent_T_reference, w + ".parent_T_reference");
    d.same(x.child_T_local, y.child_T_local, w + ".child_T_local");
    d.same(x.first_coordinate, y.first_coordinate, w + ".first_coordinate");
    d.same(x.coordinate_count, y.coordinate_count, w + ".coordinate_count");
    d.same(x.axes.size(), y.axes.size(), w + ".axes.size");
    for (std::size_t k = 0; k < std::min(x.axes.size(), y.axes.size()); ++k) {
      const std::string v = w + ".axes[" + std::to_string(k) + "]";
      d.same(x.axes[k].motion, y.axes[k].motion, v + ".motion");
      d.same(x.axes[k].axis, y.axes[k].axis, v + ".axis");
      d.same(x.axes[k].coordinate, y.axes[k].coordinate, v + ".coordinate");
      d.same(x.axes[k].function, y.axes[k].function, v + ".function");
      d.same(x.axes[k].constant, y.axes[k].constant, v + ".constant");
    }
  }
  d.same(a.coordinates.size(), b.coordinates.size(), "coordinates.size");
  for (std::size_t i = 0; i < std::min(a.coordinates.size(), b.coordinates.size()); ++i) {
    const Coordinate &x = a.coordinates[i], &y = b.coordinates[i];
    const std::string w = "coordinates." + x.name;
    d.same(x.name, y.name, w + ".name");
    d.same(x.joint, y.joint, w + ".joint");
    d.same(x.motion, y.motion, w + ".motion");
    d.same(x.lower, y.lower, w + ".lower");
    d.same(x.upper, y.upper, w + ".upper");
    d.same(x.default_value, y.default_value, w + ".default_value");
    d.same(x.driver, y.driver, w + ".driver");
    d.same(x.clamped, y.clamped, w + ".clamped");
  }
  auto by_dependent = [](std::vector<CoordinateCoupler> k) {
    std::sort(k.begin(), k.end(), [](const auto& p, const auto& q) { return p.dependent < q.dependent; });
    return k;
  };
  const auto ka = by_dependent(a.couplers), kb = by_dependent(b.couplers);
  d.same(ka.size(), kb.size(), "couplers.size");
  for (std::size_t i = 0; i < std::min(ka.size(), kb.size()); ++i) {
    d.same(ka[i].dependent, kb[i].dependent, "couplers.dependent");
    d.same(ka[i].independent, kb[i].independent, "couplers.independent");
    d.same(ka[i].function, kb[i].function, "couplers.function");
  }
  d.same(a.functions.size(), b.functions.size(), "functions.size");
  for (std::size_t i = 0; i < std::min(a.functions.size(), b.functions.size()); ++i) {
    const ScalarFunction &x = a.functions[i], &y = b.functions[i];
    const std::string w = "functions[" + std::to_string(i) + "]";
    d.same(x.kind, y.kind, w + ".kind");
    d.same(x.x, y.x, w + ".x");
    d.same(x.y, y.y, w + ".y");
    d.same(x.b, y.b, w + ".b");
    d.same(x.c, y.c, w + ".c");
    d.same(x.d, y.d, w + ".d");
    d.same(x.coefficients, y.coefficients, w + ".coefficients");
    d.same(x.scale, y.scale, w + ".scale");
  }
  const Scapulothoracic &s = a.scapulothoracic, &t = b.scapulothoracic;
  d.same(s.enabled, t.enabled, "scapulothoracic.enabled");
  d.same(s.joint, t.joint, "scapulothoracic.joint");
  d.same(s.scapula, t.scapula, "scapulothoracic.scapula");
  d.same(s.humerus, t.humerus, "scapulothoracic.humerus");
  d.same(s.thorax.body, t.thorax.body, "scapulothoracic.thorax.body");
  d.same(s.thorax.centre, t.thorax.centre, "scapulothoracic.thorax.centre");
  d.same(s.thorax.radii, t.thorax.radii, "scapulothoracic.thorax.radii");
  d.same(s.guide_points[0], t.guide_points[0], "scapulothoracic.guide_points[0]");
  d.same(s.guide_points[1], t.guide_points[1], "scapulothoracic.guide_points[1]");
  d.same(s.rhythm.offset, t.rhythm.offset, "scapulothoracic.rhythm.offset");
  d.same(s.rhythm.ratio, t.rhythm.ratio, "scapulothoracic.rhythm.ratio");
  d.same(s.rhythm.regression, t.rhythm.regression, "scapulothoracic.rhythm.regression");
  d.same(s.rhythm.elevation, t.rhythm.elevation, "scapulothoracic.rhythm.elevation");
  d.same(s.rhythm.plane, t.rhythm.plane, "scapulothoracic.rhythm.plane");
  d.same(s.rhythm.clavicle, t.rhythm.clavicle, "scapulothoracic.rhythm.clavicle");
  d.same(s.rhythm.protraction, t.rhythm.protraction, "scapulothoracic.rhythm.protraction");
  const RhythmTerms* terms[3][2] = {{&s.rhythm.clavicle_protraction, &t.rhythm.clavicle_protraction},
                                    {&s.rhythm.clavicle_elevation, &t.rhythm.clavicle_elevation},
                                    {&s.rhythm.scapula_protraction, &t.rhythm.scapula_protraction}};
  const char* term_names[3] = {"clavicle_protraction", "clavicle_elevation", "scapula_protraction"};
  for (int k = 0; k < 3; ++k) {
    if (k == 2 && !s.rhythm.protraction && !t.rhythm.protraction) continue;  // unused, not written
    const std::string f = std::string("scapulothoracic.rhythm.") + term_names[k];
    d.same(terms[k][0]->offset, terms[k][1]->offset, f + ".offset");
    d.same(terms[k][0]->elevation, terms[k][1]->elevation, f + ".elevation");
    d.same(terms[k][0]->plane, terms[k][1]->plane, f + ".plane");
  }
  if (s.rhythm.clavicle || t.rhythm.clavicle) d.same(s.clavicle_joint, t.clavicle_joint, "scapulothoracic.clavicle_joint");
  const Glenoid &g = a.glenoid, &h = b.glenoid;
  d.same(g.enabled, h.enabled, "glenoid.enabled");
  d.same(g.joint, h.joint, "glenoid.joint");
  d.same(g.centre, h.centre, "glenoid.centre");
  d.same(g.parent_T_glenoid.translation, h.parent_T_glenoid.translation, "glenoid.parent_T_glenoid.translation");
  if (!((g.parent_T_glenoid.rotation - h.parent_T_glenoid.rotation).cwiseAbs().maxCoeff() <= 1e-15))
    d.same(0, 1, "glenoid.parent_T_glenoid.rotation (beyond 1e-15)");
  d.same(g.half_angle_y, h.half_angle_y, "glenoid.half_angle_y");
  d.same(g.half_angle_z, h.half_angle_z, "glenoid.half_angle_z");
  const HumerothoracicLimits &u = a.limits.humerothoracic, &v = b.limits.humerothoracic;
  d.same(u.enabled, v.enabled, "limits.humerothoracic.enabled");
  d.same(u.humerus, v.humerus, "limits.humerothoracic.humerus");
  d.same(u.elbow, v.elbow, "limits.humerothoracic.elbow");
  d.same(u.long_axis, v.long_axis, "limits.humerothoracic.long_axis");
  d.same(u.length, v.length, "limits.humerothoracic.length");
  d.same(u.clear_of_thorax, v.clear_of_thorax, "limits.humerothoracic.clear_of_thorax");
  d.same(u.planes.size(), v.planes.size(), "limits.humerothoracic.planes.size");
  for (std::size_t k = 0; k < std::min(u.planes.size(), v.planes.size()); ++k) {
    d.same(u.planes[k], v.planes[k], "limits.humerothoracic.planes[" + std::to_string(k) + "]");
    d.same(u.max_elevations[k], v.max_elevations[k], "limits.humerothoracic.max_elevations[" + std::to_string(k) + "]");
  }
  d.same(u.rotation_elevations.size(), v.rotation_elevations.size(), "limits.humerothoracic.rotation.size");
  for (std::size_t k = 0; k < std::min(u.rotation_elevations.size(), v.rotation_elevations.size()); ++k) {
    const std::string w = "limits.humerothoracic.rotation[" + std::to_string(k) + "]";
    d.same(u.rotation_elevations[k], v.rotation_elevations[k], w + ".elevation");
    d.same(u.max_internal[k], v.max_internal[k], w + ".internal");
    d.same(u.max_external[k], v.max_external[k], w + ".external");
  }
  d.same(a.obstacles.size(), b.obstacles.size(), "obstacles.size");
  for (std::size_t i = 0; i < std::min(a.obstacles.size(), b.obstacles.size()); ++i) {
    const Obstacle &x = a.obstacles[i], &y = b.obstacles[i];
    const std::string w = "obstacles." + x.name;
    d.same(x.name, y.name, w + ".name");
    d.same(x.body, y.body, w + ".body");
    d.same(x.shape, y.shape, w + ".shape");
    d.same(x.body_T_obstacle, y.body_T_obstacle, w + ".body_T_obstacle");
    d.same(x.radius, y.radius, w + ".radius");
    d.same(x.length, y.length, w + ".length");
    d.same(x.radii, y.radii, w + ".radii");
    d.same(x.ring_radius, y.ring_radius, w + ".ring_radius");
    d.same(x.side, y.side, w + ".side");
  }
  d.same(a.muscles.size(), b.muscles.size(), "muscles.size");
  for (std::size_t i = 0; i < std::min(a.muscles.size(), b.muscles.size()); ++i) {
    const Muscle &x = a.muscles[i], &y = b.muscles[i];
    const std::string w = "muscles." + x.name;
    d.same(x.name, y.name, w + ".name");
    d.same(x.pcsa, y.pcsa, w + ".pcsa");
    d.same(x.max_stress, y.max_stress, w + ".max_stress");
    d.same(x.optimal_fibre_length, y.optimal_fibre_length, w + ".optimal_fibre_length");
    d.same(x.tendon_slack_length, y.tendon_slack_length, w + ".tendon_slack_length");
    d.same(x.pennation_angle, y.pennation_angle, w + ".pennation_angle");
    d.same(x.lines, y.lines, w + ".lines");
  }
  d.same(a.lines.size(), b.lines.size(), "lines.size");
  for (std::size_t i = 0; i < std::min(a.lines.size(), b.lines.size()); ++i) {
    const ActionLine &x = a.lines[i], &y = b.lines[i];
    const std::string w = "lines." + x.name;
    d.same(x.name, y.name, w + ".name");
    d.same(x.muscle, y.muscle, w + ".muscle");
    d.same(x.pcsa_fraction, y.pcsa_fraction, w + ".pcsa_fraction");
    d.same(x.origin, y.origin, w + ".origin");
    d.same(x.insertion, y.insertion, w + ".insertion");
    d.same(x.path.size(), y.path.size(), w + ".path.size");
    for (std::size_t e = 0; e < std::min(x.path.size(), y.path.size()); ++e) {
      const std::string v = w + ".path[" + std::to_string(e) + "]";
      d.same(x.path[e].kind, y.path[e].kind, v + ".kind");
      d.same(x.path[e].obstacle, y.path[e].obstacle, v + ".obstacle");
      d.same(x.path[e].via, y.path[e].via, v + ".via");
    }
  }
  d.same(a.import_notes, b.import_notes, "import_notes");
  d.same(a.hand_body, b.hand_body, "hand_body");
  d.same(a.hand_point, b.hand_point, "hand_point");
  return d.text();
}

}  // namespace sinew::test
