#pragma once
// Bootstrap intervals for the mean and the sd of an ensemble metric (docs/robustness.md), beside
// the exact order-statistic intervals of the quantiles (statistics.h).
//
// Poisson bootstrap (Hanley & MacGibbon 2006; Chamandy et al. 2012): resample b gives member i
// the weight w_ib ~ Poisson(1), drawn from member i's own stream (member_stream.h,
// Stream::kBootstrap: keyed on (seed, i) only), the b-th draw, by inversion of the Poisson
// cumulative distribution on that uniform. As n grows it is the ordinary (multinomial)
// bootstrap; unlike it, a member's weights do not depend on how many members there are or how
// they were split over threads, ranks or shards, so any member's contribution can be
// recomputed alone and every design and metric sees the same resamples (paired).
// Resample b's statistics over the members with a number (NaN skipped, as in Summarise):
//   W_b = sum_i w_ib,  mean_b = sum_i w_ib x_i / W_b,
//   sd_b = sqrt(sum_i w_ib (x_i - mean_b)^2 / (W_b - 1))
// (resamples with W_b < 2 are left out). The 95 % interval is the percentile interval
// (Efron & Tibshirani 1993, ch. 13): the type-7 2.5 % and 97.5 % quantiles of the resampled
// statistic.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "pipeline/ensemble/statistics.h"

namespace smc::ensemble {

inline constexpr std::size_t kBootstrapResamples = 1000;

// w_ib for members 0 .. members-1 and resamples 0 .. resamples-1, stored [member][resample]
// (one byte each; a Poisson(1) draw above 255 has probability below 1e-500).
struct BootstrapWeights {
  std::size_t members = 0, resamples = 0;
  std::vector<std::uint8_t> w;
  std::uint8_t at(std::size_t member, std::size_t resample) const {
    return w[member * resamples + resample];
  }
};
BootstrapWeights PoissonBootstrapWeights(std::uint64_t seed, std::size_t members,
                                         std::size_t resamples = kBootstrapResamples);

// The Poisson(1) variate of a uniform u in (0, 1) by inversion: the least k with
// P(X <= k) >= u.
int PoissonOneFromUniform(double u);

struct BootstrapIntervals {
  std::size_t resamples = 0;  // resamples used (W_b >= 2); 0: no interval (all NaN)
  Interval mean, sd;          // percentile 95 %
};
// values[i]: member i's number (NaN: none); values.size() must equal weights.members.
BootstrapIntervals Bootstrap(const std::vector<double>& values, const BootstrapWeights& weights);

}  // namespace smc::ensemble
