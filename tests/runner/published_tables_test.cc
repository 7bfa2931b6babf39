// The published-number diffs of Tables 13-14, the printed laws and the gain audit,
// as tests: a regression in any reproduced cell fails CI.
#include <gtest/gtest.h>

#include <set>

#include "pipeline/runner/job.h"
#include "tests/runner/shipped_scenarios.h"

namespace smc::runner {
namespace {

using test_support::RunScenarioNamed;

double Dev(const nlohmann::json& cell) {
  const auto& d = cell["deviation_percent"];
  return d.is_number() ? d.get<double>() : 1e9;
}

// Table 14, eta = 0, z': 3.03 % as printed. The linear law alone (no switching term)
// with the printed coefficients gives 0.6147 against 0.5966; no reading of the
// printed K or of Eq. 177/183 closes it (see reports/table14/table.md). The test pins
// it so that it can neither grow nor vanish unnoticed.
bool KnownGap(const std::string& table, const nlohmann::json& cell) {
  return table == "table14" && cell["quantity"] == "zdot_ss" &&
         cell["eta_over_eta_crit"].get<double>() == 0.0;
}

class SteadyStateTable : public testing::TestWithParam<std::string> {};

TEST_P(SteadyStateTable, EveryAsPrintedCellWithin3PercentOfThePublishedOne) {
  const JobOutput out = RunScenarioNamed(GetParam());
  ASSERT_FALSE(out.solver_failures);
  const auto& cells = out.result["steady_state"]["comparison"];
  int compared = 0;
  for (const auto& cell : cells) {
    if (!cell.contains("published")) continue;
    ++compared;
    if (KnownGap(GetParam(), cell)) {
      EXPECT_GT(Dev(cell), 3.0);
      EXPECT_LT(Dev(cell), 3.1);
      continue;
    }
    EXPECT_LE(Dev(cell), 3.0) << cell.dump();
  }
  EXPECT_EQ(compared, 31);  // eta_crit + 5 rows x 6 quantities
}

INSTANTIATE_TEST_SUITE_P(Published, SteadyStateTable, testing::Values("table13", "table14"));

TEST(SteadyStateTable, Table14HalfCriticalRowIsFlaggedAsTheOtherBranch) {
  const JobOutput out = RunScenarioNamed("table14");
  int cells = 0;
  double printed_zdot = 0.0;
  for (const auto& cell : out.result["steady_state"]["comparison"]) {
    if (!cell.contains("eta_over_eta_crit") || cell["eta_over_eta_crit"].get<double>() != 0.5) continue;
    if (cell["quantity"] == "theta_ss_deg") {
      ++cells;
      EXPECT_NE(cell["flag"].get<std::string>().find("other saturated branch"), std::string::npos);
    }
    if (cell["quantity"] == "zdot_ss") printed_zdot = cell["published"].get<double>();
  }
  EXPECT_EQ(cells, 1);
  ASSERT_GT(printed_zdot, 0.0);
  // and the consistent branch drifts more slowly than the printed one (docs/decoding.md, errata)
  int rows = 0;
  for (const auto& row : out.result["steady_state"]["rows"])
    if (row["eta_over_eta_crit"].get<double>() == 0.5 && row["mode"] == "consistent") {
      ++rows;
      EXPECT_LT(row["zdot_ss"].get<double>(), printed_zdot);
    }
  EXPECT_EQ(rows, 1);
}

TEST(SteadyStateTable, Table14DeltaPartsBecauseEq177DropsCosTheta) {
  const JobOutput out = RunScenarioNamed("table14");
  int cells = 0;
  for (const auto& cell : out.result["steady_state"]["comparison"])
    if (cell["quantity"] == "delta_ss" && cell["eta_over_eta_crit"].get<double>() == 2.0) {
      ++cells;
      EXPECT_NE(cell["flag"].get<std::string>().find("Eq. 177 drops the cos(theta)"), std::string::npos);
    }
  EXPECT_EQ(cells, 1);
}

TEST(ControlLaws, EveryPrintedCoefficientWithin2PercentOrItsPrintedDigits) {
  const JobOutput out = RunScenarioNamed("control_laws");
  ASSERT_FALSE(out.solver_failures);
  ASSERT_EQ(out.result["designs"].size(), 4u);
  for (const auto& d : out.result["designs"]) EXPECT_LE(d["max_deviation_percent"].get<double>(), 2.0) << d["name"];
  EXPECT_EQ(out.cells_exceeding, 0);
  EXPECT_EQ(out.cells_compared, 44);
}

TEST(GainAudit, FlagsExactlyTheMisprintsItCanProve) {
  const JobOutput out = RunScenarioNamed("gain_audit");
  ASSERT_EQ(out.result["audit"].size(), 24u);
  std::set<std::string> misprints, via_printed_Ks;
  for (const auto& a : out.result["audit"]) {
    const std::string id = a["table"].get<std::string>() + "." + a["stage"].get<std::string>() +
                           "." + a["case"].get<std::string>();
    if (a["flag"] == "MISPRINT") misprints.insert(id);
    if (a["flag"] == "ok with the printed Ks") via_printed_Ks.insert(id);
  }
  EXPECT_EQ(misprints, (std::set<std::string>{"table16.optimized.ss4_beam", "table17.optimized.ss4_beam"}));
  EXPECT_EQ(via_printed_Ks, (std::set<std::string>{"table17.optimized.ss3_head"}));
}

}  // namespace
}  // namespace smc::runner
