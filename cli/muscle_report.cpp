#include "muscle_report.hpp"

#include <cmath>
#include <cstdio>

#include "sinew/optimisation/problem_file.hpp"
#include "sinew/wrapping/wrap_lines.hpp"
#include "text_format.hpp"

namespace sinew::cli {

std::string lines_table(const Model& model, const Data& data, const std::vector<int>& axes) {
  std::string head = format("  %-34s %8s %8s", "line", "L (cm)", "Fmax (N)");
  for (int c : axes) head += format(" %8s", model.coordinates[c].name.c_str());
  std::string out = "Action lines: length, moment arms (mm, = -dL/dq) about the constrained axes\n" + head + "  status\n";
  std::string torque = "\nMaximum torques (N·m, = Fmax x moment arm)\n" + head + "\n";
  for (int l = 0; l < static_cast<int>(model.lines.size()); ++l) {
    const LineState& s = data.lines[l];
    std::string row = format("  %-34s %8.2f %8.1f", model.lines[l].name.c_str(), s.length * 100, model.max_force(l));
    out += row;
    torque += row;
    for (int c : axes) {
      out += format(" %8.2f", data.moment_arms(c, l) * 1000);
      torque += format(" %8.2f", data.max_torques(c, l));
    }
    out += format("  %s\n", s.status == LineStatus::ok ? "" : to_string(s.status));
    torque += "\n";
  }
  return out + torque;
}

void lines_json(JsonWriter& json, const Model& model, const Data& data) {
  std::vector<Vec3> path;
  json.key("lines").begin_array();
  for (int l = 0; l < static_cast<int>(model.lines.size()); ++l) {
    const LineState& s = data.lines[l];
    json.begin_object()
        .key("name").value(model.lines[l].name)
        .key("muscle").value(model.muscles[model.lines[l].muscle].name)
        .key("status").value(to_string(s.status))
        .key("length").value(s.length)
        .key("max_force").value(model.max_force(l));
    json.key("moment_arms").begin_object();
    for (size_t c = 0; c < model.coordinates.size(); ++c)
      json.key(model.coordinates[c].name).value(data.moment_arms(static_cast<int>(c), l));
    json.end_object().key("max_torques").begin_object();
    for (size_t c = 0; c < model.coordinates.size(); ++c)
      json.key(model.coordinates[c].name).value(data.max_torques(static_cast<int>(c), l));
    json.end_object();
    sample_line(model, data, l, 5, path);
    json.key("path").begin_array();
    for (const Vec3& p : path) json.vector(p);
    json.end_array().end_object();
  }
  json.end_array();
  json.key("obstacles").begin_array();
  for (size_t o = 0; o < model.obstacles.size(); ++o) {
    const Obstacle& ob = model.obstacles[o];
    const Transform& t = data.world_T_obstacle[o];
    json.begin_object()
        .key("name").value(ob.name)
        .key("body").value(model.bodies[ob.body].name)
        .key("shape").value(to_string(ob.shape))
        .key("radius").value(ob.radius)
        .key("length").value(ob.length)
        .key("centre").vector(t.translation)
        .key("axis").vector(t.rotation.col(2))
        .end_object();
  }
  json.end_array();
}

double nearest_torque(const ActivationReport& r, size_t k) {
  const auto i = static_cast<Eigen::Index>(k);
  return r.solution->nearest_torques[i] + (r.offsets.size() ? r.offsets[i] : 0.0);
}

std::string activations_table(const Model& model, const ActivationReport& r) {
  const ActivationSolution& s = *r.solution;
  std::string out = format("\nStatic optimisation (%s): %s\n", to_string(r.cost), to_string(s.status));
  if (!r.girdle.empty()) out += "  " + r.girdle + "\n";
  if (!r.stability.empty()) out += "  " + r.stability + "\n";
  out += format("  %-8s %10s %10s %10s %22s\n", "axis", "asked", "achieved", "residual", "feasible range (N·m)");
  for (size_t k = 0; k < r.axes.size(); ++k) {
    const double achieved = r.requested[k] + s.torque_residual[k];
    std::string range = "-";
    if (r.ranges) {
      const AxisRange& a = (*r.ranges)[k];
      range = a.status == RangeStatus::ok ? format("[%8.2f, %8.2f]", a.min, a.max) : to_string(a.status);
    }
    const double shown = s.status == SolveStatus::infeasible ? nearest_torque(r, k) : achieved;
    out += format("  %-8s %10.3f %10.3f %10.2e %22s\n", model.coordinates[r.axes[k]].name.c_str(), r.requested[k], shown,
                  shown - r.requested[k], range.c_str());
  }
  if (s.status == SolveStatus::infeasible && s.inequalities_unmet) {
    out += "  infeasible: " + (r.infeasible_cause.empty() ? std::string("the torques are within reach, but not with the inequalities")
                                                          : r.infeasible_cause);
    return out + "\n  (no activations are reported)\n";
  }
  if (s.status == SolveStatus::infeasible) {
    out += "  infeasible: the muscles cannot produce these torques; axes that cannot be met:";
    for (int a : s.failing_axes) out += " " + model.coordinates[r.axes[a]].name;
    out += "\n  (the nearest achievable torques are shown under 'achieved'; no activations are reported)\n";
    return out;
  }
  if (s.status != SolveStatus::optimal)
    return out + "  not converged: " + s.reason + "\n  (no activations are reported)\n";
  out += format("  objective %s in %d iterations\n\n  %-34s %10s %10s\n",
                format_magnitude(s.objective, s.objective_log10).c_str(), s.iterations, "line", "activation",
                "force (N)");
  for (int l = 0; l < static_cast<int>(model.lines.size()); ++l)
    out += format("  %-34s %10.4f %10.1f\n", model.lines[l].name.c_str(), s.activations[l],
                  s.activations[l] * model.max_force(l));
  return out;
}

void activations_json(JsonWriter& json, const Model& model, const ActivationReport& r) {
  const ActivationSolution& s = *r.solution;
  json.key("optimisation").begin_object()
      .key("cost").value(to_string(r.cost))
      .key("status").value(to_string(s.status));
  if (s.status == SolveStatus::not_converged) json.key("reason").value(s.reason);
  if (!r.stability.empty()) json.key("stability").value(r.stability);
  if (!r.girdle.empty()) json.key("girdle").value(r.girdle);
  if (s.status == SolveStatus::infeasible && s.inequalities_unmet) json.key("cause").value(r.infeasible_cause);
  json.key("objective").value(s.objective)  // null where beyond a double: see objective_log10
      .key("objective_log10").value(s.objective_log10)
      .key("iterations").value(s.iterations);
  json.key("axes").begin_array();
  for (size_t k = 0; k < r.axes.size(); ++k) {
    json.begin_object().key("name").value(model.coordinates[r.axes[k]].name)
        .key("requested").value(r.requested[k]);
    if (s.status == SolveStatus::infeasible) json.key("nearest").value(nearest_torque(r, k));
    else json.key("residual").value(s.torque_residual[k]);
    if (r.ranges) {
      const AxisRange& a = (*r.ranges)[k];
      json.key("range_status").value(to_string(a.status)).key("min").value(a.min).key("max").value(a.max);
    }
    json.end_object();
  }
  json.end_array().key("failing_axes").begin_array();
  for (int a : s.failing_axes) json.value(model.coordinates[r.axes[a]].name);
  json.end_array();
  if (s.status == SolveStatus::optimal) {
    json.key("activations").begin_object();
    for (size_t l = 0; l < model.lines.size(); ++l) json.key(model.lines[l].name).value(s.activations[l]);
    json.end_object().key("forces").begin_object();
    for (size_t l = 0; l < model.lines.size(); ++l)
      json.key(model.lines[l].name).value(s.activations[l] * model.max_force(static_cast<int>(l)));
    json.end_object();
  }
  json.end_object();
}

}  // namespace sinew::cli
