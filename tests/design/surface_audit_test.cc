// The audit of a printed surface (surface_audit.h) on a hand-made design model with
// B = [B1; 0], where K = -B1^-1 (A_top + S2^T A_bottom) is linear in the printed rows S2:
// the first-order rounding bound is then exact and has a closed form to check against.
#include "pipeline/design/surface_audit.h"

#include <gtest/gtest.h>

#include <cmath>

#include "pipeline/common/dense_decompositions.h"

namespace smc::design {
namespace {

struct Hand {
  Eigen::MatrixXd A = Eigen::MatrixXd(4, 4), B = Eigen::MatrixXd::Zero(4, 2), S2 = Eigen::MatrixXd(2, 2);
  Hand() {
    A << -0.5, 0.2, 0.1, 0.0,  //
        0.3, -0.9, -0.4, 0.0,  //
        0.0, 1.0, 0.0, 0.0,    //
        1.0, 0.0, -6.0, 0.0;
    B.topRows(2) << 0.02, -0.01, 0.015, 0.03;
    S2 << 0.8, -0.2, 0.05, 0.4;
  }
  Eigen::MatrixXd Ks() const { return -B.topRows(2).inverse(); }
};

TEST(SurfaceAudit, GainsByBothRoutesAgreeWhenKsIsExact) {
  const Hand h;
  const SurfaceAudit a = AuditPrintedSurface(h.A, h.B, h.Ks(), h.S2, Eigen::MatrixXd::Zero(2, 2));
  ASSERT_TRUE(a.ok) << a.message;
  // K = -B1^-1 (A_top + S2^T A_bottom)
  const Eigen::MatrixXd K = h.Ks() * (h.A.topRows(2) + h.S2.transpose() * h.A.bottomRows(2));
  EXPECT_LT((a.K_T - K.transpose()).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_LT((a.K_T_printed_Ks - K.transpose()).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_EQ(a.eigenvalues.size(), 2u);
  EXPECT_EQ(a.K_T_rounding_bound.cwiseAbs().maxCoeff(), 0.0);  // nothing rounded
  for (double b : a.eigenvalue_rounding_bound) EXPECT_EQ(b, 0.0);
  // A rounded Ks moves only the second route.
  const SurfaceAudit off = AuditPrintedSurface(h.A, h.B, 1.01 * h.Ks(), h.S2, Eigen::MatrixXd::Zero(2, 2));
  EXPECT_LT((off.K_T - a.K_T).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_GT((off.K_T_printed_Ks - a.K_T).cwiseAbs().maxCoeff(), 1e-3);
}

TEST(SurfaceAudit, RoundingBoundIsTheSumOfEachEntrysEffect) {
  const Hand h;
  Eigen::MatrixXd half(2, 2);
  half << 0.005, 0.0005, 0.05, 0.005;
  const SurfaceAudit a = AuditPrintedSurface(h.A, h.B, h.Ks(), h.S2, half);
  ASSERT_TRUE(a.ok) << a.message;
  // dK(r, c) / dS2(i, j) = Ks(r, j) A_bottom(i, c): bound(K^T)(c, r) = sum |.| h_ij.
  const Eigen::MatrixXd Ks = h.Ks(), Ab = h.A.bottomRows(2);
  for (int r = 0; r < 2; ++r)
    for (int c = 0; c < 4; ++c) {
      double expected = 0.0;
      for (int i = 0; i < 2; ++i)
        for (int j = 0; j < 2; ++j) expected += std::abs(Ks(r, j) * Ab(i, c)) * half(i, j);
      EXPECT_NEAR(a.K_T_rounding_bound(c, r), expected, 1e-6 * (1.0 + expected)) << r << c;
    }
  const SurfaceAudit twice = AuditPrintedSurface(h.A, h.B, h.Ks(), h.S2, 2.0 * half);
  EXPECT_NEAR(twice.K_T_rounding_bound.sum(), 2.0 * a.K_T_rounding_bound.sum(), 1e-9);
  for (size_t k = 0; k < a.eigenvalue_rounding_bound.size(); ++k)
    EXPECT_GT(a.eigenvalue_rounding_bound[k], 0.0);
}

TEST(GainCell, WithinTheToleranceAgrees) {
  const GainCellCheck c = CheckGainCell(10.05, 99.0, 10.0, 0.005, 0.0, 1.0);
  EXPECT_NEAR(c.deviation_percent, 0.5, 1e-9);
  EXPECT_TRUE(c.within_percent);
  EXPECT_FALSE(c.within_rounding);
  EXPECT_EQ(c.verdict, GainCellVerdict::kAgrees);
}

TEST(GainCell, OutsideTheToleranceButWithinRoundingAgrees) {
  // 5 % off, but the printed S allows +-0.6 and the cell's own digit +-0.05.
  const GainCellCheck c = CheckGainCell(10.5, 99.0, 10.0, 0.05, 0.6, 1.0);
  EXPECT_FALSE(c.within_percent);
  EXPECT_TRUE(c.within_rounding);
  EXPECT_DOUBLE_EQ(c.rounding_allowance, 0.65);
  EXPECT_EQ(c.verdict, GainCellVerdict::kAgrees);
}

TEST(GainCell, OnlyThePrintedKsRouteAgrees) {
  const GainCellCheck c = CheckGainCell(10.5, 10.02, 10.0, 0.005, 0.1, 1.0);
  EXPECT_FALSE(c.within_percent);
  EXPECT_FALSE(c.within_rounding);
  EXPECT_TRUE(c.within_printed_Ks);
  EXPECT_EQ(c.verdict, GainCellVerdict::kAgreesThroughPrintedKs);
}

TEST(GainCell, NoRouteAgreesIsAMisprint) {
  const GainCellCheck c = CheckGainCell(10.5, 10.4, 10.0, 0.005, 0.1, 1.0);
  EXPECT_EQ(c.verdict, GainCellVerdict::kMisprint);
  EXPECT_NEAR(c.deviation_percent, 5.0, 1e-9);
}

TEST(GainCell, APrintedZeroIsJudgedOnRoundingAlone) {
  const GainCellCheck agree = CheckGainCell(0.004, 1.0, 0.0, 0.005, 0.0, 1.0);
  EXPECT_FALSE(agree.within_percent);
  EXPECT_EQ(agree.deviation_percent, 0.0);
  EXPECT_EQ(agree.verdict, GainCellVerdict::kAgrees);
  EXPECT_EQ(CheckGainCell(0.006, 1.0, 0.0, 0.005, 0.0, 1.0).verdict, GainCellVerdict::kMisprint);
}

TEST(GainCell, EigenvalueFlaggedOnlyBeyondToleranceAndRounding) {
  EXPECT_FALSE(EigenvalueMisprinted(0.01, 0.02, 0.0));   // within the tolerance
  EXPECT_FALSE(EigenvalueMisprinted(0.05, 0.02, 0.06));  // within its rounding bound
  EXPECT_TRUE(EigenvalueMisprinted(0.05, 0.02, 0.01));
  EXPECT_FALSE(EigenvalueMisprinted(0.05, 0.02, 0.04995));  // the bound's 1e-4 margin
}

}  // namespace
}  // namespace smc::design
