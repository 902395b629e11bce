#pragma once
// Torques and loads on the command line: `--torque GH.z=-15 --torque UH=8` (N·m),
// `--hand-load 0,-50,0` (N, world frame), `--hand-moment`, `--no-weights`, `--axes`, `--cost`,
// `--exponent`. An option that would change nothing (a criterion without loads, an exponent of
// a criterion that has none) is refused rather than ignored.
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "sinew/loads/static_torques.hpp"
#include "sinew/model/data.hpp"
#include "sinew/model/model.hpp"
#include "sinew/optimisation/posture_solve.hpp"
#include "sinew/optimisation/problem.hpp"

namespace sinew::cli {

struct LoadOptions {
  std::vector<std::string> torques;  // "NAME=NM"
  std::string hand_load, hand_moment;  // "fx,fy,fz"
  bool no_weights = false;
  bool no_stability = false;         // --no-stability: the plain torque problem
  bool seven_axes = false;           // --seven-axes: the seed's torque balance, no girdle equilibrium
  const CLI::Option* seven_axes_option = nullptr;
  bool no_conoid = false;            // --no-conoid: the girdle without the conoid ligament
  const CLI::Option* no_conoid_option = nullptr;
  bool balance_sc_y = false;         // --balance-sc-y: SC.y (the clavicle's protraction) balanced too
  const CLI::Option* balance_sc_y_option = nullptr;
  std::string axes;                  // "SC.z,SC.y,..." (default: the seed's)
  std::string cost = "sum_squares";
  double exponent = 0.0;             // p of sum_power, n of stress, when --exponent is given
  const CLI::Option* axes_option = nullptr;
  const CLI::Option* cost_option = nullptr;
  const CLI::Option* exponent_option = nullptr;
  const CLI::Option* no_weights_option = nullptr;

  void add_to(CLI::App& command);
  void add_axes_to(CLI::App& command);  // --axes alone (part of add_to)
  // --no-stability, --seven-axes, --no-conoid, --balance-sc-y alone (part of add_to)
  void add_equilibrium_to(CLI::App& command);
  void add_cost_to(CLI::App& command);  // --cost and --exponent alone (part of add_to)
  bool requested() const { return !torques.empty() || !hand_load.empty() || !hand_moment.empty(); }
  // Refuses criterion options when nothing is to be solved (`loads_given` says whether
  // torques or loads were asked for; `loads_option` names how they are asked), and loads on a
  // model without muscle lines.
  void require_loads_for_criterion(const Model& model, bool loads_given, const std::string& loads_option) const;
  std::vector<int> constrained_axes(const Model& model) const;
  // Whether the girdle is balanced whole with the thorax contact (loads/girdle_equilibrium.hpp):
  // on a model with the scapulothoracic contact, unless --seven-axes or --axes. Refuses
  // the options where they contradict each other or change nothing (girdle_balanced); with
  // `torque_series` (run --torques), where torques from a file keep their own axes.
  bool girdle_equilibrium(const Model& model, bool torque_series = false) const;
  // Refuses a hand load (`option` names it) on a model without a hand, where it would act nowhere.
  static void require_hand(const Model& model, const std::string& option);
  void set_cost(ActivationProblem& problem) const;
  // The hand load of --hand-load and --hand-moment (zero when neither is given).
  HandLoad hand() const;
  // Whether the segment weights are part of the loads: with a hand load, unless --no-weights.
  bool weights() const { return (!hand_load.empty() || !hand_moment.empty()) && !no_weights; }
  // Refuses a criterion whose derived weights overflow for this model's muscles
  // (optimisation/problem_limits.hpp), e.g. the stress cost with --exponent 60.
  static void check_cost_magnitudes(const Model& model, const ActivationProblem& criterion);
  // The loads of --torque, --hand-load, --hand-moment and --no-weights: the explicit torques
  // plus, with a hand load, the torques that hold the arm against its weight and the load.
  PostureLoads posture_loads(const Model& model) const;
};

}  // namespace sinew::cli
