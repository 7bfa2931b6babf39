#include "pipeline/ensemble/member_plant.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

#include "models/model_loader.h"
#include "tests/support/model_fixture.h"

namespace smc::ensemble {
namespace {

using test_support::Model6kt;

TEST(MemberPlant, ZeroSpreadIsTheNominalPlant) {
  const SuboffModel m = Model6kt();
  const MemberPlant p = DrawMemberPlant(m, 0.05, 0.001, SpreadSpec{}, 5, 3);
  EXPECT_EQ(p.model.A, m.A);
  EXPECT_EQ(p.model.B, m.B);
  EXPECT_EQ(p.F_d_ft_s2, 0.05);
  EXPECT_EQ(p.M_d_rad_s2, 0.001);
}

TEST(MemberPlant, FactorsAreOnePlusSpreadTimesTheStandardDraw) {
  const SuboffModel m = Model6kt();
  SpreadSpec s = SpreadSpec::Blanket(SpreadDistribution::kNormal, 0.1);
  s.trim = 0.2;
  const MemberFactors x = StandardDraws(s.distribution, 11, 42);
  const MemberPlant p = DrawMemberPlant(m, 0.05, 0.001, s, 11, 42);
  for (int r = 0; r < 2; ++r) {
    for (int c = 0; c < 4; ++c) EXPECT_DOUBLE_EQ(p.model.A(r, c), m.A(r, c) * (1 + 0.1 * x.A(r, c)));
    for (int c = 0; c < 2; ++c) EXPECT_DOUBLE_EQ(p.model.B(r, c), m.B(r, c) * (1 + 0.1 * x.B(r, c)));
  }
  EXPECT_DOUBLE_EQ(p.M_d_rad_s2, 0.001 * (1 + 0.2 * x.trim));
  // Kinematic rows theta', z' (Eq. 171-172) never change.
  EXPECT_EQ(p.model.A.row(2), m.A.row(2));
  EXPECT_EQ(p.model.A.row(3), m.A.row(3));
  EXPECT_EQ(p.model.B.row(2), m.B.row(2));
}

TEST(MemberPlant, WiderSpreadScalesTheSameDeviation) {
  const SuboffModel m = Model6kt();
  const auto p10 = DrawMemberPlant(m, 0, 0, SpreadSpec::Blanket(SpreadDistribution::kUniform, 0.1), 1, 7);
  const auto p20 = DrawMemberPlant(m, 0, 0, SpreadSpec::Blanket(SpreadDistribution::kUniform, 0.2), 1, 7);
  EXPECT_NEAR(p20.factors.A(1, 1) - 1, 2 * (p10.factors.A(1, 1) - 1), 1e-15);
}

TEST(MemberPlant, DrawsStayInsideTheirSupport) {
  double max_normal = 0, max_uniform = 0;
  for (std::uint64_t i = 0; i < 2000; ++i) {
    const MemberFactors n = StandardDraws(SpreadDistribution::kNormal, 2, i);
    const MemberFactors u = StandardDraws(SpreadDistribution::kUniform, 2, i);
    max_normal = std::max({max_normal, n.A.cwiseAbs().maxCoeff(), n.B.cwiseAbs().maxCoeff()});
    max_uniform = std::max({max_uniform, u.A.cwiseAbs().maxCoeff(), u.B.cwiseAbs().maxCoeff()});
  }
  EXPECT_LE(max_normal, 3.0);
  EXPECT_GT(max_normal, 2.5);  // 24000 draws reach past 2.5 sd almost surely
  EXPECT_LT(max_uniform, 1.0);
  EXPECT_GT(max_uniform, 0.99);
}

TEST(MemberPlant, BadSpreadsAreNamed) {
  SpreadSpec s;
  s.A(1, 2) = -0.1;
  EXPECT_NE(ValidateSpread(s).find("A[1][2]"), std::string::npos);
  EXPECT_NE(ValidateSpread(s).find("negative"), std::string::npos);
  s.A(1, 2) = 0.35;
  EXPECT_NE(ValidateSpread(s).find("wider"), std::string::npos);
  s.distribution = SpreadDistribution::kUniform;
  EXPECT_EQ(ValidateSpread(s), "");
  s.trim = std::numeric_limits<double>::quiet_NaN();
  EXPECT_NE(ValidateSpread(s).find("trim"), std::string::npos);
  EXPECT_THROW(DrawMemberPlant(Model6kt(), 0, 0, s, 1, 1), std::invalid_argument);
}

}  // namespace
}  // namespace smc::ensemble
