// The verdict per optimiser (docs/periscope_depth.md), from two committed full-size studies (COBYLA
// named by `replicates.full_study`, SQP by `replicates.full_study_sqp`; studies/full_study_report.h), in the
// Table 15-17 paragraphs and in Table 18's section.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "pipeline/studies/full_study_report.h"
#include "pipeline/studies/replicate_report.h"
#include "tests/support/replicate_fixtures.h"
#include "tests/support/scratch_dir.h"

namespace smc::studies {
namespace {

using periscope::SeaPerEvaluation;

using test_support::DistributionOfRatios;

periscope::ReplicateStudy Study(const std::string& optimiser, const std::vector<double>& fixed,
                                const std::vector<double>& redraw) {
  periscope::ReplicateStudy a;
  a.case_name = "ss3_head";
  a.optimiser = optimiser;
  a.protocols = {DistributionOfRatios(SeaPerEvaluation::kFixed, fixed),
                 DistributionOfRatios(SeaPerEvaluation::kRedraw, redraw)};
  return a;
}

// A study folder as its own run writes it: study.json and table15/result.json (replicates per case
// written by ReplicateMarkdown, the report's own form).
std::filesystem::path WriteStudy(const std::string& name, const std::string& commit,
                                 const periscope::ReplicateStudy& a, double printed_ratio) {
  nlohmann::json rep;
  ReplicateMarkdown(a, printed_ratio, periscope::BestPlacing(printed_ratio, a), {}, &rep);
  const std::filesystem::path dir =
      test_support::TempPath("optimiser_verdict") / name;
  std::filesystem::create_directories(dir / "table15");
  std::ofstream(dir / "study.json") << nlohmann::json{{"commit", commit}, {"replicates", 4}}.dump();
  std::ofstream(dir / "table15/result.json")
      << nlohmann::json{{"optimisation", {{"cases", {{{"case", "ss3_head"}, {"calibration_mode", "per_case"},
                                                      {"calibration", {{"converged", false}}},
                                                      {"replicates", rep}}}}}}}.dump();
  return dir;
}

TEST(OptimiserVerdict, ATable15CaseGivesThePercentilesPerOptimiserAndWhetherTheVerdictDependsOnIt) {
  // COBYLA: 0.2 inside fixed (percentile 50), below redraw; SQP: below fixed, inside redraw.
  const auto cobyla = WriteStudy("cobyla", "1111111111111111", Study("cobyla", {0.1, 0.3, 0.15, 0.25}, {0.5, 0.6, 0.7, 0.8}), 0.2);
  const auto sqp = WriteStudy("sqp", "2222222222222222", Study("sqp", {0.5, 0.6, 0.7, 0.8}, {0.1, 0.3, 0.15, 0.25}), 0.2);
  const std::optional<FullStudy> a = OptionalFullStudy(cobyla.string(), "table15");
  const std::optional<FullStudy> b = OptionalFullStudy(sqp.string(), "table15");
  ASSERT_TRUE(a && b);
  nlohmann::json j;
  const std::string md = SqpStudyCaseMarkdown(a, b, sqp.string(), "ss3_head", &j);
  EXPECT_NE(md.find("**Verdict from the full-size study at commit 222222222222 (R = 4"), std::string::npos) << md;
  EXPECT_NE(md.find("COBYLA (R = 4, commit 111111111111) 50 under `fixed`, 0 under `redraw`, placed best by `fixed`; "
                    "SQP (R = 4, commit 222222222222) 0 under `fixed`, 50 under `redraw`, placed best by `redraw`. "
                    "The verdict DEPENDS on the optimiser"),
            std::string::npos)
      << md;
  EXPECT_TRUE(j.at("per_optimiser").at("depends_on_optimiser").get<bool>());
  EXPECT_EQ(j.at("per_optimiser").at("per_optimiser")[1].at("percentile_redraw"), 50.0);
  EXPECT_EQ(j.at("full_study_sqp").at("commit"), "2222222222222222");

  // Table 18: the same per table and case, counted.
  const periscope::ReplicateStudy own = Study("cobyla", {0.1, 0.3}, {0.5, 0.6});
  PlacedRatio p{15, "ss3_head", 0.2, &own, cobyla.string(), "per_case", sqp.string(), periscope::BestPlacing(0.2, own)};
  nlohmann::json t18;
  const std::string sec = ProtocolVerdictSection({p}, {}, &t18);
  EXPECT_NE(sec.find("### The verdict per optimiser"), std::string::npos) << sec;
  EXPECT_NE(sec.find("| 15 | ss3_head | 0.200 | COBYLA | 50 | 0 | fixed | SQP | 0 | 50 | redraw | yes |"), std::string::npos)
      << sec;
  EXPECT_NE(sec.find("The verdict depends on the optimiser in 1 of 1 cases (Table 15 ss3_head)"), std::string::npos) << sec;
  EXPECT_NE(sec.find("Calibration mode of every verdict above: `per_case`"), std::string::npos) << sec;
  EXPECT_NE(sec.find("Optimiser: SQP only (the study's"), std::string::npos) << sec;
  EXPECT_EQ(t18.at("per_optimiser").at("depends_on_optimiser"), 1);
  EXPECT_EQ(t18.at("per_optimiser").at("rows")[0].at("sqp").at("verdict"), "redraw");
  EXPECT_EQ(t18.at("full_study_sqp").at("commit"), "2222222222222222");
  std::filesystem::remove_all(cobyla.parent_path());
}

TEST(OptimiserVerdict, TheSameVerdictDoesNotDependAndOutsideEverySearchOfBothIsUnexplained) {
  const auto cobyla = WriteStudy("c2", "aaaaaaaaaaaa", Study("cobyla", {0.5, 0.6, 0.7, 0.8}, {0.4, 0.6, 0.9, 0.8}), 0.1);
  const auto sqp = WriteStudy("s2", "bbbbbbbbbbbb", Study("sqp", {0.3, 0.6, 0.7, 0.8}, {0.5, 0.6, 0.4, 0.8}), 0.1);
  const std::optional<FullStudy> a = OptionalFullStudy(cobyla.string(), "table15");
  const std::optional<FullStudy> b = OptionalFullStudy(sqp.string(), "table15");
  ASSERT_TRUE(a && b);
  const std::vector<StudyCase> per = {{&*a, a->Find("ss3_head")}, {&*b, b->Find("ss3_head")}};
  EXPECT_FALSE(VerdictDependsOnOptimiser(per));
  EXPECT_TRUE(NoProtocolExplains(per));
  nlohmann::json j;
  const std::string md = OptimiserVerdictMarkdown(per, &j);
  EXPECT_NE(md.find("The verdict does not depend on the optimiser. No protocol here explains the printed ratio "
                    "under either optimiser."),
            std::string::npos)
      << md;
  // One study only: no per-optimiser line, and a case missing from a study is not "unexplained".
  EXPECT_EQ(OptimiserVerdictMarkdown({per[0], {&*b, nullptr}}, &j), "");
  EXPECT_FALSE(NoProtocolExplains({per[0], {&*b, nullptr}}));

  const periscope::ReplicateStudy own = Study("cobyla", {0.5, 0.6}, {0.5, 0.6});
  nlohmann::json t18;
  const std::string sec =
      ProtocolVerdictSection(
          {PlacedRatio{15, "ss3_head", 0.1, &own, cobyla.string(), "shared", sqp.string(), periscope::BestPlacing(0.1, own)}},
          {}, &t18);
  EXPECT_NE(sec.find("No protocol explains the printed ratio under either optimiser in 1 (Table 15 ss3_head)"),
            std::string::npos)
      << sec;
  EXPECT_NE(sec.find("Calibration mode of every verdict above: `shared`."), std::string::npos) << sec;
  std::filesystem::remove_all(cobyla.parent_path());
}

TEST(OptimiserVerdict, ANamedButAbsentSqpStudyIsASentence) {
  nlohmann::json j;
  const std::string missing = test_support::TempPath("no_such_sqp_study").string();
  EXPECT_FALSE(OptionalFullStudy(missing, "table15"));
  const std::string md = SqpStudyCaseMarkdown(std::nullopt, std::nullopt, missing, "ss3_head", &j);
  EXPECT_NE(md.find("`replicates.full_study_sqp` (`" + missing + "`) is not in this checkout"), std::string::npos) << md;
  EXPECT_EQ(SqpStudyCaseMarkdown(std::nullopt, std::nullopt, "", "ss3_head", &j), "");
  // Table 18 without both studies: no per-optimiser section.
  const periscope::ReplicateStudy own = Study("cobyla", {0.5, 0.6}, {0.5, 0.6});
  nlohmann::json t18;
  const std::string sec = ProtocolVerdictSection(
      {PlacedRatio{15, "ss3_head", 0.1, &own, "", "per_case", missing, periscope::BestPlacing(0.1, own)}}, {}, &t18);
  EXPECT_EQ(sec.find("The verdict per optimiser"), std::string::npos) << sec;
  EXPECT_FALSE(t18.contains("per_optimiser"));
}

}  // namespace
}  // namespace smc::studies
