// One printed case of Tables 15-17 audited (case_audit.h).
#include "pipeline/design/case_audit.h"

#include <algorithm>

namespace smc::design {
namespace {

// The printed lower rows S2 of a surface and half a unit of each printed entry.
SurfaceAudit AuditLower(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                        const Eigen::MatrixXd& Ks_printed, const PrintedCells& lower) {
  const int m = 2, n = static_cast<int>(A.rows());
  Eigen::MatrixXd low(n - m, m), half(n - m, m);
  for (int i = 0; i < n - m; ++i)
    for (int j = 0; j < m; ++j) {
      low(i, j) = lower[i][j].value;
      half(i, j) = lower[i][j].HalfUnit();
    }
  return AuditPrintedSurface(A, B, Ks_printed, low, half);
}

void CheckKCells(double tolerance_percent, CaseAudit& f) {
  const SurfaceAudit& a = f.audit;
  for (size_t r = 0; r < f.K_printed.size(); ++r)
    for (size_t c = 0; c < f.K_printed[r].size(); ++c) {
      GainCellFinding k;
      k.row = static_cast<int>(r);
      k.col = static_cast<int>(c);
      k.printed = f.K_printed[r][c];
      k.reproduced = a.K_T(k.row, k.col);
      k.via_printed_Ks = a.K_T_printed_Ks(k.row, k.col);
      k.check = CheckGainCell(k.reproduced, k.via_printed_Ks, k.printed.value, k.printed.HalfUnit(),
                              a.K_T_rounding_bound(k.row, k.col), tolerance_percent);
      if (k.printed.value != 0.0) f.worst_K_percent = std::max(f.worst_K_percent, k.check.deviation_percent);
      ++f.cells_compared;
      if (k.check.verdict == GainCellVerdict::kAgreesThroughPrintedKs) f.through_printed_Ks.push_back(k);
      if (k.check.verdict == GainCellVerdict::kMisprint) {
        ++f.cells_exceeding;
        f.misprinted_cells.push_back(k);
      }
    }
}

void CheckEigenvalues(double tolerance, CaseAudit& f) {
  const SurfaceAudit& a = f.audit;
  const auto& eig_pub = f.eigenvalues_printed;
  for (size_t k = 0; k < eig_pub.size() && k < a.eigenvalues.size(); ++k) {
    const double err = std::abs(a.eigenvalues[k] - eig_pub[k]);
    f.worst_eigenvalue_error = std::max(f.worst_eigenvalue_error, err);
    ++f.cells_compared;
    if (EigenvalueMisprinted(err, tolerance, a.eigenvalue_rounding_bound[k])) {
      ++f.cells_exceeding;
      f.misprinted_eigenvalues.push_back({eig_pub[k], a.eigenvalues[k], err});
    }
  }
  f.unstable_printed = UnstableEigenvalues(eig_pub);
}

}  // namespace

CaseFlag CaseAudit::Flag() const {
  if (Problems() > 0) return CaseFlag::kMisprint;
  return through_printed_Ks.empty() ? CaseFlag::kOk : CaseFlag::kOkWithPrintedKs;
}

CaseAudit AuditCase(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                    const Eigen::MatrixXd& Ks_printed, const PrintedCells& lower,
                    const PrintedCells& K_printed,
                    const std::vector<std::complex<double>>& eigenvalues_printed,
                    double K_tolerance_percent, double eigenvalue_tolerance) {
  CaseAudit f;
  f.audit = AuditLower(A, B, Ks_printed, lower);
  f.K_printed = K_printed;
  f.eigenvalues_printed = eigenvalues_printed;
  if (!f.audit.ok) return f;
  CheckKCells(K_tolerance_percent, f);
  CheckEigenvalues(eigenvalue_tolerance, f);
  return f;
}

}  // namespace smc::design
