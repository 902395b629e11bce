// sinew's engine throws InputError (a file, line and field with the message) for every user
// mistake; the binding raises them as the Python classes of sinew/errors.py, keeping the
// message the command line prints and the file, line and field as attributes.
#include <exception>

#include "convert.hpp"

namespace sinew::python {

namespace {

void raise(const char* name, const std::string& message) {
  py::object cls = py::module_::import("sinew.errors").attr(name);
  PyErr_SetObject(cls.ptr(), cls(message).ptr());
}

void raise_input(const char* name, const InputError& e) {
  py::object cls = py::module_::import("sinew.errors").attr(name);
  py::object error = cls(e.what());
  error.attr("file") = e.file().empty() ? py::object(py::none()) : py::object(py::str(e.file()));
  error.attr("line") = e.line() > 0 ? py::object(py::int_(e.line())) : py::object(py::none());
  error.attr("field") = e.field().empty() ? py::object(py::none()) : py::object(py::str(e.field()));
  PyErr_SetObject(cls.ptr(), error.ptr());
}

}  // namespace

void register_errors(py::module_&) {
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const ModelFileError& e) {
      raise_input("ModelError", e);
    } catch (const InputError& e) {
      raise_input("InputError", e);
    } catch (const PostureError& e) {
      raise("PostureError", e.what());
    } catch (const SolveError& e) {
      raise("SolveError", e.what());
    }
    // Everything else (py::error_already_set, std::bad_alloc, other std::exception) falls to
    // pybind11's own translators.
  });
}

Array zeros(const std::vector<py::ssize_t>& shape) {
  Array a(shape);
  std::fill(a.mutable_data(), a.mutable_data() + a.size(), 0.0);
  return a;
}

Array to_array(const Eigen::VectorXd& v) {
  Array a({static_cast<py::ssize_t>(v.size())});
  std::copy(v.data(), v.data() + v.size(), a.mutable_data());
  return a;
}

Array to_array(const Eigen::MatrixXd& m) {
  Array a({static_cast<py::ssize_t>(m.rows()), static_cast<py::ssize_t>(m.cols())});
  auto out = a.mutable_unchecked<2>();
  for (Eigen::Index r = 0; r < m.rows(); ++r)
    for (Eigen::Index c = 0; c < m.cols(); ++c) out(r, c) = m(r, c);
  return a;
}

Array to_array(const Vec3& v) {
  Array a({py::ssize_t{3}});
  for (int k = 0; k < 3; ++k) a.mutable_data()[k] = v[k];
  return a;
}

std::vector<int> user_coordinates(const Model& model) {
  std::vector<int> user;
  for (int c = 0; c < static_cast<int>(model.coordinates.size()); ++c)
    if (model.coordinates[c].driver == CoordinateDriver::user) user.push_back(c);
  return user;
}

}  // namespace sinew::python
