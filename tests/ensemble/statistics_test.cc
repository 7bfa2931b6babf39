#include "pipeline/ensemble/statistics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "tests/support/model_fixture.h"

namespace smc::ensemble {
namespace {

using test_support::kNaN;

TEST(Statistics, SummaryClosedForm) {
  const Summary s = Summarise({1, 2, kNaN, 3, 4});
  EXPECT_EQ(s.n, 4u);  // the NaN (a diverged member) is skipped, never averaged
  EXPECT_DOUBLE_EQ(s.mean, 2.5);
  EXPECT_DOUBLE_EQ(s.sd, std::sqrt(5.0 / 3.0));
  EXPECT_DOUBLE_EQ(s.mean_ci.high - s.mean, kZ95 * std::sqrt(5.0 / 3.0) / 2.0);
  EXPECT_EQ(s.min, 1);
  EXPECT_EQ(s.max, 4);
  EXPECT_TRUE(std::isnan(Summarise({}).mean));
  EXPECT_TRUE(std::isnan(Summarise({1.0}).sd));
}

TEST(Statistics, WilsonClosedForm) {
  // k = 0: [0, z^2 / (n + z^2)].
  const Proportion zero = Wilson(0, 10);
  EXPECT_DOUBLE_EQ(zero.ci.low, 0.0);
  EXPECT_NEAR(zero.ci.high, kZ95 * kZ95 / (10 + kZ95 * kZ95), 1e-15);
  // k = n/2: symmetric about 1/2 with half-width z sqrt(n/4 + z^2/4) / (n + z^2).
  const Proportion half = Wilson(50, 100);
  const double hw = kZ95 * std::sqrt(25.0 + kZ95 * kZ95 / 4) / (100 + kZ95 * kZ95);
  EXPECT_NEAR(half.ci.low, 0.5 - hw, 1e-15);
  EXPECT_NEAR(half.ci.high, 0.5 + hw, 1e-15);
  EXPECT_DOUBLE_EQ(Wilson(10, 10).ci.high, 1.0);
  EXPECT_TRUE(std::isnan(Wilson(0, 0).estimate));
}

TEST(Statistics, BinomialCdfClosedForm) {
  EXPECT_NEAR(BinomialCdf(0, 3, 0.5), 0.125, 1e-14);
  EXPECT_NEAR(BinomialCdf(1, 3, 0.5), 0.5, 1e-14);
  EXPECT_NEAR(BinomialCdf(1, 4, 0.2), 0.8 * 0.8 * 0.8 * 0.8 + 4 * 0.2 * 0.8 * 0.8 * 0.8, 1e-14);
  EXPECT_EQ(BinomialCdf(3, 3, 0.5), 1.0);
}

TEST(Statistics, QuantileType7) {
  EXPECT_DOUBLE_EQ(Quantile({5, 1, 4, 2, 3}, 0.5).value, 3.0);
  EXPECT_DOUBLE_EQ(Quantile({5, 1, 4, 2, 3}, 0.25).value, 2.0);
  EXPECT_DOUBLE_EQ(Quantile({1, 2}, 0.5).value, 1.5);
  EXPECT_DOUBLE_EQ(Quantile({1, 2, 3, 4}, 0.9).value, 3.7);
}

// The exact interval of the median of 100: order statistics whose binomial coverage is at
// least 95 %, and minimal (dropping either end falls below 95 %).
TEST(Statistics, QuantileIntervalExactCoverage) {
  std::vector<double> v;
  for (int i = 100; i >= 1; --i) v.push_back(i);  // x_(k) = k
  for (double p : {0.5, 0.05, 0.95}) {
    const QuantileEstimate q = Quantile(v, p);
    const auto l = static_cast<std::size_t>(q.ci.low), u = static_cast<std::size_t>(q.ci.high);
    auto cover = [&](std::size_t a, std::size_t b) {
      return BinomialCdf(b - 1, 100, p) - BinomialCdf(a - 1, 100, p);
    };
    EXPECT_NEAR(q.coverage, cover(l, u), 1e-12) << p;
    EXPECT_GE(cover(l, u), 0.95) << p;
    EXPECT_LT(cover(l + 1, u), 0.95) << p;
    EXPECT_LT(cover(l, u - 1), 0.95) << p;
    EXPECT_LE(q.ci.low, q.value);
    EXPECT_GE(q.ci.high, q.value);
  }
  // The textbook median interval of 100 is [x_(40), x_(61)] (coverage 0.9648); the minimal
  // one found here is one rank narrower on one side.
  const QuantileEstimate m = Quantile(v, 0.5);
  EXPECT_GE(m.ci.low, 40);
  EXPECT_LE(m.ci.high, 61);
  // Ten members cannot bound the 5 % quantile at 95 %.
  EXPECT_TRUE(std::isinf(Quantile({1, 2, 3, 4, 5, 6, 7, 8, 9, 10}, 0.05).ci.low));
}

TEST(Statistics, RunningMeanAtPowersOfTwoAndTheEnd) {
  const std::vector<RunningPoint> r = RunningMean({1, 3, 5, kNaN, 9, 11});
  ASSERT_EQ(r.size(), 4u);
  EXPECT_EQ(r[0].members, 1u);
  EXPECT_EQ(r[1].members, 2u);
  EXPECT_EQ(r[2].members, 4u);
  EXPECT_EQ(r[3].members, 6u);
  EXPECT_DOUBLE_EQ(r[1].mean, 2.0);
  EXPECT_DOUBLE_EQ(r[2].mean, 3.0);
  EXPECT_DOUBLE_EQ(r[3].mean, 29.0 / 5.0);
  const Summary s = Summarise({1, 3, 5, 9, 11});
  EXPECT_NEAR(r[3].ci.high, s.mean_ci.high, 1e-12);
  EXPECT_TRUE(std::isnan(r[0].ci.low));
}

}  // namespace
}  // namespace smc::ensemble
