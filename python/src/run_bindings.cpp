// sinew.run: a whole motion through the engine's batch runner (batch/run_motion.hpp), with the
// checks and columns of `sinew run`, as NumPy arrays instead of a table file.
#include <atomic>
#include <cmath>
#include <sstream>
#include <thread>

#include <pybind11/stl.h>

#include "arguments.hpp"
#include "bindings.hpp"
#include "convert.hpp"
#include "sinew/batch/motion.hpp"
#include "sinew/batch/run_motion.hpp"
#include "sinew/loads/girdle_equilibrium.hpp"
#include "sinew/io/read_table.hpp"

namespace sinew::python {

namespace {

// A table given as a path (read as `sinew run` reads it) or as (name, columns, time, values,
// in_degrees) from sinew/_tables.py; `field` names the keyword in messages. In-memory tables
// get the reader's own checks of the numbers and the time order; their "line" is the row + 1.
Table table_of(const std::string& field, const py::object& spec) {
  if (py::isinstance<py::str>(spec)) return read_table(spec.cast<std::string>(), field);
  const py::tuple t = spec.cast<py::tuple>();
  Table table;
  table.source = t[0].cast<std::string>();
  table.columns = t[1].cast<std::vector<std::string>>();
  const Array time = Array::ensure(t[2]), values = Array::ensure(t[3]);
  if (!t[4].is_none()) table.in_degrees = t[4].cast<bool>();
  const py::ssize_t n = time.size(), cols = static_cast<py::ssize_t>(table.columns.size());
  if (values.ndim() != 2 || values.shape(0) != n || values.shape(1) != cols)
    throw InputError(table.source, 0, field, "the columns must have one value per time");
  if (n == 0) throw InputError(table.source, 0, field, "the table has no rows");
  table.time.assign(time.data(), time.data() + n);
  table.values.assign(values.data(), values.data() + n * cols);
  table.label_line = 1;
  for (py::ssize_t r = 0; r < n; ++r) {
    table.lines.push_back(static_cast<int>(r) + 2);  // row r as a CSV's line r + 2
    if (!std::isfinite(table.time[r])) throw InputError(table.source, table.lines[r], "time", "not a finite number");
    if (r > 0 && !(table.time[r] > table.time[r - 1])) {
      std::ostringstream m;
      m.precision(17);
      m << "time " << table.time[r] << " does not come after " << table.time[r - 1] << " (row " << r - 1
        << "): time must increase from row to row";
      throw InputError(table.source, table.lines[r], "time", m.str());
    }
    for (py::ssize_t c = 0; c < cols; ++c)
      if (!std::isfinite(table.values[r * cols + c]))
        throw InputError(table.source, table.lines[r], table.columns[c], "not a finite number");
  }
  return table;
}

py::tuple run(const ModelHandle& h, const py::object& motion_spec, const py::object& torques_spec,
              const py::object& hand_spec, const std::string& angles, const std::string& cost,
              std::optional<double> exponent, std::optional<std::vector<std::string>> axes, bool lengths,
              bool moment_arms, bool reactions, int threads, bool stability, bool seven_axes, bool balance_sc_y,
              bool conoid) {
  const std::string call = "run()";
  const Model& model = *h.model;
  // The checks of `sinew run` (cli/run_command.cpp), in its order.
  if (angles != "deg" && angles != "rad") throw InputError(call, 0, "angles", "must be deg or rad");
  const bool loaded = !torques_spec.is_none() || !hand_spec.is_none();
  if (!torques_spec.is_none() && !hand_spec.is_none())
    throw InputError(call, 0, "hand_load", "give either torques or hand_load, not both");
  const Criterion criterion = parse_criterion(call, cost, exponent);
  if (!loaded && (axes || cost != "sum_squares" || exponent))
    throw InputError(call, 0, axes ? "axes" : exponent ? "exponent" : "cost",
                     "chooses how requested torques are met, but none are requested: give torques or hand_load");
  if (loaded && model.lines.empty())
    throw InputError(call, 0, "torques", "the model " + model.source_file + " has no muscle lines to produce torques");
  const std::string magnitudes = check_cost_magnitudes(model, criterion.cost, criterion.exponent);
  if (!magnitudes.empty())
    throw InputError(call, 0, "exponent", magnitudes + " (muscles are numbered as the model's lines)");
  if (!hand_spec.is_none() && model.hand_body < 0)
    throw InputError(call, 0, "hand_load", "the model " + model.source_file + " has no hand (hand: {body, point}) for the load to act on");
  if (threads < 0) throw InputError(call, 0, "threads", "must be 0 (every core) or more");
  // The girdle in equilibrium, as `sinew run`.
  const bool girdle = girdle_balanced(model, seven_axes, axes.has_value(), balance_sc_y, !conoid, !torques_spec.is_none(),
                                      {call, "seven_axes", "axes", "balance_sc_y", "conoid"});

  const Table motion_table = table_of("motion", motion_spec);
  const Motion motion =
      motion_from_table(model, motion_table, angles == "deg" ? AngleUnit::degrees : AngleUnit::radians);
  RunLoads loads;
  loads.axes = parse_axes(call, model, axes);
  TorqueSeries torques;
  HandLoadSeries hand;
  py::list ignored;
  if (!torques_spec.is_none()) {
    torques = torques_from_table(model, table_of("torques", torques_spec), loads.axes, motion);
    for (const auto& c : torques.ignored) ignored.append(c);
    loads.torques = &torques;
  }
  if (!hand_spec.is_none()) {
    hand = hand_loads_from_table(table_of("hand_load", hand_spec), motion);
    loads.hand = &hand;
  }
  if (reactions && !loads.any())
    throw InputError(call, 0, "reactions", "needs torques or hand_load: the reactions are those of the solved forces");

  RunSettings settings;
  settings.cost = criterion.cost;
  settings.exponent = criterion.exponent;
  settings.lengths = lengths;
  settings.moment_arms = moment_arms;
  settings.reactions = reactions;
  settings.threads = threads > 0 ? threads : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  settings.girdle = girdle;
  settings.conoid = conoid;
  settings.balance_sc_y = balance_sc_y;
  settings.stability = stability;
  std::vector<std::string> columns{"time"};
  for (const std::string& c : make_run_layout(model, settings, loads).columns) columns.push_back(c);
  const py::ssize_t width = static_cast<py::ssize_t>(columns.size());
  Array values = uninitialised({static_cast<py::ssize_t>(motion.frames()), width});
  double* out = values.mutable_data();
  RunSummary s;
  {
    py::gil_scoped_release release;
    long written = 0;
    s = run_motion_values(model, motion, loads, settings, [&](const double* rows, long frames, long) {
      std::copy(rows, rows + frames * width, out + written * width);
      written += frames;
    });
  }
  py::dict summary;
  summary["frames"] = s.frames;
  summary["infeasible"] = s.infeasible;
  summary["not_converged"] = s.not_converged;
  summary["invalid_postures"] = s.invalid_postures;
  summary["clamped_frames"] = s.clamped_frames;
  summary["first_infeasible"] = s.first_infeasible;
  summary["first_invalid"] = s.first_invalid;
  summary["first_clamped"] = s.first_clamped;
  summary["seconds"] = s.seconds;
  summary["threads"] = s.threads;
  summary["ignored_torque_columns"] = ignored;
  return py::make_tuple(columns, values, summary);
}

}  // namespace

void bind_run(py::module_& m) {
  m.def("run", &run, "A whole motion as (columns, values, summary), GIL released (sinew.run).", py::arg("model"), py::arg("motion"), py::arg("torques") = py::none(),
        py::arg("hand_load") = py::none(), py::arg("angles") = "deg", py::arg("cost") = "sum_squares",
        py::arg("exponent") = py::none(), py::arg("axes") = py::none(), py::arg("lengths") = false,
        py::arg("moment_arms") = false, py::arg("reactions") = false, py::arg("threads") = 0,
        py::arg("stability") = true, py::arg("seven_axes") = false, py::arg("balance_sc_y") = false,
        py::arg("conoid") = true);
}

}  // namespace sinew::python
