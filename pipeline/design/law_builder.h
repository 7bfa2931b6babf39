#pragma once
// Builds a ControlLaw from a declarative law specification: a printed law (S^T,
// optionally K, from the thesis) or a design from Q (Utkin LQR) or poles (Utkin
// placement); for state feedback, LQR on the same Q (Chapter IV, rebuilt).
#include <complex>
#include <string>
#include <vector>

#include "models/suboff_model.h"
#include "pipeline/control/control_law.h"
#include "pipeline/design/utkin.h"

namespace smc::design {

// Where a law comes from: printed S^T (and K), Utkin's method with an LQR surface
// (Eq. 139-146) or with placed poles (Eq. 137-138), or LQR state feedback.
enum class LawSource { kPrinted, kUtkinLqr, kUtkinPlacement, kLqr };
std::string ToString(LawSource source);  // printed | utkin_lqr | utkin_placement | lqr

struct LawSpec {
  LawSource source = LawSource::kPrinted;
  Eigen::MatrixXd S_T;         // printed: m x n (one row per surface)
  Eigen::MatrixXd K;           // printed, optional (0 x 0 when absent): m x n
  std::vector<double> Q_diag;  // utkin_lqr / lqr: n weights
  std::vector<double> R_diag;  // lqr: m weights
  std::vector<Complex> poles;  // utkin_placement: n - m poles
};

struct LawRequest {
  std::vector<int> planes;     // kBow / kStern per control
  bool integral = false;       // append zI (Eq. 194, 230)
  LawSpec spec;
  std::vector<double> phi;     // per control
  std::vector<double> eta;     // per control (may be replaced later, e.g. eta/eta_crit)
  double delta_max_rad = 0.4;
  LawFamily family = LawFamily::kSlidingMode;
};

struct BuiltLaw {
  bool ok = false;
  std::string message;
  ControlLaw law;
  SurfaceDesign design;  // S, K, Ks, eigenvalues as designed (or from the printed S)
};

// The model's A and the B columns of the chosen planes, augmented with zI if asked.
Eigen::MatrixXd DesignA(const SuboffModel& model, bool integral);
Eigen::MatrixXd DesignB(const SuboffModel& model, const std::vector<int>& planes, bool integral);

BuiltLaw BuildLaw(const SuboffModel& model, const LawRequest& request);

// LQR state feedback (Chapter IV, rebuilt): u = K x with K = -R^-1 B^T X, X the stabilising
// solution of A^T X + X A - X B R^-1 B^T X + Q = 0 (SLICOT SB02MD); `eigenvalues` are those of
// A + B K, S and Ks are empty. Q is n x n, R m x m, both symmetric positive definite.
SurfaceDesign DesignLqr(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                        const Eigen::MatrixXd& Q, const Eigen::MatrixXd& R);

}  // namespace smc::design
