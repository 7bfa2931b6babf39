#pragma once
// JSON forms of Eigen matrices (row lists) and eigenvalue lists ([re, im] pairs).
#include <Eigen/Dense>
#include <complex>
#include <nlohmann/json.hpp>
#include <vector>

namespace smc::runner {

inline nlohmann::json Rows(const Eigen::MatrixXd& m) {
  nlohmann::json out = nlohmann::json::array();
  for (int r = 0; r < m.rows(); ++r) {
    nlohmann::json row = nlohmann::json::array();
    for (int c = 0; c < m.cols(); ++c) row.push_back(m(r, c));
    out.push_back(row);
  }
  return out;
}

inline nlohmann::json Eigen(const std::vector<std::complex<double>>& ev) {
  nlohmann::json out = nlohmann::json::array();
  for (const auto& e : ev) out.push_back({e.real(), e.imag()});
  return out;
}

std::string FormatComplex(const std::complex<double>& z, int decimals = 4);

}  // namespace smc::runner
