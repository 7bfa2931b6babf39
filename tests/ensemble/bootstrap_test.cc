#include "pipeline/ensemble/bootstrap.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

#include "pipeline/ensemble/member_stream.h"

namespace smc::ensemble {
namespace {

TEST(Bootstrap, PoissonInversionAtKnownQuantiles) {
  // P(X <= 0) = e^-1 = 0.3679, P(X <= 1) = 0.7358, P(X <= 2) = 0.9197, P(X <= 3) = 0.9810.
  EXPECT_EQ(PoissonOneFromUniform(1e-9), 0);
  EXPECT_EQ(PoissonOneFromUniform(0.36), 0);
  EXPECT_EQ(PoissonOneFromUniform(0.37), 1);
  EXPECT_EQ(PoissonOneFromUniform(0.73), 1);
  EXPECT_EQ(PoissonOneFromUniform(0.74), 2);
  EXPECT_EQ(PoissonOneFromUniform(0.95), 3);
  EXPECT_EQ(PoissonOneFromUniform(0.99), 4);
}

TEST(Bootstrap, WeightsArePoissonOneAndKeyedOnSeedAndMember) {
  const BootstrapWeights w = PoissonBootstrapWeights(42, 300, 1000);
  double sum = 0.0, sum2 = 0.0;
  for (std::uint8_t x : w.w) {
    sum += x;
    sum2 += double(x) * x;
  }
  const double n = double(w.w.size()), mean = sum / n, var = sum2 / n - mean * mean;
  EXPECT_NEAR(mean, 1.0, 0.01);  // 3e5 draws: sd of the mean 0.0018
  EXPECT_NEAR(var, 1.0, 0.02);
  // Member i's weights depend on (seed, i) only: not on how many members there are.
  const BootstrapWeights fewer = PoissonBootstrapWeights(42, 100, 1000);
  for (std::size_t i = 0; i < 100; ++i)
    for (std::size_t b = 0; b < 1000; ++b) ASSERT_EQ(fewer.at(i, b), w.at(i, b));
  const BootstrapWeights other = PoissonBootstrapWeights(43, 100, 1000);
  EXPECT_NE(other.w, fewer.w);
}

// A known case: 2000 normal values (mean 5, sd 2). The percentile intervals must match the
// normal theory, mean -+ 1.96 s / sqrt(n) and s -+ 1.96 s / sqrt(2 (n - 1)), to 12 % of their
// half-widths (1000 resamples: the Monte Carlo error of a 2.5 % quantile is about 6 % of it).
TEST(Bootstrap, NormalSampleMatchesNormalTheory) {
  const std::size_t n = 2000;
  MemberStream draws(7, 0, Stream::kPlant);
  std::vector<double> x(n);
  for (double& v : x) v = 5.0 + 2.0 * draws.Normal();
  const Summary s = Summarise(x);
  const BootstrapIntervals b = Bootstrap(x, PoissonBootstrapWeights(20261215, n));
  EXPECT_EQ(b.resamples, kBootstrapResamples);
  const double mean_half = kZ95 * s.sd / std::sqrt(double(n));
  const double sd_half = kZ95 * s.sd / std::sqrt(2.0 * double(n - 1));
  EXPECT_NEAR(b.mean.low, s.mean - mean_half, 0.12 * mean_half);
  EXPECT_NEAR(b.mean.high, s.mean + mean_half, 0.12 * mean_half);
  EXPECT_NEAR(b.sd.low, s.sd - sd_half, 0.12 * sd_half);
  EXPECT_NEAR(b.sd.high, s.sd + sd_half, 0.12 * sd_half);
}

TEST(Bootstrap, ConstantValuesGiveDegenerateIntervals) {
  const std::vector<double> x(50, 3.25);
  const BootstrapIntervals b = Bootstrap(x, PoissonBootstrapWeights(1, 50));
  EXPECT_EQ(b.mean.low, 3.25);
  EXPECT_EQ(b.mean.high, 3.25);
  EXPECT_EQ(b.sd.low, 0.0);
  EXPECT_EQ(b.sd.high, 0.0);
}

TEST(Bootstrap, NaNMembersAreSkippedAndTooFewGiveNoInterval) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const BootstrapIntervals none = Bootstrap({nan, nan, nan}, PoissonBootstrapWeights(1, 3));
  EXPECT_EQ(none.resamples, 0u);
  EXPECT_TRUE(std::isnan(none.mean.low) && std::isnan(none.sd.high));
  // A NaN member contributes nothing: changing its slot's value to another NaN changes nothing,
  // and the interval lies within the finite values.
  const BootstrapIntervals some =
      Bootstrap({1.0, nan, 2.0, 4.0, nan, 3.0}, PoissonBootstrapWeights(5, 6));
  EXPECT_GT(some.resamples, 900u);
  EXPECT_GE(some.mean.low, 1.0);
  EXPECT_LE(some.mean.high, 4.0);
  EXPECT_LT(some.mean.low, some.mean.high);
  EXPECT_THROW(Bootstrap({1.0, 2.0}, PoissonBootstrapWeights(5, 3)), std::invalid_argument);
}

}  // namespace
}  // namespace smc::ensemble
