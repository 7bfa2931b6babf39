// The report forms of Tables 15-17 (table_study_report.h): each sentence follows the field it is
// built from; a few golden texts keep the wording stable.
#include "pipeline/periscope/table_study_report.h"

#include <gtest/gtest.h>

#include <string>

namespace smc::periscope {
namespace {

// A case with an optimum and a printed optimum in the given verdict (numbers made up: the
// forms only format them).
struct FakeTableCase {
  CalibrationResult calibration;
  OptimisedDesign optimum;
  TableCaseResult r;
  explicit FakeTableCase(PrintedVerdict verdict) {
    optimum.initial_metrics.rms_error_ft = 1.5;
    optimum.initial_report.status = verdict == PrintedVerdict::kInitialFails ? EvalStatus::kSimulationFailed
                                                                             : EvalStatus::kOk;
    r.case_name = "ss3_head";
    r.optimum.calibration = &calibration;
    r.optimum.optimum = &optimum;
    PrintedOptimum p;
    p.verdict = verdict;
    p.metrics.rms_error_ft = 1.75;
    if (verdict == PrintedVerdict::kPrintedFails) {
      p.evaluation.status = EvalStatus::kLeftEnvelope;
      p.evaluation.message = "pitch beyond the envelope";
    }
    r.printed = p;
  }
};

TEST(TableStudyReport, ThePrintedVerdictLineFollowsTheVerdictField) {
  EXPECT_EQ(PrintedVerdictLine(FakeTableCase(PrintedVerdict::kBeatsInitial).r), "");
  TableCaseResult none = FakeTableCase(PrintedVerdict::kDoesNotBeat).r;
  none.printed.reset();
  EXPECT_EQ(PrintedVerdictLine(none), "");  // no printed optimum declared: nothing to say
  // Golden texts of the three other verdicts.
  EXPECT_EQ(PrintedVerdictLine(FakeTableCase(PrintedVerdict::kDoesNotBeat).r),
            "- The printed optimised design does NOT beat the printed initial design in the rebuilt sea (RMS "
            "1.750 ft vs 1.500 ft): the rebuilt sea differs from the thesis's in a way that matters for the "
            "optimum.\n");
  EXPECT_EQ(PrintedVerdictLine(FakeTableCase(PrintedVerdict::kPrintedFails).r),
            "- The printed optimised design FAILS in the rebuilt sea (" +
                std::string(ToString(EvalStatus::kLeftEnvelope)) +
                ": pitch beyond the envelope): the rebuilt sea differs from the thesis's in a way that "
                "matters for the optimum.\n");
  EXPECT_EQ(PrintedVerdictLine(FakeTableCase(PrintedVerdict::kInitialFails).r),
            "- The printed initial design fails in the rebuilt sea (" +
                std::string(ToString(EvalStatus::kSimulationFailed)) +
                "), so the printed optimum (RMS 1.750 ft) cannot be compared with it.\n");
}

TEST(TableStudyReport, TheCaseTableHasOneRowPerDesignQuantityOfTheScheme) {
  const compare::Reference ref(std::string(SMC_SOURCE_ROOT) + "/reference/thesis_tables.yaml");
  const FakeTableCase f(PrintedVerdict::kBeatsInitial);
  const PublishedCells pi{&ref, "table15.initial.", "ss3_head"}, po{&ref, "table15.optimized.", "ss3_head"};
  // S rows (2, 3 with integral), K^T rows (4, 5), eta, H / F, (w_co), then five performance rows.
  EXPECT_EQ(CaseTable(Scheme::kSmcBasic, f.r, pi, po).size(), 2u + 4u + 2u + 5u);
  EXPECT_EQ(CaseTable(Scheme::kSmcFeedforward, f.r, pi, po).size(), 2u + 4u + 3u + 5u);
  EXPECT_EQ(CaseTable(Scheme::kSmcIntegral, f.r, pi, po).size(), 3u + 5u + 2u + 5u);
  // The published column reads the reference by name; an absent case reads "n/a".
  EXPECT_NE(pi.Num("rms_error_ft"), "n/a");
  EXPECT_EQ((PublishedCells{&ref, "table15.initial.", "no_such_case"}).Num("rms_error_ft"), "n/a");
}

TEST(TableStudyReport, CalibrationLabelsNameWhatTheModeCalibrates) {
  EXPECT_NE(CalibrationLabelsLine(CalibrationMode::kNone).find("every reproduced number is a PREDICTION"),
            std::string::npos);
  EXPECT_NE(CalibrationLabelsLine(CalibrationMode::kShared).find("one pair of wave scales for all cases"),
            std::string::npos);
  EXPECT_NE(CalibrationLabelsLine(CalibrationMode::kPerCase), CalibrationLabelsLine(CalibrationMode::kJoint));
  EXPECT_EQ(SchemeWords(Scheme::kSmcIntegral), "sliding mode with integral control");
}

}  // namespace
}  // namespace smc::periscope
