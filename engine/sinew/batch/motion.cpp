#include "sinew/batch/motion.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "sinew/error.hpp"
#include "sinew/input_limits.hpp"
#include "sinew/model/near_names.hpp"

namespace sinew {

namespace {

constexpr double kDegree = 3.14159265358979323846 / 180.0;

std::string canonical(std::string s) {
  for (char& c : s) c = c == '_' ? '.' : static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

std::string join(const std::vector<std::string>& names) {
  std::string s;
  for (const auto& n : names) s += (s.empty() ? "" : ", ") + n;
  return s;
}

// Maps every column to a coordinate; refuses unknown and repeated columns, naming them.
std::vector<int> map_columns(const Model& model, const Table& table, bool torque, const std::vector<std::string>& valid) {
  std::vector<int> out;
  std::string unknown, first_unknown;
  for (const auto& column : table.columns) {
    const int c = column_coordinate(model, column, torque);
    if (c < 0) {
      if (first_unknown.empty()) first_unknown = column;
      unknown += (unknown.empty() ? "'" : "; '") + column + "'" + suggest(column, valid);
    }
    const auto earlier = std::find(out.begin(), out.end(), c);
    if (c >= 0 && earlier != out.end())
      throw InputError(table.source, table.label_line, column,
                       "names the same coordinate as column '" + table.columns[earlier - out.begin()] + "' (" +
                           model.coordinates[c].name + ")");
    out.push_back(c);
  }
  if (!unknown.empty())
    throw InputError(table.source, table.label_line, first_unknown,
                     std::string("unknown column") + (std::count(out.begin(), out.end(), -1) > 1 ? "s " : " ") + unknown);
  return out;
}

}  // namespace

int column_coordinate(const Model& model, const std::string& column, bool torque) {
  std::string name = canonical(column);
  for (const char* suffix : {".moment", ".torque"})
    if (torque && name.size() > std::string(suffix).size() && name.ends_with(suffix))
      name.resize(name.size() - std::string(suffix).size());
  for (size_t i = 0; i < model.coordinates.size(); ++i)
    if (canonical(model.coordinates[i].name) == name) return static_cast<int>(i);
  return -1;
}

Motion motion_from_table(const Model& model, const Table& table, AngleUnit undeclared) {
  std::vector<std::string> user;
  for (const auto& c : model.coordinates)
    if (c.driver == CoordinateDriver::user) user.push_back(c.name);
  Motion m;
  m.source = table.source;
  m.coordinates = map_columns(model, table, false, user);
  for (int k = 0; k < table.cols(); ++k) {
    const Coordinate& c = model.coordinates[m.coordinates[k]];
    if (c.driver != CoordinateDriver::user && model.scapulothoracic.rhythm.clavicle &&
        c.joint == model.scapulothoracic.clavicle_joint)
      throw InputError(table.source, table.label_line, table.columns[k],
                       "'" + c.name + "' is driven by the scapulohumeral rhythm, which moves the clavicle with the arm, "
                       "not an input: remove the column, or switch the rhythm off (leave out --rhythm, or drop the "
                       "model's scapulothoracic.rhythm.clavicle)");
    if (c.driver != CoordinateDriver::user)
      throw InputError(table.source, table.label_line, table.columns[k],
                       "'" + c.name + "' is solved by the scapulothoracic contact, not an input: remove the column");
  }
  std::vector<std::string> missing;
  for (size_t i = 0; i < model.coordinates.size(); ++i)
    if (model.coordinates[i].driver == CoordinateDriver::user &&
        std::find(m.coordinates.begin(), m.coordinates.end(), static_cast<int>(i)) == m.coordinates.end())
      missing.push_back(model.coordinates[i].name);
  if (!missing.empty())
    throw InputError(table.source, table.label_line, missing.front(),
                     "missing column" + std::string(missing.size() > 1 ? "s " : " ") + "for " + join(missing) +
                         " (every user coordinate needs one: " + join(user) + ")");

  const AngleUnit unit = table.in_degrees ? (*table.in_degrees ? AngleUnit::degrees : AngleUnit::radians) : undeclared;
  const double scale = unit == AngleUnit::degrees ? kDegree : 1.0;
  m.time = table.time;
  m.lines = table.lines;
  m.q.resize(table.values.size());
  for (int r = 0; r < table.rows(); ++r)
    for (int k = 0; k < table.cols(); ++k) {
      const double v = table.at(r, k);
      if (unit == AngleUnit::radians && std::abs(v) > kLargestRadians) {
        std::ostringstream s;
        s << v << " is beyond 2π but the table is in radians ("
          << (table.in_degrees ? "inDegrees=no" : "the unit assumed for tables that do not declare one")
          << "): the values look like degrees; " << (table.in_degrees ? "set inDegrees=yes" : "say the angles are degrees");
        throw InputError(table.source, table.lines[r], table.columns[k], s.str());
      }
      m.q[static_cast<size_t>(r) * table.cols() + k] = v * scale;
    }
  return m;
}

namespace {

// A load value, which must lie within `bounds` (input_limits.hpp).
double bounded(const Table& table, int row, int column, const limits::Bounds& bounds) {
  const double v = table.at(row, column);
  const std::string problem = limits::check(v, bounds);
  if (!problem.empty()) throw InputError(table.source, table.lines[row], table.columns[column], problem);
  return v;
}

// A load table must be sampled at the motion's times, row for row.
void require_motion_times(const Table& table, const Motion& motion, const char* what) {
  if (table.rows() != motion.frames()) {
    const int row = std::min(table.rows(), motion.frames()) - 1;
    throw InputError(table.source, table.rows() > motion.frames() ? table.lines[row + 1] : table.lines.back(), "time",
                     "has " + std::to_string(table.rows()) + " rows but the motion " + motion.source + " has " +
                         std::to_string(motion.frames()) + ": " + what + " must be given at the motion's times");
  }
  for (int r = 0; r < table.rows(); ++r)
    if (std::abs(table.time[r] - motion.time[r]) > kTimeTolerance) {
      std::ostringstream s;
      s.precision(10);
      s << "time " << table.time[r] << " differs from the motion's " << motion.time[r] << " (" << motion.source
        << " line " << motion.lines[r] << "): " << what << " must be given at the motion's times";
      throw InputError(table.source, table.lines[r], "time", s.str());
    }
}

}  // namespace

HandLoadSeries hand_loads_from_table(const Table& table, const Motion& motion) {
  const std::vector<std::string> names{"force.x", "force.y", "force.z", "moment.x", "moment.y", "moment.z"};
  std::vector<int> column_of(6, -1);
  for (int k = 0; k < table.cols(); ++k) {
    const auto it = std::find(names.begin(), names.end(), canonical(table.columns[k]));
    if (it == names.end())
      throw InputError(table.source, table.label_line, table.columns[k],
                       "unknown column '" + table.columns[k] + "'" + suggest(table.columns[k], names));
    if (column_of[it - names.begin()] >= 0)
      throw InputError(table.source, table.label_line, table.columns[k], "names the same component as an earlier column");
    column_of[it - names.begin()] = k;
  }
  std::vector<std::string> missing;
  for (int i = 0; i < 3; ++i)
    if (column_of[i] < 0) missing.push_back(names[i]);
  if (!missing.empty())
    throw InputError(table.source, table.label_line, missing.front(),
                     "missing column" + std::string(missing.size() > 1 ? "s " : " ") + "for " + join(missing) +
                         " (a hand load needs force.x, force.y, force.z in N; moment.x, .y, .z in N·m are optional)");
  require_motion_times(table, motion, "hand loads");
  HandLoadSeries h;
  h.source = table.source;
  h.values.assign(static_cast<size_t>(table.rows()) * 6, 0.0);
  for (int r = 0; r < table.rows(); ++r)
    for (int i = 0; i < 6; ++i)
      if (column_of[i] >= 0)
        h.values[r * 6 + i] = bounded(table, r, column_of[i], i < 3 ? limits::kForce : limits::kTorque);
  return h;
}

TorqueSeries torques_from_table(const Model& model, const Table& table, const std::vector<int>& axes,
                                const Motion& motion) {
  std::vector<std::string> valid;
  for (const auto& c : model.coordinates) valid.push_back(c.name);
  const std::vector<int> columns = map_columns(model, table, true, valid);
  TorqueSeries t;
  t.source = table.source;
  t.axes = axes;
  std::vector<int> column_of_axis(axes.size(), -1);
  std::vector<std::string> missing;
  for (size_t a = 0; a < axes.size(); ++a) {
    const auto it = std::find(columns.begin(), columns.end(), axes[a]);
    if (it == columns.end()) missing.push_back(model.coordinates[axes[a]].name);
    else column_of_axis[a] = static_cast<int>(it - columns.begin());
  }
  std::vector<std::string> constrained;
  for (int a : axes) constrained.push_back(model.coordinates[a].name);
  if (!missing.empty())
    throw InputError(table.source, table.label_line, missing.front(),
                     "missing torque column" + std::string(missing.size() > 1 ? "s " : " ") + "for " + join(missing) +
                         " (the constrained axes are " + join(constrained) + ")");
  for (size_t k = 0; k < columns.size(); ++k)
    if (std::find(axes.begin(), axes.end(), columns[k]) == axes.end()) t.ignored.push_back(table.columns[k]);
  require_motion_times(table, motion, "torques");
  t.tau.resize(static_cast<size_t>(table.rows()) * axes.size());
  for (int r = 0; r < table.rows(); ++r)
    for (size_t a = 0; a < axes.size(); ++a) t.tau[r * axes.size() + a] = bounded(table, r, column_of_axis[a], limits::kTorque);
  return t;
}

}  // namespace sinew
