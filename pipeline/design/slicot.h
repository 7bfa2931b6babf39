#pragma once
// Thin, checked wrappers over the two SLICOT routines the design stage needs
// (the library behind MATLAB's and python-control's care/place):
//   SB02MD  continuous algebraic Riccati equation  A^T X + X A - X G X + Q = 0
//   SB01BD  state-feedback pole assignment         eig(A + B F) = poles
// Errors are reported through a status, never as numbers.
#include <Eigen/Dense>
#include <complex>
#include <string>
#include <vector>

namespace smc::design {

struct CareSolution {
  bool ok = false;
  int info = 0;            // SB02MD INFO (0 = success)
  std::string message;     // what INFO means
  Eigen::MatrixXd X;       // stabilising solution
  double rcond = 0.0;      // SB02MD estimate of the reciprocal condition number
  double relative_residual = 0.0;  // ||residual|| / (||A^T X|| + ||X A|| + ||X G X|| + ||Q||)
};

// G and Q symmetric. Uses the Schur method with the stable eigenvalues first.
CareSolution SolveCare(const Eigen::MatrixXd& A, const Eigen::MatrixXd& G,
                       const Eigen::MatrixXd& Q);

struct PlacementSolution {
  bool ok = false;
  int info = 0;
  int iwarn = 0;
  std::string message;
  Eigen::MatrixXd F;  // m x n, eig(A + B F) = requested poles
};

// poles: complex ones in conjugate pairs. Every eigenvalue of A is reassigned.
PlacementSolution PlacePoles(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                             const std::vector<std::complex<double>>& poles);

}  // namespace smc::design
