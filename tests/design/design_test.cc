#include <gtest/gtest.h>

#include "models/model_loader.h"
#include "pipeline/common/dense_decompositions.h"
#include "pipeline/design/slicot.h"
#include "pipeline/design/utkin.h"

namespace smc::design {
namespace {

SuboffModel Model() { return LoadModel(std::string(SMC_SOURCE_ROOT) + "/models/suboff_6kt.yaml"); }

TEST(Slicot, CareScalarClosedForm) {
  // a x + x a - g x^2 + q = 0  ->  x = (a + sqrt(a^2 + g q)) / g
  Eigen::MatrixXd A(1, 1), G(1, 1), Q(1, 1);
  A << 0.3;
  G << 2.0;
  Q << 5.0;
  const CareSolution s = SolveCare(A, G, Q);
  ASSERT_TRUE(s.ok) << s.message;
  EXPECT_NEAR(s.X(0, 0), (0.3 + std::sqrt(0.09 + 10.0)) / 2.0, 1e-12);
}

TEST(Slicot, CareResidualOnReducedSuboffProblem) {
  const SuboffModel m = Model();
  const Eigen::MatrixXd A22 = m.A.bottomRightCorner(2, 2);
  const Eigen::MatrixXd A21 = m.A.bottomLeftCorner(2, 2);
  const Eigen::MatrixXd G = A21 * A21.transpose() / 100.0;
  Eigen::MatrixXd Q = Eigen::MatrixXd::Zero(2, 2);
  Q.diagonal() << 100.0, 1.0;
  const CareSolution s = SolveCare(A22, G, Q);
  ASSERT_TRUE(s.ok) << s.message;
  EXPECT_LT(s.relative_residual, 1e-9);
}

TEST(Slicot, PolePlacementAssignsRequestedPoles) {
  Eigen::MatrixXd A(2, 2), B(2, 1);
  A << 0, 1, 0, 0;
  B << 0, 1;
  const PlacementSolution p = PlacePoles(A, B, {{-1.0, 0.5}, {-1.0, -0.5}});
  ASSERT_TRUE(p.ok) << p.message;
  const Eigen::VectorXcd ev = linalg::Eigenvalues(A + B * p.F);
  for (int i = 0; i < 2; ++i) {
    EXPECT_NEAR(ev(i).real(), -1.0, 1e-9);
    EXPECT_NEAR(std::abs(ev(i).imag()), 0.5, 1e-9);
  }
}

TEST(Slicot, UncontrollablePairIsAStatusNotANumber) {
  Eigen::MatrixXd A(2, 2), B(2, 1);
  A << -1, 0, 0, -2;
  B << 1, 0;
  const PlacementSolution p = PlacePoles(A, B, {{-3.0, 0.0}, {-4.0, 0.0}});
  EXPECT_FALSE(p.ok);
  EXPECT_FALSE(p.message.empty());
}

TEST(Utkin, GainsSatisfyInvarianceAndZeroEigenvalues) {
  const SuboffModel m = Model();
  const SurfaceDesign d = DesignUtkinLqr(m.A, m.B, Eigen::Vector4d(100, 100, 100, 1).asDiagonal());
  ASSERT_TRUE(d.ok) << d.message;
  EXPECT_LT(d.invariance_residual, 1e-10);
  const Eigen::VectorXcd ev = linalg::Eigenvalues(m.A + m.B * d.K);
  int zeros = 0;
  for (int i = 0; i < 4; ++i) zeros += std::abs(ev(i)) < 1e-8;
  EXPECT_EQ(zeros, 2);
}

TEST(Utkin, QrPathEqualsDirectPathWhenNoneIsNeeded) {
  const SuboffModel m = Model();
  const Eigen::MatrixXd Q = Eigen::Vector4d(100, 100, 100, 1).asDiagonal();
  const SurfaceDesign direct = DesignUtkinLqr(m.A, m.B, Q);
  const SurfaceDesign via_qr = DesignUtkinLqr(m.A, m.B, Q, UtkinOptions{.force_qr = true});
  ASSERT_TRUE(direct.ok && via_qr.ok);
  EXPECT_FALSE(direct.used_qr_transform);
  EXPECT_TRUE(via_qr.used_qr_transform);
  EXPECT_LT((direct.S - via_qr.S).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_LT((direct.K - via_qr.K).cwiseAbs().maxCoeff(), 1e-7);
}

TEST(Utkin, PrintedMimoSurfaceAndEigenvaluesEq216) {
  const SuboffModel m = Model();
  const SurfaceDesign d = DesignUtkinLqr(m.A, m.B, Eigen::Vector4d(100, 100, 100, 1).asDiagonal());
  ASSERT_TRUE(d.ok);
  EXPECT_NEAR(d.S(2, 0), -0.0985, 5e-5);
  EXPECT_NEAR(d.S(2, 1), 1.7281, 5e-5);
  EXPECT_NEAR(d.S(3, 0), 0.0170, 5e-5);
  EXPECT_NEAR(d.S(3, 1), -0.0985, 5e-5);
  ASSERT_EQ(d.eigenvalues.size(), 2u);
  EXPECT_NEAR(d.eigenvalues[0].real(), -0.8725, 5e-4);
  EXPECT_NEAR(d.eigenvalues[0].imag(), 0.5063, 5e-4);
}

TEST(Utkin, PlacementReproducesTheLqrSurfaceFromItsEigenvalues) {
  const SuboffModel m = Model();
  const SurfaceDesign lqr = DesignUtkinLqr(m.A, m.B, Eigen::Vector4d(100, 100, 100, 1).asDiagonal());
  ASSERT_TRUE(lqr.ok);
  const SurfaceDesign placed = DesignUtkinPlacement(m.A, m.B, lqr.eigenvalues);
  ASSERT_TRUE(placed.ok) << placed.message;
  for (size_t i = 0; i < 2; ++i) EXPECT_NEAR(std::abs(placed.eigenvalues[i] - lqr.eigenvalues[i]), 0.0, 1e-8);
}

TEST(Utkin, SternOnlyNeedsQrAndNormalisesW) {
  const SuboffModel m = Model();
  const SurfaceDesign d =
      DesignUtkinLqr(m.A, m.B.col(kStern), Eigen::Vector4d(100, 100, 100, 1).asDiagonal());
  ASSERT_TRUE(d.ok) << d.message;
  EXPECT_TRUE(d.used_qr_transform);
  EXPECT_DOUBLE_EQ(d.S(0, 0), 1.0);
  EXPECT_LT(d.invariance_residual, 1e-10);
  EXPECT_EQ(d.eigenvalues.size(), 3u);
}

}  // namespace
}  // namespace smc::design
