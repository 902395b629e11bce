#pragma once
// Shared pieces of the _sinew module: the model handle Python holds, the translation of the
// engine's exceptions into sinew's Python exceptions, and NumPy conversions.
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include "sinew/error.hpp"
#include "sinew/model/model.hpp"

namespace sinew::python {

namespace py = pybind11;

// A loaded model, shared by every Python object that refers to it (immutable once loaded).
struct ModelHandle {
  std::shared_ptr<const Model> model;
};

// A model file that could not be loaded: raised as sinew.ModelError.
class ModelFileError : public InputError {
 public:
  explicit ModelFileError(const InputError& e) : InputError(e) {}
};

// A posture the model cannot take or a solve that did not succeed: sinew.PostureError and
// sinew.SolveError.
class PostureError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};
class SolveError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Registers the translation of the engine's exceptions (error.hpp) into sinew.errors.
void register_errors(py::module_& module);

using Array = py::array_t<double, py::array::c_style | py::array::forcecast>;

// A new NumPy array of `shape`, zero-filled.
Array zeros(const std::vector<py::ssize_t>& shape);
// A new NumPy array of `shape` left unset, for results that write every element.
inline Array uninitialised(const std::vector<py::ssize_t>& shape) { return Array(shape); }
// A 1-D array copied from an Eigen vector.
Array to_array(const Eigen::VectorXd& v);
// A 2-D [rows x cols] array copied from an Eigen matrix.
Array to_array(const Eigen::MatrixXd& m);
Array to_array(const Vec3& v);

// The model's user coordinates (those a posture sets), Model::coordinates indices.
std::vector<int> user_coordinates(const Model& model);

}  // namespace sinew::python
