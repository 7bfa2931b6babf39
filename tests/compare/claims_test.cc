// Claim verdicts and counts (claims.h) on hand-made sides.
#include "pipeline/compare/claims.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace smc::compare {
namespace {

TEST(Claims, AgreesOnlyWhenBothSidesGiveTheSameAnswer) {
  EXPECT_EQ(JudgeClaim(true, true), ClaimVerdict::kAgrees);
  EXPECT_EQ(JudgeClaim(false, false), ClaimVerdict::kAgrees);
  EXPECT_EQ(JudgeClaim(true, false), ClaimVerdict::kDiffers);
  EXPECT_EQ(JudgeClaim(false, true), ClaimVerdict::kDiffers);
  EXPECT_EQ(JudgeClaim(std::nullopt, true), ClaimVerdict::kNotChecked);
  EXPECT_EQ(JudgeClaim(false, std::nullopt), ClaimVerdict::kNotChecked);
  EXPECT_STREQ(ToString(ClaimVerdict::kAgrees), "agrees");
  EXPECT_STREQ(ToString(ClaimVerdict::kDiffers), "DIFFERS");
  EXPECT_STREQ(ToString(ClaimVerdict::kNotChecked), "not checked");
}

TEST(Claims, BelowIsUnknownForAMissingOrInfiniteNumber) {
  EXPECT_EQ(Below(1.0, 2.0), std::optional<bool>(true));
  EXPECT_EQ(Below(2.0, 1.0), std::optional<bool>(false));
  EXPECT_EQ(Below(1.0, 1.0), std::optional<bool>(false));
  EXPECT_FALSE(Below(std::nan(""), 1.0).has_value());
  EXPECT_FALSE(Below(1.0, std::numeric_limits<double>::infinity()).has_value());
}

TEST(Claims, CountKeepsSelfChecksAndMissingSidesOut) {
  const std::vector<Claim> claims = {
      {"a", "x", true, true, false, true},               // agrees; differs over realisations
      {"b", "x", true, false, true, true},               // differs; agrees over realisations
      {"c", "x", std::nullopt, true, true, true},        // not checked on either side
      {"d", "x", false, false, std::nullopt, true},      // agrees; not checked over realisations
      {"e", "x", std::nullopt, false, std::nullopt, false},  // self-check: never counted
  };
  const ClaimCount one = CountClaims(claims, false);
  EXPECT_EQ(one.agree, 2);
  EXPECT_EQ(one.total, 3);
  EXPECT_EQ(one.not_checked, 1);
  const ClaimCount ens = CountClaims(claims, true);
  EXPECT_EQ(ens.agree, 1);
  EXPECT_EQ(ens.total, 2);
  EXPECT_EQ(ens.not_checked, 2);
}

}  // namespace
}  // namespace smc::compare
