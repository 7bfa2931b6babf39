// Bad periscope-depth scenarios (approach and optimisation kinds) are InputErrors that
// name the file, the key and the line, as for every other kind.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "pipeline/common/input_error.h"
#include "pipeline/scenario/optimisation_spec.h"
#include "pipeline/scenario/scenario.h"
#include "tests/scenario/scenario_copies.h"
#include "tests/support/referenced_scenarios.h"

namespace smc::scenario {
namespace {
namespace fs = std::filesystem;

std::string Variant(const std::string& base, const std::string& name, const std::string& from,
                    const std::string& to) {
  std::ifstream in(std::string(SMC_SOURCE_ROOT) + "/scenarios/" + base + ".yaml");
  std::string text(std::istreambuf_iterator<char>(in), {});
  const auto pos = text.find(from);
  EXPECT_NE(pos, std::string::npos) << from;
  if (pos != std::string::npos) text.replace(pos, from.size(), to);
  // A temporary copy of the layout (scenario_copies.h), so relative paths resolve.
  const fs::path dir = copies::ScenarioCopyDir("periscope_scenario_errors");
  const std::string path = (dir / (name + ".yaml")).string();
  std::ofstream(path) << text;
  // The scenarios the variant names (sea_from, sources, approach_from), beside it.
  test_support::CopyReferencedScenarios(fs::path(SMC_SOURCE_ROOT) / "scenarios" / (base + ".yaml"), path);
  return path;
}

int LineOf(const std::string& base, const std::string& needle) {
  std::ifstream in(std::string(SMC_SOURCE_ROOT) + "/scenarios/" + base + ".yaml");
  std::string line;
  for (int n = 1; std::getline(in, line); ++n)
    if (line.find(needle) != std::string::npos) return n;
  return -1;
}

TEST(PeriscopeScenario, UnknownApproachKeyNamesFileKeyAndLine) {
  const std::string path = Variant("figure35", "approach_unknown", "  step_time_s: 20.0",
                                   "  step_time_s: 20.0\n  step_tme_s: 1.0");
  try {
    LoadScenario(path);
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), path);
    EXPECT_EQ(e.key(), "approach.step_tme_s") << e.what();
    EXPECT_EQ(e.line(), LineOf("figure35", "  step_time_s: 20.0") + 1) << e.what();
    EXPECT_NE(std::string(e.what()).find("unknown key"), std::string::npos) << e.what();
  }
}

TEST(PeriscopeScenario, NonFiniteApproachValueIsAnError) {
  const std::string path =
      Variant("figure35", "approach_nan", "  t_end_s: 700.0", "  t_end_s: .nan");
  try {
    LoadScenario(path);
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "approach.t_end_s") << e.what();
    EXPECT_NE(std::string(e.what()).find("finite"), std::string::npos) << e.what();
  }
}

TEST(PeriscopeScenario, OptimisationMaxEvaluationsMustBeAWholeNumber) {
  const std::string path =
      Variant("table17", "optimisation_bad_evals", "  max_evaluations: 120", "  max_evaluations: many");
  try {
    LoadScenario(path);
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_NE(e.key().find("max_evaluations"), std::string::npos) << e.what();
    EXPECT_EQ(e.line(), LineOf("table17", "  max_evaluations: 120")) << e.what();
  }
}

TEST(PeriscopeScenario, RealisationSpreadNeedsAtLeastTwoRealisations) {
  const std::string path =
      Variant("table16", "spread_one_member", "  realisations: 16", "  realisations: 1");
  try {
    LoadScenario(path);
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "realisation_spread.realisations") << e.what();
    EXPECT_EQ(e.line(), LineOf("table16", "  realisations: 16")) << e.what();
    EXPECT_NE(std::string(e.what()).find("[2, 256]"), std::string::npos) << e.what();
  }
}

TEST(PeriscopeScenario, RealisationSpreadUnknownKeyIsAnError) {
  const std::string path =
      Variant("table15", "spread_unknown_key", "  seed_stride: 1000", "  seed_stride: 1000\n  members: 3");
  try {
    LoadScenario(path);
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_NE(e.key().find("members"), std::string::npos) << e.what();
    EXPECT_EQ(e.line(), LineOf("table15", "  seed_stride: 1000") + 1) << e.what();
  }
}

TEST(PeriscopeScenario, SecondOrderMustBeMeanOrSlowlyVarying) {
  const std::string path = Variant("table15", "second_order_bad", "  cases: [ss3_head, ss3_beam, ss4_head, ss4_beam]",
                                   "  cases: [ss3_head, ss3_beam, ss4_head, ss4_beam]\n  second_order: quadratic");
  try {
    LoadScenario(path);
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "waves.second_order") << e.what();
    EXPECT_EQ(e.line(), LineOf("table15", "  cases: [ss3_head, ss3_beam, ss4_head, ss4_beam]") + 1) << e.what();
    EXPECT_NE(std::string(e.what()).find("slowly_varying"), std::string::npos) << e.what();
  }
}

TEST(PeriscopeScenario, TheSlowlyVaryingVariantSetsEveryCaseAndTheTablesDoNot) {
  const OptimisationScenario variant =
      LoadScenario(std::string(SMC_SOURCE_ROOT) + "/scenarios/variants/table15_slowly_varying.yaml")
          .Spec<OptimisationScenario>();
  ASSERT_EQ(variant.sea.cases.size(), 4u);
  for (const auto& c : variant.sea.cases) EXPECT_TRUE(c.slowly_varying_suction) << c.name;
  const OptimisationScenario table =
      LoadScenario(std::string(SMC_SOURCE_ROOT) + "/scenarios/table15.yaml").Spec<OptimisationScenario>();
  for (const auto& c : table.sea.cases) EXPECT_FALSE(c.slowly_varying_suction) << c.name;
  EXPECT_EQ(table.spread.realisations, 16);
  EXPECT_EQ(table.spread.seed_stride, 1000u);
}

TEST(SimulationScenario, ASectionOfAnotherKindIsAnError) {
  const std::string path =
      Variant("figure28", "foreign_section", "name: figure28", "name: figure28\nwaves: {case: ss3_head}");
  try {
    LoadScenario(path);
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "waves") << e.what();
    EXPECT_EQ(e.line(), 2) << e.what();
    EXPECT_NE(std::string(e.what()).find("a section of kind simulation"), std::string::npos);
  }
}

}  // namespace
}  // namespace smc::scenario
