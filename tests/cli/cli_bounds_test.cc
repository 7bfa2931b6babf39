// Resource bounds (scenarios/README.md, resource bounds): a simulation, periscope protocol or ensemble past its
// bounds is bad input before anything runs: exit 2, the key and line, the estimate, and
// nothing written. The bound follows the section's limit_samples (raised, the same
// scenario passes `check`). Ensembles count members x cases x designs runs.
#include <gtest/gtest.h>

#include "tests/cli/cli_helpers.h"
#include "tests/support/sanitizer.h"

namespace smc::cli_test {
namespace {

class CliBounds : public testing::Test {
 protected:
  void SetUp() override { dir_ = Scratch(testing::UnitTest::GetInstance()->current_test_info()->name()); }
  void TearDown() override { fs::remove_all(dir_); }

  // `run` of the scenario is refused with exit 2, `needle` on stderr, nothing at --out.
  void ExpectRefused(const std::string& scenario, const std::string& needle) {
    ASSERT_FALSE(scenario.empty());
    const fs::path out = dir_ / "out";
    const Result r = Repro("run --scenario " + scenario + " --out " + out.string(), dir_);
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_NE(r.err.find(needle), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(out));
  }
  fs::path dir_;
};

TEST_F(CliBounds, SampleStepPastTheBoundIsBadInputWithTheEstimate) {
  ExpectRefused(Variant(dir_, "tiny_dt", "figure28", "  sample_dt_s: 0.5", "  sample_dt_s: 1.0e-9"),
                "tiny_dt.yaml:29: key 'simulation.sample_dt_s': a run of at most 1e+06 output "
                "samples (limit_samples); this one needs 6e+11 samples per run (duration 600 s / "
                "spacing 1e-09 s), about 223517 GiB");
}

TEST_F(CliBounds, AbsurdHorizonIsBadInput) {
  ExpectRefused(Variant(dir_, "long", "figure28", "  duration_s: 600", "  duration_s: 1.0e7"),
                "key 'simulation.sample_dt_s': a run of at most 1e+06 output samples");
}

TEST_F(CliBounds, StepBoundPastTheLimitIsBadInput) {
  ExpectRefused(Variant(dir_, "steps", "figure28", "  sample_dt_s: 0.5",
                        "  sample_dt_s: 0.5\n  max_step_s: 1.0e-6"),
                "key 'simulation.max_step_s': a run of at most 1e+07 integrator steps "
                "(limit_steps); this one needs at least 6e+08");
}

TEST_F(CliBounds, RaisedLimitAcceptsTheSameRun) {
  const std::string s = Variant(dir_, "raised", "figure28", "  sample_dt_s: 0.5",
                                "  sample_dt_s: 1.0e-4\n  limit_samples: 1.0e7");
  ASSERT_FALSE(s.empty());
  EXPECT_EQ(Repro("check --scenario " + s, dir_).status, 0);
  const std::string low = Variant(dir_, "low", "figure28", "  sample_dt_s: 0.5",
                                  "  sample_dt_s: 1.0e-4");
  EXPECT_EQ(Repro("check --scenario " + low, dir_).status, 2);
  const std::string bad = Variant(dir_, "bad", "figure28", "  sample_dt_s: 0.5",
                                  "  sample_dt_s: 0.5\n  limit_samples: -1");
  const Result r = Repro("check --scenario " + bad, dir_);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("key 'simulation.limit_samples': a positive number of samples"),
            std::string::npos) << r.err;
}

// Within a raised bound but past the memory the process may have: exit 3, not an abort.
TEST_F(CliBounds, OutOfMemoryIsAResourceFailure) {
#ifdef SMC_ASAN
  GTEST_SKIP() << "AddressSanitizer reserves its shadow memory: no ulimit -v under it";
#endif
  const std::string s = Variant(dir_, "oom", "figure28", "  sample_dt_s: 0.5",
                                "  sample_dt_s: 1.0e-5\n  limit_samples: 1.0e9");
  ASSERT_FALSE(s.empty());
  const Result r = Repro("run --scenario " + s + " --out " + (dir_ / "out").string(), dir_,
                         "ulimit -v 1000000; ");
  EXPECT_EQ(r.status, 3) << r.err;
  EXPECT_NE(r.err.find("error: out of memory"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir_ / "out"));
}

// The periscope-depth protocol of the chapter's sea (table15.yaml's calibration.protocol, which
// Tables 16-18 and Figures 35-39 share): refused in the table, and in a figure taking that sea.
TEST_F(CliBounds, PeriscopeProtocolPastTheBoundIsBadInput) {
  const std::string protocol_dt = "    sample_dt_s: 0.5";
  const int line = LineOf("table15", protocol_dt);
  ASSERT_GT(line, 0);
  ExpectRefused(VariantWithReferences(dir_, "p_dt", "table15", protocol_dt, "    sample_dt_s: 1.0e-9"),
                "p_dt.yaml:" + std::to_string(line) +
                    ": key 'calibration.protocol.sample_dt_s': a run of at most 1e+06 output samples");
  // Figure 35 whose sea_from names that table.
  const std::string f35 = VariantWithReferences(dir_, "f35_p_dt", "figure35", "sea_from: table15.yaml",
                                                "sea_from: p_dt.yaml");
  ExpectRefused(f35, "p_dt.yaml:" + std::to_string(line) +
                         ": key 'calibration.protocol.sample_dt_s': a run of at most 1e+06 output samples");
}

TEST_F(CliBounds, EnsembleMemberRunPastTheBoundIsBadInput) {
  ExpectRefused(Variant(dir_, "e_dt", "robustness_stern", "sample_dt_s: 1.0,", "sample_dt_s: 1.0e-6,"),
                "key 'ensemble.simulation.sample_dt_s': a run of at most 1e+06 output samples "
                "(limit_samples); this one needs 1.5e+09 samples per run");
}

// robustness_stern with `members` members (and as many for its full size), written as dir/<file>.yaml.
std::string Members(const fs::path& dir, const std::string& file, const std::string& members,
                    const std::string& from = "", const std::string& to = "") {
  const std::string path = Variant(dir, file, "robustness_stern", "full_size_members: 10000",
                                   "full_size_members: " + members);
  std::string text = Read(path);
  const std::string count = "  members: 200 ";
  const auto pos = text.find(count);
  if (path.empty() || pos == std::string::npos) return "";
  text.replace(pos, count.size(), "  members: " + members + " ");
  if (!from.empty()) {
    const auto at = text.find(from);
    if (at == std::string::npos) return "";
    text.replace(at, from.size(), to);
  }
  std::ofstream(path) << text;
  return path;
}

TEST_F(CliBounds, EnsembleOfTooManyMembersIsBadInputWithTheEstimate) {
  // 10^7 members x 4 cases x 4 designs x 1501 samples = 2.4e11 > 1e10.
  ExpectRefused(Members(dir_, "e_members", "10000000"),
                "e_members.yaml:14: key 'ensemble.members': an ensemble of at most 1e+10 "
                "output samples in all and 2 GiB (both follow the simulation's limit_samples); "
                "this one needs 2.4016e+11 samples (10000000 members x 16 runs x 1501 samples "
                "per run), about 610.361 GiB");
  // The same count given on the command line is refused the same way, before any member runs.
  const std::string ok = Variant(dir_, "e_ok", "robustness_stern");
  const Result r = Repro("ensemble --quiet --scenario " + ok + " --members 10000000 --out " +
                             (dir_ / "ens").string(), dir_);
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find("key '--members': an ensemble of at most 1e+10 output samples"),
            std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir_ / "ens"));
  // Raising the simulation's limit_samples raises the ensemble's bounds with it.
  const std::string raised = Members(dir_, "e_raised", "10000000", "atol: 1.0e-8}",
                                     "atol: 1.0e-8, limit_samples: 1.0e9}");
  ASSERT_FALSE(raised.empty());
  EXPECT_EQ(Repro("check --scenario " + raised, dir_).status, 0) << Read(dir_ / "stderr.txt");
}

}  // namespace
}  // namespace smc::cli_test
