#pragma once
// JSON forms of Eigen matrices (row lists) and eigenvalue lists ([re, im] pairs), and a complex
// number as the tables print it.
#include <Eigen/Dense>
#include <complex>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace smc::report {

nlohmann::json Rows(const Eigen::MatrixXd& m);

nlohmann::json Eigen(const std::vector<std::complex<double>>& ev);

std::string FormatComplex(const std::complex<double>& z, int decimals = 4);

}  // namespace smc::report
