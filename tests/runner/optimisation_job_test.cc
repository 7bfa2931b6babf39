// The optimisation job on a reduced scenario (one case, short protocols, few evaluations):
// result.json holds per case the initial and optimised designs, the three metrics, the
// optimiser status and evaluation count and the calibration with its inputs; a figure
// scenario reuses the table's optimum; bad keys fail with the key named.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "pipeline/common/input_error.h"
#include "pipeline/runner/job.h"
#include "tests/runner/reduced_scenarios.h"

namespace smc::runner {
namespace {
namespace fs = std::filesystem;

using test_support::kReducedProtocol;

std::string TableText(const std::string& extra_opt = "") {
  const std::string root = SMC_SOURCE_ROOT;
  return "name: t15_reduced\nkind: optimisation\ndescription: reduced Table 15\n"
         "model: " +
         root + "/models/suboff_6kt.yaml\nreference: " + root +
         "/reference/thesis_tables.yaml\ntable: 15\nscheme: smc_basic\n"
         "waves:\n  components: 12\n  seed_base: 1\n  cases: [ss3_head]\n"
         "calibration:\n  protocol:" +
         kReducedProtocol +
         "  mean_tolerance_ft: 0.01\n  rms_tolerance_ft: 0.01\n  max_iterations: 2\n"
         "  designs:\n    ss3_head: {S_lower: [[-0.0985, 1.7281], [0.0170, -0.0985]], eta: [0.05, "
         "0.05], phi: [1, 1],"
         " H_F_klb: [20, 0], mean_depth_ft: 53.46, rms_error_ft: 1.48}\n"
         "optimisation:\n  objective: rms_about_mean\n  max_real_eigenvalue: -0.01\n"
         "  search_protocol:" +
         std::string(kReducedProtocol) + "  reporting_protocol:" + kReducedProtocol +
         "  max_evaluations: 6\n  xtol_rel_scaled: 1.0e-3\n  initial_step_scaled: 1.0\n  threads: "
         "2\n" +
         extra_opt +
         "realisation_spread:\n  realisations: 3\n  seed_stride: 1000\n"
         "initial_designs:\n  ss3_head: {S_lower: [[-0.0985, 1.7281], [0.0170, -0.0985]], eta: "
         "[0.05, 0.05], phi: [1, 1],"
         " H_F_klb: [20, 0]}\n";
}

fs::path WriteOptimisationScenario(const std::string& name, const std::string& text) {
  return test_support::WriteScenario("smc_optimisation_job_test", name, text);
}

TEST(OptimisationJob, ResultJsonHoldsTheDesignsMetricsStatusAndCalibration) {
  const auto s =
      scenario::LoadScenario(WriteOptimisationScenario("t15_reduced.yaml", TableText()).string());
  const JobOutput o = RunJob(s);
  const auto& cases = o.result.at("optimisation").at("cases");
  ASSERT_EQ(cases.size(), 1u);
  const auto& c = cases[0];
  EXPECT_EQ(c.at("case"), "ss3_head");
  for (const char* stage : {"initial", "optimised"}) {
    ASSERT_TRUE(c.contains(stage));
    EXPECT_TRUE(c.at(stage).contains("design"));
    for (const char* m : {"mean_depth_ft", "rms_error_ft", "max_error_ft"})
      EXPECT_TRUE(c.at(stage).at("metrics").contains(m)) << stage << " " << m;
  }
  EXPECT_TRUE(c.at("optimiser").at("status").get<std::string>().rfind("NLOPT_", 0) == 0);
  EXPECT_LE(c.at("optimiser").at("evaluations").get<int>(), 6);
  // Every evaluation of the search is in its trace, the first one the initial design.
  EXPECT_EQ(c.at("search_protocol").at("evaluations"), c.at("optimiser").at("evaluations"));
  EXPECT_TRUE(c.at("calibration").contains("inputs"));
  EXPECT_TRUE(c.at("calibration").at("inputs").contains("target"));
  EXPECT_TRUE(c.contains("printed_optimised_in_rebuilt_sea"));
  EXPECT_LE(c.at("optimised").at("metrics").at("rms_error_ft").get<double>(),
            c.at("initial").at("metrics").at("rms_error_ft").get<double>() + 1e-9);
  EXPECT_NE(o.markdown.find("ss3_head"), std::string::npos);
  EXPECT_NE(o.markdown.find("PREDICTION"), std::string::npos);

  // The realisation spread: member 0 is the case's own realisation, so its numbers are the
  // table's; the other members are other seeds.
  const auto& sp = c.at("realisation_spread");
  EXPECT_EQ(sp.at("seeds"), nlohmann::json({1, 1001, 2001}));
  ASSERT_EQ(sp.at("printed_initial").at("members").size(), 3u);
  EXPECT_EQ(sp.at("printed_initial").at("members")[0].at("rms_error_ft"),
            c.at("initial").at("metrics").at("rms_error_ft"));
  EXPECT_EQ(sp.at("pipeline_optimised").at("members")[0].at("rms_error_ft"),
            c.at("optimised").at("metrics").at("rms_error_ft"));
  EXPECT_NE(sp.at("printed_initial").at("members")[1].at("rms_error_ft"),
            sp.at("printed_initial").at("members")[0].at("rms_error_ft"));
  EXPECT_TRUE(sp.at("printed_initial").at("rms_error_ft").contains("p90"));
  EXPECT_NE(o.markdown.find("Realisation spread"), std::string::npos);

  // A figure over the same table: the same optimum (cached), a PNG and the CSV columns.
  const std::string fig = std::string("name: f37_reduced\nkind: optimisation\ndescription: reduced\n") +
                          "model: " + SMC_SOURCE_ROOT + "/models/suboff_6kt.yaml\nfigure: 37\n"
                          "sources: [t15_reduced.yaml]\ncase: ss3_head\n";
  const JobOutput f =
      RunJob(scenario::LoadScenario(WriteOptimisationScenario("f37_reduced.yaml", fig).string()));
  EXPECT_EQ(f.figures, std::vector<std::string>{"figure37.png"});
  EXPECT_EQ(f.result.at("figure").at("optimiser").at("evaluations"),
            c.at("optimiser").at("evaluations"));
  EXPECT_EQ(f.result.at("figure").at("optimised").at("design"), c.at("optimised").at("design"));
}

TEST(OptimisationJob, UnknownOptimisationKeyIsNamed) {
  // Caught when the scenario is loaded, before any job runs or any report is written.
  try {
    scenario::LoadScenario(
        WriteOptimisationScenario("bad.yaml", TableText("  max_evalutions: 3\n")).string());
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("max_evalutions"), std::string::npos) << e.what();
  }
}


// Two cases optimised on one thread and on two, each in a fresh process (so that no cache
// is shared): the optimisation numbers are identical.
TEST(OptimisationJob, OneThreadAndTwoGiveIdenticalOptima) {
  auto variant = [](const std::string& threads) {
    std::string t = TableText();
    auto replace = [&t](const std::string& from, const std::string& to) {
      const auto pos = t.find(from);
      ASSERT_NE(pos, std::string::npos) << from;
      t.replace(pos, from.size(), to);
    };
    replace("cases: [ss3_head]", "cases: [ss3_head, ss3_beam]");
    replace("mean_depth_ft: 53.46, rms_error_ft: 1.48}\n",
            "mean_depth_ft: 53.46, rms_error_ft: 1.48}\n    ss3_beam: {S_lower: [[-0.0985, 1.7281], "
            "[0.0170, -0.0985]], eta: [0.05, 0.05], phi: [1, 1], H_F_klb: [20, 0], "
            "mean_depth_ft: 49.55, rms_error_ft: 3.37}\n");
    t += "  ss3_beam: {S_lower: [[-0.0985, 1.7281], [0.0170, -0.0985]], eta: [0.05, 0.05], "
         "phi: [1, 1], H_F_klb: [20, 0]}\n";
    replace("threads: 2", "threads: " + threads);
    return t;
  };
  nlohmann::json results[2];
  const char* threads[] = {"1", "2"};
  for (int k = 0; k < 2; ++k) {
    const fs::path scenario = WriteOptimisationScenario(
        std::string("t15_threads") + threads[k] + ".yaml", variant(threads[k]));
    const fs::path out = scenario.parent_path() / (std::string("out_threads") + threads[k]);
    fs::remove_all(out);
    const std::string cmd = std::string(SMC_REPRO_BIN) + " run --scenario " + scenario.string() +
                            " --out " + out.string() + " > /dev/null 2>&1";
    const int status = std::system(cmd.c_str());
    ASSERT_TRUE(WIFEXITED(status));
    ASSERT_LE(WEXITSTATUS(status), 1);  // 1: the reduced calibration may not converge (reported)
    std::ifstream in(out / "result.json");
    results[k] = nlohmann::json::parse(in).at("optimisation");
  }
  ASSERT_EQ(results[0].at("cases").size(), 2u);
  EXPECT_EQ(results[0].dump(), results[1].dump());
}

}  // namespace
}  // namespace smc::runner
