#include "pipeline/ensemble/bootstrap.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "pipeline/common/not_a_number.h"
#include "pipeline/ensemble/member_stream.h"

namespace smc::ensemble {
namespace {

// Type-7 quantile of sorted values (n >= 1).
double SortedQuantile(const std::vector<double>& sorted, double p) {
  const double h = p * double(sorted.size() - 1);
  const std::size_t lo = static_cast<std::size_t>(std::floor(h));
  const std::size_t hi = std::min(lo + 1, sorted.size() - 1);
  return sorted[lo] + (h - double(lo)) * (sorted[hi] - sorted[lo]);
}

Interval Percentile95(std::vector<double> v) {
  if (v.empty()) return {kNaN, kNaN};
  std::sort(v.begin(), v.end());
  return {SortedQuantile(v, 0.025), SortedQuantile(v, 0.975)};
}

}  // namespace

int PoissonOneFromUniform(double u) {
  constexpr double kExpMinusOne = 0.36787944117144233;  // e^-1 = P(X = 0)
  double p = kExpMinusOne, cdf = p;
  int k = 0;
  while (u > cdf && k < 255) {
    ++k;
    p /= k;
    cdf += p;
  }
  return k;
}

BootstrapWeights PoissonBootstrapWeights(std::uint64_t seed, std::size_t members,
                                         std::size_t resamples) {
  BootstrapWeights out;
  out.members = members;
  out.resamples = resamples;
  out.w.resize(members * resamples);
  for (std::size_t i = 0; i < members; ++i) {
    MemberStream stream(seed, i, Stream::kBootstrap);
    for (std::size_t b = 0; b < resamples; ++b)
      out.w[i * resamples + b] = static_cast<std::uint8_t>(PoissonOneFromUniform(stream.Uniform01()));
  }
  return out;
}

BootstrapIntervals Bootstrap(const std::vector<double>& values, const BootstrapWeights& weights) {
  if (values.size() != weights.members)
    throw std::invalid_argument("Bootstrap: " + std::to_string(values.size()) + " values for " +
                                std::to_string(weights.members) + " members");
  std::vector<std::size_t> have;  // members with a number
  for (std::size_t i = 0; i < values.size(); ++i)
    if (!std::isnan(values[i])) have.push_back(i);
  // Member by member over the resamples (the weights are stored [member][resample], so the
  // walk is sequential); each resample's sums still run over the members in order.
  const std::size_t nb = weights.resamples;
  std::vector<double> w_sum(nb, 0.0), wx(nb, 0.0), ss(nb, 0.0), mean(nb);
  for (std::size_t i : have) {
    const std::uint8_t* w = &weights.w[i * nb];
    const double x = values[i];
    for (std::size_t b = 0; b < nb; ++b) {
      w_sum[b] += w[b];
      wx[b] += w[b] * x;
    }
  }
  for (std::size_t b = 0; b < nb; ++b) mean[b] = wx[b] / w_sum[b];
  for (std::size_t i : have) {
    const std::uint8_t* w = &weights.w[i * nb];
    const double x = values[i];
    for (std::size_t b = 0; b < nb; ++b) ss[b] += w[b] * (x - mean[b]) * (x - mean[b]);
  }
  std::vector<double> means, sds;
  means.reserve(nb);
  sds.reserve(nb);
  for (std::size_t b = 0; b < nb; ++b) {
    if (w_sum[b] < 2.0) continue;  // resamples with W_b < 2 are left out
    means.push_back(mean[b]);
    sds.push_back(std::sqrt(ss[b] / (w_sum[b] - 1.0)));
  }
  BootstrapIntervals out;
  out.resamples = means.size();
  out.mean = Percentile95(means);
  out.sd = Percentile95(sds);
  return out;
}

}  // namespace smc::ensemble
