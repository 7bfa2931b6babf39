#pragma once
// One printed case of Tables 15-17 audited (surface_audit.h): every printed cell of K^T and
// every printed sliding-surface eigenvalue against what the printed surface gives, with each
// finding a field. audit_report.h words them.
//   - a K^T cell agrees (tolerance or rounding), agrees only through the printed Ks of
//     Eq. 217, or is a misprint (GainCellVerdict);
//   - a printed eigenvalue is misprinted when its error exceeds both the tolerance and its
//     rounding bound;
//   - a printed optimum with an unstable eigenvalue breaks its own constraint.
// The case's flag: a misprint of any kind, else "ok with the printed Ks" when a cell needed
// them, else ok.
#include <complex>
#include <string>
#include <vector>

#include "pipeline/compare/reference.h"
#include "pipeline/design/surface_audit.h"

namespace smc::design {

using PrintedCells = std::vector<std::vector<compare::Printed>>;

struct GainCellFinding {
  int row = 0, col = 0;            // state, control (0 bow, 1 stern)
  compare::Printed printed;
  double reproduced = 0.0;         // from the decoded B
  double via_printed_Ks = 0.0;     // K = Ks S^T A with the printed Ks (Eq. 217)
  GainCellCheck check;
};

struct EigenvalueFinding {
  std::complex<double> printed, reproduced;
  double error = 0.0;
};

enum class CaseFlag { kOk, kOkWithPrintedKs, kMisprint };

struct CaseAudit {
  SurfaceAudit audit;                                 // !audit.ok: nothing else is filled
  std::vector<GainCellFinding> misprinted_cells;      // verdict kMisprint
  std::vector<GainCellFinding> through_printed_Ks;    // verdict kAgreesThroughPrintedKs
  std::vector<EigenvalueFinding> misprinted_eigenvalues;
  std::vector<std::complex<double>> unstable_printed; // printed eigenvalues with Re > 0
  double worst_K_percent = 0.0;                       // over the cells printed non-zero
  double worst_eigenvalue_error = 0.0;
  int cells_compared = 0, cells_exceeding = 0;        // K cells and eigenvalues
  std::vector<std::complex<double>> eigenvalues_printed;
  PrintedCells K_printed;
  int Problems() const {
    return static_cast<int>(misprinted_cells.size() + misprinted_eigenvalues.size() +
                            unstable_printed.size());
  }
  CaseFlag Flag() const;
};

// The printed surface S2 (`lower`, (n - m) x m), K^T and eigenvalues of one case under the
// design model (A, B) and the printed Ks.
CaseAudit AuditCase(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                    const Eigen::MatrixXd& Ks_printed, const PrintedCells& lower,
                    const PrintedCells& K_printed,
                    const std::vector<std::complex<double>>& eigenvalues_printed,
                    double K_tolerance_percent, double eigenvalue_tolerance);

}  // namespace smc::design
