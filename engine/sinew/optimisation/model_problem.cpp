#include "sinew/optimisation/model_problem.hpp"

#include "sinew/error.hpp"
#include "sinew/model/near_names.hpp"

namespace sinew {

std::vector<int> default_constrained_axes(const Model& model) {
  std::vector<int> axes;
  // The seed's seven axes on a model with the scapulothoracic solve (seed ch. 3): SC about its x
  // and z, GH about all three, UH, UR. The seed's SC frame has x forward, y to the left and z up,
  // and its clavicle's y runs from SC to AC, so it balances the clavicle's elevation (x, the
  // shrug) and protraction (z) and leaves its axial rotation (y) free. In this model's frames
  // (x lateral, y up, z posterior) those are SC.z and SC.y; SC.x is the axial rotation
  // (loads/girdle_equilibrium.hpp, clavicle_axial_coordinate).
  if (model.scapulothoracic.enabled)
    for (const char* name : {"SC.z", "SC.y", "GH.x", "GH.y", "GH.z", "UH", "UR"}) {
      const int c = model.coordinate_index(name);
      if (c >= 0) axes.push_back(c);
    }
  if (!axes.empty()) return axes;
  // Otherwise every coordinate the user sets (not locked, coupled or solved).
  for (int c = 0; c < static_cast<int>(model.coordinates.size()); ++c)
    if (model.coordinates[c].driver == CoordinateDriver::user) axes.push_back(c);
  return axes;
}

std::vector<int> parse_axes(const Model& model, const std::string& list) {
  std::vector<std::string> given;
  size_t start = 0;
  while (start <= list.size()) {
    const size_t comma = std::min(list.find(',', start), list.size());
    if (comma > start) given.push_back(list.substr(start, comma - start));
    start = comma + 1;
  }
  return parse_axes(model, given, "", "--axes");
}

std::vector<int> parse_axes(const Model& model, const std::vector<std::string>& given, const std::string& file,
                            const std::string& field) {
  std::vector<std::string> names;
  for (const auto& c : model.coordinates) names.push_back(c.name);
  std::vector<int> axes;
  for (const std::string& name : given) {
    const int c = model.coordinate_index(name);
    if (c < 0) throw InputError(file, 0, field, "unknown coordinate '" + name + "'" + suggest(name, names));
    for (int a : axes)
      if (a == c) throw InputError(file, 0, field, "'" + name + "' given twice");
    axes.push_back(c);
  }
  if (axes.empty()) throw InputError(file, 0, field, "no axes given");
  return axes;
}

void make_activation_problem(const Model& model, int axes, ActivationProblem& problem) {
  const auto lines = static_cast<int>(model.lines.size());
  problem.torque_per_activation = Eigen::MatrixXd::Zero(axes, lines);
  problem.torques = Eigen::VectorXd::Zero(axes);
  problem.max_force.resize(lines);
  problem.pcsa.resize(lines);
  for (int l = 0; l < lines; ++l) {
    const ActionLine& line = model.lines[l];
    problem.max_force[l] = model.max_force(l);
    problem.pcsa[l] = line.pcsa_fraction * model.muscles[line.muscle].pcsa;
  }
}

void fill_activation_problem(const Model& model, const Data& data, const std::vector<int>& axes,
                             const Eigen::VectorXd& torques, ActivationProblem& problem) {
  for (int r = 0; r < static_cast<int>(axes.size()); ++r) {
    problem.torques[r] = torques[axes[r]];
    for (int l = 0; l < static_cast<int>(model.lines.size()); ++l)
      problem.torque_per_activation(r, l) = data.moment_arms(axes[r], l) * problem.max_force[l];  // seed eq. 3.15
  }
}

}  // namespace sinew
