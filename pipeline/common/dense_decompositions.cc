#include "pipeline/common/dense_decompositions.h"

template class Eigen::FullPivLU<Eigen::MatrixXd>;
template class Eigen::PartialPivLU<Eigen::MatrixXd>;

namespace smc::linalg {

Eigen::VectorXcd Eigenvalues(const Eigen::MatrixXd& A) {
  const Eigen::EigenSolver<Eigen::MatrixXd> es(A);
  return es.eigenvalues();
}

Eigen::MatrixXd FullRightSingularVectors(const Eigen::MatrixXd& A) {
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(A, Eigen::ComputeFullV);
  return svd.matrixV();
}

}  // namespace smc::linalg
