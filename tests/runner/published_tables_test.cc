// The published-number diffs of the printed laws and the gain audit through their jobs, as
// tests: a regression in any reproduced cell fails CI. Tables 13-14 are tested on the stage's
// comparison in tests/steady_state/published_steady_test.cc.
#include <gtest/gtest.h>

#include <set>

#include "pipeline/runner/job.h"
#include "tests/runner/shipped_scenarios.h"

namespace smc::runner {
namespace {

using test_support::RunScenarioNamed;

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
