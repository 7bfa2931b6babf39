// Tables 15-17 reports (docs/periscope_depth.md) on a reduced scenario: the evaluation trace
// (evaluations.csv), the search protocol in result.json, and the replicate searches with their
// verdict.
#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "pipeline/common/input_error.h"
#include "pipeline/runner/job.h"
#include "pipeline/studies/replicate_report.h"
#include "tests/runner/reduced_scenarios.h"
#include "tests/support/replicate_fixtures.h"
#include "tests/support/scratch_dir.h"

namespace smc::runner {
using studies::FullStudy;
using studies::FullStudyCase;
using studies::FullStudyCaseMarkdown;
using studies::ProtocolVerdictSection;
using studies::ReadFullStudy;
using studies::ReplicateMarkdown;
namespace {

using test_support::kReducedProtocol;

std::string TableText(const std::string& name, const std::string& extra_opt, const std::string& tail) {
  const std::string root = SMC_SOURCE_ROOT;
  const std::string p = kReducedProtocol;
  return "name: " + name + "\nkind: optimisation\ndescription: reduced Table 15\n"
         "model: " + root + "/models/suboff_6kt.yaml\nreference: " + root +
         "/reference/thesis_tables.yaml\ntable: 15\nscheme: smc_basic\n"
         "waves:\n  components: 12\n  seed_base: 1\n  cases: [ss3_head]\n"
         "calibration:\n  protocol:" + p +
         "  mean_tolerance_ft: 0.01\n  rms_tolerance_ft: 0.01\n  max_iterations: 2\n"
         "  designs:\n    ss3_head: {S_lower: [[-0.0985, 1.7281], [0.0170, -0.0985]], eta: [0.05, 0.05], phi: [1, 1],"
         " H_F_klb: [20, 0], mean_depth_ft: 53.46, rms_error_ft: 1.48}\n"
         "optimisation:\n  objective: rms_about_mean\n  max_real_eigenvalue: -0.01\n"
         "  search_protocol:" + p + "  reporting_protocol:" + p +
         "  max_evaluations: 5\n  xtol_rel_scaled: 1.0e-3\n  initial_step_scaled: 1.0\n  threads: 2\n" +
         extra_opt + tail +
         "initial_designs:\n  ss3_head: {S_lower: [[-0.0985, 1.7281], [0.0170, -0.0985]], eta: [0.05, 0.05], phi: [1, 1],"
         " H_F_klb: [20, 0]}\n";
}

JobOutput RunReduced(const std::string& name, const std::string& extra_opt, const std::string& tail = "") {
  const auto path = test_support::WriteScenario("smc_protocol_report_test", name + ".yaml",
                                                TableText(name, extra_opt, tail));
  return RunJob(scenario::LoadScenario(path.string()));
}

std::string File(const JobOutput& o, const std::string& name) {
  for (const auto& [n, content] : o.files.files())
    if (n == name) return content;
  return "";
}

TEST(ProtocolReport, EvaluationTraceHasOneLinePerEvaluationAndMarksTheBestSeen) {
  const JobOutput o = RunReduced("t15_trace", "  sea_per_evaluation: redraw\n");
  const std::string csv = File(o, "evaluations.csv");
  ASSERT_FALSE(csv.empty());
  std::istringstream in(csv);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line.rfind("case,replicate,sea_per_evaluation,optimiser,index,seed,S_theta_1", 0), 0u) << line;
  EXPECT_NE(line.find("rms_error_ft,mean_depth_ft,feasible,status,best_seen"), std::string::npos);
  int rows = 0, best = 0;
  while (std::getline(in, line)) {
    ++rows;
    EXPECT_NE(line.find(",redraw,cobyla,"), std::string::npos) << line;
    best += line.back() == '1';
  }
  const auto& c = o.result.at("optimisation").at("cases")[0];
  EXPECT_EQ(rows, c.at("optimiser").at("evaluations").get<int>());
  EXPECT_EQ(best, 1);
  const auto& sp = c.at("search_protocol");
  EXPECT_EQ(sp.at("sea_per_evaluation"), "redraw");
  EXPECT_EQ(sp.at("first_evaluation_seed"), 1);  // the case's own realisation
  EXPECT_NE(o.markdown.find("fresh realisation of the case's sea"), std::string::npos);
}

TEST(ProtocolReport, ReplicatesGiveDistributionsPercentilesAndAVerdict) {
  const JobOutput o = RunReduced("t15_replicates", "", "replicates:\n  count: 2\n  protocols: [fixed, redraw]\n");
  const auto& rep = o.result.at("optimisation").at("cases")[0].at("replicates");
  ASSERT_TRUE(rep.is_object()) << rep.dump();
  EXPECT_EQ(rep.at("replicates"), 2);
  for (const char* p : {"fixed", "redraw"}) {
    const auto& d = rep.at("protocols").at(p);
    ASSERT_EQ(d.at("searches").size(), 2u);
    EXPECT_EQ(d.at("searches")[0].at("stream_seed"), 1);  // replicate 0: the case's own stream
    EXPECT_NE(d.at("searches")[1].at("stream_seed"), 1);
    EXPECT_TRUE(d.contains("printed_ratio_percentile"));
  }
  // Replicate 0 under fixed is the table's own search.
  const auto& c = o.result.at("optimisation").at("cases")[0];
  EXPECT_EQ(rep.at("protocols").at("fixed").at("searches")[0].at("evaluations"),
            c.at("optimiser").at("evaluations"));
  EXPECT_NEAR(rep.at("printed_ratio").get<double>(), 0.27 / 1.48, 1e-12);
  EXPECT_TRUE(rep.at("verdict").contains("protocol"));
  EXPECT_NE(o.markdown.find("Verdict:"), std::string::npos);
  const std::string csv = File(o, "replicates.csv");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 5);  // header + 2 protocols x 2 replicates
}

using test_support::DistributionOfRatios;

TEST(ProtocolReport, Table18SectionCountsTheProtocolThatPlacesEachPrintedRatio) {
  using periscope::SeaPerEvaluation;
  periscope::ReplicateStudy a, b;
  a.case_name = "ss3_head";
  b.case_name = "ss3_beam";
  a.optimiser = b.optimiser = "cobyla";
  a.protocols = {DistributionOfRatios(SeaPerEvaluation::kFixed, {0.9, 1.0}),
                 DistributionOfRatios(SeaPerEvaluation::kRedraw, {0.1, 0.3})};
  b.protocols = a.protocols;
  nlohmann::json j;
  const std::string md = ProtocolVerdictSection({{15, "ss3_head", 0.2, &a, "", "per_case", "", periscope::BestPlacing(0.2, a)},
                                                 {15, "ss3_beam", 0.05, &b, "", "per_case", "", periscope::BestPlacing(0.05, b)}},
                                                {periscope::CalibrationMode::kPerCase, 0, 2}, &j);
  EXPECT_EQ(j.at("placed_by_redraw"), 1);
  EXPECT_EQ(j.at("unexplained"), 1);
  EXPECT_EQ(j.at("rows")[0].at("verdict"), "redraw");
  EXPECT_EQ(j.at("rows")[1].at("verdict"), "none");
  EXPECT_NE(md.find("explained by no protocol here: 1 (Table 15 ss3_beam)"), std::string::npos) << md;
}


// A committed full-size study (full_study.h) read back from the result.json its
// own run wrote (here: written by the same ReplicateMarkdown), cited per case and in Table 18.
TEST(ProtocolReport, TheFullSizeStudyIsReadBackFromItsResultJsonAndCited) {
  using periscope::SeaPerEvaluation;
  periscope::ReplicateStudy a;
  a.case_name = "ss3_head";
  a.optimiser = "cobyla";
  a.protocols = {DistributionOfRatios(SeaPerEvaluation::kFixed, {0.9, 1.0, 0.95, 0.97}),
                 DistributionOfRatios(SeaPerEvaluation::kRedraw, {0.1, 0.3, 0.15, 0.25})};
  nlohmann::json rep;
  ReplicateMarkdown(a, 0.2, periscope::BestPlacing(0.2, a), {periscope::CalibrationMode::kPerCase, 1, 1}, &rep);
  const std::filesystem::path dir = test_support::TempPath("full_study");
  std::filesystem::create_directories(dir / "table15");
  std::ofstream(dir / "study.json") << R"({"commit": "abcdef1234567890", "replicates": 4})";
  std::ofstream(dir / "table15/result.json")
      << nlohmann::json{{"optimisation", {{"cases", {{{"case", "ss3_head"}, {"calibration_mode", "per_case"},
                                                      {"calibration", {{"converged", true}}},
                                                      {"replicates", rep}}}}}}}.dump();
  const FullStudy st = ReadFullStudy(dir.string(), "table15");
  ASSERT_EQ(st.cases.size(), 1u);
  const FullStudyCase& c = st.cases[0];
  EXPECT_EQ(c.replicates, 4);
  EXPECT_DOUBLE_EQ(c.protocols.at("redraw").printed_percentile, 50.0);
  EXPECT_DOUBLE_EQ(c.protocols.at("fixed").printed_percentile, 0.0);
  EXPECT_EQ(c.verdict_protocol, "redraw");
  nlohmann::json j;
  const std::string md = FullStudyCaseMarkdown(st, c, &j);
  EXPECT_NE(md.find("from the full-size study at commit abcdef123456 (R = 4"), std::string::npos) << md;
  EXPECT_NE(md.find("at percentile 50 of the 4 replicates"), std::string::npos) << md;
  EXPECT_NE(md.find("below every one of the 4 replicates"), std::string::npos) << md;
  EXPECT_EQ(j.at("percentile_redraw"), 50.0);
  // Table 18: the same from the study, beside the reduced run's section.
  nlohmann::json t18;
  const std::string sec = ProtocolVerdictSection(
      {{15, "ss3_head", 0.2, &a, dir.string(), "per_case", "", periscope::BestPlacing(0.2, a)}}, {}, &t18);
  EXPECT_NE(sec.find("### The verdict from the full-size study at commit abcdef123456"), std::string::npos) << sec;
  EXPECT_EQ(t18.at("full_study").at("placed_by_redraw"), 1);
  EXPECT_EQ(t18.at("full_study").at("rows")[0].at("percentile_fixed"), 0.0);
  // A study folder without its table is bad input naming the file.
  EXPECT_THROW(ReadFullStudy(dir.string(), "table16"), InputError);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace smc::runner
