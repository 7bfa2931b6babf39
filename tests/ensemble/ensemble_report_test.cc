// The ensemble's typed claims judged in the stage (claims.h: JudgeAll) and their report forms
// (ensemble_report.h): the verdicts and counts are fields; a few golden texts keep the words.
#include "pipeline/ensemble/ensemble_report.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace smc::ensemble {
namespace {

EnsemblePlan TwoCasePlan() {
  EnsemblePlan plan;
  plan.members = 30;
  plan.cases.resize(2);
  plan.cases[0].label = "force";
  plan.cases[1].label = "moment";
  plan.designs.resize(2);
  plan.designs[0].label = "basic";
  plan.designs[1].label = "integral";
  return plan;
}

// 30 members, integral's RMS below basic's in every one; basic settles in "moment" only
// (P(settled) of 100 aggregated runs).
struct ReportFixture {
  EnsemblePlan plan = TwoCasePlan();
  std::vector<CaseAggregate> agg = std::vector<CaseAggregate>(2);
  std::vector<MemberResult> members;
  ReportFixture() {
    for (auto& c : agg) c.designs.resize(2);
    for (auto& c : agg)
      for (auto& d : c.designs) d.settled = Wilson(0, 100);
    agg[1].designs[0].settled = Wilson(100, 100);  // low end 0.963 (30 of 30 would be 0.886)
    for (int i = 0; i < 30; ++i) {
      MemberResult m;
      m.member = static_cast<std::uint64_t>(i);
      m.records.resize(2);
      for (auto& row : m.records)
        for (double v : {2.0, 1.0}) {
          Record r;
          r.metrics.rms_about_command_ft = v;
          row.push_back(r);
        }
      members.push_back(m);
    }
  }
};

ClaimSpec SettledClaim() {
  ClaimSpec c;
  c.kind = ClaimKind::kProbabilityAtLeast;
  c.text = "basic settles";
  c.quantity = ClaimQuantity::kSettled;
  c.designs = {"basic"};
  c.at_least = 0.9;
  return c;
}

ClaimSpec LowerComparison() {
  ClaimSpec c;
  c.kind = ClaimKind::kPairedLower;
  c.text = "integral is better";
  c.metric = Metric::kRmsAboutCommandFt;
  c.design = "integral";
  c.designs = {"basic"};
  c.at_least = 0.5;
  return c;
}

TEST(EnsembleReport, JudgeAllReturnsTheVerdictsAsFields) {
  const ReportFixture f;
  const EnsembleVerdicts v = JudgeAll(f.plan, {SettledClaim()}, {LowerComparison()}, f.agg, f.members);
  ASSERT_EQ(v.claims.size(), 1u);
  ASSERT_EQ(v.comparisons.size(), 1u);
  EXPECT_EQ(v.claims[0].spec.kind, ClaimKind::kProbabilityAtLeast);
  ASSERT_EQ(v.claims[0].claim_rows.size(), 2u);
  EXPECT_TRUE(v.claims[0].comparison_rows.empty());
  EXPECT_EQ(v.claims[0].claim_rows[0].verdict, Verdict::kFails);
  EXPECT_EQ(v.claims[0].claim_rows[1].verdict, Verdict::kHolds);
  EXPECT_EQ(v.claim_count.holds, 1);
  EXPECT_EQ(v.claim_count.fails, 1);
  EXPECT_EQ(v.comparisons[0].spec.kind, ClaimKind::kPairedLower);
  ASSERT_EQ(v.comparisons[0].comparison_rows.size(), 2u);
  EXPECT_EQ(v.comparisons[0].comparison_rows[1].probability.k, 30u);
  EXPECT_EQ(v.comparison_count.holds, 2);
  EXPECT_EQ(v.comparison_count.fails + v.comparison_count.undecided, 0);
}

TEST(EnsembleReport, JsonCarriesEveryRowsVerdict) {
  const ReportFixture f;
  const EnsembleVerdicts v = JudgeAll(f.plan, {SettledClaim()}, {LowerComparison()}, f.agg, f.members);
  const nlohmann::json claims = ClaimsJson(v), comparisons = ComparisonsJson(v);
  ASSERT_EQ(claims.size(), 1u);
  EXPECT_EQ(claims[0]["quantity"], "settled");
  EXPECT_EQ(claims[0]["rows"][0]["verdict"], "fails");
  EXPECT_EQ(claims[0]["rows"][1]["verdict"], "holds");
  EXPECT_EQ(comparisons[0]["quantity"], "rms_about_command_ft");
  EXPECT_EQ(comparisons[0]["rows"][0]["against"], "basic");
  EXPECT_EQ(comparisons[0]["rows"][0]["probability"]["k"], 30);
  EXPECT_TRUE(ComparisonsJson(JudgeAll(f.plan, {}, {}, f.agg, f.members)).empty());
}

// Golden texts: the wording of the verdicts and of the speed line.
TEST(EnsembleReport, VerdictWordsAreStable) {
  const Proportion p{27, 30, 0.9, {0.744, 0.965}};
  EXPECT_EQ(ClaimWords(Verdict::kUndecided, p, 0.9, 30),
            "undecided at 30 members: the 95 % interval [0.744, 0.965] contains 0.90 (run the full size)");
  EXPECT_EQ(ClaimWords(Verdict::kHolds, p, 0.7, 30), "holds: the 95 % interval [0.744, 0.965] lies at or above 0.70");
  EXPECT_EQ(ComparisonWords(Verdict::kFails, p, 0.99, 30), "fails: the 95 % interval [0.744, 0.965] lies below 0.99");
  EXPECT_EQ(ProbText(p), "0.900 [0.744, 0.965]");
  EXPECT_EQ(ProbText(Proportion{}), "n/a");
  EXPECT_EQ(SpeedSentence(0, 4, 0.0, 1, "merged from members files"),
            "Speed (a timing, not a result): not measured in this process (no member was computed "
            "here: merged from members files).");
  EXPECT_EQ(SpeedSentence(10, 4, 2.0, 2, ""),
            "Speed (a timing, not a result): 5.0 members per second per core, 20.0 simulations per "
            "second per core (10 members x 4 runs in 2.000 s of CPU time on 2 threads).");
}

TEST(EnsembleReport, MarkdownHasOneTablePerClaimAndNoneWithout) {
  const ReportFixture f;
  const EnsembleVerdicts v = JudgeAll(f.plan, {SettledClaim()}, {LowerComparison()}, f.agg, f.members);
  const std::string md = ClaimsMarkdown(v, 30);
  EXPECT_EQ(md.rfind("## The chapter's claims\n\n> basic settles\n\n", 0), 0u);
  EXPECT_EQ(ClaimsMarkdown(JudgeAll(f.plan, {}, {}, f.agg, f.members), 30), "");
  EXPECT_EQ(ComparisonsMarkdown(JudgeAll(f.plan, {}, {}, f.agg, f.members), 30), "");
}

}  // namespace
}  // namespace smc::ensemble
