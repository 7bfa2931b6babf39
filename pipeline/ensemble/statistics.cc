#include "pipeline/ensemble/statistics.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "pipeline/common/not_a_number.h"

namespace smc::ensemble {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

std::vector<double> Finite(const std::vector<double>& values) {
  std::vector<double> out;
  out.reserve(values.size());
  for (double v : values)
    if (!std::isnan(v)) out.push_back(v);
  return out;
}

double LogChoose(std::size_t n, std::size_t k) {
  return std::lgamma(double(n) + 1) - std::lgamma(double(k) + 1) - std::lgamma(double(n - k) + 1);
}

// P(X = k), X ~ Binomial(n, p), 0 < p < 1.
double BinomialPmf(std::size_t k, std::size_t n, double p) {
  return std::exp(LogChoose(n, k) + double(k) * std::log(p) + double(n - k) * std::log1p(-p));
}

}  // namespace

Summary Summarise(const std::vector<double>& values) {
  const std::vector<double> v = Finite(values);
  Summary s;
  s.n = v.size();
  s.mean = s.sd = s.min = s.max = kNaN;
  s.mean_ci = {kNaN, kNaN};
  if (v.empty()) return s;
  double sum = 0.0;
  for (double x : v) sum += x;
  s.mean = sum / double(s.n);
  s.min = *std::min_element(v.begin(), v.end());
  s.max = *std::max_element(v.begin(), v.end());
  if (s.n < 2) return s;
  double ss = 0.0;
  for (double x : v) ss += (x - s.mean) * (x - s.mean);
  s.sd = std::sqrt(ss / double(s.n - 1));
  const double half = kZ95 * s.sd / std::sqrt(double(s.n));
  s.mean_ci = {s.mean - half, s.mean + half};
  return s;
}

double BinomialCdf(std::size_t k, std::size_t n, double p) {
  if (k >= n) return 1.0;
  if (p <= 0.0) return 1.0;
  if (p >= 1.0) return 0.0;
  double sum = 0.0;
  for (std::size_t j = 0; j <= k; ++j) sum += BinomialPmf(j, n, p);
  return std::min(1.0, sum);
}

QuantileEstimate Quantile(const std::vector<double>& values, double p) {
  std::vector<double> v = Finite(values);
  std::sort(v.begin(), v.end());
  QuantileEstimate q;
  q.p = p;
  q.ci = {-kInf, kInf};
  const std::size_t n = v.size();
  if (n == 0) {
    q.value = kNaN;
    return q;
  }
  const double h = (double(n) - 1.0) * p;  // type 7
  const std::size_t lo = static_cast<std::size_t>(std::floor(h));
  const std::size_t hi = std::min(n - 1, lo + 1);
  q.value = v[lo] + (h - double(lo)) * (v[hi] - v[lo]);
  // Ranks 1 <= l < u <= n: [x_(l), x_(u)] covers the p-quantile with probability
  // P(l <= X <= u - 1) = F(u - 1) - F(l - 1), X ~ Bin(n, p) the count below it. Start at the
  // ranks around n p and widen on the side that adds more probability.
  if (p <= 0.0 || p >= 1.0 || n < 2) return q;
  std::size_t l = std::clamp<std::size_t>(static_cast<std::size_t>(std::floor(double(n) * p)), 1, n - 1);
  std::size_t u = l + 1;
  std::vector<double> pmf(n + 1), cdf(n + 1);
  for (std::size_t j = 0; j <= n; ++j) {
    pmf[j] = BinomialPmf(j, n, p);
    cdf[j] = (j ? cdf[j - 1] : 0.0) + pmf[j];
  }
  auto coverage = [&](std::size_t a, std::size_t b) { return cdf[b - 1] - cdf[a - 1]; };
  double c = coverage(l, u);
  while (c < 0.95) {
    const bool can_low = l > 1, can_high = u < n;
    if (!can_low && !can_high) break;
    const double gain_low = can_low ? pmf[l - 1] : -1.0;
    const double gain_high = can_high ? pmf[u] : -1.0;
    if (gain_low >= gain_high) --l;
    else ++u;
    c = coverage(l, u);
  }
  q.coverage = c;
  if (c < 0.95) return q;  // too few members for an exact 95 % interval: +-inf
  q.ci = {v[l - 1], v[u - 1]};
  return q;
}

Proportion Wilson(std::size_t k, std::size_t n) {
  Proportion r;
  r.k = k;
  r.n = n;
  if (n == 0) {
    r.estimate = kNaN;
    r.ci = {0.0, 1.0};
    return r;
  }
  const double p = double(k) / double(n), z2 = kZ95 * kZ95, nn = double(n);
  r.estimate = p;
  const double centre = (p + z2 / (2 * nn)) / (1 + z2 / nn);
  const double half = kZ95 * std::sqrt(p * (1 - p) / nn + z2 / (4 * nn * nn)) / (1 + z2 / nn);
  r.ci = {std::max(0.0, centre - half), std::min(1.0, centre + half)};
  return r;
}

std::vector<RunningPoint> RunningMean(const std::vector<double>& values) {
  std::vector<RunningPoint> out;
  double sum = 0.0, sum2 = 0.0;
  std::size_t k = 0, next = 1;
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (!std::isnan(values[i])) {
      sum += values[i];
      sum2 += values[i] * values[i];
      ++k;
    }
    const std::size_t seen = i + 1;
    if (seen != next && seen != values.size()) continue;
    if (seen == next) next *= 2;
    RunningPoint pt;
    pt.members = seen;
    pt.mean = k ? sum / double(k) : kNaN;
    pt.ci = {kNaN, kNaN};
    if (k >= 2) {
      const double var = std::max(0.0, (sum2 - double(k) * pt.mean * pt.mean) / double(k - 1));
      const double half = kZ95 * std::sqrt(var / double(k));
      pt.ci = {pt.mean - half, pt.mean + half};
    }
    out.push_back(pt);
  }
  return out;
}

}  // namespace smc::ensemble
