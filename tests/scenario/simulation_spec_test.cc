// Bad simulation scenarios (Figures 28-33): each defect is an InputError naming the file,
// the key, the line and what was expected; the runner exits 2 and writes nothing.
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "pipeline/common/input_error.h"
#include "pipeline/scenario/scenario.h"
#include "tests/scenario/scenario_copies.h"
#include "pipeline/scenario/simulation_spec.h"

namespace smc::scenario {
namespace {
namespace fs = std::filesystem;

struct EditedScenario {
  std::string path;
  int line = 0;  // 1-based line of the replaced text
};

// A copy of scenarios/<from_file> with one replacement, in a temporary copy of the layout
// (scenario_copies.h) so that its relative model and reference paths resolve.
EditedScenario MakeVariant(const std::string& name, const std::string& from_file,
                           const std::string& from, const std::string& to) {
  std::string text = copies::ReadText(std::string(SMC_SOURCE_ROOT) + "/scenarios/" + from_file);
  const auto pos = text.find(from);
  EXPECT_NE(pos, std::string::npos) << from;
  EditedScenario v;
  if (pos != std::string::npos) {
    text.replace(pos, from.size(), to);
    v.line = 1 + static_cast<int>(std::count(text.begin(), text.begin() + pos, '\n'));
  }
  const fs::path dir = copies::ScenarioCopyDir("simulation_spec");
  v.path = (dir / (name + ".yaml")).string();
  std::ofstream(v.path) << text;
  return v;
}

struct BadSimulationCase {
  std::string name, file, from, to, key, expected;
};

class BadSimulationScenario : public testing::TestWithParam<BadSimulationCase> {};

TEST_P(BadSimulationScenario, NamesFileKeyLineAndExpectation) {
  const BadSimulationCase& c = GetParam();
  const EditedScenario v = MakeVariant(c.name, c.file, c.from, c.to);
  try {
    LoadScenario(v.path);
    FAIL() << "expected an InputError for " << c.name;
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_EQ(e.file(), v.path) << what;
    EXPECT_EQ(e.key(), c.key) << what;
    EXPECT_EQ(e.line(), v.line) << what;
    EXPECT_NE(what.find(c.expected), std::string::npos) << what;
  }
}

INSTANTIATE_TEST_SUITE_P(
    FigureVariants, BadSimulationScenario,
    testing::Values(
        BadSimulationCase{"zero_rtol", "figure28.yaml", "  rtol: 1.0e-6", "  rtol: 0",
                          "simulation.rtol", "0 < rtol < 1"},
        BadSimulationCase{"rtol_one", "figure28.yaml", "  rtol: 1.0e-6", "  rtol: 1",
                          "simulation.rtol", "0 < rtol < 1"},
        BadSimulationCase{"negative_atol", "figure28.yaml", "  atol: 1.0e-8", "  atol: -1e-8",
                          "simulation.atol", "a positive absolute tolerance"},
        BadSimulationCase{"zero_duration", "figure28.yaml", "  duration_s: 600", "  duration_s: 0",
                          "simulation.duration_s", "a positive run length in s"},
        BadSimulationCase{"negative_duration", "figure32.yaml", "  duration_s: 1500",
                          "  duration_s: -10", "simulation.duration_s",
                          "a positive run length in s"},
        BadSimulationCase{"zero_sample_dt", "figure28.yaml", "  sample_dt_s: 0.5",
                          "  sample_dt_s: 0", "simulation.sample_dt_s",
                          "a positive output spacing"},
        BadSimulationCase{"nan_initial_theta", "figure28.yaml", "theta_deg: 0.0", "theta_deg: .nan",
                          "simulation.initial_state.theta_deg", "a finite number"},
        BadSimulationCase{"inf_initial_depth", "figure29.yaml", "z: 0.0, x_e", "z: .inf, x_e",
                          "simulation.initial_state.z", "a finite number"},
        BadSimulationCase{"vertical_start", "figure28.yaml", "theta_deg: 0.0", "theta_deg: 90",
                          "simulation.initial_state.theta_deg", "strictly between -90 and 90 deg"},
        BadSimulationCase{"zI_without_integral", "figure28.yaml", "x_e: 0.0}", "x_e: 0.0, zI: 0.0}",
                          "simulation.initial_state.zI", "no zI"},
        BadSimulationCase{"unknown_variant", "figure28.yaml", "  variant: basic",
                          "  variant: bang_bang", "controller.variant", "feedforward_nonlinear"},
        BadSimulationCase{"run_variant_of_other_size", "figure28.yaml",
                          "    - {eta_over_eta_crit: 0}",
                          "    - {eta_over_eta_crit: 0, variant: integral}",
                          "runs.cases[0].variant", "feedforward_linear"},
        BadSimulationCase{"feedforward_at_zero_gain", "figure30.yaml",
                          "    - {eta_over_eta_crit: 0.5}", "    - {eta_over_eta_crit: 0}",
                          "runs.cases[0].eta_over_eta_crit", "S_f (Eq. 190) divides by eta"},
        BadSimulationCase{"negative_ratio", "figure29.yaml", "    - {eta_over_eta_crit: 0.5}",
                          "    - {eta_over_eta_crit: -0.5}", "runs.cases[1].eta_over_eta_crit",
                          "a non-negative ratio"},
        BadSimulationCase{"unknown_simulation_key", "figure28.yaml", "  sample_dt_s: 0.5",
                          "  max_stepsize_s: 1\n  sample_dt_s: 0.5", "simulation.max_stepsize_s",
                          "unknown key"},
        BadSimulationCase{"published_key_missing", "figure32.yaml", "integral_eta_crit.moment",
                          "integral_eta_crit.torque", "runs.published_eta_crit",
                          "a dotted key of a number"},
        BadSimulationCase{"bad_crosscheck_tolerance", "figure33.yaml", "  relative: 1.0e-3",
                          "  relative: 0", "crosscheck.relative", "0 < relative < 1"},
        BadSimulationCase{"unknown_crosscheck_key", "figure33.yaml", "  absolute: 1.0e-4",
                          "  slack: 2\n  absolute: 1.0e-4", "crosscheck.slack", "unknown key"}),
    [](const testing::TestParamInfo<BadSimulationCase>& info) { return info.param.name; });

TEST(SimulationScenario, EveryFigureScenarioLoads) {
  for (int n = 28; n <= 33; ++n) {
    const std::string path =
        std::string(SMC_SOURCE_ROOT) + "/scenarios/figure" + std::to_string(n) + ".yaml";
    const Scenario s = LoadScenario(path);
    const SimulationSpec& spec = s.Spec<SimulationSpec>();
    EXPECT_EQ(spec.figure.number, n);
    EXPECT_GE(spec.runs.size(), 5u) << path;
    EXPECT_FALSE(spec.duration_reason.empty()) << path;
    EXPECT_EQ(spec.initial.z_ft, 0.0) << "start from rest at depth 0";
  }
}

TEST(SimulationScenario, BadScenarioExitsTwoAndWritesNothing) {
  const EditedScenario v =
      MakeVariant("cli_zero_rtol", "figure28.yaml", "  rtol: 1.0e-6", "  rtol: 0");
  const fs::path out = copies::ScenarioCopyDir("simulation_spec") / "cli_out";
  fs::remove_all(out);
  const std::string cmd = std::string(SMC_REPRO_BIN) + " run --scenario " + v.path + " --out " +
                          out.string() + " > /dev/null 2>&1";
  const int status = std::system(cmd.c_str());
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 2);
  EXPECT_FALSE(fs::exists(out));
}

}  // namespace
}  // namespace smc::scenario
