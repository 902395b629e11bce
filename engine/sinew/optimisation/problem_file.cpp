#include "sinew/optimisation/problem_file.hpp"

#include <cmath>
#include <utility>

#include <yaml-cpp/yaml.h>

#include "sinew/error.hpp"
#include "sinew/input_limits.hpp"
#include "sinew/io/text_file.hpp"
#include "sinew/model/yaml_reader.hpp"
#include "sinew/optimisation/activation_solver.hpp"
#include "sinew/optimisation/problem_limits.hpp"

namespace sinew {

namespace {
constexpr double m2_per_cm2 = 1e-4;
// F_max of a muscle in a problem: positive, and as large as a model's (input_limits.hpp).
constexpr limits::Bounds kPositiveForce{1e-9, limits::kMuscleForce.highest, "N"};

// Lists of the problem file, on top of the model loader's YAML checks (file:line:field errors).
struct Reader : YamlReader {
  using YamlReader::YamlReader;
  // `size` numbers, each times `scale` within `bounds` (input_limits.hpp).
  Eigen::VectorXd numbers(const YAML::Node& n, const std::string& field, std::size_t size, const std::string& per,
                          double scale, const limits::Bounds& bounds) const {
    expect_sequence(n, field);
    if (n.size() != size)
      fail(n, field, std::to_string(n.size()) + " values, expected " + std::to_string(size) + " (one per " + per + ")");
    Eigen::VectorXd v(static_cast<Eigen::Index>(size));
    for (std::size_t i = 0; i < size; ++i) v[static_cast<Eigen::Index>(i)] = number(n[i], field, scale, bounds);
    return v;
  }
};
}  // namespace

const char* to_string(Cost cost) {
  switch (cost) {
    case Cost::sum_squares: return "sum_squares";
    case Cost::sum_power: return "sum_power";
    case Cost::stress: return "stress";
    case Cost::force_ratio_squared: return "force_ratio_squared";
    case Cost::min_max: return "min_max";
  }
  return "unknown";
}

bool cost_from_string(const std::string& name, Cost& cost) {
  for (Cost c : {Cost::sum_squares, Cost::sum_power, Cost::stress, Cost::force_ratio_squared, Cost::min_max})
    if (name == to_string(c)) {
      cost = c;
      return true;
    }
  return false;
}

namespace {
ProblemFile problem_from_yaml(const Reader& r, const YAML::Node& root, const std::string& path) {
  r.allow_only(root, {"muscles", "axes", "torque_per_activation", "torques", "max_force", "pcsa", "weights", "cost",
                      "p", "n"}, "");
  ProblemFile out;
  out.muscles = r.names(r.require(root, "muscles", ""), "muscles");
  out.axes = r.names(r.require(root, "axes", ""), "axes");
  const std::size_t n = out.muscles.size(), m = out.axes.size();
  ActivationProblem& p = out.problem;

  const YAML::Node rows = r.require(root, "torque_per_activation", "");
  if (!rows.IsSequence() || rows.size() != m)
    r.fail(rows, "torque_per_activation", "one row per axis expected (" + std::to_string(m) + ")");
  p.torque_per_activation.resize(static_cast<Eigen::Index>(m), static_cast<Eigen::Index>(n));
  for (std::size_t j = 0; j < m; ++j)
    p.torque_per_activation.row(static_cast<Eigen::Index>(j)) =
        r.numbers(rows[j], "torque_per_activation", n, "muscle", 1.0, limits::kTorquePerActivation).transpose();
  p.torques = r.numbers(r.require(root, "torques", ""), "torques", m, "axis", 1.0, limits::kTorque);
  if (root["max_force"]) p.max_force = r.numbers(root["max_force"], "max_force", n, "muscle", 1.0, kPositiveForce);
  if (root["pcsa"]) p.pcsa = r.numbers(root["pcsa"], "pcsa", n, "muscle", m2_per_cm2, limits::kPcsa);  // cm² -> m²
  if (root["weights"]) p.weights = r.numbers(root["weights"], "weights", n, "muscle", 1.0, limits::kWeight);

  const YAML::Node cost = root["cost"];
  if (cost) {
    const std::string name = cost.IsScalar() ? cost.Scalar() : "";
    if (!cost_from_string(name, p.cost)) r.fail(cost, "cost", "unknown cost '" + name + "' (sum_squares, sum_power, stress, "
                              "force_ratio_squared, min_max)");
  }
  // The exponent belongs to one cost each: given for another, it would be ignored.
  for (const auto& [field, owner] : {std::pair<const char*, Cost>{"p", Cost::sum_power}, {"n", Cost::stress}})
    if (root[field] && p.cost != owner)
      r.fail(root[field], field, std::string("is the exponent of cost ") + to_string(owner) + ", not of " + to_string(p.cost));
  if (p.cost == Cost::sum_power) p.exponent = r.number(r.require(root, "p", ""), "p", 1.0, limits::kExponent);
  if (p.cost == Cost::stress) p.exponent = root["n"] ? r.number(root["n"], "n", 1.0, limits::kExponent) : 3.0;
  if (p.cost == Cost::stress && p.pcsa.size() == 0) r.fail(cost, "pcsa", "the stress cost needs the PCSA of every muscle");
  std::string problem = check_magnitudes(p);  // what the values give together
  if (problem.empty()) problem = validate(p);  // anything the field checks above missed
  if (!problem.empty()) throw InputError(path, 0, "", problem);
  return out;
}
}  // namespace

ProblemFile load_problem_text(const std::string& text, const std::string& source) {
  const Reader r(source);
  const YAML::Node root = r.parse(text, "YAML/JSON");
  try {
    return problem_from_yaml(r, root, source);
  } catch (const YAML::Exception& e) {  // e.g. a map where a number is expected, deep inside
    throw InputError(source, e.mark.line + 1, "", e.msg);
  }
}

ProblemFile load_problem_file(const std::string& path) {
  return load_problem_text(read_text_file(path, "--problem", kLargestYamlFile), path);
}

}  // namespace sinew
