// `sinew pose`: evaluate one posture of the model and report it: coordinates, the solved AC
// angles, bone placements, line lengths, moment arms, max torques and, with torques or a hand
// load, the activations that the chosen criterion predicts and the joint reactions they give.
#include <cstdio>
#include <memory>

#include "commands.hpp"
#include "exit_codes.hpp"
#include "load_options.hpp"
#include "muscle_report.hpp"
#include "posture_options.hpp"
#include "reaction_report.hpp"
#include "report.hpp"
#include "sinew/error.hpp"
#include "sinew/evaluate.hpp"
#include "sinew/loads/girdle_equilibrium.hpp"
#include "sinew/loads/glenoid_stability.hpp"
#include "sinew/model/load_model.hpp"
#include "sinew/optimisation/posture_solve.hpp"

namespace sinew::cli {

namespace {
struct PoseOptions {
  PostureOptions posture;
  LoadOptions loads;
  bool json = false;
};

// kExitSuccess: solved or nothing asked; kExitUnsolved: the torques are infeasible or the solver failed.
int run_pose(const GlobalOptions& global, const PoseOptions& options) {
  Model model = load_model_or_default(global.model_file);
  options.posture.adjust_model(model);
  options.loads.require_loads_for_criterion(model, options.loads.requested(), "--torque or --hand-load");
  Data data = make_data(model);
  options.posture.apply(model, data);
  const Eigen::VectorXd asked = data.q;
  evaluate(model, data);
  require_scapula_solved(data);
  const std::string outside = options.posture.within_humerothoracic_limits(model, data, "--set");
  if (!outside.empty()) std::fprintf(stderr, "sinew pose: note: %s (--strict refuses it)\n", outside.c_str());

  ActivationProblem criterion;
  options.loads.set_cost(criterion);
  // Glenohumeral stability and the girdle's contact rows need the solver with inequalities: the
  // dual's costs (p <= 3). The whole girdle in equilibrium with the thorax contact, or the axes
  // asked for (the seed's).
  PostureSolveOptions settings;
  settings.cost = criterion.cost;
  settings.exponent = criterion.exponent;
  settings.stability = !options.loads.no_stability;
  settings.girdle = options.loads.girdle_equilibrium(model);
  settings.conoid = !options.loads.no_conoid;
  settings.balance_sc_y = options.loads.balance_sc_y;
  if (!settings.girdle)
    settings.axes = options.loads.constrained_axes(model);
  PostureSolver solver(model, data, settings);
  const std::vector<int>& axes = solver.axes();
  ActivationReport report;
  report.axes = axes;
  report.girdle = describe_girdle(model, solver.static_optimisation());
  report.stability = describe_stability(model, solver.static_optimisation());
  const bool solve = options.loads.requested();
  if (solve) {
    const PostureLoads loads = options.loads.posture_loads(model);
    for (const std::string& t : options.loads.torques) {
      const int c = model.coordinate_index(t.substr(0, t.find('=')));
      if (!solver.accepts_torque(c))
        throw InputError("", 0, "--torque " + t, "'" + model.coordinates[c].name + "' is not a constrained axis (" +
                         (solver.balanced() && c == solver.static_optimisation().girdle_equilibrium->free_coordinate
                              ? "hold the conoid ligament (drop --no-conoid) or balance it with --balance-sc-y, or add it with --axes)"
                              : "add it with --axes)"));
    }
    LoadOptions::check_cost_magnitudes(model, criterion);
    if (!solver.solve(model, data, loads)) {
      std::fprintf(stderr, "sinew: unsolved: %s\n", solver.indeterminate().c_str());
      return kExitUnsolved;
    }
    report.requested = solver.requested();
    report.offsets = solver.offsets();
    report.solution = &solver.solution();
    report.infeasible_cause = solver.infeasible_cause();
    report.ranges = &solver.ranges();
    report.cost = criterion.cost;
  }
  const bool reacted = solve && solver.reacted();
  const ThoraxContact* contact = solver.contact();
  if (options.json) {
    JsonWriter json;
    json.begin_object().key("model").value(model.name);
    kinematics_json(json, model, data, asked);
    lines_json(json, model, data);
    if (solve) activations_json(json, model, report);
    if (reacted) reactions_json(json, model, solver.reactions(), contact);
    json.end_object();
    std::printf("%s\n", json.str().c_str());
  } else {
    std::printf("sinew pose: %s\n\n%s", model.name.c_str(), kinematics_table(model, data, asked).c_str());
    if (!model.lines.empty()) std::printf("\n%s", lines_table(model, data, axes).c_str());
    if (solve) std::printf("%s", activations_table(model, report).c_str());
    if (reacted) std::printf("%s", reactions_table(model, solver.reactions(), contact).c_str());
  }
  return solve && report.solution->status != SolveStatus::optimal ? kExitUnsolved : kExitSuccess;
}
}  // namespace

void add_pose_command(CLI::App& app, GlobalOptions& global) {
  auto options = std::make_shared<PoseOptions>();
  CLI::App* cmd = app.add_subcommand("pose", "Evaluate one posture: bones, lines, moment arms, max torques, activations");
  options->posture.add_to(*cmd);
  options->loads.add_to(*cmd);
  cmd->add_flag("--json", options->json, "Print JSON instead of tables");
  cmd->callback([&global, options] {
    const int status = run_pose(global, *options);
    if (status != 0) throw CLI::RuntimeError(status);
  });
}

}  // namespace sinew::cli
