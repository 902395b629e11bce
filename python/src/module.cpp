// _sinew: the compiled half of the sinew Python package (python/sinew/__init__.py wraps it).
// A client of the engine like the command line: every number comes from the engine's own
// functions; this module converts arguments and results and releases the GIL while they run.
#include "bindings.hpp"
#include "convert.hpp"

PYBIND11_MODULE(_sinew, m) {
  m.doc() = "sinew's engine (private: use the sinew package)";
  sinew::python::register_errors(m);
  sinew::python::bind_model(m);
  sinew::python::bind_run(m);
}
