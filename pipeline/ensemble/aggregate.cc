#include "pipeline/ensemble/aggregate.h"

#include <cmath>
#include <limits>
#include <stdexcept>

#include "pipeline/common/name_table.h"

namespace smc::ensemble {

namespace {

// The one name table of the metrics, in report order.
constexpr NameEntry<Metric> kMetricNames[] = {
    {Metric::kRmsAboutCommandFt, "rms_about_command_ft"},
    {Metric::kRmsAboutMeanFt, "rms_about_mean_ft"},
    {Metric::kMeanErrorFt, "mean_error_ft"},
    {Metric::kMaxAbsErrorFt, "max_abs_error_ft"},
    {Metric::kWithinFraction, "within_fraction"},
    {Metric::kSaturationFraction, "saturation_fraction"},
    {Metric::kRmsPlaneRateRadS, "rms_plane_rate_rad_s"},
    {Metric::kMaxAbsPitchRad, "max_abs_pitch_rad"},
    {Metric::kTimeToReachS, "time_to_reach_s"},
    {Metric::kOvershootFt, "overshoot_ft"},
    {Metric::kSteadyErrorFt, "steady_error_ft"},
    {Metric::kMinDepthFt, "min_depth_ft"},
    {Metric::kEtaCrit, "eta_crit"},
};

}  // namespace

const char* ToString(Metric m) { return NameOf(kMetricNames, m); }

std::optional<Metric> MetricNamed(std::string_view name) { return ValueNamed(kMetricNames, name); }

const std::vector<Metric>& AggregatedMetrics() {
  static const std::vector<Metric> kAll = ValuesOf(kMetricNames);
  return kAll;
}

const std::vector<std::string>& AggregatedMetricNames() {
  static const std::vector<std::string> kNames = NamesOf(kMetricNames);
  return kNames;
}

double MetricValue(const Record& r, Metric metric) {
  const MemberMetrics& m = r.metrics;
  if (metric == Metric::kEtaCrit) return r.eta_crit;
  if (m.diverged) return std::numeric_limits<double>::quiet_NaN();
  switch (metric) {
    case Metric::kRmsAboutCommandFt: return m.rms_about_command_ft;
    case Metric::kRmsAboutMeanFt: return m.rms_about_mean_ft;
    case Metric::kMeanErrorFt: return m.mean_error_ft;
    case Metric::kMaxAbsErrorFt: return m.max_abs_error_ft;
    case Metric::kWithinFraction: return m.within_fraction;
    case Metric::kSaturationFraction: return m.saturation_fraction;
    case Metric::kRmsPlaneRateRadS: return m.rms_plane_rate_rad_s;
    case Metric::kMaxAbsPitchRad: return m.max_abs_pitch_rad;
    case Metric::kTimeToReachS: return m.time_to_reach_s;
    case Metric::kOvershootFt: return m.overshoot_ft;
    case Metric::kSteadyErrorFt: return m.steady_error_ft;
    case Metric::kMinDepthFt: return m.min_depth_ft;
    case Metric::kEtaCrit: break;
  }
  return r.eta_crit;
}

const MetricAggregate& AggregateOf(const DesignAggregate& d, Metric metric) {
  for (const MetricAggregate& m : d.metrics)
    if (m.metric == metric) return m;
  throw std::logic_error(std::string("no aggregate of ") + ToString(metric));
}

namespace {

DesignAggregate AggregateDesign(const std::vector<MemberResult>& members, std::size_t c,
                                std::size_t d, double required, const BootstrapWeights& weights) {
  DesignAggregate a;
  a.members = members.size();
  std::size_t diverged = 0, broached = 0, settled = 0, within = 0;
  for (const MemberResult& m : members) {
    const MemberMetrics& x = m.records[c][d].metrics;
    diverged += x.diverged;
    broached += x.broached;
    settled += !x.diverged && x.settled;
    within += !x.diverged && x.within_fraction >= required;
  }
  const std::size_t n = members.size();
  a.diverged = Wilson(diverged, n);
  a.broached = Wilson(broached, n);
  a.settled = Wilson(settled, n);
  a.within = Wilson(within, n);
  for (const Metric metric : AggregatedMetrics()) {
    std::vector<double> v;
    v.reserve(n);
    for (const MemberResult& m : members) v.push_back(MetricValue(m.records[c][d], metric));
    MetricAggregate ma;
    ma.metric = metric;
    ma.name = ToString(metric);
    ma.summary = Summarise(v);
    for (double p : {0.05, 0.5, 0.95}) ma.quantiles.push_back(Quantile(v, p));
    ma.bootstrap = Bootstrap(v, weights);
    if (metric == Metric::kRmsAboutCommandFt) {
      a.running_rms = RunningMean(v);
      a.rms_values = v;
    }
    a.metrics.push_back(std::move(ma));
  }
  return a;
}

Proportion Beats(const std::vector<MemberResult>& members, std::size_t c, std::size_t a,
                 std::size_t b) {
  std::size_t wins = 0, n = 0;
  for (const MemberResult& m : members) {
    const MemberMetrics& x = m.records[c][a].metrics;
    const MemberMetrics& y = m.records[c][b].metrics;
    if (x.diverged && y.diverged) continue;
    ++n;
    if (y.diverged || (!x.diverged && x.rms_about_command_ft < y.rms_about_command_ft)) ++wins;
  }
  return Wilson(wins, n);
}

}  // namespace

std::vector<CaseAggregate> Aggregate(const PreparedEnsemble& e,
                                     const std::vector<MemberResult>& members,
                                     double required) {
  std::vector<CaseAggregate> out;
  const BootstrapWeights weights = PoissonBootstrapWeights(e.plan.seed, members.size());
  for (std::size_t c = 0; c < e.plan.cases.size(); ++c) {
    CaseAggregate ca;
    const std::size_t nd = e.plan.designs.size();
    for (std::size_t d = 0; d < nd; ++d)
      ca.designs.push_back(AggregateDesign(members, c, d, required, weights));
    for (std::size_t a = 0; a < nd; ++a)
      for (std::size_t b = a + 1; b < nd; ++b) ca.pairs.push_back({a, b, Beats(members, c, a, b)});
    out.push_back(std::move(ca));
  }
  return out;
}

}  // namespace smc::ensemble
