#pragma once
// The parts of the _sinew module, each defined in its own file.
#include <pybind11/pybind11.h>

namespace sinew::python {

void bind_model(pybind11::module_& m);  // model_bindings.cpp: Model, load_model, default_model
void bind_run(pybind11::module_& m);    // run_bindings.cpp: run

}  // namespace sinew::python
