#include "pipeline/ensemble/aggregate.h"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace smc::ensemble {

const std::vector<std::string>& AggregatedMetricNames() {
  static const std::vector<std::string> kNames = {
      "rms_about_command_ft", "rms_about_mean_ft",   "mean_error_ft",        "max_abs_error_ft",
      "within_fraction",      "saturation_fraction", "rms_plane_rate_rad_s", "max_abs_pitch_rad",
      "time_to_reach_s",      "overshoot_ft",        "steady_error_ft",      "min_depth_ft",
      "eta_crit"};
  return kNames;
}

double MetricValue(const Record& r, const std::string& name) {
  const MemberMetrics& m = r.metrics;
  if (name == "eta_crit") return r.eta_crit;
  if (m.diverged) return std::numeric_limits<double>::quiet_NaN();
  if (name == "rms_about_command_ft") return m.rms_about_command_ft;
  if (name == "rms_about_mean_ft") return m.rms_about_mean_ft;
  if (name == "mean_error_ft") return m.mean_error_ft;
  if (name == "max_abs_error_ft") return m.max_abs_error_ft;
  if (name == "within_fraction") return m.within_fraction;
  if (name == "saturation_fraction") return m.saturation_fraction;
  if (name == "rms_plane_rate_rad_s") return m.rms_plane_rate_rad_s;
  if (name == "max_abs_pitch_rad") return m.max_abs_pitch_rad;
  if (name == "time_to_reach_s") return m.time_to_reach_s;
  if (name == "overshoot_ft") return m.overshoot_ft;
  if (name == "steady_error_ft") return m.steady_error_ft;
  if (name == "min_depth_ft") return m.min_depth_ft;
  throw std::invalid_argument("unknown ensemble metric '" + name + "'");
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
  for (const std::string& name : AggregatedMetricNames()) {
    std::vector<double> v;
    v.reserve(n);
    for (const MemberResult& m : members) v.push_back(MetricValue(m.records[c][d], name));
    MetricAggregate ma;
    ma.name = name;
    ma.summary = Summarise(v);
    for (double p : {0.05, 0.5, 0.95}) ma.quantiles.push_back(Quantile(v, p));
    ma.bootstrap = Bootstrap(v, weights);
    if (name == "rms_about_command_ft") {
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
