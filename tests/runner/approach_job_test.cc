// The approach job (Figures 35-36) on a reduced copy of scenarios/figure35.yaml in the sea of
// table15.yaml (uncalibrated: calibration.mode none), 12 wave components, three realisations. result.json holds the run's
// observations and their spread over the realisations (member 0 is the run itself); the report
// checks the chapter's observations and draws the figure.
#include <gtest/gtest.h>

#include <fstream>
#include <iterator>
#include <utility>
#include <vector>

#include "pipeline/runner/job.h"
#include "pipeline/scenario/scenario.h"
#include "tests/runner/reduced_scenarios.h"
#include "tests/support/referenced_scenarios.h"

namespace smc::runner {
namespace {

// `text` with each of `edits` (from, to) applied once; a `from` that is not there is a failure.
std::string Edited(std::string text, const std::vector<std::pair<std::string, std::string>>& edits) {
  for (const auto& [from, to] : edits) {
    const auto pos = text.find(from);
    EXPECT_NE(pos, std::string::npos) << from;
    if (pos != std::string::npos) text.replace(pos, from.size(), to);
  }
  return text;
}

std::string Read(const std::string& path) {
  std::ifstream in(path);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

const std::string kRoot = SMC_SOURCE_ROOT;

// A shipped scenario's text with absolute model and reference paths.
std::string Absolute(const std::string& text) {
  return Edited(text, {{"model: ../models/", "model: " + kRoot + "/models/"},
                       {"reference: ../reference/", "reference: " + kRoot + "/reference/"}});
}

// figure35.yaml with 3 realisations, beside the scenarios it names (sea_from: table15.yaml,
// whose calibration.score names figure35.yaml): the sea of table15.yaml with 12 wave components.
std::filesystem::path WriteReduced() {
  const std::string f35 = kRoot + "/scenarios/figure35.yaml";
  const auto path = test_support::WriteScenario(
      "smc_approach_job_test", "f35_reduced.yaml",
      Edited(Absolute(Read(f35)), {{"realisations: 16", "realisations: 3"}}));
  test_support::WriteScenario("smc_approach_job_test", "table15.yaml",
                              Edited(Absolute(Read(kRoot + "/scenarios/table15.yaml")),
                                     {{"components: 32", "components: 12"}}));
  test_support::CopyReferencedScenarios(f35, path, Absolute);
  return path;
}

TEST(ApproachJob, ObservationsTheirSpreadAndTheFigure) {
  const auto path = WriteReduced();
  const JobOutput o = RunJob(scenario::LoadScenario(path.string()));
  const auto& a = o.result.at("approach");
  ASSERT_TRUE(a.at("ok").get<bool>()) << o.markdown;
  EXPECT_EQ(o.figures, std::vector<std::string>{"figure35.png"});
  EXPECT_EQ(o.cells_compared, 4);
  const auto& sp = a.at("realisation_spread");
  EXPECT_EQ(sp.at("realisations"), 3);
  ASSERT_EQ(sp.at("members").size(), 3u);
  EXPECT_EQ(sp.at("members")[0].at("seed"), 1);
  EXPECT_EQ(sp.at("members")[1].at("seed"), 1001);
  // Member 0 is the run of the figure.
  ASSERT_TRUE(sp.at("members")[0].at("ok").get<bool>());
  EXPECT_EQ(sp.at("members")[0].at("mean_depth_ft"), a.at("mean_depth_ft"));
  EXPECT_EQ(sp.at("members")[0].at("max_theta_deg"), a.at("max_theta_deg"));
  EXPECT_LE(sp.at("mean_depth_ft").at("min").get<double>(), a.at("mean_depth_ft").get<double>());
  EXPECT_GE(sp.at("mean_depth_ft").at("max").get<double>(), a.at("mean_depth_ft").get<double>());
  EXPECT_NE(o.markdown.find("## Over 3 realisations of the sea"), std::string::npos);
  EXPECT_NE(o.markdown.find("## Checks against the chapter"), std::string::npos);
}

}  // namespace
}  // namespace smc::runner
