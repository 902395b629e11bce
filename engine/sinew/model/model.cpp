#include "sinew/model/model.hpp"

namespace sinew {

int principal_axis(const Joint& joint, int coordinate) {
  for (const JointAxis& a : joint.axes) {
    if (a.coordinate != coordinate) continue;
    int k = 2;
    a.axis.cwiseAbs().maxCoeff(&k);
    return k;
  }
  return 2;
}

const char* to_string(CoordinateDriver driver) {
  switch (driver) {
    case CoordinateDriver::user: return "user";
    case CoordinateDriver::scapulothoracic: return "scapulothoracic";
    case CoordinateDriver::coupled: return "coupled";
    case CoordinateDriver::locked: return "locked";
  }
  return "unknown";
}

double display_scale(const Coordinate& c) {
  return c.motion == CoordinateMotion::rotational ? 180.0 / 3.14159265358979323846 : 1.0;
}
const char* display_unit(const Coordinate& c) { return c.motion == CoordinateMotion::rotational ? "deg" : "m"; }

namespace {
template <class Items>
int find_by_name(const Items& items, const std::string& name) {
  for (int i = 0; i < static_cast<int>(items.size()); ++i)
    if (items[i].name == name) return i;
  return -1;
}
}  // namespace

const char* to_string(ObstacleShape shape) {
  switch (shape) {
    case ObstacleShape::sphere: return "sphere";
    case ObstacleShape::cylinder: return "cylinder";
    case ObstacleShape::ellipsoid: return "ellipsoid";
    case ObstacleShape::torus: return "torus";
  }
  return "unknown";
}

int Model::body_index(const std::string& n) const { return find_by_name(bodies, n); }
int Model::joint_index(const std::string& n) const { return find_by_name(joints, n); }
int Model::coordinate_index(const std::string& n) const { return find_by_name(coordinates, n); }
int Model::line_index(const std::string& n) const { return find_by_name(lines, n); }

double Model::max_force(int line) const {
  const ActionLine& l = lines[line];
  const Muscle& m = muscles[l.muscle];
  return l.pcsa_fraction * m.pcsa * m.max_stress;  // seed eq. 6.3
}

}  // namespace sinew
