#include "python/bind_support.h"

#include <pybind11/complex.h>

#include <cmath>
#include <cstdio>
#include <sstream>
#include <stdexcept>

#include "pipeline/common/cancellation.h"
#include "pipeline/common/input_error.h"
#include "pipeline/report/report_dir.h"

namespace smc::py_binding {
namespace {

// The exception classes (module attributes, alive as long as the interpreter).
PyObject* input_error_type = nullptr;
PyObject* solver_error_type = nullptr;

py::object NoneIfEmpty(const std::string& s) { return s.empty() ? py::object(py::none()) : py::str(s); }

void SetInputError(const std::string& message, const std::string& file, const std::string& key,
                   int line, const std::string& expected) {
  py::object error = py::reinterpret_borrow<py::object>(input_error_type)(message);
  error.attr("file") = NoneIfEmpty(file);
  error.attr("key") = py::str(key);
  error.attr("line") = line > 0 ? py::object(py::int_(line)) : py::object(py::none());
  error.attr("expected") = py::str(expected);
  PyErr_SetObject(input_error_type, error.ptr());
}

std::string Shape(long rows, long cols) {
  auto dim = [](long n) { return n < 0 ? std::string("n") : std::to_string(n); };
  return cols == 0 ? "(" + dim(rows) + ",)" : "(" + dim(rows) + ", " + dim(cols) + ")";
}

std::string ShapeOf(const py::array& a) {
  std::string s = "(";
  for (py::ssize_t i = 0; i < a.ndim(); ++i) s += (i ? ", " : "") + std::to_string(a.shape(i));
  return s + (a.ndim() == 1 ? ",)" : ")");
}

// A float64 C-contiguous array of `value`; InputError when it is not numeric.
py::array_t<double, py::array::c_style> AsFloat64(const py::handle& value, const std::string& key,
                                                  const std::string& expected) {
  if (value.is_none()) ThrowInput(key, expected + ", got None");
  if (py::isinstance<py::str>(value) || py::isinstance<py::bytes>(value))
    ThrowInput(key, expected + ", got a string");
  py::array a;
  try {
    a = py::array::ensure(value);
  } catch (const py::error_already_set&) {
  }
  if (!a) ThrowInput(key, expected + ", got " + std::string(py::str(py::type::of(value).attr("__name__"))));
  const char kind = a.dtype().kind();
  if (kind != 'f' && kind != 'i' && kind != 'u')
    ThrowInput(key, expected + ", got an array of dtype " + std::string(py::str(a.dtype())));
  return py::array_t<double, py::array::c_style>::ensure(a);
}

void CheckFinite(const double* p, py::ssize_t n, const std::string& key) {
  for (py::ssize_t i = 0; i < n; ++i)
    if (!std::isfinite(p[i])) ThrowInput(key, "finite numbers, entry " + std::to_string(i) + " is " + std::to_string(p[i]));
}

}  // namespace

void ThrowInput(const std::string& key, const std::string& expected, const std::string& file, int line) {
  throw InputError(file, key, line, expected);
}

void ThrowSolver(const std::string& message) {
  PyErr_SetString(solver_error_type, message.c_str());
  throw py::error_already_set();
}

void RegisterErrors(py::module_& m) {
  input_error_type = PyErr_NewExceptionWithDoc(
      "smc_depth.InputError",
      "Bad input (a scenario, a model file, an array): a ValueError whose attributes name the\n"
      "file (None for a dict or an argument), the key (a dotted scenario key or the argument),\n"
      "the 1-based line in the file (None when not from a file) and what was expected.",
      PyExc_ValueError, nullptr);
  solver_error_type = PyErr_NewExceptionWithDoc(
      "smc_depth.SolverError",
      "A numerical failure that leaves no result (a Riccati equation without a stabilising\n"
      "solution, a steady state Ceres did not find); the message is the solver's status.",
      PyExc_RuntimeError, nullptr);
  m.add_object("InputError", py::handle(input_error_type));
  m.add_object("SolverError", py::handle(solver_error_type));
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const InputError& e) {
      SetInputError(e.what(), e.file(), e.key(), e.line(), e.expected());
    } catch (const report::OutputRefused& e) {  // an output folder that is not the tool's
      SetInputError(e.what(), "", "out", 0, e.what());
    } catch (const report::OutputIoError& e) {  // the system refused a write
      PyErr_SetString(PyExc_OSError, e.what());
    } catch (const std::invalid_argument& e) {  // a stage's own validation (e.g. sim::Simulate)
      SetInputError(e.what(), "", "", 0, e.what());
    } catch (const Cancelled&) {
      PyErr_SetNone(PyExc_KeyboardInterrupt);
    }
  });
}

Eigen::MatrixXd Matrix(const py::handle& value, const std::string& key, long rows, long cols) {
  const std::string expected = "a float64 array of shape " + Shape(rows, cols);
  const auto a = AsFloat64(value, key, expected);
  if (a.ndim() != 2 || (rows >= 0 && a.shape(0) != rows) || (cols >= 0 && a.shape(1) != cols) ||
      a.shape(0) == 0 || a.shape(1) == 0)
    ThrowInput(key, expected + ", got shape " + ShapeOf(a));
  CheckFinite(a.data(), a.size(), key);
  Eigen::MatrixXd out(a.shape(0), a.shape(1));
  for (py::ssize_t r = 0; r < a.shape(0); ++r)
    for (py::ssize_t c = 0; c < a.shape(1); ++c) out(r, c) = a.at(r, c);
  return out;
}

Eigen::VectorXd Vector(const py::handle& value, const std::string& key, long size) {
  const std::string expected = size < 0 ? "a non-empty float64 vector"
                                        : "a float64 vector of shape " + Shape(size, 0);
  const auto a = AsFloat64(value, key, expected);
  const bool scalar_ok = a.ndim() == 0 && size == 1;
  if (!scalar_ok && (a.ndim() != 1 || a.shape(0) == 0 || (size >= 0 && a.shape(0) != size)))
    ThrowInput(key, expected + ", got shape " + ShapeOf(a));
  CheckFinite(a.data(), a.size(), key);
  return Eigen::Map<const Eigen::VectorXd>(a.data(), a.size());
}

double Finite(const py::handle& value, const std::string& key) {
  const std::string expected = "a finite real number, got ";
  const std::string type = py::str(py::type::of(value).attr("__name__"));
  if (value.is_none() || py::isinstance<py::str>(value) || !PyNumber_Check(value.ptr()) ||
      PyComplex_Check(value.ptr()) || (py::isinstance<py::array>(value) && py::array(py::reinterpret_borrow<py::object>(value)).ndim() != 0))
    ThrowInput(key, expected + "a " + type);
  const double v = PyFloat_AsDouble(value.ptr());
  if (v == -1.0 && PyErr_Occurred()) {
    PyErr_Clear();
    ThrowInput(key, expected + "a " + type);
  }
  if (!std::isfinite(v)) ThrowInput(key, expected + std::to_string(v));
  return v;
}

py::array_t<double> ToArray(const Eigen::MatrixXd& m) {
  py::array_t<double> a({m.rows(), m.cols()});
  auto r = a.mutable_unchecked<2>();
  for (Eigen::Index i = 0; i < m.rows(); ++i)
    for (Eigen::Index j = 0; j < m.cols(); ++j) r(i, j) = m(i, j);
  return a;
}

py::array_t<double> ToArray(const Eigen::VectorXd& v) {
  py::array_t<double> a(v.size());
  std::copy(v.data(), v.data() + v.size(), a.mutable_data());
  return a;
}

py::array_t<double> ToArray(std::vector<double>&& v) {
  auto* owned = new std::vector<double>(std::move(v));
  py::capsule free(owned, [](void* p) { delete static_cast<std::vector<double>*>(p); });
  return py::array_t<double>(static_cast<py::ssize_t>(owned->size()), owned->data(), free);
}

py::array_t<std::complex<double>> ToArray(const std::vector<std::complex<double>>& v) {
  py::array_t<std::complex<double>> a(static_cast<py::ssize_t>(v.size()));
  std::copy(v.begin(), v.end(), a.mutable_data());
  return a;
}

std::string Brief(const Eigen::MatrixXd& m, int digits) {
  std::ostringstream out;
  out.precision(digits);
  out << "[";
  for (Eigen::Index i = 0; i < m.rows(); ++i) {
    out << (i ? ", [" : "[");
    for (Eigen::Index j = 0; j < m.cols(); ++j) out << (j ? ", " : "") << m(i, j);
    out << "]";
  }
  out << "]";
  return out.str();
}

std::string BriefVector(const Eigen::VectorXd& v, int digits) {
  const std::string m = Brief(Eigen::MatrixXd(v.transpose()), digits);
  return m.substr(1, m.size() - 2);
}

}  // namespace smc::py_binding
