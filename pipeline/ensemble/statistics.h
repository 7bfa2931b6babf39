#pragma once
// Aggregates of an ensemble with their uncertainty. Deterministic: no resampling, so
// every interval is a closed form of the member values (and the same on any split).
//
//   Summary      n, mean, sample sd (n - 1), the mean's 95 % interval mean -+ 1.96 sd / sqrt(n)
//   Quantile     type-7 estimate (linear between order statistics, R's default) with the
//                exact distribution-free 95 % interval [x_(l), x_(u)]: the order statistics
//                whose ranks l < u are the narrowest pair around n p with
//                P(l <= Binomial(n, p) < u) >= 0.95 (Hahn & Meeker 1991, section 5.2)
//   Wilson       95 % score interval of a proportion k / n (Wilson 1927):
//                (p + z^2/2n -+ z sqrt(p(1-p)/n + z^2/4n^2)) / (1 + z^2/n), z = 1.959964
//   Running      the mean and its interval after the first 1, 2, ..., n members
#include <cstddef>
#include <vector>

namespace smc::ensemble {

constexpr double kZ95 = 1.959963984540054;

struct Interval {
  double low = 0.0, high = 0.0;
};

struct Summary {
  std::size_t n = 0;            // values counted (NaN values are skipped, never averaged)
  double mean = 0.0, sd = 0.0;  // NaN when n == 0 (sd NaN when n < 2)
  Interval mean_ci;             // NaN when n < 2
  double min = 0.0, max = 0.0;
};
Summary Summarise(const std::vector<double>& values);

struct QuantileEstimate {
  double p = 0.5;
  double value = 0.0;
  Interval ci;           // exact order-statistic interval; +-inf when n is too small
  double coverage = 0.0;  // its actual binomial coverage (>= 0.95 when finite)
};
// values: NaN skipped. p in [0, 1].
QuantileEstimate Quantile(const std::vector<double>& values, double p);

struct Proportion {
  std::size_t k = 0, n = 0;
  double estimate = 0.0;  // k / n (NaN when n == 0)
  Interval ci;            // Wilson 95 % ([0, 1] when n == 0)
};
Proportion Wilson(std::size_t k, std::size_t n);

struct RunningPoint {
  std::size_t members = 0;
  double mean = 0.0;
  Interval ci;
};
// The running mean at member counts 1, 2, 4, ... and n (NaN values skipped but counted
// in `members`, the number of members seen).
std::vector<RunningPoint> RunningMean(const std::vector<double>& values);

// P(X <= k) for X ~ Binomial(n, p), summed in log space (stable for n up to 10^6).
double BinomialCdf(std::size_t k, std::size_t n, double p);

}  // namespace smc::ensemble
