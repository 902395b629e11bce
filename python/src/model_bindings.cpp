// sinew.Model: loading, the model's description, and one posture's evaluation and solve.
#include <algorithm>
#include <limits>
#include <map>
#include <optional>
#include <thread>

#include <pybind11/stl.h>

#include "arguments.hpp"
#include "bindings.hpp"
#include "convert.hpp"
#include "sinew/batch/evaluate_postures.hpp"
#include "sinew/evaluate.hpp"
#include "sinew/input_limits.hpp"
#include "sinew/kinematics/humerothoracic.hpp"
#include "sinew/loads/girdle_equilibrium.hpp"
#include "sinew/math/angles.hpp"
#include "sinew/kinematics/rhythm.hpp"
#include "sinew/kinematics/scapulothoracic.hpp"
#include "sinew/model/load_model.hpp"
#include "sinew/model/near_names.hpp"
#include "sinew/optimisation/model_problem.hpp"
#include "sinew/optimisation/posture_solve.hpp"
#include "sinew/optimisation/problem_file.hpp"
#include "sinew/wrapping/wrap_lines.hpp"

namespace sinew::python {

namespace {

// Points along each wrapped line per obstacle arc, as `sinew pose --json` samples them.
constexpr int kPathPointsPerObstacle = 5;

ModelHandle handle(Model model) { return ModelHandle{std::make_shared<const Model>(std::move(model))}; }

// `rhythm`: de Groot & Brand's rhythm driving the clavicle and scapula (SC and AC solved), as
// the command line's --rhythm.
Model with_rhythm(Model model, bool rhythm) {
  if (!rhythm) return model;
  const std::string problem = clavicle_rhythm_problem(model);
  if (!problem.empty()) throw InputError(model.source_file, 0, "rhythm", "the model " + model.source_file + ": " + problem);
  set_scapular_rhythm(model, default_regression_rhythm(model));
  return model;
}

ModelHandle load(const std::string& path, bool rhythm) {
  Model model;
  try {
    model = load_model(path);
  } catch (const InputError& e) {
    throw ModelFileError(e);
  }
  return handle(with_rhythm(std::move(model), rhythm));
}

const Array posture_array(const std::string& call, const Model& model, const py::object& q) {
  Array a = Array::ensure(q);
  const py::ssize_t n = static_cast<py::ssize_t>(user_coordinates(model).size());
  if (!a || a.ndim() != 1 || a.shape(0) != n)
    throw InputError(call, 0, "q", "needs one value per user coordinate (" + std::to_string(n) +
                                       ", Model.user_coordinates order)");
  return a;
}

// Everything `sinew pose --json` reports of the evaluated posture, as arrays.
py::dict evaluation(const Model& model, const Data& data, const Eigen::VectorXd& asked) {
  const py::ssize_t nq = static_cast<py::ssize_t>(model.coordinates.size());
  const py::ssize_t nl = static_cast<py::ssize_t>(model.lines.size());
  const py::ssize_t nb = static_cast<py::ssize_t>(model.bodies.size());
  Array q = zeros({nq}), requested = zeros({nq});
  py::list limit;
  for (py::ssize_t i = 0; i < nq; ++i) {
    const double scale = display_scale(model.coordinates[i]);
    q.mutable_data()[i] = data.q[i] * scale;
    requested.mutable_data()[i] = asked[i] * scale;
    limit.append(to_string(data.limit_report[i]));
  }
  Array lengths = zeros({nl});
  py::list status, path_points;
  std::vector<Vec3> path;
  for (py::ssize_t l = 0; l < nl; ++l) {
    lengths.mutable_data()[l] = data.lines[l].length;
    status.append(to_string(data.lines[l].status));
    sample_line(model, data, static_cast<int>(l), kPathPointsPerObstacle, path);
    Array p = zeros({static_cast<py::ssize_t>(path.size()), 3});
    for (size_t k = 0; k < path.size(); ++k)
      for (int j = 0; j < 3; ++j) p.mutable_data()[3 * k + j] = path[k][j];
    path_points.append(p);
  }
  Array origins = zeros({nb, 3}), rotations = zeros({nb, 3, 3});
  for (py::ssize_t b = 0; b < nb; ++b) {
    const Transform& t = data.world_T_body[b];
    for (int r = 0; r < 3; ++r) {
      origins.mutable_data()[3 * b + r] = t.translation[r];
      for (int c = 0; c < 3; ++c) rotations.mutable_data()[9 * b + 3 * r + c] = t.rotation(r, c);
    }
  }
  const auto& s = data.scapulothoracic;
  py::dict scapula;
  scapula["status"] = to_string(s.status);
  scapula["iterations"] = s.iterations;
  scapula["residual"] = s.residual;
  scapula["outside_limits"] = s.outside_limits;
  Array guide = zeros({static_cast<py::ssize_t>(data.guide_points_world.size()), 3});
  for (size_t k = 0; k < data.guide_points_world.size(); ++k)
    for (int j = 0; j < 3; ++j) guide.mutable_data()[3 * k + j] = data.guide_points_world[k][j];
  scapula["guide_points"] = guide;

  py::dict out;
  out["q"] = q;
  out["requested"] = requested;
  out["limit"] = limit;
  out["scapulothoracic"] = scapula;
  out["lengths"] = lengths;
  out["line_status"] = status;
  out["moment_arms"] = to_array(data.moment_arms);
  out["max_torques"] = to_array(data.max_torques);
  out["path_points"] = path_points;
  out["body_origins"] = origins;
  out["body_rotations"] = rotations;
  return out;
}

// Sets and evaluates the posture; raises PostureError where the scapula has no contact pose.
void pose(const std::string& call, const Model& model, const py::object& q, bool degrees, bool strict, Data& data,
          Eigen::VectorXd& asked) {
  const Array a = posture_array(call, model, q);
  set_posture(call, model, a.data(), degrees, strict, data);
  asked = data.q;
  {
    py::gil_scoped_release release;
    evaluate(model, data);
  }
  const std::string failure = posture_failure(data);
  if (!failure.empty()) throw PostureError(failure);
  // Strict also refuses a posture outside the humerothoracic limits (kinematics/humerothoracic.hpp).
  if (strict) {
    const std::string outside = describe(check_humerothoracic(model, data));
    if (!outside.empty()) throw InputError(call, 0, "q", outside + " (strict)");
  }
}

py::dict evaluate_one(const ModelHandle& h, const py::object& q, bool degrees, bool strict) {
  const Model& model = *h.model;
  Data data = make_data(model);
  Eigen::VectorXd asked;
  pose("evaluate()", model, q, degrees, strict, data, asked);
  return evaluation(model, data, asked);
}

// out[key] when it is a C-contiguous array of `shape` and type T (to be written over), else a new one.
template <class T>
py::array_t<T> output(const py::object& out, const char* key, const std::vector<py::ssize_t>& shape) {
  if (!out.is_none()) {
    const py::dict d = out.cast<py::dict>();
    if (d.contains(key) && py::isinstance<py::array_t<T>>(d[key])) {
      py::array_t<T> a = d[key].cast<py::array_t<T>>();
      bool same = a.ndim() == static_cast<py::ssize_t>(shape.size()) && (a.flags() & py::array::c_style) && a.writeable();
      for (size_t k = 0; same && k < shape.size(); ++k) same = a.shape(k) == shape[k];
      if (same) return a;
    }
    throw InputError("evaluate_many()", 0, std::string("out[") + key + "]",
                     "needs a writeable C-contiguous array of the result's shape and type (a previous result)");
  }
  return py::array_t<T>(shape);
}

py::dict evaluate_many(const ModelHandle& h, const py::object& q, bool degrees, int threads, const py::object& out) {
  const std::string call = "evaluate_many()";
  const Model& model = *h.model;
  const std::vector<int> user = user_coordinates(model);
  const Array a = Array::ensure(q);
  if (!a || a.ndim() != 2 || a.shape(1) != static_cast<py::ssize_t>(user.size()))
    throw InputError(call, 0, "q", "needs an (n, " + std::to_string(user.size()) +
                                       ") array: one row per posture, one column per user coordinate");
  if (threads < 0) throw InputError(call, 0, "threads", "must be 0 (every core) or more");
  const py::ssize_t n = a.shape(0), nq = static_cast<py::ssize_t>(model.coordinates.size()),
                    nl = static_cast<py::ssize_t>(model.lines.size());
  // The frames as a motion in radians (batch/motion.hpp), checked as evaluate() checks one.
  Motion motion;
  motion.source = call;
  motion.coordinates = user;
  motion.q.resize(static_cast<size_t>(n) * user.size());
  motion.time.resize(n);
  motion.lines.resize(n);
  Data scratch = make_data(model);
  for (py::ssize_t f = 0; f < n; ++f) {
    set_posture(call, model, a.data() + f * user.size(), degrees, false, scratch);
    for (size_t k = 0; k < user.size(); ++k) motion.q[f * user.size() + k] = scratch.q[user[k]];
    motion.time[f] = static_cast<double>(f);
    motion.lines[f] = static_cast<int>(f) + 1;
  }
  Array out_q = output<double>(out, "q", {n, nq}), lengths = output<double>(out, "lengths", {n, nl}),
        moment_arms = output<double>(out, "moment_arms", {n, nq, nl}),
        max_torques = output<double>(out, "max_torques", {n, nq, nl});
  py::array_t<bool> valid = output<bool>(out, "valid", {n});
  double *pq = out_q.mutable_data(), *pl = lengths.mutable_data(), *pm = moment_arms.mutable_data(),
         *pt = max_torques.mutable_data();
  bool* pv = valid.mutable_data();
  std::vector<double> scale(nq);
  for (py::ssize_t i = 0; i < nq; ++i) scale[i] = degrees ? display_scale(model.coordinates[i]) : 1.0;
  {
    py::gil_scoped_release release;
    const int n_threads = threads > 0 ? threads : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    evaluate_postures(model, motion, n_threads, [&](int f, const Data& d) {
      const bool ok = posture_failure(d).empty();
      const double nan = std::numeric_limits<double>::quiet_NaN();
      pv[f] = ok;
      for (py::ssize_t i = 0; i < nq; ++i) pq[f * nq + i] = ok ? d.q[i] * scale[i] : nan;
      for (py::ssize_t l = 0; l < nl; ++l) pl[f * nl + l] = ok ? d.lines[l].length : nan;
      for (py::ssize_t i = 0; i < nq; ++i)
        for (py::ssize_t l = 0; l < nl; ++l) {
          pm[(f * nq + i) * nl + l] = ok ? d.moment_arms(i, l) : nan;
          pt[(f * nq + i) * nl + l] = ok ? d.max_torques(i, l) : nan;
        }
    });
  }
  py::dict result;
  result["q"] = out_q;
  result["valid"] = valid;
  result["lengths"] = lengths;
  result["moment_arms"] = moment_arms;
  result["max_torques"] = max_torques;
  return result;
}

py::dict reactions_dict(const Model& model, const JointReactions& r) {
  py::dict joints;
  for (size_t j = 0; j < model.joints.size(); ++j) {
    const JointReaction& x = r.joints[j];
    py::dict d;
    d["force"] = to_array(x.force);
    d["moment"] = to_array(x.moment);
    d["force_proximal"] = to_array(x.force_proximal);
    d["moment_proximal"] = to_array(x.moment_proximal);
    joints[py::str(model.joints[j].name)] = d;
  }
  return joints;
}

py::dict glenoid_dict(const GlenoidLoad& g) {
  py::dict d;
  d["force"] = to_array(g.force);
  d["angle"] = g.angle * kDegPerRad;
  d["superior_angle"] = g.superior_angle * kDegPerRad;
  d["anterior_angle"] = g.anterior_angle * kDegPerRad;
  d["ellipse"] = g.ellipse;
  d["loaded"] = g.loaded;
  d["compressive"] = g.compressive;
  d["inside"] = g.inside;
  return d;
}

py::dict solve(const ModelHandle& h, const py::object& q, bool degrees, bool strict,
               const std::map<std::string, double>& torques, const py::object& hand_load,
               const py::object& hand_moment, std::optional<bool> weights, bool stability, const std::string& cost,
               std::optional<double> exponent, std::optional<std::vector<std::string>> axes_names, bool seven_axes,
               bool balance_sc_y, bool conoid, bool check) {
  const std::string call = "solve()";
  const Model& model = *h.model;
  const bool hand_given = !hand_load.is_none() || !hand_moment.is_none();
  // The command line's checks, in its order (cli/pose_command.cpp, cli/load_options.cpp).
  if (torques.empty() && !hand_given)
    throw InputError(call, 0, "torques", "nothing to solve: give torques or hand_load (or hand_moment)");
  if (model.lines.empty())
    throw InputError(call, 0, "torques", "the model " + model.source_file + " has no muscle lines to produce torques");
  if (weights && !*weights && !hand_given)
    throw InputError(call, 0, "weights", "leaves the segment weights out of a hand load, but no hand_load is given");
  if (hand_given && model.hand_body < 0)
    throw InputError(call, 0, hand_load.is_none() ? "hand_moment" : "hand_load",
                     "the model " + model.source_file + " has no hand (hand: {body, point}) for the load to act on");
  Data data = make_data(model);
  Eigen::VectorXd asked;
  pose(call, model, q, degrees, strict, data, asked);
  const Criterion criterion = parse_criterion(call, cost, exponent);
  // The girdle in equilibrium, with the command line's rules (girdle_balanced).
  PostureSolveOptions settings;
  settings.cost = criterion.cost;
  settings.exponent = criterion.exponent;
  settings.stability = stability;
  settings.girdle = girdle_balanced(model, seven_axes, axes_names.has_value(), balance_sc_y, !conoid, false,
                                    {call, "seven_axes", "axes", "balance_sc_y", "conoid"});
  settings.conoid = conoid;
  settings.balance_sc_y = balance_sc_y;
  if (!settings.girdle)
    settings.axes = parse_axes(call, model, axes_names);
  PostureSolver solver(model, data, settings);
  const std::vector<int>& axes = solver.axes();

  PostureLoads loads;
  loads.hand_given = hand_given;
  if (!hand_load.is_none())
    loads.hand.force = parse_vector3(call, "hand_load", hand_load, limits::kForce.lowest, limits::kForce.highest, "N");
  if (!hand_moment.is_none())
    loads.hand.moment =
        parse_vector3(call, "hand_moment", hand_moment, limits::kTorque.lowest, limits::kTorque.highest, "N·m");
  loads.weights = hand_given && weights.value_or(true);
  std::vector<std::string> names;
  for (const auto& c : model.coordinates) names.push_back(c.name);
  for (const auto& [name, value] : torques) {
    const int c = model.coordinate_index(name);
    if (c < 0) throw InputError(call, 0, "torques[" + name + "]", "unknown coordinate '" + name + "'" + suggest(name, names));
    const std::string problem = limits::check(value, limits::kTorque);
    if (!problem.empty()) throw InputError(call, 0, "torques[" + name + "]", problem);
    if (!solver.accepts_torque(c))
      throw InputError(call, 0, "torques[" + name + "]",
                       "'" + model.coordinates[c].name + "' is not a constrained axis (add it with axes=...)");
    loads.torques.emplace_back(c, value);
  }
  const std::string magnitudes = check_cost_magnitudes(model, criterion.cost, criterion.exponent);
  if (!magnitudes.empty())
    throw InputError(call, 0, "exponent", magnitudes + " (muscles are numbered as the model's lines)");

  bool determined = false;
  {
    py::gil_scoped_release release;
    determined = solver.solve(model, data, loads);
  }
  if (!determined) throw SolveError("unsolved: " + solver.indeterminate());
  const ActivationSolution& s = solver.solution();
  const py::ssize_t na = static_cast<py::ssize_t>(axes.size()), nl = static_cast<py::ssize_t>(model.lines.size());
  py::list axis_names, range_status, failing;
  Array ranges = zeros({na, 2});
  for (py::ssize_t k = 0; k < na; ++k) {
    axis_names.append(model.coordinates[axes[k]].name);
    range_status.append(to_string(solver.ranges()[k].status));
    ranges.mutable_data()[2 * k] = solver.ranges()[k].min;
    ranges.mutable_data()[2 * k + 1] = solver.ranges()[k].max;
  }
  for (int a : s.failing_axes) failing.append(model.coordinates[axes[a]].name);
  Array activations = to_array(s.activations), forces = zeros({nl});
  for (py::ssize_t l = 0; l < nl; ++l) forces.mutable_data()[l] = s.activations[l] * solver.problem().max_force[l];

  py::dict out;
  out["evaluation"] = evaluation(model, data, asked);
  out["cost"] = to_string(criterion.cost);
  out["exponent"] = criterion.exponent;
  out["status"] = to_string(s.status);
  out["reason"] = s.reason;
  out["stability"] = solver.stable();
  out["girdle"] = solver.balanced();
  out["cause"] = solver.infeasible_cause();
  out["objective"] = s.objective;  // inf where beyond a double: see objective_log10
  out["objective_log10"] = s.objective_log10;
  out["iterations"] = s.iterations;
  out["axes"] = axis_names;
  out["requested"] = to_array(solver.requested());
  out["residual"] = to_array(s.torque_residual);
  Eigen::VectorXd nearest = s.nearest_torques;  // in the torques as asked
  if (solver.offsets().size()) nearest += solver.offsets();
  out["nearest"] = s.status == SolveStatus::infeasible ? py::object(to_array(nearest)) : py::object(py::none());
  out["ranges"] = ranges;
  out["range_status"] = range_status;
  out["failing_axes"] = failing;
  out["activations"] = activations;
  out["forces"] = forces;
  out["joint_reactions"] = solver.reacted() ? py::object(reactions_dict(model, solver.reactions())) : py::object(py::none());
  out["glenoid"] = solver.reacted() && solver.reactions().glenoid.evaluated
                       ? py::object(glenoid_dict(solver.reactions().glenoid))
                       : py::object(py::none());
  py::object contact = py::none();
  if (const ThoraxContact* c = solver.contact()) {
    py::list points;
    for (int k = 0; k < 2; ++k) {
      py::dict d;
      d["position"] = to_array(c->points[k]);
      d["normal"] = to_array(c->normals[k]);
      d["force"] = to_array(c->forces[k]);
      points.append(d);
    }
    contact = points;
  }
  out["thorax_contact"] = contact;
  py::object conoid_pull = py::none();
  if (const ThoraxContact* c = solver.contact(); c && c->conoid.origin_body >= 0) {
    py::dict d;
    d["origin"] = to_array(c->conoid.origin);
    d["insertion"] = to_array(c->conoid.insertion);
    d["direction"] = to_array(c->conoid.direction);
    d["tension"] = c->conoid.tension;
    conoid_pull = d;
  }
  out["conoid"] = conoid_pull;
  if (check && s.status != SolveStatus::optimal) {
    std::string message = std::string("the solve is ") + to_string(s.status);
    if (!failing.empty()) {
      message += ": the muscles cannot produce the torques about";
      for (int a : s.failing_axes) message += " " + model.coordinates[axes[a]].name;
    }
    if (!solver.infeasible_cause().empty()) message += ": " + solver.infeasible_cause();
    if (!s.reason.empty()) message += ": " + s.reason;
    throw SolveError(message);
  }
  return out;
}

py::list coordinates(const Model& model) {
  py::list out;
  for (const Coordinate& c : model.coordinates) {
    py::dict d;
    d["name"] = c.name;
    d["joint"] = model.joints[c.joint].name;
    d["lower"] = c.lower * display_scale(c);
    d["upper"] = c.upper * display_scale(c);
    d["default"] = c.default_value * display_scale(c);
    d["unit"] = display_unit(c);
    d["driver"] = to_string(c.driver);
    d["clamped"] = c.clamped;
    out.append(d);
  }
  return out;
}

py::list lines(const Model& model) {
  py::list out;
  for (int l = 0; l < static_cast<int>(model.lines.size()); ++l) {
    py::dict d;
    d["name"] = model.lines[l].name;
    d["muscle"] = model.muscles[model.lines[l].muscle].name;
    d["max_force"] = model.max_force(l);
    out.append(d);
  }
  return out;
}

}  // namespace

void bind_model(py::module_& m) {
  py::class_<ModelHandle>(m, "Model", "A loaded model (immutable); see sinew.Model.")
      .def_property_readonly("name", [](const ModelHandle& h) { return h.model->name; })
      .def_property_readonly("source_file", [](const ModelHandle& h) { return h.model->source_file; })
      .def_property_readonly("coordinates", [](const ModelHandle& h) { return coordinates(*h.model); })
      .def_property_readonly("lines", [](const ModelHandle& h) { return lines(*h.model); })
      .def_property_readonly("axes",
                             [](const ModelHandle& h) {
                               std::vector<std::string> names;
                               for (int c : default_constrained_axes(*h.model)) names.push_back(h.model->coordinates[c].name);
                               return names;
                             })
      .def_property_readonly("bodies",
                             [](const ModelHandle& h) {
                               std::vector<std::string> names;
                               for (const Body& b : h.model->bodies) names.push_back(b.name);
                               return names;
                             })
      .def_property_readonly("joints",
                             [](const ModelHandle& h) {
                               std::vector<std::string> names;
                               for (const Joint& j : h.model->joints) names.push_back(j.name);
                               return names;
                             })
      .def_property_readonly("has_hand", [](const ModelHandle& h) { return h.model->hand_body >= 0; })
      .def_property_readonly("has_glenoid", [](const ModelHandle& h) { return h.model->glenoid.enabled; })
      .def_property_readonly("import_notes", [](const ModelHandle& h) { return h.model->import_notes; })
      .def("evaluate", &evaluate_one, "One posture's evaluation as a dict (sinew.Model.evaluate).", py::arg("q"),
           py::arg("degrees") = true, py::arg("strict") = false)
      .def("evaluate_many", &evaluate_many, "Many postures' evaluations, GIL released (sinew.Model.evaluate_many).",
           py::arg("q"), py::arg("degrees") = true, py::arg("threads") = 0, py::arg("out") = py::none())
      .def("solve", &solve, "One posture's static optimisation as a dict (sinew.Model.solve).", py::arg("q"), py::arg("degrees") = true, py::arg("strict") = false,
           py::arg("torques") = std::map<std::string, double>{}, py::arg("hand_load") = py::none(),
           py::arg("hand_moment") = py::none(), py::arg("weights") = py::none(), py::arg("stability") = true,
           py::arg("cost") = "sum_squares", py::arg("exponent") = py::none(), py::arg("axes") = py::none(),
           py::arg("seven_axes") = false, py::arg("balance_sc_y") = false, py::arg("conoid") = true,
           py::arg("check") = false);
  m.def("load_model", &load, "Loads a YAML or .osim model file (sinew.load_model).", py::arg("path"),
        py::arg("rhythm") = false);
  m.def(
      "default_model", [](bool rhythm) { return handle(with_rhythm(load_default_model(), rhythm)); },
      "The built-in default model.", py::arg("rhythm") = false);
}

}  // namespace sinew::python
