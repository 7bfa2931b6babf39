// `smc_repro ensemble` / `merge` as processes: the same numbers for 1 thread, 2 threads,
// 3 merged shards and mpirun -np 2; a killed shard resumes without redoing its members. Both
// for stern-plane members and for periscope-depth members in waves.
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "pipeline/ensemble/shards.h"
#include "tests/ensemble/reduced_ensemble.h"
#include "tests/support/ensemble_numbers.h"
#include "tests/support/run_repro.h"

namespace smc::ensemble {
namespace {

namespace fs = std::filesystem;
using test_support::ReducedEnsembleYaml;
using test_support::ReducedPeriscopeYaml;
using test_support::TempDir;
using test_support::TempPath;
using test_support::WriteFile;

using test_support::ReadWhole;
using test_support::RunRepro;

using test_support::EnsembleReportNumbers;

// Runs `yaml` on 1 thread, 2 threads, 3 shards merged (in any order) and mpirun -np 2, and
// expects the same numbers from each (docs/robustness.md).
void ExpectIdenticalOnThreadsShardsAndMpiRanks(const std::string& name, const std::string& yaml) {
  const fs::path dir = TempDir(name);
  const std::string s = WriteFile(dir / "s.yaml", yaml);
  ASSERT_EQ(
      RunRepro("ensemble --quiet --threads 1 --scenario " + s + " --out " + (dir / "t1").string(),
               dir / "t1.log"),
      0)
      << ReadWhole(dir / "t1.log");
  ASSERT_EQ(
      RunRepro("ensemble --quiet --threads 2 --scenario " + s + " --out " + (dir / "t2").string(),
               dir / "t2.log"),
      0);
  for (int i = 0; i < 3; ++i)
    ASSERT_EQ(RunRepro("ensemble --quiet --shard " + std::to_string(i) + "/3 --scenario " + s +
                           " --out " + (dir / "shards").string(),
                       dir / "sh.log"),
              0)
        << ReadWhole(dir / "sh.log");
  // Shards in any order.
  ASSERT_EQ(RunRepro("merge --scenario " + s + " --out " + (dir / "merged").string() + " " +
                         (dir / "shards/shard-2-of-3.jsonl").string() + " " +
                         (dir / "shards/shard-0-of-3.jsonl").string() + " " +
                         (dir / "shards/shard-1-of-3.jsonl").string(),
                     dir / "m.log"),
            0)
      << ReadWhole(dir / "m.log");
  // detect_leaks=0: under make sanitize, OpenMPI's plugins leave allocations at MPI_Finalize
  // that LeakSanitizer reports from unloaded modules (no suppression can name them).
  const std::string mpi =
      "ASAN_OPTIONS=detect_leaks=0 "
      "OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1 "
      "mpirun -np 2 --oversubscribe " + std::string(SMC_REPRO_BIN) + " ensemble --quiet --threads 1 --scenario " +
      s + " --out " + (dir / "mpi").string() + " > " + (dir / "mpi.log").string() + " 2>&1";
  ASSERT_EQ(WEXITSTATUS(std::system(mpi.c_str())), 0) << ReadWhole(dir / "mpi.log");
  const std::string reference = EnsembleReportNumbers(dir / "t1");
  EXPECT_EQ(EnsembleReportNumbers(dir / "t2"), reference);
  EXPECT_EQ(EnsembleReportNumbers(dir / "merged"), reference);
  EXPECT_EQ(EnsembleReportNumbers(dir / "mpi"), reference);
  const auto j = nlohmann::json::parse(ReadWhole(dir / "mpi/result.json"));
  EXPECT_EQ(j["execution"]["workers"], 2);
}

// Runs one shard of `members` members of `yaml`, truncates its members file as a kill would
// (two members finished, the third torn), resumes it, and expects the merged report to equal
// a fresh run on 2 threads.
void ExpectKilledShardResumesWithoutRedoingMembers(const std::string& name, const std::string& yaml,
                                                   int members) {
  const fs::path dir = TempDir(name);
  const std::string s = WriteFile(dir / "s.yaml", yaml);
  const std::string args = "ensemble --shard 0/1 --threads 1 --scenario " + s + " --out " + (dir / "a").string();
  ASSERT_EQ(RunRepro(args, dir / "full.log"), 0) << ReadWhole(dir / "full.log");
  const fs::path file = dir / "a/shard-0-of-1.jsonl";
  const std::string complete = ReadWhole(file);
  // What a kill leaves: the header, two finished members and a torn third line.
  std::istringstream lines(complete);
  std::string header, m0, m1, m2;
  std::getline(lines, header), std::getline(lines, m0), std::getline(lines, m1), std::getline(lines, m2);
  std::ofstream(file, std::ios::trunc) << header << "\n" << m0 << "\n" << m1 << "\n" << m2.substr(0, m2.size() / 2);
  ASSERT_EQ(RunRepro(args, dir / "resume.log"), 0) << ReadWhole(dir / "resume.log");
  EXPECT_NE(ReadWhole(dir / "resume.log")
                .find("resuming: 2 members already done, " + std::to_string(members - 2) +
                      " to run (0 failed"),
            std::string::npos)
      << ReadWhole(dir / "resume.log");
  // Progress on stderr with the time left (at least once: at the end).
  const std::string todo = std::to_string(members - 2);
  EXPECT_NE(ReadWhole(dir / "resume.log").find("members " + todo + "/" + todo + " (100 %), "),
            std::string::npos)
      << ReadWhole(dir / "resume.log");
  EXPECT_NE(ReadWhole(dir / "resume.log").find(" s left"), std::string::npos)
      << ReadWhole(dir / "resume.log");
  ASSERT_EQ(
      RunRepro("merge --scenario " + s + " --out " + (dir / "r").string() + " " + file.string(),
               dir / "m.log"),
      0)
      << ReadWhole(dir / "m.log");
  ASSERT_EQ(
      RunRepro("ensemble --quiet --threads 2 --scenario " + s + " --out " + (dir / "b").string(),
               dir / "b.log"),
      0);
  EXPECT_EQ(EnsembleReportNumbers(dir / "r"), EnsembleReportNumbers(dir / "b"));
}

TEST(EnsembleCli, IdenticalOnThreadsShardsAndMpiRanks) {
  ExpectIdenticalOnThreadsShardsAndMpiRanks("cli_split", ReducedEnsembleYaml(7));
}

// The same for periscope-depth members in waves (two-plane designs, a sea per member).
TEST(EnsembleCli, PeriscopeMembersIdenticalOnThreadsShardsAndMpiRanks) {
  ExpectIdenticalOnThreadsShardsAndMpiRanks("cli_split_periscope", ReducedPeriscopeYaml(4));
}

TEST(EnsembleCli, KilledShardResumesWithoutRedoingMembers) {
  ExpectKilledShardResumesWithoutRedoingMembers("cli_resume", ReducedEnsembleYaml(5), 5);
  // A members file of another run is refused, not mixed in.
  const fs::path dir = TempPath("cli_resume");
  const std::string other = WriteFile(dir / "o.yaml", ReducedEnsembleYaml(5, "blanket: 0.1"));
  EXPECT_EQ(RunRepro("ensemble --shard 0/1 --scenario " + other + " --out " + (dir / "a").string(),
                     dir / "o.log"),
            2);
  EXPECT_NE(ReadWhole(dir / "o.log").find("another run"), std::string::npos)
      << ReadWhole(dir / "o.log");
}

TEST(EnsembleCli, KilledPeriscopeShardResumesWithoutRedoingMembers) {
  ExpectKilledShardResumesWithoutRedoingMembers("cli_resume_periscope", ReducedPeriscopeYaml(4), 4);
}

// Members whose integration failed (here: too many steps) are kept with their status and
// re-run only with --rerun-failed.
TEST(EnsembleCli, FailedMembersAreKeptAndRerunOnlyOnRequest) {
  const fs::path dir = TempDir("cli_failed");
  std::string yaml = ReducedEnsembleYaml(3);
  const std::string sim = "atol: 1.0e-8}";
  yaml.replace(yaml.find(sim), sim.size(), "atol: 1.0e-8, max_steps: 20}");
  const std::string s = WriteFile(dir / "s.yaml", yaml);
  const std::string args = "ensemble --shard 0/1 --threads 1 --scenario " + s + " --out " + dir.string();
  ASSERT_EQ(RunRepro(args, dir / "a.log"), 0) << ReadWhole(dir / "a.log");
  const MembersFile f = ReadMembersFile((dir / "shard-0-of-1.jsonl").string());
  ASSERT_EQ(f.members.size(), 3u);
  EXPECT_TRUE(MemberFailed(f.members[0]));
  EXPECT_EQ(f.members[0].records[0][0].metrics.StatusText(), "max steps exceeded");
  ASSERT_EQ(RunRepro(args, dir / "b.log"), 0);
  EXPECT_NE(ReadWhole(dir / "b.log").find("3 members already done, 0 to run (0 failed"),
            std::string::npos)
      << ReadWhole(dir / "b.log");
  ASSERT_EQ(RunRepro(args + " --rerun-failed", dir / "c.log"), 0);
  EXPECT_NE(
      ReadWhole(dir / "c.log").find("0 members already done, 3 to run (3 failed ones re-run)"),
      std::string::npos)
      << ReadWhole(dir / "c.log");
}

// The same for periscope-depth members (item 6): a member whose runs hit max_steps is kept
// with that status, counted done on a restart, and re-run only with --rerun-failed.
TEST(EnsembleCli, FailedPeriscopeMembersAreKeptAndRerunOnlyOnRequest) {
  const fs::path dir = TempDir("cli_failed_periscope");
  std::string yaml = ReducedPeriscopeYaml(2);
  const std::string protocol = "max_step_s: 0.5}";
  yaml.replace(yaml.find(protocol), protocol.size(), "max_step_s: 0.5, max_steps: 20}");
  const std::string s = WriteFile(dir / "s.yaml", yaml);
  const std::string args = "ensemble --shard 0/1 --threads 1 --scenario " + s + " --out " + dir.string();
  ASSERT_EQ(RunRepro(args, dir / "a.log"), 0) << ReadWhole(dir / "a.log");
  const MembersFile f = ReadMembersFile((dir / "shard-0-of-1.jsonl").string());
  ASSERT_EQ(f.members.size(), 2u);
  EXPECT_TRUE(MemberFailed(f.members[0]));
  EXPECT_EQ(f.members[0].records[0][0].metrics.StatusText(), "max steps exceeded");
  ASSERT_EQ(RunRepro(args, dir / "b.log"), 0);
  EXPECT_NE(ReadWhole(dir / "b.log").find("2 members already done, 0 to run (0 failed"),
            std::string::npos)
      << ReadWhole(dir / "b.log");
  ASSERT_EQ(RunRepro(args + " --rerun-failed", dir / "c.log"), 0);
  EXPECT_NE(
      ReadWhole(dir / "c.log").find("0 members already done, 2 to run (2 failed ones re-run)"),
      std::string::npos)
      << ReadWhole(dir / "c.log");
}

TEST(EnsembleCli, MergeRefusesMissingMembersAndBadShards) {
  const fs::path dir = TempDir("cli_merge_errors");
  const std::string s = WriteFile(dir / "s.yaml", ReducedEnsembleYaml(4));
  ASSERT_EQ(RunRepro("ensemble --quiet --shard 0/2 --scenario " + s + " --out " + dir.string(),
                     dir / "a.log"),
            0);
  EXPECT_EQ(RunRepro("merge --scenario " + s + " --out " + (dir / "r").string() + " " +
                         (dir / "shard-0-of-2.jsonl").string(),
                     dir / "m.log"),
            2);
  EXPECT_NE(ReadWhole(dir / "m.log").find("member 2 of 4 is in none of the files"),
            std::string::npos)
      << ReadWhole(dir / "m.log");
  EXPECT_FALSE(fs::exists(dir / "r"));
  EXPECT_EQ(RunRepro("ensemble --shard 3/3 --scenario " + s + " --out " + (dir / "b").string(), dir / "b.log"), 2);
  EXPECT_FALSE(fs::exists(dir / "b"));
  EXPECT_NE(ReadWhole(dir / "b.log").find("0 <= i < n"), std::string::npos)
      << ReadWhole(dir / "b.log");
}

TEST(Shards, RangesPartitionTheMembers) {
  for (std::uint64_t n : {1, 2, 3, 7}) {
    std::uint64_t next = 0;
    for (std::uint64_t i = 0; i < n; ++i) {
      const ShardRange r = ShardMembers(10, i, n);
      EXPECT_EQ(r.first, next);
      EXPECT_LE(r.last - r.first, 10 / n + 1);
      next = r.last;
    }
    EXPECT_EQ(next, 10u);
  }
  std::uint64_t i = 0, n = 0;
  ParseShard("2/5", &i, &n);
  EXPECT_EQ(i, 2u);
  EXPECT_EQ(n, 5u);
  for (const char* bad : {"5/5", "1/0", "-1/3", "1/3x", "a/b", "1"})
    EXPECT_THROW(ParseShard(bad, &i, &n), std::invalid_argument) << bad;
}

}  // namespace
}  // namespace smc::ensemble
