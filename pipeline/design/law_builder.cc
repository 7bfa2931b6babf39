#include "pipeline/design/law_builder.h"

#include "pipeline/common/dense_decompositions.h"
#include "pipeline/design/slicot.h"

namespace smc::design {

Eigen::MatrixXd DesignA(const SuboffModel& model, bool integral) {
  const Eigen::MatrixXd A = model.A;
  return integral ? AugmentIntegralA(A) : A;
}

Eigen::MatrixXd DesignB(const SuboffModel& model, const std::vector<int>& planes, bool integral) {
  Eigen::MatrixXd B(4, planes.size());
  for (size_t j = 0; j < planes.size(); ++j) B.col(j) = model.B.col(planes[j]);
  return integral ? AugmentIntegralB(B) : B;
}

SurfaceDesign DesignLqr(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                        const Eigen::MatrixXd& Q, const Eigen::MatrixXd& R) {
  SurfaceDesign d;
  d.method = "lqr";
  const Eigen::MatrixXd Rinv = R.inverse();
  Eigen::MatrixXd G = B * Rinv * B.transpose();
  G = 0.5 * (G + G.transpose());
  const CareSolution care = SolveCare(A, G, Q);
  d.message = care.message;
  if (!care.ok) return d;
  d.K = -Rinv * B.transpose() * care.X;
  d.riccati_relative_residual = care.relative_residual;
  const Eigen::VectorXcd eigenvalues = linalg::Eigenvalues(A + B * d.K);
  for (int i = 0; i < eigenvalues.size(); ++i) d.eigenvalues.push_back(eigenvalues(i));
  d.ok = true;
  return d;
}

std::string ToString(LawSource source) {
  switch (source) {
    case LawSource::kPrinted: return "printed";
    case LawSource::kUtkinLqr: return "utkin_lqr";
    case LawSource::kUtkinPlacement: return "utkin_placement";
    case LawSource::kLqr: return "lqr";
  }
  return "?";
}

BuiltLaw BuildLaw(const SuboffModel& model, const LawRequest& rq) {
  BuiltLaw out;
  const Eigen::MatrixXd A = DesignA(model, rq.integral);
  const Eigen::MatrixXd B = DesignB(model, rq.planes, rq.integral);
  const int n = static_cast<int>(A.rows());
  const int m = static_cast<int>(B.cols());
  const LawSpec& s = rq.spec;
  if (s.source == LawSource::kPrinted) {
    out.design = GainsFromSurface(A, B, s.S_T.transpose());
    if (out.design.ok && s.K.size() > 0) out.design.K = s.K;  // keep the printed K (Ks from S)
  } else if (s.source == LawSource::kUtkinLqr) {
    Eigen::VectorXd q = Eigen::Map<const Eigen::VectorXd>(s.Q_diag.data(), n);
    out.design = DesignUtkinLqr(A, B, q.asDiagonal());
  } else if (s.source == LawSource::kUtkinPlacement) {
    out.design = DesignUtkinPlacement(A, B, s.poles);
  } else if (s.source == LawSource::kLqr) {
    Eigen::VectorXd q = Eigen::Map<const Eigen::VectorXd>(s.Q_diag.data(), n);
    Eigen::VectorXd r = Eigen::Map<const Eigen::VectorXd>(s.R_diag.data(), m);
    out.design = DesignLqr(A, B, q.asDiagonal(), r.asDiagonal());
  } else {
    out.message = "unknown law source '" + ToString(s.source) + "'";
    return out;
  }
  if (!out.design.ok) {
    out.message = out.design.message;
    return out;
  }
  ControlLaw& law = out.law;
  law.family = rq.family;
  law.planes = rq.planes;
  law.K = out.design.K;
  law.delta_max_rad = rq.delta_max_rad;
  if (rq.family == LawFamily::kSlidingMode) {
    law.S = out.design.S;
    law.Ks = out.design.Ks;
    law.phi = Eigen::Map<const Eigen::VectorXd>(rq.phi.data(), m);
    law.eta = Eigen::Map<const Eigen::VectorXd>(rq.eta.data(), m);
  } else {
    law.S = Eigen::MatrixXd::Zero(n, m);
    law.Ks = Eigen::MatrixXd::Zero(m, m);
    law.phi = Eigen::VectorXd::Ones(m);
    law.eta = Eigen::VectorXd::Zero(m);
  }
  out.ok = true;
  out.message = out.design.message;
  return out;
}

}  // namespace smc::design
