// Figures 35-36 as one experiment (approach_study.h): the verdicts and counts are the fields
// they are computed from, and member 0 of the spread is the run itself.
#include "pipeline/periscope/approach_study.h"

#include <gtest/gtest.h>

#include "tests/periscope/printed_designs.h"
#include "tests/support/periscope_fixtures.h"

namespace smc::periscope {
namespace {

TEST(ApproachStudy, VerdictsAndTheSpreadCountAreTheFieldsTheyAreComputedFrom) {
  ApproachStudySpec spec;
  spec.sea_case = test_support::CheapSea(0).spec;
  CaseCalibration none;
  none.mode = CalibrationMode::kNone;  // the sea as it is: no fit, one run of the design
  none.design = PrintedInitialDesign(Scheme::kSmcBasic);
  none.target = {53.46, 1.48};
  none.protocol = test_support::CheapSetup(1, 1e-4).reporting;
  spec.sea_calibration = none;
  spec.design = PrintedInitialDesign(Scheme::kSmcBasic);
  spec.approach.t_end_s = 300.0;
  spec.approach.mean_from_s = 200.0;
  spec.approach.rtol = 1e-4;
  spec.claims = {5.0, 1.0, 50.5, 0.5};
  spec.spread = {3, 1000};
  Session session;
  const ApproachStudy study = RunApproachStudy(test_support::Model6kt(), spec, session);
  ASSERT_NE(study.calibration, nullptr);
  EXPECT_EQ(study.calibration->status, CalibrationStatus::kUncalibrated);
  EXPECT_EQ(study.sea.spec.scales.first_order, study.calibration->scales.first_order);
  ASSERT_TRUE(study.run.ok) << study.run.message;
  const ApproachResult& r = study.run;
  const compare::ApproachVerdicts v =
      compare::JudgeApproach(spec.claims, spec.approach.target_depth_ft, {r.no_overshoot, r.max_theta_deg, r.mean_depth_ft});
  EXPECT_EQ(study.verdicts.agree, v.agree);
  EXPECT_EQ(study.verdicts.no_overshoot, r.no_overshoot);
  EXPECT_EQ(study.verdicts.on_printed_side, v.on_printed_side);
  ASSERT_TRUE(study.spread);
  EXPECT_EQ(study.spread->seeds, (std::vector<std::uint64_t>{1, 1001, 2001}));
  ASSERT_EQ(study.spread->spread.members.size(), 3u);
  EXPECT_EQ(study.spread->spread.members[0].mean_depth_ft, r.mean_depth_ft);  // member 0 is the run
  EXPECT_EQ(study.spread->on_printed_side,
            compare::CountOnPrintedSide(study.spread->spread.mean_depth_ft, spec.claims.mean_depth_ft,
                                        spec.approach.target_depth_ft));
  EXPECT_LE(study.spread->on_printed_side, study.spread->spread.ran);
  EXPECT_NE(study.loop.disturbance, nullptr);  // the loop as run, with the sea's waves
}

}  // namespace
}  // namespace smc::periscope
