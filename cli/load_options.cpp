#include "load_options.hpp"

#include <cmath>
#include <cstdio>

#include "checked_options.hpp"
#include "sinew/error.hpp"
#include "sinew/input_limits.hpp"
#include "sinew/loads/girdle_equilibrium.hpp"
#include "sinew/model/near_names.hpp"
#include "sinew/optimisation/criterion.hpp"
#include "sinew/optimisation/model_problem.hpp"
#include "sinew/optimisation/posture_solve.hpp"
#include "sinew/optimisation/problem_file.hpp"

namespace sinew::cli {

void LoadOptions::add_to(CLI::App& command) {
  command.add_option("--torque", torques, "Requested joint torque, N·m: NAME=VALUE (e.g. GH.z=-15, UH=8)");
  command.add_option("--hand-load", hand_load, "Force at the hand, N, world frame: fx,fy,fz (e.g. 0,-50,0)");
  command.add_option("--hand-moment", hand_moment, "Moment on the hand, N·m, world frame: mx,my,mz");
  no_weights_option = command.add_flag("--no-weights", no_weights, "With a hand load: leave out the segment weights");
  add_equilibrium_to(command);
  add_axes_to(command);
  add_cost_to(command);
}

void LoadOptions::add_equilibrium_to(CLI::App& command) {
  command.add_flag("--no-stability", no_stability,
                   "Leave out glenohumeral stability (the GH force kept inside the glenoid cone; on by "
                   "default when the model has a glenoid)");
  seven_axes_option = command.add_flag(
      "--seven-axes", seven_axes,
      "The seed's problem: torques about SC.z, SC.y, GH.x, GH.y, GH.z, UH and UR only, with neither the AC "
      "moments nor the thorax's contact on the scapula (default: the whole girdle in equilibrium)");
  no_conoid_option = command.add_flag(
      "--no-conoid", no_conoid,
      "With the girdle in equilibrium: leave out the conoid ligament (by default held where the model has it, a "
      "tension >= 0 from the clavicle to the coracoid, so that SC and AC are balanced about every axis); SC.y, "
      "the clavicle's protraction, is then carried by SC unless --balance-sc-y");
  balance_sc_y_option = command.add_flag(
      "--balance-sc-y", balance_sc_y,
      "With the girdle in equilibrium and --no-conoid (or a model without the ligament): balance SC.y as well, "
      "which the default model's muscles and the thorax contact manage in under a third of postures");
}

void LoadOptions::add_axes_to(CLI::App& command) {
  axes_option = command.add_option("--axes", axes, "Constrained joint axes (default: the whole girdle in equilibrium, or with --seven-axes "
                               "SC.z,SC.y,GH.x,GH.y,GH.z,UH,UR)");
}

void LoadOptions::add_cost_to(CLI::App& command) {
  cost_option = command.add_option("--cost", cost, "Criterion: sum_squares, sum_power, stress, force_ratio_squared, min_max");
  exponent_option = add_number(command, "--exponent", exponent, "p of sum_power, n of stress (default 3)", limits::kExponent);
}

void LoadOptions::require_loads_for_criterion(const Model& model, bool loads_given, const std::string& loads_option) const {
  if (!loads_given) {
    for (const CLI::Option* o : {axes_option, cost_option, exponent_option})
      if (given(o))
        throw InputError("", 0, o->get_name(), "chooses how requested torques are met, but none are requested: give " + loads_option);
  } else if (model.lines.empty()) {
    throw InputError("", 0, loads_option, "the model " + model.source_file + " has no muscle lines to produce torques");
  }
  if (given(no_weights_option) && hand_load.empty() && hand_moment.empty())
    throw InputError("", 0, "--no-weights", "leaves the segment weights out of a hand load, but no --hand-load is given");
  if (!hand_load.empty()) require_hand(model, "--hand-load");
  if (!hand_moment.empty()) require_hand(model, "--hand-moment");
}

void LoadOptions::require_hand(const Model& model, const std::string& option) {
  if (model.hand_body < 0)
    throw InputError("", 0, option, "the model " + model.source_file + " has no hand (hand: {body, point}) for the load to act on");
}

std::vector<int> LoadOptions::constrained_axes(const Model& model) const {
  return given(axes_option) ? parse_axes(model, axes) : default_constrained_axes(model);
}

bool LoadOptions::girdle_equilibrium(const Model& model, bool torque_series) const {
  return girdle_balanced(model, given(seven_axes_option), given(axes_option), given(balance_sc_y_option),
                         given(no_conoid_option), torque_series, {"", "--seven-axes", "--axes", "--balance-sc-y", "--no-conoid"});
}

void LoadOptions::set_cost(ActivationProblem& problem) const {
  // The exponent's range is checked as it is parsed (add_number, limits::kExponent).
  const Criterion c = parse_criterion(cost, given(exponent_option) ? std::optional<double>(exponent) : std::nullopt,
                                      CriterionFields{"", "--cost ", "--exponent"});
  problem.cost = c.cost;
  problem.exponent = c.exponent;
}

HandLoad LoadOptions::hand() const {
  HandLoad load;
  if (!hand_load.empty()) load.force = parse_vector(hand_load, "--hand-load", limits::kForce);
  if (!hand_moment.empty()) load.moment = parse_vector(hand_moment, "--hand-moment", limits::kTorque);
  return load;
}

void LoadOptions::check_cost_magnitudes(const Model& model, const ActivationProblem& criterion) {
  const std::string problem = sinew::check_cost_magnitudes(model, criterion.cost, criterion.exponent);
  if (!problem.empty()) throw InputError("", 0, "--exponent", problem + " (muscles are numbered as the model's lines)");
}

PostureLoads LoadOptions::posture_loads(const Model& model) const {
  PostureLoads loads;
  loads.hand_given = !hand_load.empty() || !hand_moment.empty();
  loads.hand = hand();
  loads.weights = weights();
  for (const CoordinateValue& t : parse_coordinate_values(model, torques, "--torque", "N·m", limits::kTorque, false))
    loads.torques.emplace_back(t.coordinate, t.value);
  return loads;
}

}  // namespace sinew::cli
