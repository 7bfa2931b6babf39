// Audit of a printed two-control surface (surface_audit.h).
#include "pipeline/design/surface_audit.h"

#include <cmath>

namespace smc::design {
namespace {

Eigen::MatrixXd Surface(const Eigen::MatrixXd& lower, int n, int m) {
  Eigen::MatrixXd S(n, m);
  S.topRows(m) = Eigen::MatrixXd::Identity(m, m);
  S.bottomRows(n - m) = lower;
  return S;
}

// First-order rounding bounds of K^T and of the eigenvalues (central differences).
void AddRoundingBounds(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                       const Eigen::MatrixXd& low, const Eigen::MatrixXd& half,
                       SurfaceAudit& out) {
  const int n = static_cast<int>(A.rows()), m = static_cast<int>(low.cols());
  out.K_T_rounding_bound = Eigen::MatrixXd::Zero(n, m);
  out.eigenvalue_rounding_bound.assign(out.eigenvalues.size(), 0.0);
  constexpr double kStep = 1e-7;
  for (int i = 0; i < n - m; ++i)
    for (int j = 0; j < m; ++j) {
      Eigen::MatrixXd up = low, dn = low;
      up(i, j) += kStep;
      dn(i, j) -= kStep;
      const auto du = GainsFromSurface(A, B, Surface(up, n, m));
      const auto dd = GainsFromSurface(A, B, Surface(dn, n, m));
      out.K_T_rounding_bound += ((du.K - dd.K).transpose() / (2 * kStep)).cwiseAbs() * half(i, j);
      for (size_t k = 0; k < out.eigenvalues.size() && k < du.eigenvalues.size(); ++k)
        out.eigenvalue_rounding_bound[k] +=
            std::abs(du.eigenvalues[k] - dd.eigenvalues[k]) / (2 * kStep) * half(i, j);
    }
}

}  // namespace

SurfaceAudit AuditPrintedSurface(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                                 const Eigen::MatrixXd& Ks_printed,
                                 const Eigen::MatrixXd& S_lower,
                                 const Eigen::MatrixXd& S_lower_half_unit) {
  const int n = static_cast<int>(A.rows()), m = static_cast<int>(S_lower.cols());
  SurfaceAudit out;
  const SurfaceDesign d = GainsFromSurface(A, B, Surface(S_lower, n, m));
  if (!d.ok) {
    out.message = d.message;
    return out;
  }
  out.K_T = d.K.transpose();
  out.K_T_printed_Ks = (Ks_printed * Surface(S_lower, n, m).transpose() * A).transpose();
  out.eigenvalues = d.eigenvalues;
  AddRoundingBounds(A, B, S_lower, S_lower_half_unit, out);
  out.ok = true;
  return out;
}

GainCellCheck CheckGainCell(double K_reproduced, double K_via_printed_Ks, double printed,
                            double printed_half_unit, double rounding_bound,
                            double tolerance_percent) {
  GainCellCheck c;
  const double diff = std::abs(K_reproduced - printed);
  c.deviation_percent = printed != 0.0 ? 100.0 * diff / std::abs(printed) : 0.0;
  c.within_percent = printed != 0.0 && c.deviation_percent <= tolerance_percent;
  c.rounding_allowance = rounding_bound + printed_half_unit;
  const double allowed = c.rounding_allowance + 1e-12;
  c.within_rounding = diff <= allowed;
  const double alt_diff = std::abs(K_via_printed_Ks - printed);
  c.within_printed_Ks =
      (printed != 0.0 && 100.0 * alt_diff / std::abs(printed) <= tolerance_percent) ||
      alt_diff <= allowed;
  if (!c.within_percent && !c.within_rounding)
    c.verdict = c.within_printed_Ks ? GainCellVerdict::kAgreesThroughPrintedKs
                                    : GainCellVerdict::kMisprint;
  return c;
}

bool EigenvalueMisprinted(double error, double tolerance, double rounding_bound) {
  return error > tolerance && error > rounding_bound + 1e-4;
}

std::vector<std::complex<double>> UnstableEigenvalues(const std::vector<std::complex<double>>& eigenvalues) {
  std::vector<std::complex<double>> out;
  for (const auto& e : eigenvalues)
    if (e.real() > 0) out.push_back(e);
  return out;
}

}  // namespace smc::design
