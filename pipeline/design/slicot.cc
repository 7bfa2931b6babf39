#include "pipeline/design/slicot.h"

#include <cstddef>
#include <limits>

extern "C" {
// gfortran convention: every argument by pointer, one hidden size_t length per
// CHARACTER argument appended at the end; arrays column-major (Eigen's default).
void sb02md_(const char* dico, const char* hinv, const char* uplo, const char* scal,
             const char* sort, const int* n, double* a, const int* lda, double* g,
             const int* ldg, double* q, const int* ldq, double* rcond, double* wr, double* wi,
             double* s, const int* lds, double* u, const int* ldu, int* iwork, double* dwork,
             const int* ldwork, int* bwork, int* info, std::size_t, std::size_t, std::size_t,
             std::size_t, std::size_t);
void sb01bd_(const char* dico, const int* n, const int* m, const int* np, const double* alpha,
             double* a, const int* lda, double* b, const int* ldb, double* wr, double* wi,
             int* nfp, int* nap, int* nup, double* f, const int* ldf, double* z, const int* ldz,
             const double* tol, double* dwork, const int* ldwork, int* iwarn, int* info,
             std::size_t);
}

namespace smc::design {
namespace {

std::string Sb02mdMessage(int info) {
  switch (info) {
    case 0: return "converged";
    case 1: return "SB02MD INFO=1: the matrix A is singular (discrete case)";
    case 2: return "SB02MD INFO=2: the Hamiltonian matrix could not be reduced to Schur form";
    case 3: return "SB02MD INFO=3: the Schur form could not be reordered";
    case 4: return "SB02MD INFO=4: the Hamiltonian has fewer than N stable eigenvalues";
    case 5: return "SB02MD INFO=5: the system for the solution is singular to working precision";
    default: return "SB02MD INFO=" + std::to_string(info) + ": argument error";
  }
}

std::string Sb01bdMessage(int info) {
  switch (info) {
    case 0: return "assigned";
    case 1: return "SB01BD INFO=1: the reduction of A to Schur form failed";
    case 2: return "SB01BD INFO=2: a failure in reordering the Schur form";
    case 3: return "SB01BD INFO=3: the number of eigenvalues to assign is not matched";
    case 4: return "SB01BD INFO=4: an eigenvalue could not be assigned (uncontrollable pair)";
    default: return "SB01BD INFO=" + std::to_string(info) + ": argument error";
  }
}

}  // namespace

CareSolution SolveCare(const Eigen::MatrixXd& A, const Eigen::MatrixXd& G,
                       const Eigen::MatrixXd& Q) {
  const int n = static_cast<int>(A.rows());
  CareSolution out;
  Eigen::MatrixXd a = A, g = G, q = Q;
  Eigen::MatrixXd s(2 * n, 2 * n), u(2 * n, 2 * n);
  std::vector<double> wr(2 * n), wi(2 * n);
  std::vector<int> iwork(2 * n), bwork(2 * n);
  const int ldwork = std::max(3, 6 * n) * 4;
  std::vector<double> dwork(ldwork);
  const int lds = 2 * n;
  int info = 0;
  double rcond = 0.0;
  sb02md_("C", "D", "U", "N", "S", &n, a.data(), &n, g.data(), &n, q.data(), &n, &rcond,
          wr.data(), wi.data(), s.data(), &lds, u.data(), &lds, iwork.data(), dwork.data(),
          &ldwork, bwork.data(), &info, 1, 1, 1, 1, 1);
  out.info = info;
  out.message = Sb02mdMessage(info);
  out.rcond = rcond;
  if (info != 0) return out;
  out.X = 0.5 * (q + q.transpose());
  const Eigen::MatrixXd residual = A.transpose() * out.X + out.X * A - out.X * G * out.X + Q;
  const double scale = (A.transpose() * out.X).norm() + (out.X * A).norm() +
                       (out.X * G * out.X).norm() + Q.norm();
  out.relative_residual = residual.norm() / std::max(scale, 1e-300);
  out.ok = true;
  return out;
}

PlacementSolution PlacePoles(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                             const std::vector<std::complex<double>>& poles) {
  const int n = static_cast<int>(A.rows());
  const int m = static_cast<int>(B.cols());
  PlacementSolution out;
  if (static_cast<int>(poles.size()) != n) {
    out.info = 3;
    out.message = "pole placement needs " + std::to_string(n) + " poles, got " +
                  std::to_string(poles.size());
    return out;
  }
  Eigen::MatrixXd a = A, b = B, f(m, n), z(n, n);
  std::vector<double> wr(n), wi(n);
  for (int i = 0; i < n; ++i) {
    wr[i] = poles[i].real();
    wi[i] = poles[i].imag();
  }
  const double alpha = -std::numeric_limits<double>::max();  // reassign every eigenvalue
  const double tol = 0.0;
  const int ldwork = std::max({1, 5 * m, 5 * n, 2 * n + 4 * m}) * 4;
  std::vector<double> dwork(ldwork);
  int nfp = 0, nap = 0, nup = 0, iwarn = 0, info = 0;
  const int ldf = m;
  sb01bd_("C", &n, &m, &n, &alpha, a.data(), &n, b.data(), &n, wr.data(), wi.data(), &nfp, &nap,
          &nup, f.data(), &ldf, z.data(), &n, &tol, dwork.data(), &ldwork, &iwarn, &info, 1);
  out.info = info;
  out.iwarn = iwarn;
  out.message = Sb01bdMessage(info);
  if (info != 0) return out;
  if (nap != n) {
    out.message = "SB01BD assigned " + std::to_string(nap) + " of " + std::to_string(n) +
                  " eigenvalues (the pair is not controllable)";
    return out;
  }
  out.F = f;
  out.ok = true;
  return out;
}

}  // namespace smc::design
