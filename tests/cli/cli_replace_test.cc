// The whole command, end to end (docs/output_folders.md): a duplicate key in a
// scenario or in its model is bad input naming both lines (exit 2, nothing written), and a
// kill -9 of smc_repro itself at each step of replacing a report (report_dir.h test hook
// SMC_TEST_STOP_AT) leaves the old report or the new one, complete; the next run removes
// what the killed one left.
#include <gtest/gtest.h>
#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>

#include "tests/cli/cli_helpers.h"
#include "tests/support/kill_at_step.h"

namespace smc::cli_test {
namespace {

TEST(CliInput, DuplicateKeyInTheScenarioNamesBothLines) {
  const fs::path dir = Scratch("dup_scenario");
  const std::string s = Variant(dir, "dup", "table13", "disturbance: {F_d: 0.0, M_d: 0.001}\n",
                                "disturbance: {F_d: 0.0, M_d: 0.001}\ndisturbance: {F_d: 0.0, M_d: 0.002}\n");
  ASSERT_FALSE(s.empty());
  for (const std::string& cmd : {"run --scenario " + s + " --out " + (dir / "o").string(),
                                "check --scenario " + s}) {
    const Result r = Repro(cmd, dir);
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_NE(r.err.find("dup.yaml:20: key 'disturbance': each key once in a mapping "
                         "('disturbance' is also on line 19)"),
              std::string::npos) << r.err;
  }
  EXPECT_FALSE(fs::exists(dir / "o"));
  fs::remove_all(dir);
}

TEST(CliInput, DuplicateKeyInTheModelNamesBothLines) {
  const fs::path dir = Scratch("dup_model");
  std::string model = Read(fs::path(SMC_SOURCE_ROOT) / "models" / "suboff_6kt.yaml");
  const std::string key = "delta_max_rad: 0.4";
  const auto pos = model.find(key);
  ASSERT_NE(pos, std::string::npos);
  model.insert(pos, "delta_max_rad: 0.3\n");
  const int line = 1 + static_cast<int>(std::count(model.begin(), model.begin() + pos, '\n'));
  std::ofstream(dir / "m.yaml") << model;
  const std::string s = Variant(dir, "t", "table13", std::string(SMC_SOURCE_ROOT) + "/models/suboff_6kt.yaml",
                                (dir / "m.yaml").string());
  const Result r = Repro("run --scenario " + s + " --out " + (dir / "o").string(), dir);
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find("m.yaml:" + std::to_string(line + 1) + ": key 'delta_max_rad': each key once in a "
                       "mapping ('delta_max_rad' is also on line " + std::to_string(line) + ")"),
            std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "o"));
  fs::remove_all(dir);
}

// Starts `smc_repro run` stopped by the hook at `step`, then kills it with SIGKILL. False
// when it never reached the step.
bool RunKilledAt(const std::string& step, const std::string& scenario, const fs::path& out) {
  return test_support::KillAtStep(step, [&] {
    const int devnull = open("/dev/null", O_WRONLY);
    dup2(devnull, 1);
    dup2(devnull, 2);
    execl(SMC_REPRO_BIN, SMC_REPRO_BIN, "run", "--scenario", scenario.c_str(), "--out",
          out.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  });
}

TEST(CliReplace, KillNineAtEachStepLeavesTheOldOrTheNewReportComplete) {
  const fs::path dir = Scratch("kill");
  const std::string old_s = Variant(dir, "old", "table13");
  const std::string new_s = Variant(dir, "new", "table13", "for five ratios", "for 5 ratios");
  ASSERT_FALSE(new_s.empty());
  const fs::path reports = dir / "reports", out = reports / "table13";
  const std::vector<std::string> files = {".smc-report", "result.json", "table.csv", "table.md"};
  for (const std::string step : {"temp_partial", "temp_written", "temp_marked", "exchanged", "removed"}) {
    SCOPED_TRACE(step);
    fs::remove_all(reports);
    ASSERT_EQ(Repro("run --scenario " + old_s + " --out " + out.string(), dir).status, 0);
    const auto old_report = Snapshot(out);
    ASSERT_TRUE(RunKilledAt(step, new_s, out));
    const auto after = Snapshot(out);
    std::vector<std::string> names;
    for (const auto& [name, text] : after) names.push_back(name);
    EXPECT_EQ(names, files);  // complete, never a mix
    const bool is_new = step == "exchanged" || step == "removed";
    if (is_new) EXPECT_NE(after.at("table.md").find("for 5 ratios"), std::string::npos);
    else EXPECT_EQ(after, old_report);
    // The next run replaces it and removes every temporary the killed one left.
    ASSERT_EQ(Repro("run --scenario " + old_s + " --out " + out.string(), dir).status, 0);
    std::vector<std::string> left;
    for (const auto& e : fs::directory_iterator(reports)) left.push_back(e.path().filename().string());
    EXPECT_EQ(left, std::vector<std::string>{"table13"});
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace smc::cli_test
