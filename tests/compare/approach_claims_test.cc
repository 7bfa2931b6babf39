// The approach's four observations (pipeline/compare/approach_claims.h) on hand-made runs:
// each verdict turns on its own number, at the tolerance edge inclusive, and the side of the
// command needs both means on the same side.
#include "pipeline/compare/approach_claims.h"

#include <gtest/gtest.h>

namespace smc::compare {
namespace {

// The chapter's numbers in the shipped scenario's form: about 10 deg of trim, mean 61.5 ft
// at a 60 ft command (deeper than commanded).
ApproachPrinted PrintedApproach() { return {10.0, 2.0, 61.5, 0.5}; }

TEST(ApproachClaims, ARunAsPrintedAgreesOnAllFour) {
  const ApproachVerdicts v = JudgeApproach(PrintedApproach(), 60.0, {true, 10.5, 61.25});
  EXPECT_TRUE(v.no_overshoot);
  EXPECT_TRUE(v.max_trim_as_printed);
  EXPECT_TRUE(v.mean_depth_as_printed);
  EXPECT_TRUE(v.on_printed_side);
  EXPECT_EQ(v.agree, ApproachVerdicts::kObservations);
}

TEST(ApproachClaims, EachObservationTurnsOnItsOwnNumber) {
  const ApproachVerdicts overshoot = JudgeApproach(PrintedApproach(), 60.0, {false, 10.0, 61.5});
  EXPECT_FALSE(overshoot.no_overshoot);
  EXPECT_EQ(overshoot.agree, 3);
  const ApproachVerdicts trim = JudgeApproach(PrintedApproach(), 60.0, {true, 12.5, 61.5});
  EXPECT_FALSE(trim.max_trim_as_printed);
  EXPECT_TRUE(trim.mean_depth_as_printed);
  EXPECT_EQ(trim.agree, 3);
  const ApproachVerdicts mean = JudgeApproach(PrintedApproach(), 60.0, {true, 10.0, 62.5});
  EXPECT_FALSE(mean.mean_depth_as_printed);
  EXPECT_TRUE(mean.on_printed_side);  // still deeper than the command
  EXPECT_EQ(mean.agree, 3);
}

TEST(ApproachClaims, TolerancesAreInclusiveAndTwoSided) {
  // 0.5 and 2.0 are exact in binary: |61.0 - 61.5| = 0.5, |8.0 - 10.0| = 2.0.
  const ApproachVerdicts edge = JudgeApproach(PrintedApproach(), 60.0, {true, 8.0, 61.0});
  EXPECT_TRUE(edge.max_trim_as_printed);
  EXPECT_TRUE(edge.mean_depth_as_printed);
  const ApproachVerdicts below = JudgeApproach(PrintedApproach(), 60.0, {true, 7.75, 60.75});
  EXPECT_FALSE(below.max_trim_as_printed);
  EXPECT_FALSE(below.mean_depth_as_printed);
}

TEST(ApproachClaims, TheSideOfTheCommandNeedsBothMeansOnIt) {
  EXPECT_TRUE(OnPrintedSideOfCommand(60.2, 61.5, 60.0));   // both deeper
  EXPECT_TRUE(OnPrintedSideOfCommand(59.0, 58.5, 60.0));   // both shallower
  EXPECT_FALSE(OnPrintedSideOfCommand(59.8, 61.5, 60.0));  // shallower, printed deeper
  EXPECT_FALSE(OnPrintedSideOfCommand(60.0, 61.5, 60.0));  // on the command: neither side
  const ApproachVerdicts shallow = JudgeApproach(PrintedApproach(), 60.0, {true, 10.0, 59.0});
  EXPECT_FALSE(shallow.on_printed_side);
  EXPECT_FALSE(shallow.mean_depth_as_printed);
  EXPECT_EQ(shallow.agree, 2);
}

}  // namespace
}  // namespace smc::compare
