#pragma once
// Sliding-surface design by Utkin's method (Eq. 130-146) and the gains that follow
// from any surface (Eq. 129):
//   K  = -(S^T B)^-1 S^T A,   Ks = -(S^T B)^-1,   S^T (A + B K) = 0.
// For B = [B1; 0] (first m states actuated), S^T = [I, S2^T] and S2 comes from
//   LQR on the reduced system x2' = A22 x2 + A21 x1 (x1 as its input), Eq. 141-146:
//     Q^ = Q22 - Q21 Q11^-1 Q12,  A^ = A22 - A21 Q11^-1 Q12
//     A^T k + k A^ - k A21 Q11^-1 A21^T k + Q^ = 0,   S2^T = Q11^-1 (Q12 + A21^T k)
//   or pole placement of eig(A22 - A21 S2^T) (Eq. 137-138).
// Otherwise (stern planes alone) B = T R by QR, the design is done in y = T^T x with
// Q_y = T^T Q T, and S = T S_y is mapped back (as SMLQR.M of the thesis's Appendix A).
// The surface is normalised so that its leading m x m block is the identity (for one
// control: the coefficient of w is 1, as Eq. 186 and 201 are printed).
#include <Eigen/Dense>
#include <complex>
#include <string>
#include <vector>

namespace smc::design {

using Complex = std::complex<double>;

struct SurfaceDesign {
  bool ok = false;
  std::string message;            // solver status in words
  std::string method;             // "utkin_lqr", "utkin_placement" or "given_surface"
  bool used_qr_transform = false;
  Eigen::MatrixXd S;              // n x m, columns are the surfaces
  Eigen::MatrixXd K;              // m x n
  Eigen::MatrixXd Ks;             // m x m
  std::vector<Complex> eigenvalues;  // the n - m sliding-surface eigenvalues
  double invariance_residual = 0.0;  // max |S^T (A + B K)|
  double riccati_relative_residual = 0.0;  // LQR only
};

struct UtkinOptions {
  bool force_qr = false;  // use the QR transform even when B is already [B1; 0]
};

// K, Ks and the sliding eigenvalues for a given surface S (n x m).
SurfaceDesign GainsFromSurface(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                               const Eigen::MatrixXd& S);

// Utkin's LQR design; Q is n x n symmetric positive definite.
SurfaceDesign DesignUtkinLqr(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                             const Eigen::MatrixXd& Q, const UtkinOptions& options = {});

// Utkin's pole-placement design; n - m poles (complex ones in conjugate pairs).
SurfaceDesign DesignUtkinPlacement(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                                   const std::vector<Complex>& poles,
                                   const UtkinOptions& options = {});

// Eigenvalues of the dynamics on S^T x = 0 under u = K x: those of A + B K restricted
// to the null space of S^T, sorted by real part, then by imaginary part descending.
std::vector<Complex> SlidingEigenvalues(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                                        const Eigen::MatrixXd& S, const Eigen::MatrixXd& K);

// True when the rows of B below the first m are zero and its top m x m block is invertible.
bool IsUtkinForm(const Eigen::MatrixXd& B);

// Augments [w, q, theta, z] with zI' = z (Eq. 194, 200): 5 x 5 A and 5 x m B.
Eigen::MatrixXd AugmentIntegralA(const Eigen::MatrixXd& A4);
Eigen::MatrixXd AugmentIntegralB(const Eigen::MatrixXd& B4);

}  // namespace smc::design
