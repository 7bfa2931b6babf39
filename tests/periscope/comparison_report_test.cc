// The report forms of Table 18 and Figures 35-36 (comparison_report.h, approach_report.h): each
// verdict and count printed follows the field it is built from; a few golden texts keep the
// wording stable.
#include "pipeline/periscope/comparison_report.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "pipeline/periscope/approach_report.h"

namespace smc::periscope {
namespace {

compare::Claim ClaimOf(std::optional<bool> thesis, std::optional<bool> reproduced, bool counted = true) {
  compare::Claim c;
  c.what = "beam seas harder than head (full_state)";
  c.where = "sea state 3";
  c.thesis = thesis;
  c.reproduced = reproduced;
  c.counted = counted;
  return c;
}

TEST(ComparisonReport, TheClaimsTableVerdictIsTheJudgementOfTheTwoFields) {
  const std::vector<compare::Claim> claims = {ClaimOf(true, true), ClaimOf(true, false), ClaimOf(std::nullopt, true),
                                              ClaimOf(true, true, false)};
  const std::string md = ClaimsTable(claims, false, 0).Markdown();
  EXPECT_EQ(ClaimsTable(claims, false, 0).size(), claims.size());
  EXPECT_EQ(SelfChecks(claims), 1);
  // Golden rows: the verdict column is compare::JudgeClaim's; a self-check says so.
  EXPECT_NE(md.find("| yes | yes | agrees |"), std::string::npos) << md;
  EXPECT_NE(md.find("| yes | no | DIFFERS |"), std::string::npos) << md;
  EXPECT_NE(md.find("| not printed | yes | not checked |"), std::string::npos) << md;
  EXPECT_NE(md.find("| (not a claim of the chapter) | yes | self-check, not counted |"), std::string::npos) << md;
}

TEST(ComparisonReport, TheClaimCountSentenceIsTheCount) {
  ClaimsSection s;
  s.mode = CalibrationMode::kShared;
  s.mean_depth_tolerance_ft = 0.5;
  s.one = {3, 5, 1};
  s.self_checks = 2;
  const report::Table empty({"claim"});
  const std::string md = ClaimsProse(s, empty);
  EXPECT_NE(md.find("3 of 5 checks agree; 1 not checked (a published cell unreadable in the OCR, or a failed "
                    "solve); 2 self-checks of the rebuilt full-state rows are listed but not counted.\n"),
            std::string::npos)
      << md;
  EXPECT_EQ(md.find("realisations"), std::string::npos);  // no spread: no count over realisations
  s.realisations = 8;
  s.over_realisations = compare::ClaimCount{4, 6, 0};
  EXPECT_NE(ClaimsProse(s, empty).find("Over the 8 realisations"), std::string::npos);
  EXPECT_NE(ClaimsProse(s, empty).find(": 4 of 6 checks agree; 0 not checked.\n"), std::string::npos);
}

// Two rows (full state, sliding mode with feedforward) in one case, numbers made up: the claims'
// inputs carry the cells' numbers and the published ones, the mean depth only where claimed.
TEST(ComparisonReport, TheClaimInputsAreTheCellsAndThePublishedNumbers) {
  const compare::Reference ref(std::string(SMC_SOURCE_ROOT) + "/reference/thesis_tables.yaml");
  CalibrationResult calibration;
  OptimisedDesign full, sliding;
  full.optimised_metrics.rms_error_ft = 0.9;
  sliding.optimised_metrics.rms_error_ft = 1.1;
  sliding.optimised_metrics.mean_depth_ft = 50.2;
  sliding.initial_metrics.rms_error_ft = 1.6;
  sliding.optimised_report.status = EvalStatus::kOk;
  full.optimised_report.status = EvalStatus::kSimulationFailed;  // a failed run: no reproduced RMS
  ComparisonStudy study;
  study.case_count = 1;
  study.cells.resize(2);
  study.cells[0].optimum = {&calibration, {}, &full};
  study.cells[1].optimum = {&calibration, {}, &sliding};
  ComparisonView v;
  v.ref = &ref;
  v.rows = {{"full_state_feedforward", "full state ff", Scheme::kFullStateFeedforward, ObjectiveKind::kRmsAboutCommand},
            {"sliding_mode_disturbance_feedforward", "smc ff", Scheme::kSmcFeedforward,
             ObjectiveKind::kRmsAboutCommand}};
  Case c;
  c.name = "ss3_head";
  c.sea_state = 3;
  v.cases = {c};
  v.study = &study;
  const compare::Table18Results in = ComparisonClaimInputs(v, {{"feedforward", 0, 1, 50.0, 16}}, 0.5);
  ASSERT_EQ(in.variants.size(), 1u);
  const compare::VariantRows& r = in.variants[0];
  EXPECT_EQ(in.mean_depth_tolerance_ft, 0.5);
  EXPECT_EQ(r.full_state_label, "full state ff");
  EXPECT_EQ(r.claims_mean_depth, ClaimsMeanDepthRemoved(Scheme::kSmcFeedforward));
  EXPECT_TRUE(r.claims_mean_depth);
  EXPECT_EQ(r.z_cmd_ft, 50.0);
  EXPECT_TRUE(std::isnan(r.full_state[0].rms_ft));
  EXPECT_EQ(r.sliding_mode[0].rms_ft, 1.1);
  EXPECT_EQ(r.sliding_mode[0].mean_depth_ft, 50.2);
  EXPECT_EQ(r.sliding_mode[0].published_rms_ft, ref.Value("table18.rows.sliding_mode_disturbance_feedforward.ss3_head"));
  ASSERT_TRUE(r.sliding_mode[0].published_optimised_rms_ft);
  EXPECT_EQ(*r.sliding_mode[0].published_optimised_rms_ft, ref.Value("table16.optimized.rms_error_ft.ss3_head"));
  EXPECT_FALSE(r.full_state[0].published_mean_depth_ft);  // the full-state row claims nothing of its mean
}

TEST(ApproachReport, TheChecksTableAndSummaryFollowTheVerdicts) {
  ApproachResult r;
  r.ok = true;
  r.mean_depth_ft = 61.2;
  r.max_theta_deg = 4.9;
  r.no_overshoot = true;
  ApproachSpec a;
  a.target_depth_ft = 60;
  const compare::ApproachPrinted claim{5, 1, 61.4, 0.5};
  compare::ApproachVerdicts v;
  v.no_overshoot = true;
  v.max_trim_as_printed = false;
  v.mean_depth_as_printed = true;
  v.on_printed_side = true;
  v.agree = 3;
  const std::string md = ApproachChecksTable(r, a, claim, v).Markdown();
  EXPECT_EQ(ApproachChecksTable(r, a, claim, v).size(), std::size_t(compare::ApproachVerdicts::kObservations));
  EXPECT_NE(md.find("| DIFFERS (tolerance +-1.0 deg) |"), std::string::npos) << md;
  EXPECT_NE(md.find("mean 1.40 ft deeper than the command"), std::string::npos) << md;
  EXPECT_EQ(ApproachSummary("figure35", r, claim, v),
            "figure35: mean depth at PD 61.20 ft (printed 61.40), max trim 4.9 deg (about 5), overshoot none; "
            "3/4 observations agree");
  EXPECT_EQ(ApproachJson(0, SeaCase{}, a, r, v)["checks"]["max_trim_as_printed"], false);
}

}  // namespace
}  // namespace smc::periscope
