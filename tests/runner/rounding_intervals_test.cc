// Tables 13-14: every steady-state cell with its rounding interval (docs/steady_states.md).
#include <gtest/gtest.h>

#include "pipeline/runner/job.h"
#include "tests/runner/shipped_scenarios.h"

namespace smc::runner {
namespace {

using test_support::RunScenarioNamed;

class RoundingIntervals : public testing::TestWithParam<std::string> {};

TEST_P(RoundingIntervals, EveryPublishedCellIsPlacedAgainstAnIntervalAroundTheReproducedOne) {
  const JobOutput out = RunScenarioNamed(GetParam());
  const auto& ss = out.result["steady_state"];
  ASSERT_TRUE(ss["rounding"]["ok"].get<bool>()) << ss["rounding"].dump();
  EXPECT_EQ(ss["rounding"]["coefficients_moved"].get<int>(), 15);
  int placed = 0;
  for (const auto& cell : ss["comparison"]) {
    if (!cell.contains("published")) continue;
    ASSERT_TRUE(cell.contains("rounding_interval")) << cell.dump();
    ASSERT_TRUE(cell.contains("inside_rounding")) << cell.dump();
    ++placed;
    const auto& iv = cell["rounding_interval"];
    if (!iv["low"].is_number()) continue;  // an infinite (drifting) cell
    const double lo = iv["low"].get<double>(), hi = iv["high"].get<double>();
    const double v = cell["as_printed"].get<double>();
    EXPECT_LE(lo, v);
    EXPECT_GE(hi, v);
  }
  EXPECT_EQ(placed, 31);
  // Golden text: the dominant coefficient's precision is computed from its printed text.
  EXPECT_NE(out.markdown.find("moves a cell most: A(q,w) (in 21 of them); A(q,w) is printed as "
                              "0.0006, one significant digit, so its rounding alone is +-8 %."),
            std::string::npos);
}

INSTANTIATE_TEST_SUITE_P(Published, RoundingIntervals, testing::Values("table13", "table14"));

// The one cell outside 3 %: z' at eta = 0 of Table 14 is 0.6147 as printed against 0.5966
// published, a cancellation (z' = w cos(theta) - u sin(theta)); within the rounding of the
// printed coefficients the published value is reached.
TEST(RoundingIntervals, Table14ZdotAtEtaZeroAgreesWithinTheRounding) {
  const JobOutput out = RunScenarioNamed("table14");
  int found = 0;
  for (const auto& cell : out.result["steady_state"]["comparison"]) {
    if (!cell.contains("eta_over_eta_crit") || cell["quantity"] != "zdot_ss" ||
        cell["eta_over_eta_crit"].get<double>() != 0.0)
      continue;
    ++found;
    EXPECT_FALSE(cell["within"].get<bool>());  // still outside the 3 % tolerance
    EXPECT_TRUE(cell["inside_rounding"].get<bool>());
    const double lo = cell["rounding_interval"]["low"].get<double>();
    EXPECT_LT(lo, cell["published"].get<double>());
    EXPECT_NE(cell["flag"].get<std::string>().find("inside the rounding interval"), std::string::npos);
  }
  EXPECT_EQ(found, 1);
}

}  // namespace
}  // namespace smc::runner
