#include "pipeline/waves/fast_math.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <vector>

namespace smc::waves {
namespace {

// Distance in units in the last place between two finite doubles of the same sign.
double UlpDistance(double a, double b) {
  if (a == b) return 0.0;
  return std::abs(a - b) / std::abs(std::nextafter(b, 2.0 * b) - b);
}

std::vector<double> Uniform(double lo, double hi, int n, std::uint64_t seed) {
  std::mt19937_64 g(seed);
  std::vector<double> x(static_cast<std::size_t>(n));
  for (double& v : x) v = lo + (hi - lo) * ((g() >> 11) * 0x1.0p-53);
  return x;
}

TEST(FastMath, ExpWithinTwoUlpOfLibm) {
  // The wave decays exp(-k z) (x <= 0) and the table growth exp(k s x) (either sign).
  for (const auto& [lo, hi] : {std::pair{-700.0, 700.0}, std::pair{-1.0, 1.0}, std::pair{-50.0, 0.0}}) {
    const std::vector<double> x = Uniform(lo, hi, 200001, 7);
    std::vector<double> y(x.size());
    ExpArray(x.data(), y.data(), x.size());
    double worst = 0.0;
    for (std::size_t i = 0; i < x.size(); ++i) worst = std::max(worst, UlpDistance(y[i], std::exp(x[i])));
    EXPECT_LE(worst, 2.0) << "[" << lo << ", " << hi << "]";
  }
}

TEST(FastMath, ExpOutsideItsRangeIsLibm) {
  const double inf = std::numeric_limits<double>::infinity();
  const std::vector<double> x{-800.0, -745.0, 705.0, 710.0, -inf, inf, 0.0, -0.0};
  std::vector<double> y(x.size());
  ExpArray(x.data(), y.data(), x.size());
  for (std::size_t i = 0; i < x.size(); ++i) EXPECT_EQ(y[i], std::exp(x[i])) << x[i];
  const double nan = std::numeric_limits<double>::quiet_NaN();
  double out = 0.0;
  ExpArray(&nan, &out, 1);
  EXPECT_TRUE(std::isnan(out));
}

// sin and cos within 2 ulp where they are not small, and within 2^-53 absolute near zeros
// (where the reduced argument, not the polynomial, sets the error).
void ExpectSinCosClose(double lo, double hi, double ulps) {
  const std::vector<double> x = Uniform(lo, hi, 200001, 11);
  std::vector<double> s(x.size()), c(x.size());
  SinCosArray(x.data(), s.data(), c.data(), x.size());
  double worst_ulp = 0.0, worst_abs = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    for (const auto& [got, want] : {std::pair{s[i], std::sin(x[i])}, std::pair{c[i], std::cos(x[i])}}) {
      worst_abs = std::max(worst_abs, std::abs(got - want));
      if (std::abs(want) > 0.25) worst_ulp = std::max(worst_ulp, UlpDistance(got, want));
    }
  }
  EXPECT_LE(worst_ulp, ulps) << "[" << lo << ", " << hi << "]";
  EXPECT_LE(worst_abs, 0x1.0p-53 * ulps) << "[" << lo << ", " << hi << "]";
}

TEST(FastMath, SinCosWithinTwoUlpOfLibm) {
  ExpectSinCosClose(-4.0, 4.0, 2.0);
  ExpectSinCosClose(-2000.0, 2000.0, 2.0);  // omega t + phi of a 400-1000 s run
}

TEST(FastMath, SinCosAtLargeArgumentsStillClose) {
  // Up to the limit the three-part reduction is exact to well below an ulp of the result.
  ExpectSinCosClose(-kSinCosMaxArgument, kSinCosMaxArgument, 2.0);
}

TEST(FastMath, SinCosBeyondItsRangeIsLibm) {
  const double inf = std::numeric_limits<double>::infinity();
  const std::vector<double> x{2e6, -3.5e9, 1e300, inf, -inf};
  std::vector<double> s(x.size()), c(x.size());
  SinCosArray(x.data(), s.data(), c.data(), x.size());
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(s[i], std::sin(x[i])) << x[i];
    EXPECT_EQ(c[i], std::cos(x[i])) << x[i];
  }
  EXPECT_TRUE(std::isnan(s[3]) && std::isnan(c[4]));
}

TEST(FastMath, SinCosExactQuadrantValues) {
  const std::vector<double> x{0.0, -0.0};
  std::vector<double> s(2), c(2);
  SinCosArray(x.data(), s.data(), c.data(), 2);
  EXPECT_EQ(s[0], 0.0);
  EXPECT_EQ(c[0], 1.0);
  EXPECT_EQ(c[1], 1.0);
}

}  // namespace
}  // namespace smc::waves
