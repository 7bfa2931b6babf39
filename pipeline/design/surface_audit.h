#pragma once
// Audit of a printed two-control sliding surface (Tables 15-17): the gains and the sliding-
// surface eigenvalues recomputed from the printed S, and how far the rounding of the
// printed S lets them move.
//
// With S = [I; S2] (rows w, q the identity, S2 the printed lower rows) and the design model
// (A, B) of the stage, K = -(S^T B)^-1 S^T A and the sliding eigenvalues are those of
// A22 - A21 S2^T (GainsFromSurface, utkin.h). Since B = [B1; 0], S^T B = B1 for every
// printed surface, so the printed Ks = -B1^-1 of Eq. 217 gives K a second, independent way:
// K = Ks S^T A.
//
// Rounding bound: each printed entry of S2 may be off by half a unit of its last printed
// digit (h_ij); to first order, with central differences of step 1e-7,
//   bound(K_rc) = sum_ij |dK_rc / dS2_ij| h_ij,   bound(lambda_k) = sum_ij |dlambda_k / dS2_ij| h_ij.
#include <Eigen/Dense>
#include <complex>
#include <string>
#include <vector>

#include "pipeline/design/utkin.h"

namespace smc::design {

struct SurfaceAudit {
  bool ok = false;
  std::string message;                 // why GainsFromSurface failed, when it did
  Eigen::MatrixXd K_T;                 // n x m, from the decoded B
  Eigen::MatrixXd K_T_printed_Ks;      // n x m, (Ks_printed S^T A)^T (Eq. 217)
  std::vector<Complex> eigenvalues;    // the n - m sliding-surface eigenvalues
  Eigen::MatrixXd K_T_rounding_bound;  // n x m, first-order bound per cell
  std::vector<double> eigenvalue_rounding_bound;  // one per eigenvalue, |d lambda|
};

// S2 (n - m) x m as printed and half a unit of each of its printed entries.
SurfaceAudit AuditPrintedSurface(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                                 const Eigen::MatrixXd& Ks_printed,
                                 const Eigen::MatrixXd& S_lower,
                                 const Eigen::MatrixXd& S_lower_half_unit);

// One printed cell of K^T against the audit.
enum class GainCellVerdict {
  kAgrees,                  // within the relative tolerance or the rounding allowance
  kAgreesThroughPrintedKs,  // only K = Ks S^T A with the printed Ks agrees
  kMisprint,                // no route agrees
};

struct GainCellCheck {
  double deviation_percent = 0.0;    // 100 |K - printed| / |printed| (0 when printed is 0)
  double rounding_allowance = 0.0;   // rounding bound of the cell + half its printed unit
  bool within_percent = false;       // printed != 0 and deviation <= tolerance
  bool within_rounding = false;      // |K - printed| <= allowance (+1e-12)
  bool within_printed_Ks = false;    // the Eq. 217 route within the tolerance or the allowance
  GainCellVerdict verdict = GainCellVerdict::kAgrees;
};

GainCellCheck CheckGainCell(double K_reproduced, double K_via_printed_Ks, double printed,
                            double printed_half_unit, double rounding_bound,
                            double tolerance_percent);

// A printed eigenvalue is flagged when its error exceeds both the tolerance and its
// rounding bound (+1e-4).
bool EigenvalueMisprinted(double error, double tolerance, double rounding_bound);

// The eigenvalues with a positive real part: an unstable sliding surface, which breaks the
// optimisation's own constraint max Re(eig) < E < 0 (Eq. 221, 229, 234).
std::vector<std::complex<double>> UnstableEigenvalues(const std::vector<std::complex<double>>& eigenvalues);

}  // namespace smc::design
