#include "pipeline/ensemble/member_stream.h"

#include <gtest/gtest.h>

#include <cmath>

namespace smc::ensemble {
namespace {

TEST(MemberStream, SameKeySameNumbersWhateverElseRan) {
  MemberStream a(7, 12, Stream::kPlant);
  MemberStream other(7, 11, Stream::kPlant);
  for (int i = 0; i < 100; ++i) other.Normal();
  MemberStream b(7, 12, Stream::kPlant);
  for (int i = 0; i < 50; ++i) EXPECT_EQ(a.Normal(), b.Normal());
}

TEST(MemberStream, MembersAndStreamsDiffer) {
  EXPECT_NE(MemberKey(7, 1, Stream::kPlant), MemberKey(7, 2, Stream::kPlant));
  EXPECT_NE(MemberKey(7, 1, Stream::kPlant), MemberKey(7, 1, Stream::kSea));
  EXPECT_NE(MemberKey(7, 1, Stream::kPlant), MemberKey(8, 1, Stream::kPlant));
  // seed ^ member collisions of a naive key (seed 1 member 0 vs seed 0 member 1) are avoided.
  EXPECT_NE(MemberKey(1, 0, Stream::kPlant), MemberKey(0, 1, Stream::kPlant));
}

TEST(MemberStream, SplitMix64KnownValue) {
  // Reference output of Vigna's splitmix64.c for state 0 (first call): 0xE220A8397B1DCDAF.
  EXPECT_EQ(SplitMix64(0), 0xE220A8397B1DCDAFull);
}

TEST(MemberStream, UniformOpenIntervalAndMoments) {
  MemberStream r(1, 0, Stream::kPlant);
  const int n = 200000;
  double s = 0, s2 = 0, smin = 1, smax = 0;
  for (int i = 0; i < n; ++i) {
    const double u = r.Uniform01();
    s += u, s2 += u * u, smin = std::min(smin, u), smax = std::max(smax, u);
  }
  EXPECT_GT(smin, 0.0);
  EXPECT_LT(smax, 1.0);
  // mean 1/2 (sd of the mean sqrt(1/12/n) = 6.5e-4), variance 1/12.
  EXPECT_NEAR(s / n, 0.5, 5 * 6.5e-4);
  EXPECT_NEAR(s2 / n - (s / n) * (s / n), 1.0 / 12.0, 2e-3);
}

TEST(MemberStream, NormalMoments) {
  MemberStream r(3, 9, Stream::kSea);
  const int n = 200000;
  double s = 0, s2 = 0, s4 = 0;
  for (int i = 0; i < n; ++i) {
    const double x = r.Normal();
    s += x, s2 += x * x, s4 += x * x * x * x;
  }
  EXPECT_NEAR(s / n, 0.0, 5 / std::sqrt(double(n)));
  EXPECT_NEAR(s2 / n, 1.0, 5 * std::sqrt(2.0 / n));
  EXPECT_NEAR(s4 / n, 3.0, 5 * std::sqrt(96.0 / n));  // E x^4 = 3, var x^4 = 105 - 9
}

}  // namespace
}  // namespace smc::ensemble
