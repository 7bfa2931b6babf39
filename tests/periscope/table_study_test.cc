// Tables 15-17 as one experiment (table_study.h): its verdicts, counts and placements are
// fields, each checked here against what it is computed from.
#include "pipeline/periscope/table_study.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <stdexcept>

#include "pipeline/periscope/table_study_report.h"
#include "tests/periscope/printed_designs.h"
#include "tests/support/periscope_fixtures.h"

namespace smc::periscope {
namespace {

using test_support::CheapSetup;
using test_support::Model6kt;

// One cheap ss3_head case, uncalibrated (mode none: one evaluation of the initial design), with a
// printed optimised design that moves eta, a 3-member spread and one replicate per protocol.
TableStudySpec CheapStudy(double published_ratio) {
  TableStudySpec spec;
  spec.label = "test";
  spec.setup = CheapSetup(3, 1e-4);
  spec.spread = {3, 1000};
  spec.replicates = {1, {SeaPerEvaluation::kFixed, SeaPerEvaluation::kRedraw}, 1};
  TableCaseSpec c;
  c.sea = test_support::CheapSea(0).spec;
  c.initial = PrintedInitialDesign(Scheme::kSmcBasic);
  c.calibration.design = c.initial;
  c.calibration.target = {53.46, 1.48};
  c.calibration.protocol = spec.setup.reporting;
  c.calibration.mode = CalibrationMode::kNone;
  Design printed = c.initial;
  printed.eta = {0.08, 0.08};
  c.printed_optimised = printed;
  c.published = {53.46, 1.48, 1.48 * published_ratio, published_ratio};
  spec.cases = {c};
  return spec;
}

TEST(TableStudy, VerdictsCountsAndPlacementsAreTheFieldsTheyAreComputedFrom) {
  Session session;
  const TableStudy study = RunTableStudy(Model6kt(), CheapStudy(1e-3), session);
  ASSERT_EQ(study.cases.size(), 1u);
  const TableCaseResult& r = study.cases[0];
  const OptimisedDesign& od = *r.optimum.optimum;
  // The count of calibrations that met their targets is a count, in the spec's mode.
  EXPECT_EQ(study.calibration.mode, CalibrationMode::kNone);
  EXPECT_EQ(study.calibration.cases, 1);
  EXPECT_EQ(study.calibration.met, r.optimum.calibration->ok() ? 1 : 0);
  // Its initial design is the one its sea's calibration names, but under mode none nothing is
  // fitted (issue 20): its initial numbers are predictions, not targets.
  EXPECT_FALSE(r.calibrated_on_initial);
  // The printed optimum judged against the printed initial design in the same sea.
  ASSERT_TRUE(r.printed);
  const bool both_ran = r.printed->evaluation.ok() && od.initial_report.ok();
  ASSERT_TRUE(both_ran) << r.printed->evaluation.message;
  EXPECT_EQ(r.printed->beats_initial(), r.printed->metrics.rms_error_ft < od.initial_metrics.rms_error_ft);
  EXPECT_EQ(study.printed_beats_initial_everywhere, r.printed->beats_initial());
  // Paired over the spread: member 0 is the case's own realisation.
  ASSERT_TRUE(r.spreads);
  const CaseSpreads& sp = *r.spreads;
  EXPECT_EQ(sp.seeds, (std::vector<std::uint64_t>{1, 1001, 2001}));
  EXPECT_DOUBLE_EQ(sp.pipeline_ratio_in_sample,
                   sp.optimised.members[0].rms_error_ft / sp.initial.members[0].rms_error_ft);
  const std::vector<double> ratios = PairedRmsRatios(sp.initial, *sp.printed);
  EXPECT_EQ(sp.printed_ratio.n, 3);
  EXPECT_DOUBLE_EQ(sp.printed_ratio.min, *std::min_element(ratios.begin(), ratios.end()));
  // A published ratio of 0.001 lies below every paired ratio: the reduction is beyond the design.
  EXPECT_EQ(sp.published_ratio, Placement::kBelowMinimum);
  EXPECT_TRUE(sp.published_reduction_beyond_design());
  EXPECT_EQ(sp.published_initial_rms, Place(1.48, sp.initial.rms_error_ft));
  // The replicate verdict places the published ratio among the study's own replicates.
  ASSERT_NE(r.replicates, nullptr);
  ASSERT_TRUE(r.replicate_verdict);
  EXPECT_EQ(r.replicate_verdict->protocol, BestPlacing(1e-3, *r.replicates).protocol);
  EXPECT_EQ(r.replicate_verdict->protocol, "none");  // below every replicate of both protocols
  // The figure's response is the same optimum, shared through the session.
  const OptimisedResponse f = RunOptimisedResponse(Model6kt(), CheapStudy(1e-3), r.case_name, session);
  EXPECT_EQ(f.optimum.optimum, r.optimum.optimum);
  ASSERT_TRUE(f.evaluation.samples);
  EXPECT_EQ(f.metrics.rms_error_ft, od.optimised_metrics.rms_error_ft);
  EXPECT_THROW(RunOptimisedResponse(Model6kt(), CheapStudy(1e-3), "no_such_case", session), std::invalid_argument);
}

TEST(TableStudy, ThePrintedRatioInsideTheSpreadIsPlacedThere) {
  Session session;
  const TableStudy first = RunTableStudy(Model6kt(), CheapStudy(1e-3), session);
  const Spread& q = first.cases[0].spreads->printed_ratio;
  const TableStudy again = RunTableStudy(Model6kt(), CheapStudy(0.5 * (q.p10 + q.p90)), session);
  EXPECT_EQ(again.cases[0].spreads->published_ratio, Placement::kP10ToP90);
  EXPECT_FALSE(again.cases[0].spreads->published_reduction_beyond_design());
}

// The spread paragraph's placements are the fields (table_study_report.h SpreadMarkdown).
TEST(TableStudy, TheSpreadParagraphStatesThePlacementFields) {
  Session session;
  const TableStudy study = RunTableStudy(Model6kt(), CheapStudy(1e-3), session);
  const TableCaseResult& r = study.cases[0];
  const compare::Reference ref(std::string(SMC_SOURCE_ROOT) + "/reference/thesis_tables.yaml");
  const PublishedCells pi{&ref, "table15.initial.", r.case_name}, po{&ref, "table15.optimized.", r.case_name};
  nlohmann::json j;
  const std::string md = SpreadMarkdown(r, pi, po, &j);
  EXPECT_EQ(j["published_ratio_lies"], ToString(r.spreads->published_ratio));
  EXPECT_EQ(j["pipeline_optimum_better_out_of_sample"], r.spreads->pipeline_lower_out_of_sample);
  EXPECT_EQ(j["realisations"], r.spreads->seeds.size());
  ASSERT_TRUE(r.spreads->published_reduction_beyond_design());
  EXPECT_NE(md.find("here it cannot come from the change of design alone"), std::string::npos);  // golden
}

// Golden text: the words of a count (the one place the reports take them from).
TEST(TableStudy, CalibrationCountWords) {
  EXPECT_EQ(CasesOfWords(1, 4), "one case of four");
  EXPECT_EQ(CasesOfWords(0, 4), "no case of four");
  EXPECT_EQ(CasesOfWords(2, 4), "two cases of four");
  EXPECT_EQ(CasesOfWords(4, 4), "all four cases");
  EXPECT_EQ(CalibrationCountWords({CalibrationMode::kPerCase, 1, 4}),
            "the calibration meets its targets in one case of four");
  EXPECT_EQ(CalibrationCountWords({CalibrationMode::kShared, 0, 4}),
            "the calibration meets its targets in no case of four");
  EXPECT_EQ(CalibrationCountWords({CalibrationMode::kNone, 0, 4}),
            "the uncalibrated sea meets the calibration targets in no case of four");
  EXPECT_EQ(CalibrationModeNamed("shared"), CalibrationMode::kShared);
  EXPECT_FALSE(CalibrationModeNamed("per case"));
}

}  // namespace
}  // namespace smc::periscope
