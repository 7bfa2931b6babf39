#pragma once
// The dynamic-size Eigen decompositions the stages use, compiled once (dense_decompositions.cc)
// instead of in every translation unit that calls them: EigenSolver and JacobiSVD alone cost
// several seconds of compile time per translation unit at -O3 (docs/building.md). Each
// function runs the decomposition exactly as a caller constructing it inline would (same
// options), so the results are the same to the bit.
#include <Eigen/Dense>

// The LU factorisations (their compute functions) are instantiated in dense_decompositions.cc
// only; solve(), inverse() and determinant() stay inline where they are called. PartialPivLU
// is what MatrixXd::inverse() and determinant() use.
extern template class Eigen::FullPivLU<Eigen::MatrixXd>;
extern template class Eigen::PartialPivLU<Eigen::MatrixXd>;

namespace smc::linalg {

// The eigenvalues of a square matrix, as Eigen::EigenSolver<MatrixXd>(A).eigenvalues()
// (eigenvectors computed too, as that constructor does: the Schur form is the same).
Eigen::VectorXcd Eigenvalues(const Eigen::MatrixXd& A);

// V of the full singular value decomposition A = U S V^T (n x n for A m x n), as
// Eigen::JacobiSVD<MatrixXd>(A, Eigen::ComputeFullV).matrixV().
Eigen::MatrixXd FullRightSingularVectors(const Eigen::MatrixXd& A);

}  // namespace smc::linalg
