#include "pipeline/design/utkin.h"

#include <algorithm>
#include <cstdio>

#include "pipeline/common/dense_decompositions.h"
#include "pipeline/design/slicot.h"

namespace smc::design {
namespace {

void SortEigenvalues(std::vector<Complex>& ev) {
  for (auto& e : ev)
    if (std::abs(e.imag()) < 1e-12) e = Complex(e.real(), 0.0);
  std::sort(ev.begin(), ev.end(), [](const Complex& a, const Complex& b) {
    if (std::abs(a.real() - b.real()) > 1e-9) return a.real() < b.real();
    return a.imag() > b.imag();
  });
}

// x = T y with B = T R; returns T (orthogonal n x n).
Eigen::MatrixXd QrTransform(const Eigen::MatrixXd& B) {
  Eigen::HouseholderQR<Eigen::MatrixXd> qr(B);
  return qr.householderQ() * Eigen::MatrixXd::Identity(B.rows(), B.rows());
}

// Normalises S so that its leading m x m block is the identity.
Eigen::MatrixXd Normalise(const Eigen::MatrixXd& S) {
  const int m = static_cast<int>(S.cols());
  return S * S.topRows(m).inverse();
}

// Shared frame of both Utkin designs: optional QR transform, S2^T from `reduced`,
// then mapping back and the gains.
template <typename ReducedDesign>
SurfaceDesign UtkinDesign(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                          const Eigen::MatrixXd& Q, const UtkinOptions& options,
                          const std::string& method, ReducedDesign reduced) {
  const int n = static_cast<int>(A.rows());
  const int m = static_cast<int>(B.cols());
  const bool use_qr = options.force_qr || !IsUtkinForm(B);
  Eigen::MatrixXd T = Eigen::MatrixXd::Identity(n, n);
  if (use_qr) T = QrTransform(B);
  const Eigen::MatrixXd Ay = T.transpose() * A * T;
  const Eigen::MatrixXd Qy = T.transpose() * Q * T;

  SurfaceDesign out;
  Eigen::MatrixXd S2T;  // m x (n - m)
  std::string message;
  double residual = 0.0;
  if (!reduced(Ay, Qy, m, S2T, message, residual)) {
    out.method = method;
    out.message = message;
    out.used_qr_transform = use_qr;
    return out;
  }
  Eigen::MatrixXd Sy(n, m);
  Sy.topRows(m) = Eigen::MatrixXd::Identity(m, m);
  Sy.bottomRows(n - m) = S2T.transpose();
  out = GainsFromSurface(A, B, Normalise(T * Sy));
  out.method = method;
  out.used_qr_transform = use_qr;
  out.riccati_relative_residual = residual;
  if (out.ok) out.message = message;
  return out;
}

}  // namespace

bool IsUtkinForm(const Eigen::MatrixXd& B) {
  const int m = static_cast<int>(B.cols());
  if (B.bottomRows(B.rows() - m).cwiseAbs().maxCoeff() > 0.0) return false;
  return std::abs(B.topRows(m).determinant()) > 1e-14;
}

Eigen::MatrixXd AugmentIntegralA(const Eigen::MatrixXd& A4) {
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(5, 5);
  A.topLeftCorner(4, 4) = A4;
  A(4, 3) = 1.0;  // zI' = z
  return A;
}

Eigen::MatrixXd AugmentIntegralB(const Eigen::MatrixXd& B4) {
  Eigen::MatrixXd B = Eigen::MatrixXd::Zero(5, B4.cols());
  B.topRows(4) = B4;
  return B;
}

std::vector<Complex> SlidingEigenvalues(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                                        const Eigen::MatrixXd& S, const Eigen::MatrixXd& K) {
  const int n = static_cast<int>(A.rows());
  const int m = static_cast<int>(S.cols());
  // Orthonormal basis N of null(S^T): the last n - m right singular vectors of S^T.
  const Eigen::MatrixXd N = linalg::FullRightSingularVectors(S.transpose()).rightCols(n - m);
  const Eigen::MatrixXd reduced = N.transpose() * (A + B * K) * N;
  const Eigen::VectorXcd eigenvalues = linalg::Eigenvalues(reduced);
  std::vector<Complex> ev(eigenvalues.data(), eigenvalues.data() + (n - m));
  SortEigenvalues(ev);
  return ev;
}

SurfaceDesign GainsFromSurface(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                               const Eigen::MatrixXd& S) {
  SurfaceDesign out;
  out.method = "given_surface";
  out.S = S;
  const Eigen::MatrixXd StB = S.transpose() * B;
  Eigen::FullPivLU<Eigen::MatrixXd> lu(StB);
  if (!lu.isInvertible()) {
    out.message = "S^T B is singular: the surfaces do not see the controls";
    return out;
  }
  const Eigen::MatrixXd inv = lu.inverse();
  out.K = -inv * S.transpose() * A;
  out.Ks = -inv;
  out.invariance_residual = (S.transpose() * (A + B * out.K)).cwiseAbs().maxCoeff();
  out.eigenvalues = SlidingEigenvalues(A, B, S, out.K);
  out.ok = true;
  out.message = "gains from the surface";
  return out;
}

SurfaceDesign DesignUtkinLqr(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                             const Eigen::MatrixXd& Q, const UtkinOptions& options) {
  auto reduced = [](const Eigen::MatrixXd& Ay, const Eigen::MatrixXd& Qy, int m,
                    Eigen::MatrixXd& S2T, std::string& message, double& residual) {
    const int r = static_cast<int>(Ay.rows()) - m;
    const Eigen::MatrixXd Q11 = Qy.topLeftCorner(m, m);
    const Eigen::MatrixXd Q12 = Qy.topRightCorner(m, r);
    const Eigen::MatrixXd Q21 = Qy.bottomLeftCorner(r, m);
    const Eigen::MatrixXd Q22 = Qy.bottomRightCorner(r, r);
    const Eigen::MatrixXd A21 = Ay.bottomLeftCorner(r, m);
    const Eigen::MatrixXd A22 = Ay.bottomRightCorner(r, r);
    const Eigen::MatrixXd Q11inv = Q11.inverse();
    const Eigen::MatrixXd Ahat = A22 - A21 * Q11inv * Q12;             // Eq. 141
    Eigen::MatrixXd Qhat = Q22 - Q21 * Q11inv * Q12;                   // Eq. 141
    Qhat = 0.5 * (Qhat + Qhat.transpose());
    Eigen::MatrixXd G = A21 * Q11inv * A21.transpose();                // Eq. 144
    G = 0.5 * (G + G.transpose());
    const CareSolution care = SolveCare(Ahat, G, Qhat);
    message = care.message;
    if (!care.ok) return false;
    residual = care.relative_residual;
    S2T = Q11inv * (Q12 + A21.transpose() * care.X);                   // Eq. 146
    char buf[96];
    std::snprintf(buf, sizeof buf, "Riccati solved (SB02MD), relative residual %.1e", residual);
    message = buf;
    return true;
  };
  if (Q.rows() != A.rows() || Q.cols() != A.cols()) {
    SurfaceDesign bad;
    bad.message = "Q must be " + std::to_string(A.rows()) + "x" + std::to_string(A.rows());
    return bad;
  }
  return UtkinDesign(A, B, Q, options, "utkin_lqr", reduced);
}

SurfaceDesign DesignUtkinPlacement(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                                   const std::vector<Complex>& poles,
                                   const UtkinOptions& options) {
  auto reduced = [&poles](const Eigen::MatrixXd& Ay, const Eigen::MatrixXd&, int m,
                          Eigen::MatrixXd& S2T, std::string& message, double&) {
    const int r = static_cast<int>(Ay.rows()) - m;
    const PlacementSolution p =
        PlacePoles(Ay.bottomRightCorner(r, r), Ay.bottomLeftCorner(r, m), poles);  // Eq. 138
    message = p.message;
    if (!p.ok) return false;
    S2T = -p.F;  // A22 + A21 F = A22 - A21 S2^T
    message = "poles assigned (SB01BD)";
    return true;
  };
  const Eigen::MatrixXd Q = Eigen::MatrixXd::Identity(A.rows(), A.cols());
  return UtkinDesign(A, B, Q, options, "utkin_placement", reduced);
}

}  // namespace smc::design
