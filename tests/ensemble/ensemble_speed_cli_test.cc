// `smc_repro ensemble --wave-loads ... --sea-redraw ...` (ensemble_job.h SpeedOverrides): the
// declared speed choices of a periscope ensemble from the command line give the numbers of the
// same choices written in the scenario, are recorded in the resolved scenario and the
// provenance, and bad values are refused (exit 2, nothing written). The vectorised members are
// the same on every instruction-set level of the wave kernels (pipeline/waves/simd.h).
#include <gtest/gtest.h>

#include <cstdlib>
#include <nlohmann/json.hpp>

#include "tests/ensemble/reduced_ensemble.h"
#include "tests/support/ensemble_numbers.h"
#include "tests/support/run_repro.h"

namespace smc::ensemble {
namespace {

namespace fs = std::filesystem;
using test_support::ReducedEnsembleYaml;
using test_support::ReducedPeriscopeYaml;
using test_support::TempDir;
using test_support::WriteFile;

using test_support::ReadWhole;
using test_support::RunRepro;

using test_support::EnsembleReportNumbers;

// The reduced periscope scenario with the two keys written in it.
std::string WithSpeedKeys(std::string yaml, const std::string& wave_loads, const std::string& sea_redraw) {
  const std::string at = "    case: ss3_head\n";
  yaml.replace(yaml.find(at), at.size(),
               at + "    wave_loads: " + wave_loads + "\n    sea_redraw: " + sea_redraw + "\n");
  return yaml;
}

TEST(EnsembleSpeedCli, FlagsGiveTheNumbersOfTheScenarioKeysAndAreRecorded) {
  const fs::path dir = TempDir("cli_speed_flags");
  const std::string plain = WriteFile(dir / "plain.yaml", ReducedPeriscopeYaml(2));
  const std::string keyed =
      WriteFile(dir / "keyed.yaml", WithSpeedKeys(ReducedPeriscopeYaml(2), "vectorised", "phases"));
  ASSERT_EQ(
      RunRepro("ensemble --quiet --scenario " + plain +
                   " --wave-loads vectorised --sea-redraw phases --out " + (dir / "flags").string(),
               dir / "f.log"),
      0)
      << ReadWhole(dir / "f.log");
  ASSERT_EQ(RunRepro("ensemble --quiet --scenario " + keyed + " --out " + (dir / "keys").string(),
                     dir / "k.log"),
            0)
      << ReadWhole(dir / "k.log");
  EXPECT_EQ(EnsembleReportNumbers(dir / "flags"), EnsembleReportNumbers(dir / "keys"));
  const auto j = nlohmann::json::parse(ReadWhole(dir / "flags/result.json"));
  EXPECT_EQ(j["scenario"]["ensemble"]["periscope"]["wave_loads"], "vectorised");
  EXPECT_EQ(j["scenario"]["ensemble"]["periscope"]["sea_redraw"], "phases");
  EXPECT_NE(j["provenance"]["wave_loads"].get<std::string>().find("vectorised"), std::string::npos);
  EXPECT_EQ(j["provenance"]["command_line_overrides"],
            (nlohmann::json{{"--wave-loads", "vectorised"}, {"--sea-redraw", "phases"}}));
  const auto k = nlohmann::json::parse(ReadWhole(dir / "keys/result.json"));
  EXPECT_FALSE(k["provenance"].contains("command_line_overrides"));
  EXPECT_EQ(k["scenario"], j["scenario"]);  // the same resolved scenario (and fingerprint)
  // Flags back to the defaults override the scenario's keys: another sea model, other numbers.
  ASSERT_EQ(
      RunRepro("ensemble --quiet --scenario " + keyed +
                   " --wave-loads libm --sea-redraw realisation --out " + (dir / "back").string(),
               dir / "b.log"),
      0)
      << ReadWhole(dir / "b.log");
  const auto b = nlohmann::json::parse(ReadWhole(dir / "back/result.json"));
  EXPECT_EQ(b["scenario"]["ensemble"]["periscope"]["wave_loads"], "libm");
  EXPECT_EQ(b["scenario"]["ensemble"]["periscope"]["sea_redraw"], "realisation");
  EXPECT_NE(EnsembleReportNumbers(dir / "back"), EnsembleReportNumbers(dir / "keys"));
}

// A shard run with a flag has that flag in its fingerprint: merge needs the same flag.
TEST(EnsembleSpeedCli, ShardsRunWithFlagsMergeWithTheSameFlags) {
  const fs::path dir = TempDir("cli_speed_merge");
  const std::string s = WriteFile(dir / "s.yaml", ReducedPeriscopeYaml(2));
  ASSERT_EQ(RunRepro("ensemble --quiet --wave-loads vectorised --shard 0/1 --scenario " + s +
                         " --out " + (dir / "shards").string(),
                     dir / "s.log"),
            0)
      << ReadWhole(dir / "s.log");
  const std::string shard = (dir / "shards/shard-0-of-1.jsonl").string();
  EXPECT_EQ(RunRepro("merge --scenario " + s + " --out " + (dir / "plain").string() + " " + shard,
                     dir / "p.log"),
            2);
  EXPECT_NE(ReadWhole(dir / "p.log").find("--wave-loads"), std::string::npos)
      << ReadWhole(dir / "p.log");
  EXPECT_FALSE(fs::exists(dir / "plain"));
  ASSERT_EQ(RunRepro("merge --wave-loads vectorised --scenario " + s + " --out " +
                         (dir / "merged").string() + " " + shard,
                     dir / "m.log"),
            0)
      << ReadWhole(dir / "m.log");
  const auto j = nlohmann::json::parse(ReadWhole(dir / "merged/result.json"));
  EXPECT_EQ(j["scenario"]["ensemble"]["periscope"]["wave_loads"], "vectorised");
  EXPECT_EQ(j["provenance"]["command_line_overrides"], (nlohmann::json{{"--wave-loads", "vectorised"}}));
}

TEST(EnsembleSpeedCli, BadValuesAreRefusedAndNothingIsWritten) {
  const fs::path dir = TempDir("cli_speed_bad");
  const std::string periscope = WriteFile(dir / "p.yaml", ReducedPeriscopeYaml(2));
  const std::string stern = WriteFile(dir / "s.yaml", ReducedEnsembleYaml(2));
  struct Case {
    std::string scenario, flags, expected;
  };
  for (const Case& c : {Case{periscope, "--wave-loads fast", "'--wave-loads': expected libm or vectorised (got 'fast')"},
                        Case{periscope, "--sea-redraw phase", "'--sea-redraw': expected realisation or phases (got 'phase')"},
                        Case{stern, "--wave-loads vectorised", "'--wave-loads': expected a periscope ensemble"},
                        Case{stern, "--sea-redraw phases", "'--sea-redraw': expected a periscope ensemble"}}) {
    const fs::path out = dir / "out";
    EXPECT_EQ(RunRepro("ensemble --quiet " + c.flags + " --scenario " + c.scenario + " --out " +
                           out.string(),
                       dir / "e.log"),
              2)
        << c.flags;
    EXPECT_NE(ReadWhole(dir / "e.log").find(c.expected), std::string::npos)
        << ReadWhole(dir / "e.log");
    EXPECT_FALSE(fs::exists(out)) << c.flags;
  }
  // phases need a sea per member.
  std::string fixed = ReducedPeriscopeYaml(2);
  const std::string at = "    case: ss3_head\n";
  fixed.replace(fixed.find(at), at.size(), at + "    sea_per_member: false\n");
  const std::string f = WriteFile(dir / "f.yaml", fixed);
  EXPECT_EQ(RunRepro("ensemble --quiet --sea-redraw phases --scenario " + f + " --out " +
                         (dir / "out").string(),
                     dir / "e.log"),
            2);
  EXPECT_NE(ReadWhole(dir / "e.log")
                .find("'--sea-redraw': expected realisation when sea_per_member is false"),
            std::string::npos)
      << ReadWhole(dir / "e.log");
  EXPECT_FALSE(fs::exists(dir / "out"));
}

// The vectorised members on the SSE2 kernels (SMC_SIMD=sse2) equal those on this CPU's widest.
TEST(EnsembleSpeedCli, VectorisedMembersAreTheSameOnEverySimdLevel) {
  const fs::path dir = TempDir("cli_speed_simd");
  const std::string s = WriteFile(dir / "s.yaml", ReducedPeriscopeYaml(2));
  ASSERT_EQ(RunRepro("ensemble --quiet --wave-loads vectorised --scenario " + s + " --out " +
                         (dir / "wide").string(),
                     dir / "w.log"),
            0)
      << ReadWhole(dir / "w.log");
  setenv("SMC_SIMD", "sse2", 1);
  const int rc = RunRepro("ensemble --quiet --wave-loads vectorised --scenario " + s + " --out " +
                              (dir / "sse2").string(),
                          dir / "n.log");
  unsetenv("SMC_SIMD");
  ASSERT_EQ(rc, 0) << ReadWhole(dir / "n.log");
  EXPECT_EQ(EnsembleReportNumbers(dir / "sse2"), EnsembleReportNumbers(dir / "wide"));
}

}  // namespace
}  // namespace smc::ensemble
