// Bad scenarios: every defect is an InputError naming the file, the key, the line
// and what was expected; the runner exits 2 and writes nothing.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "pipeline/common/input_error.h"
#include <nlohmann/json.hpp>

#include "pipeline/scenario/scenario.h"
#include "tests/scenario/scenario_copies.h"

namespace smc::scenario {
namespace {
namespace fs = std::filesystem;

// Writes a variant of scenarios/table13.yaml into a temporary copy of the layout
// (scenario_copies.h, so that its relative model and reference paths resolve); its path.
std::string Table13Variant(const std::string& name, const std::string& from,
                           const std::string& to) {
  std::string text = copies::ReadText(std::string(SMC_SOURCE_ROOT) + "/scenarios/table13.yaml");
  const auto pos = text.find(from);
  EXPECT_NE(pos, std::string::npos) << from;
  if (pos != std::string::npos) text.replace(pos, from.size(), to);
  const fs::path dir = copies::ScenarioCopyDir("scenario_errors");
  const std::string path = (dir / (name + ".yaml")).string();
  std::ofstream(path) << text;
  return path;
}

struct BadTable13Case {
  std::string name, from, to, key, expected;
  int line;
};

class BadScenario : public testing::TestWithParam<BadTable13Case> {};

TEST_P(BadScenario, NamesFileKeyLineAndExpectation) {
  const BadTable13Case& c = GetParam();
  const std::string path = Table13Variant(c.name, c.from, c.to);
  try {
    LoadScenario(path);
    FAIL() << "expected an InputError for " << c.name;
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_EQ(e.file(), path) << what;
    EXPECT_EQ(e.key(), c.key) << what;
    EXPECT_EQ(e.line(), c.line) << what;
    EXPECT_NE(what.find(c.expected), std::string::npos) << what;
  }
}

INSTANTIATE_TEST_SUITE_P(
    Table13Variants, BadScenario,
    testing::Values(
        BadTable13Case{"unknown_key", "  delta_max_rad: 0.4", "  delta_max_rads: 0.4",
                       "controller.delta_max_rads", "unknown key", 18},
        BadTable13Case{"missing_key", "  as_printed_sign_sigma: -1", "",
                       "steady_state.as_printed_sign_sigma", "this key is missing", 21},
        BadTable13Case{"wrong_type", "M_d: 0.001}", "M_d: lots}", "disturbance.M_d",
                       "a number, got 'lots'", 19},
        BadTable13Case{"non_finite", "M_d: 0.001}", "M_d: .nan}", "disturbance.M_d",
                       "a finite number", 19},
        BadTable13Case{"matrix_size", "[[1.0, -67.5592, -15.4082, 0.0830]]",
                       "[[1.0, -67.5592, -15.4082]]", "controller.law.S_T[0]",
                       "a row of 4 numbers (1x4 matrix)", 15},
        BadTable13Case{
            "unknown_variant", "variant: basic", "variant: fuzzy", "controller.variant",
            "one of [basic, feedforward_nonlinear, feedforward_linear, integral, linear]", 11},
        BadTable13Case{"bad_plane", "planes: [stern]", "planes: [rudder]", "controller.planes",
                       "a list of 'bow' and/or 'stern'", 12},
        BadTable13Case{"negative_ratio", "[0, 0.5, 1.1, 2, 4]", "[0, -0.5, 1.1]",
                       "steady_state.eta_over_eta_crit", "non-negative ratios", 21},
        BadTable13Case{"bad_kind", "kind: steady_state", "kind: steady", "kind",
                       "one of [steady_state", 2}),
    [](const testing::TestParamInfo<BadTable13Case>& info) { return info.param.name; });

TEST(ScenarioRunner, BadScenarioExitsWithStatus2AndWritesNothing) {
  const std::string path =
      Table13Variant("runner_bad", "  delta_max_rad: 0.4", "  delta_max_rads: 0.4");
  const fs::path out = copies::ScenarioCopyDir("scenario_errors") / "out_should_not_exist";
  fs::remove_all(out);
  const std::string cmd = std::string(SMC_REPRO_BIN) + " run --scenario " + path + " --out " +
                          out.string() + " 2> " + out.string() + ".stderr";
  const int status = std::system(cmd.c_str());
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 2);
  EXPECT_FALSE(fs::exists(out));
  const std::string err = copies::ReadText(out.string() + ".stderr");
  EXPECT_NE(err.find("controller.delta_max_rads"), std::string::npos) << err;
  EXPECT_NE(err.find(":18:"), std::string::npos) << err;
}

TEST(ScenarioRunner, BadFlagExitsWithStatus2) {
  const int status = std::system((std::string(SMC_REPRO_BIN) + " run --scenari x 2>/dev/null").c_str());
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 2);
}

TEST(ScenarioRunner, MissingScenarioFileIsAnInputError) {
  try {
    LoadScenario("/nonexistent/scenario.yaml");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("cannot be opened"), std::string::npos);
  }
}

TEST(Scenario, ResolvedScenarioCarriesDefaults) {
  const std::string path =
      Table13Variant("defaults", "  delta_max_rad: 0.4           # Eq. 188\n", "");
  const Scenario s = LoadScenario(path);
  EXPECT_EQ(s.resolved()["controller"]["delta_max_rad"].get<double>(), 0.4);
  EXPECT_EQ(s.resolved()["name"], "table13");
}

}  // namespace
}  // namespace smc::scenario
