// The approach job (Figures 35-36) on a reduced copy of scenarios/figure35.yaml: a small
// calibration grid, 12 wave components, three realisations. result.json holds the run's
// observations and their spread over the realisations (member 0 is the run itself); the report
// checks the chapter's observations and draws the figure.
#include <gtest/gtest.h>

#include <fstream>
#include <iterator>

#include "pipeline/runner/job.h"
#include "pipeline/scenario/scenario.h"
#include "tests/runner/reduced_scenarios.h"

namespace smc::runner {
namespace {

std::string Reduced() {
  std::ifstream in(std::string(SMC_SOURCE_ROOT) + "/scenarios/figure35.yaml");
  std::string t(std::istreambuf_iterator<char>(in), {});
  auto replace = [&t](const std::string& from, const std::string& to) {
    const auto pos = t.find(from);
    EXPECT_NE(pos, std::string::npos) << from;
    if (pos != std::string::npos) t.replace(pos, from.size(), to);
  };
  const std::string root = SMC_SOURCE_ROOT;
  replace("model: ../models/suboff_6kt.yaml", "model: " + root + "/models/suboff_6kt.yaml");
  replace("reference: ../reference/thesis_tables.yaml", "reference: " + root + "/reference/thesis_tables.yaml");
  replace("components: 32", "components: 12");
  replace("a_points: 10", "a_points: 2");
  replace("b_points: 4", "b_points: 2");
  replace("refine_starts: 2", "refine_starts: 0");
  replace("realisations: 16", "realisations: 3");
  return t;
}

TEST(ApproachJob, ObservationsTheirSpreadAndTheFigure) {
  const auto path =
      test_support::WriteScenario("smc_approach_job_test", "f35_reduced.yaml", Reduced());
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
