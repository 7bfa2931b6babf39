#pragma once
// Aggregates of an ensemble (statistics.h) per case and design, and the paired
// comparisons between designs on the same member plants. Members enter in member
// order, so the numbers do not depend on how the members were split or scheduled.
//
// The mean and sd of every metric also carry Poisson-bootstrap 95 % intervals (bootstrap.h):
// member i's weights are keyed on (the ensemble's seed, i), the same for every case, design
// and metric.
//
// A diverged member (member_metrics.h) is counted in p_diverged and excluded from every
// summary of a number (it has none); in a paired comparison it loses to a design that
// did not diverge on the same plant, and a pair where both diverged is left out.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "pipeline/ensemble/bootstrap.h"
#include "pipeline/ensemble/ensemble.h"
#include "pipeline/ensemble/statistics.h"

namespace smc::ensemble {

// The numbers of a member's record that are summarised, in report order; each is named as
// its member_metrics.h field (eta_crit: Record::eta_crit), the name the scenario's
// `comparisons: quantity:` and the reports use (one table, aggregate.cc).
enum class Metric {
  kRmsAboutCommandFt, kRmsAboutMeanFt, kMeanErrorFt, kMaxAbsErrorFt, kWithinFraction,
  kSaturationFraction, kRmsPlaneRateRadS, kMaxAbsPitchRad, kTimeToReachS, kOvershootFt,
  kSteadyErrorFt, kMinDepthFt, kEtaCrit,
};
const char* ToString(Metric m);
std::optional<Metric> MetricNamed(std::string_view name);  // nullopt: no such metric

struct MetricAggregate {
  Metric metric = Metric::kRmsAboutCommandFt;
  std::string name;  // ToString(metric)
  Summary summary;
  std::vector<QuantileEstimate> quantiles;  // p = 0.05, 0.5, 0.95
  BootstrapIntervals bootstrap;             // of the mean and the sd (bootstrap.h)
};

struct DesignAggregate {
  std::size_t members = 0;
  Proportion diverged, broached, settled, within;  // within: within_fraction >= required
  std::vector<MetricAggregate> metrics;
  std::vector<RunningPoint> running_rms;  // rms_about_command_ft against member count
  std::vector<double> rms_values;         // rms_about_command_ft per member (NaN: diverged)
};

struct PairedComparison {
  std::size_t design_a = 0, design_b = 0;
  Proportion a_beats_b;  // lower rms_about_command_ft on the same member plant
};

struct CaseAggregate {
  std::vector<DesignAggregate> designs;
  std::vector<PairedComparison> pairs;  // every ordered pair a < b
};

// within_required_fraction: a member is "within" when its within_fraction is at least this.
std::vector<CaseAggregate> Aggregate(const PreparedEnsemble& e,
                                     const std::vector<MemberResult>& members,
                                     double within_required_fraction);

// The metrics summarised, and their names, in report order.
const std::vector<Metric>& AggregatedMetrics();
const std::vector<std::string>& AggregatedMetricNames();
// The metric's number of a record (NaN for a diverged member, but eta_crit).
double MetricValue(const Record& r, Metric metric);

// The aggregate of `metric` in `d` (every metric is aggregated).
const MetricAggregate& AggregateOf(const DesignAggregate& d, Metric metric);

}  // namespace smc::ensemble
