#include "checked_options.hpp"

#include <cstdio>
#include <unordered_map>

#include "posture_options.hpp"
#include "sinew/error.hpp"
#include "sinew/io/parse_number.hpp"
#include "sinew/model/near_names.hpp"

namespace sinew::cli {

namespace {
// The number `text` of `field`, or an InputError saying what is wrong with it.
double checked_number(const std::string& text, const std::string& field, const limits::Bounds& bounds) {
  std::string why;
  const std::optional<double> v = parse_finite_number(text, &why);
  if (!v) throw InputError("", 0, field, why + ": expected a finite number");
  const std::string problem = limits::check(*v, bounds);
  if (!problem.empty()) throw InputError("", 0, field, problem);
  return *v;
}
// The bounds as --help shows them after the type: "FLOAT:[0.05, 1]", or "FLOAT:finite".
std::string interval(double lowest, double highest) {
  if (lowest <= kAnyFinite.lowest && highest >= kAnyFinite.highest) return "finite";
  char text[64];
  std::snprintf(text, sizeof text, "[%g, %g]", lowest, highest);
  return text;
}
}  // namespace

CLI::Option* add_number(CLI::App& command, const std::string& name, double& value, const std::string& description,
                        const limits::Bounds& bounds) {
  return command.add_option(name, value, description)
      ->check(CLI::Validator(
          [name, bounds](std::string& text) {
            checked_number(text, name, bounds);
            return std::string();
          },
          interval(bounds.lowest, bounds.highest)));
}

CLI::Option* add_whole_number(CLI::App& command, const std::string& name, int& value, const std::string& description,
                              long lowest, long highest) {
  return command.add_option(name, value, description)
      ->check(CLI::Validator(
          [name, lowest, highest](std::string& text) {
            std::string why;
            const std::optional<long long> v = parse_whole_number(text, &why);
            if (!v) throw InputError("", 0, name, why + ": expected a whole number");
            if (*v < lowest || *v > highest)
              throw InputError("", 0, name,
                               "must be between " + std::to_string(lowest) + " and " + std::to_string(highest) +
                                   ", got " + text);
            return std::string();
          },
          interval(static_cast<double>(lowest), static_cast<double>(highest))));
}

bool given(const CLI::Option* option) { return option && option->count() > 0; }

std::vector<CoordinateValue> parse_coordinate_values(const Model& model, const std::vector<std::string>& assignments,
                                                     const std::string& option, const std::string& unit,
                                                     const limits::Bounds& bounds, bool user_only) {
  std::vector<std::string> names;
  for (const auto& c : model.coordinates)
    if (!user_only || c.driver == CoordinateDriver::user) names.push_back(c.name);
  std::vector<CoordinateValue> out;
  std::unordered_map<int, std::string> seen;
  for (const std::string& a : assignments) {
    const std::string field = option + " " + a;
    const auto eq = a.find('=');
    if (eq == std::string::npos)
      throw InputError("", 0, field, "expected NAME=VALUE in " + unit + ", e.g. " + (names.empty() ? "UH" : names.back()) + "=10");
    CoordinateValue v;
    const std::string name = a.substr(0, eq);
    v.coordinate = model.coordinate_index(name);
    v.text = a;
    if (v.coordinate < 0) throw InputError("", 0, field, "unknown coordinate '" + name + "'" + suggest(name, names));
    const CoordinateDriver driver = model.coordinates[v.coordinate].driver;
    if (user_only && driver == CoordinateDriver::scapulothoracic && model.scapulothoracic.rhythm.clavicle &&
        model.coordinates[v.coordinate].joint == model.scapulothoracic.clavicle_joint)
      throw InputError("", 0, field,
                       "'" + name + "' is driven by the scapulohumeral rhythm, which moves the clavicle with the arm; to set it, "
                       "switch the rhythm off (leave out --rhythm, give --scapular-rotation DEG, or drop the model's "
                       "scapulothoracic.rhythm.clavicle); valid: " + coordinate_names(model, true));
    if (user_only && driver == CoordinateDriver::scapulothoracic)
      throw InputError("", 0, field,
                       "'" + name + "' is solved by the scapulothoracic contact, not set; valid: " +
                           coordinate_names(model, true) + " (--scapular-rotation holds AC.z)");
    if (user_only && driver != CoordinateDriver::user)
      throw InputError("", 0, field, "'" + name + "' is " + to_string(driver) + ", not set; valid: " +
                                         coordinate_names(model, true));
    const auto [earlier, fresh] = seen.emplace(v.coordinate, a);
    if (!fresh)
      throw InputError("", 0, field, "'" + name + "' is already given (" + option + " " + earlier->second +
                                         "): give each coordinate once");
    v.value = checked_number(a.substr(eq + 1), field, bounds);
    out.push_back(v);
  }
  return out;
}

Vec3 parse_vector(const std::string& text, const std::string& option, const limits::Bounds& bounds) {
  const std::string field = option + " " + text;
  std::vector<std::string> parts{""};
  for (const char c : text) {
    if (c == ',') parts.emplace_back();
    else parts.back() += c;
  }
  if (parts.size() != 3) throw InputError("", 0, field, "expected three numbers x,y,z (world frame)");
  Vec3 v;
  for (int k = 0; k < 3; ++k) v[k] = checked_number(parts[k], field, bounds);
  return v;
}

}  // namespace sinew::cli
