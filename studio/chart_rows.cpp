#include "chart_rows.hpp"

#include <algorithm>
#include <cctype>
#include <sstream>

namespace sinew::studio {

namespace {

// Names are written with underscores in model files ("trapezius_upper"); people read spaces.
std::vector<std::string> words(std::string s) {
  std::replace(s.begin(), s.end(), '_', ' ');
  std::istringstream in(s);
  std::vector<std::string> w;
  for (std::string x; in >> x;) w.push_back(x);
  return w;
}

bool name_has(std::string name, const char* part) {
  for (char& c : name) c = char(std::tolower(static_cast<unsigned char>(c)));
  return name.find(part) != std::string::npos;
}

bool user_posed(const Model& m, int joint) {
  const Joint& j = m.joints[joint];
  return j.coordinate_count > 0 && m.coordinates[j.first_coordinate].driver == CoordinateDriver::user;
}

bool coordinate_crossed(const Data& data, int c) {
  return c < data.moment_arms.rows() && data.moment_arms.cols() > 0 &&
         data.moment_arms.row(c).cwiseAbs().maxCoeff() > kCrossingMomentArm;
}

}  // namespace

bool joint_crossed(const Model& m, const Data& data, int joint) {
  const Joint& j = m.joints[joint];
  for (int c = j.first_coordinate; c < j.first_coordinate + j.coordinate_count; ++c)
    if (coordinate_crossed(data, c)) return true;
  return false;
}

int default_chart_joint(const Model& m, const Data& data) {
  const int nb = int(m.bodies.size()), nj = int(m.joints.size());
  int humerus = m.scapulothoracic.enabled ? m.scapulothoracic.humerus : -1;
  for (int b = 0; b < nb && humerus < 0; ++b)
    if (name_has(m.bodies[b].name, "humer")) humerus = b;
  const int scapula = m.scapulothoracic.enabled ? m.scapulothoracic.scapula : -1;
  int shoulder = -1;
  // Up from the humerus to the scapula: the last joint found is the most proximal.
  for (int b = humerus, steps = 0; b >= 0 && b < nb && steps < nb; ++steps) {
    if (b == scapula || name_has(m.bodies[b].name, "scap")) break;
    const int j = m.bodies[b].joint;
    if (j < 0 || j >= nj) break;
    if (user_posed(m, j) && joint_crossed(m, data, j)) shoulder = j;
    b = m.joints[j].parent;
  }
  if (shoulder >= 0) return shoulder;
  for (int j = 0; j < nj; ++j)
    if (user_posed(m, j) && joint_crossed(m, data, j)) return j;
  for (int j = 0; j < nj; ++j)
    if (user_posed(m, j)) return j;
  return 0;
}

int default_chart_coordinate(const Model& m, const Data& data, int joint) {
  if (joint < 0 || joint >= int(m.joints.size()) || m.joints[joint].coordinate_count == 0) return -1;
  const Joint& j = m.joints[joint];
  for (int c = j.first_coordinate; c < j.first_coordinate + j.coordinate_count; ++c)
    if (coordinate_crossed(data, c)) return c;
  return j.first_coordinate;
}

std::vector<ChartRow> chart_rows(const Model& model) {
  std::vector<ChartRow> rows;
  int group = -1;
  for (int l = 0; l < static_cast<int>(model.lines.size()); ++l) {
    ChartRow row{l, "", true, 0};
    for (const std::string& w : words(model.lines[l].name)) row.label += (row.label.empty() ? "" : " ") + w;
    if (l > 0 && model.lines[l].muscle == model.lines[l - 1].muscle) {
      const std::vector<std::string> here = words(model.lines[l].name), above = words(model.lines[l - 1].name);
      std::size_t shared = 0;
      while (shared < here.size() && shared < above.size() && here[shared] == above[shared]) ++shared;
      if (shared > 0 && shared < here.size()) {  // keep at least one word
        row.label.clear();
        for (std::size_t k = shared; k < here.size(); ++k) row.label += (row.label.empty() ? "" : " ") + here[k];
      }
      row.first_of_muscle = false;
    } else {
      ++group;
    }
    row.group = group;
    rows.push_back(std::move(row));
  }
  return rows;
}

}  // namespace sinew::studio
