// The Table 18 job (comparison_summary) on reduced scenarios: one case, short protocols, a few
// evaluations per optimisation, three realisations. result.json holds the six rows with the
// published value, the reproduced optimum, its factor and its realisation spread; the claims
// are counted on the one realisation and on the realisations' means; the report says which
// numbers are predictions.
#include <gtest/gtest.h>

#include <sstream>
#include <string>
#include <vector>

#include <filesystem>
#include <fstream>

#include "pipeline/runner/job.h"
#include "tests/runner/reduced_scenarios.h"
#include "pipeline/scenario/scenario.h"

namespace smc::runner {
namespace {

// The verdicts in column `column` (1-based between the bars) of the claims table of table.md.
struct ClaimVerdicts {
  int agrees = 0, differs = 0, not_checked = 0;
};
ClaimVerdicts CountVerdicts(const std::string& markdown, int column) {
  ClaimVerdicts v;
  const std::size_t from = markdown.find("## The chapter's claims, case by case");
  if (from == std::string::npos) return v;
  const std::size_t to = markdown.find("\n## ", from + 1);
  std::istringstream in(markdown.substr(from, to == std::string::npos ? std::string::npos : to - from));
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("| ", 0) != 0) continue;
    std::vector<std::string> cells;
    std::istringstream row(line);
    for (std::string cell; std::getline(row, cell, '|');) cells.push_back(cell);
    if (static_cast<int>(cells.size()) <= column) continue;
    const std::string c = cells[column];
    if (c == " agrees ") ++v.agrees;
    if (c == " DIFFERS ") ++v.differs;
    if (c == " not checked ") ++v.not_checked;
  }
  return v;
}
namespace fs = std::filesystem;

using test_support::kReducedProtocol;

std::string Head(const std::string& name, int table, const std::string& scheme) {
  const std::string root = SMC_SOURCE_ROOT;
  return "name: " + name + "\nkind: optimisation\ndescription: reduced\nmodel: " + root +
         "/models/suboff_6kt.yaml\nreference: " + root + "/reference/thesis_tables.yaml\ntable: " +
         std::to_string(table) + "\nscheme: " + scheme + "\n";
}

std::string Optimisation(const std::string& objective) {
  return "optimisation:\n  objective: " + objective +
         "\n  max_real_eigenvalue: -0.01\n  search_protocol:" + kReducedProtocol +
         "  reporting_protocol:" + kReducedProtocol +
         "  max_evaluations: 3\n  xtol_rel_scaled: 1.0e-3\n  initial_step_scaled: 1.0\n  threads: "
         "2\n"
         "realisation_spread:\n  realisations: 3\n  seed_stride: 1000\n";
}

fs::path WriteSummaryScenario(const std::string& name, const std::string& text) {
  return test_support::WriteScenario("smc_summary_job_test", name, text);
}

TEST(SummaryJob, RowsFactorsSpreadAndClaimsOnReducedScenarios) {
  const std::string design = "{S_lower: [[-0.0985, 1.7281], [0.0170, -0.0985]], eta: [0.05, 0.05], phi: [1, 1], H_F_klb: [20, 0]";
  WriteSummaryScenario(
      "s15.yaml", Head("s15", 15, "smc_basic") +
                      "waves:\n  components: 12\n  seed_base: 1\n  cases: [ss3_head]\n"
                      "calibration:\n  protocol:" +
                      kReducedProtocol +
                      "  mean_tolerance_ft: 0.01\n  rms_tolerance_ft: 0.01\n  max_iterations: 2\n"
                      "  designs:\n    ss3_head: " +
                      design + ", mean_depth_ft: 53.46, rms_error_ft: 1.48}\n" +
                      Optimisation("rms_about_mean") + "initial_designs:\n  ss3_head: " + design +
                      "}\n");
  WriteSummaryScenario("s16.yaml", Head("s16", 16, "smc_feedforward") + "sea_from: s15.yaml\n" +
                                       Optimisation("rms_about_command") +
                                       "initial_designs:\n  ss3_head: " + design +
                                       ", w_co_rad_s: 0.25}\n");
  WriteSummaryScenario(
      "s17.yaml",
      Head("s17", 17, "smc_integral") + "sea_from: s15.yaml\n" + Optimisation("rms_about_command") +
          "initial_designs:\n  ss3_head: {S_lower: [[-0.1038, 1.7582], [0.0179, -0.1038], "
          "[0.0005, -0.0031]], eta: [0.05, 0.05], phi: [1, 1], H_F_klb: [20, 0]}\n");
  const std::string root = SMC_SOURCE_ROOT;
  std::string nested = kReducedProtocol;  // two more spaces: under full_state.optimisation
  for (std::size_t pos = 0; (pos = nested.find("\n    ", pos)) != std::string::npos; pos += 7)
    nested.replace(pos, 5, "\n      ");
  const std::string t18 =
      "name: s18\nkind: comparison_summary\ndescription: reduced\nmodel: " + root +
      "/models/suboff_6kt.yaml\nreference: " + root + "/reference/thesis_tables.yaml\n"
      "sources: [s15.yaml, s16.yaml, s17.yaml]\nfull_state:\n  H_F_klb: [20, 0]\n  schemes:\n"
      "    full_state: {objective: rms_about_mean, log10_Q: [2, 2, 2, 0], R_diag: [1, 1]}\n"
      "    full_state_feedforward: {objective: rms_about_command, log10_Q: [2, 2, 2, 0], R_diag: [1, 1], w_co_rad_s: 0.25}\n"
      "    full_state_integral: {objective: rms_about_command, log10_Q: [2, 2, 2, 0, -3], R_diag: [1, 1]}\n"
      "  optimisation:\n    max_real_eigenvalue: -0.01\n    search_protocol:" + nested +
      "    reporting_protocol:" + nested +
      "    max_evaluations: 3\n    xtol_rel_scaled: 1.0e-3\n    initial_step_scaled: 1.0\n    threads: 2\n"
      "claims:\n  mean_depth_tolerance_ft: 0.5\nrealisation_spread:\n  realisations: 3\n  seed_stride: 1000\n";
  const JobOutput o =
      RunJob(scenario::LoadScenario(WriteSummaryScenario("s18.yaml", t18).string()));
  const auto& cmp = o.result.at("comparison");
  const auto& rows = cmp.at("rows");
  ASSERT_EQ(rows.size(), 6u);
  for (const auto& r : rows) {
    const auto& c = r.at("cases").at("ss3_head");
    EXPECT_TRUE(c.at("published_rms_error_ft").is_number()) << r.at("row");
    EXPECT_LE(c.at("evaluations").get<int>(), 3);
    const auto& sp = c.at("realisation_spread");
    EXPECT_EQ(sp.at("realisations"), 3);
    // A mean over the realisations exists exactly when some realisation ran.
    EXPECT_EQ(sp.at("rms_error_ft_mean").is_number(), sp.at("failed").get<int>() < 3) << r.at("row");
    if (c.at("optimised").at("rms_error_ft").is_number() && sp.at("rms_error_ft_mean").is_number()) {
      // The mean over the realisations includes member 0, the realisation of the optimum.
      EXPECT_LE(sp.at("rms_error_ft_min").get<double>(), c.at("optimised").at("rms_error_ft").get<double>() + 1e-12);
      EXPECT_GE(sp.at("rms_error_ft_max").get<double>(), c.at("optimised").at("rms_error_ft").get<double>() - 1e-12);
    }
  }
  // One case: three "full state below sliding mode", three "optimisation lowers", two "mean
  // depth error removed" claims; no head/beam or sea-state pairs.
  const int checked = cmp.at("claims_checked").get<int>();
  // The counts are those of the verdict columns of the claims table (one row per claim).
  const ClaimVerdicts one = CountVerdicts(o.markdown, 5), over = CountVerdicts(o.markdown, 7);
  EXPECT_EQ(one.agrees + one.differs + one.not_checked, 8);
  EXPECT_EQ(over.agrees + over.differs + over.not_checked, 8);
  EXPECT_EQ(cmp.at("claims_agree").get<int>(), one.agrees);
  EXPECT_EQ(checked, one.agrees + one.differs);
  const auto& ens = cmp.at("over_realisations");
  EXPECT_EQ(ens.at("realisations"), 3);
  EXPECT_EQ(ens.at("claims_checked").get<int>(), over.agrees + over.differs);
  EXPECT_EQ(ens.at("claims_agree").get<int>(), over.agrees);
  EXPECT_NE(o.markdown.find("verdict (realisations)"), std::string::npos);
  EXPECT_NE(o.markdown.find("## Over 3 realisations"), std::string::npos);
  EXPECT_NE(o.markdown.find("PREDICTION"), std::string::npos);
}

}  // namespace
}  // namespace smc::runner
