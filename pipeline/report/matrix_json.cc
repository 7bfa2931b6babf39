// JSON forms of matrices and eigenvalues, and complex numbers as text (matrix_json.h).
#include "pipeline/report/matrix_json.h"

#include <cmath>

#include "pipeline/compare/cells.h"

namespace smc::report {

using compare::FormatNumber;

nlohmann::json Rows(const Eigen::MatrixXd& m) {
  nlohmann::json out = nlohmann::json::array();
  for (int r = 0; r < m.rows(); ++r) {
    nlohmann::json row = nlohmann::json::array();
    for (int c = 0; c < m.cols(); ++c) row.push_back(m(r, c));
    out.push_back(row);
  }
  return out;
}

nlohmann::json Eigen(const std::vector<std::complex<double>>& ev) {
  nlohmann::json out = nlohmann::json::array();
  for (const auto& e : ev) out.push_back({e.real(), e.imag()});
  return out;
}

std::string FormatComplex(const std::complex<double>& z, int decimals) {
  std::string s = FormatNumber(z.real(), decimals);
  if (std::abs(z.imag()) < 0.5 * std::pow(10.0, -decimals)) return s;
  return s + (z.imag() < 0 ? "-" : "+") + FormatNumber(std::abs(z.imag()), decimals) + "i";
}

}  // namespace smc::report
