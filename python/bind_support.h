#pragma once
// What every binding of smc_depth shares: NumPy float64 arrays in (shapes checked, a copy only
// into the stage's own Eigen types) and out (vectors moved into the array, no copy), and the
// module's errors: smc::InputError and every shape or value check raise smc_depth.InputError
// (a ValueError carrying file, key, line and expected); a numerical failure that leaves no
// result raises smc_depth.SolverError (a RuntimeError with the solver's message).
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <Eigen/Dense>
#include <complex>
#include <string>
#include <vector>

namespace smc::py_binding {

namespace py = pybind11;

// Raises smc_depth.InputError(file, key, line, expected); line 0 = unknown (None in Python).
[[noreturn]] void ThrowInput(const std::string& key, const std::string& expected,
                             const std::string& file = "", int line = 0);
// Raises smc_depth.SolverError(message).
[[noreturn]] void ThrowSolver(const std::string& message);
// Registers the exception classes on the module and the translators of the stages' errors
// (smc::InputError, std::invalid_argument from a stage's own validation, smc::Cancelled).
void RegisterErrors(py::module_& m);

// A float64 array of `rows` x `cols` (-1: any) from any array-like (lists, NumPy arrays of
// any real dtype: converted, never truncated); a wrong shape or a non-finite entry is an
// InputError naming `key` and the shape expected.
Eigen::MatrixXd Matrix(const py::handle& value, const std::string& key, long rows, long cols);
// A vector of `size` entries (-1: any length >= 1); a scalar is accepted when size is 1.
Eigen::VectorXd Vector(const py::handle& value, const std::string& key, long size);
double Finite(const py::handle& value, const std::string& key);

// Arrays out: a copy of an Eigen matrix (row-major NumPy layout), a vector moved into an
// array that owns it (no copy), complex eigenvalues.
py::array_t<double> ToArray(const Eigen::MatrixXd& m);
py::array_t<double> ToArray(const Eigen::VectorXd& v);
py::array_t<double> ToArray(std::vector<double>&& v);
py::array_t<std::complex<double>> ToArray(const std::vector<std::complex<double>>& v);

// Any vector of numbers moved into an array that owns it (integer columns of an ensemble).
template <class T>
py::array_t<T> ToArrayOf(std::vector<T>&& v) {
  auto* owned = new std::vector<T>(std::move(v));
  py::capsule free(owned, [](void* p) { delete static_cast<std::vector<T>*>(p); });
  return py::array_t<T>(static_cast<py::ssize_t>(owned->size()), owned->data(), free);
}

// "[[1, -67.56, -15.34, 0.0821]]": a short form of a matrix for __repr__.
std::string Brief(const Eigen::MatrixXd& m, int digits = 4);
std::string BriefVector(const Eigen::VectorXd& v, int digits = 4);  // "[0.1, 1]"

}  // namespace smc::py_binding
