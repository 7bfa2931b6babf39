// The ensemble's claims and paired comparisons (pipeline/ensemble/claims.h) on hand-made
// aggregates and members: where the Wilson interval lies decides, the claim's threshold is
// inclusive and the comparison's strict, a diverged run loses, and rows follow the names.
#include "pipeline/ensemble/claims.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "pipeline/ensemble/aggregate.h"

#include "tests/support/model_fixture.h"

namespace smc::ensemble {
namespace {

using test_support::kNaN;

Proportion Exact(double low, double high) { return {5, 10, 0.5, {low, high}}; }

TEST(EnsembleClaims, ClaimThresholdIsInclusiveComparisonStrict) {
  EXPECT_EQ(ClaimVerdict(Exact(0.9, 1.0), 0.9), Verdict::kHolds);
  EXPECT_EQ(ComparisonVerdict(Exact(0.9, 1.0), 0.9), Verdict::kUndecided);
  EXPECT_EQ(ClaimVerdict(Exact(0.5, 0.89), 0.9), Verdict::kFails);
  EXPECT_EQ(ComparisonVerdict(Exact(0.5, 0.89), 0.9), Verdict::kFails);
  EXPECT_EQ(ClaimVerdict(Exact(0.85, 0.95), 0.9), Verdict::kUndecided);
  EXPECT_EQ(ComparisonVerdict(Exact(0.91, 0.99), 0.9), Verdict::kHolds);
  EXPECT_EQ(ClaimVerdict(Wilson(0, 0), 0.5), Verdict::kUndecided);  // no member: [0, 1]
  EXPECT_EQ(ComparisonVerdict(Wilson(0, 0), 0.5), Verdict::kUndecided);
  EXPECT_EQ(ClaimVerdict(Wilson(100, 100), 0.9), Verdict::kHolds);
  EXPECT_EQ(ClaimVerdict(Wilson(0, 100), 0.1), Verdict::kFails);
  EXPECT_STREQ(ToString(Verdict::kUndecided), "undecided");
}

TEST(EnsembleClaims, NotDivergedIsTheComplementOfDiverged) {
  DesignAggregate a;
  a.diverged = Wilson(3, 40);
  a.broached = Wilson(1, 40);
  a.settled = Wilson(30, 40);
  const Proportion p = ClaimProbability(a, ClaimQuantity::kNotDiverged);
  EXPECT_EQ(p.k, 37u);
  EXPECT_EQ(p.n, 40u);
  EXPECT_DOUBLE_EQ(p.estimate, 1.0 - 3.0 / 40.0);
  EXPECT_DOUBLE_EQ(p.ci.low, 1.0 - a.diverged.ci.high);
  EXPECT_DOUBLE_EQ(p.ci.high, 1.0 - a.diverged.ci.low);
  EXPECT_EQ(ClaimProbability(a, ClaimQuantity::kNotBroached).k, 39u);
  EXPECT_EQ(ClaimProbability(a, ClaimQuantity::kNoOvershoot).k, 30u);  // approach: settled of the members
}

TEST(EnsembleClaims, QuantitiesAndMetricsHaveOneNameEach) {
  // The scenario's names, parsed once into the enums and printed back by the reports.
  EXPECT_EQ(ClaimQuantityNames(),
            (std::vector<std::string>{"settled", "within", "not_diverged", "not_broached", "no_overshoot"}));
  for (const std::string& name : ClaimQuantityNames()) {
    ASSERT_TRUE(ClaimQuantityNamed(name)) << name;
    EXPECT_EQ(ToString(*ClaimQuantityNamed(name)), name);
  }
  EXPECT_FALSE(ClaimQuantityNamed("diverged"));
  EXPECT_EQ(AggregatedMetricNames().size(), AggregatedMetrics().size());
  for (std::size_t i = 0; i < AggregatedMetrics().size(); ++i) {
    EXPECT_EQ(ToString(AggregatedMetrics()[i]), AggregatedMetricNames()[i]);
    EXPECT_EQ(MetricNamed(AggregatedMetricNames()[i]), AggregatedMetrics()[i]);
  }
  EXPECT_EQ(AggregatedMetricNames().front(), "rms_about_command_ft");
  EXPECT_EQ(AggregatedMetricNames().back(), "eta_crit");
  EXPECT_FALSE(MetricNamed("rms"));
}

TEST(EnsembleClaims, MetricValueReadsTheNamedFieldNaNWhenDiverged) {
  Record r;
  r.metrics.overshoot_ft = 1.5;
  r.metrics.max_abs_pitch_rad = 0.25;
  r.eta_crit = 0.004;
  EXPECT_EQ(MetricValue(r, Metric::kOvershootFt), 1.5);
  EXPECT_EQ(MetricValue(r, Metric::kMaxAbsPitchRad), 0.25);
  r.metrics.diverged = true;
  EXPECT_TRUE(std::isnan(MetricValue(r, Metric::kOvershootFt)));
  EXPECT_EQ(MetricValue(r, Metric::kEtaCrit), 0.004);  // the member's own, diverged or not
}

// Member results with one case and two designs whose RMS are the given values (NaN: diverged).
MemberResult Member(double rms_a, double rms_b) {
  MemberResult m;
  m.records.resize(1);
  for (double v : {rms_a, rms_b}) {
    Record r;
    r.metrics.diverged = std::isnan(v);
    r.metrics.rms_about_command_ft = v;
    m.records[0].push_back(r);
  }
  return m;
}

TEST(EnsembleClaims, PairedLowerADivergedRunLosesBothDivergedLeftOut) {
  const std::vector<MemberResult> members = {Member(1.0, 2.0), Member(3.0, 2.0), Member(1.0, kNaN),
                                             Member(kNaN, 1.0), Member(kNaN, kNaN), Member(2.0, 2.0)};
  const Proportion p = PairedLower(members, 0, 0, 1, Metric::kRmsAboutCommandFt);
  EXPECT_EQ(p.n, 5u);  // the member where both diverged is left out
  EXPECT_EQ(p.k, 2u);  // lower in member 0, and member 2 where b diverged; a tie is not lower
  const Proportion q = PairedLower(members, 0, 1, 0, Metric::kRmsAboutCommandFt);
  EXPECT_EQ(q.k, 2u);  // members 1 and 3
}

EnsemblePlan Plan() {
  EnsemblePlan plan;
  plan.members = 4;
  plan.cases.resize(2);
  plan.cases[0].label = "force";
  plan.cases[1].label = "moment";
  plan.designs.resize(3);
  plan.designs[0].label = "basic";
  plan.designs[1].label = "linear";
  plan.designs[2].label = "integral";
  return plan;
}

TEST(EnsembleClaims, ClaimRowsAreTheNamedDesignsInEveryCase) {
  std::vector<CaseAggregate> agg(2);
  for (auto& c : agg) c.designs.resize(3);
  for (auto& c : agg)
    for (auto& d : c.designs) d.settled = Wilson(0, 100);  // fails everywhere ...
  agg[1].designs[2].settled = Wilson(100, 100);            // ... but integral in "moment"
  const std::vector<ClaimRow> rows = JudgeClaim(Plan(), ClaimQuantity::kSettled, 0.9, {"integral", "basic"}, agg);
  ASSERT_EQ(rows.size(), 4u);  // 2 cases x the 2 named designs, in the plan's order
  EXPECT_EQ(rows[0].case_label, "force");
  EXPECT_EQ(rows[0].design_label, "basic");
  EXPECT_EQ(rows[1].design_label, "integral");
  EXPECT_EQ(rows[3].case_label, "moment");
  EXPECT_EQ(rows[3].design_label, "integral");
  EXPECT_EQ(rows[3].verdict, Verdict::kHolds);
  EXPECT_EQ(rows[2].verdict, Verdict::kFails);
  VerdictCount n;
  for (const ClaimRow& row : rows) n.Add(row.verdict);
  EXPECT_EQ(n.holds, 1);
  EXPECT_EQ(n.fails, 3);
  EXPECT_EQ(n.undecided, 0);
}

TEST(EnsembleClaims, ComparisonsFindTheirDesignsByLabel) {
  EnsemblePlan plan = Plan();
  plan.cases.resize(1);
  // Members: designs basic, linear, integral; integral lowest in every member.
  std::vector<MemberResult> members;
  for (int i = 0; i < 30; ++i) {
    MemberResult m;
    m.records.resize(1);
    for (double v : {2.0, 3.0, 1.0}) {
      Record r;
      r.metrics.rms_about_command_ft = v;
      m.records[0].push_back(r);
    }
    members.push_back(m);
  }
  const Metric rms = Metric::kRmsAboutCommandFt;
  const std::vector<ComparisonRow> rows = JudgeComparison(plan, rms, "integral", {"linear", "basic"}, 0.5, members);
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0].against, "linear");
  EXPECT_EQ(rows[1].against, "basic");
  EXPECT_EQ(rows[0].probability.k, 30u);
  EXPECT_EQ(rows[0].verdict, Verdict::kHolds);
  EXPECT_EQ(rows[1].verdict, Verdict::kHolds);
  const std::vector<ComparisonRow> reversed = JudgeComparison(plan, rms, "basic", {"integral"}, 0.5, members);
  ASSERT_EQ(reversed.size(), 1u);
  EXPECT_EQ(reversed[0].probability.k, 0u);
  EXPECT_EQ(reversed[0].verdict, Verdict::kFails);
  EXPECT_THROW(JudgeComparison(plan, rms, "full_state", {"basic"}, 0.5, members), std::invalid_argument);
}

}  // namespace
}  // namespace smc::ensemble
