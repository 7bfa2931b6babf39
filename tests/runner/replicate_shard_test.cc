// `smc_repro replicates --shard i/n` + `smc_repro merge --scenarios` (replicate_shard_job.h;
// docs/periscope_depth.md) as processes, on a reduced Table 15 (one case, R = 3, 5 evaluations,
// short protocol): the merged report equals the threaded `reproduce` bit for bit (every replicate
// number, the table, result.json but its provenance), for 2 shards in any order and for
// mpirun -np 2; shard files that miss or double a search are bad input (exit 2, nothing written).
#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "pipeline/runner/replicate_shard_job.h"
#include "tests/runner/reduced_scenarios.h"
#include "tests/support/run_repro.h"
#include "tests/support/scratch_dir.h"

namespace smc::runner {
namespace {

namespace fs = std::filesystem;
using test_support::kReducedProtocol;

using test_support::ReadWhole;
using test_support::RunRepro;

// A reduced Table 15 with replicate searches, alone in folder `dir`.
fs::path ScenarioFolder(const std::string& name) {
  const std::string root = SMC_SOURCE_ROOT, p = kReducedProtocol;
  const std::string text =
      "name: t15\nkind: optimisation\ndescription: reduced Table 15 with replicates\n"
      "model: " + root + "/models/suboff_6kt.yaml\nreference: " + root + "/reference/thesis_tables.yaml\n"
      "table: 15\nscheme: smc_basic\nwaves:\n  components: 12\n  seed_base: 1\n  cases: [ss3_head]\n"
      "calibration:\n  protocol:" + p +
      "  mean_tolerance_ft: 0.01\n  rms_tolerance_ft: 0.01\n  max_iterations: 2\n"
      "  designs:\n    ss3_head: {S_lower: [[-0.0985, 1.7281], [0.0170, -0.0985]], eta: [0.05, 0.05], phi: [1, 1],"
      " H_F_klb: [20, 0], mean_depth_ft: 53.46, rms_error_ft: 1.48}\n"
      "optimisation:\n  objective: rms_about_mean\n  max_real_eigenvalue: -0.01\n"
      "  search_protocol:" + p + "  reporting_protocol:" + p +
      "  max_evaluations: 5\n  xtol_rel_scaled: 1.0e-3\n  initial_step_scaled: 1.0\n  threads: 2\n"
      "replicates:\n  count: 3\n  protocols: [fixed, redraw]\n"
      "initial_designs:\n  ss3_head: {S_lower: [[-0.0985, 1.7281], [0.0170, -0.0985]], eta: [0.05, 0.05], phi: [1, 1],"
      " H_F_klb: [20, 0]}\n"
      "printed_optimised_designs:\n  ss3_head: {S_lower: [[-0.0816, 1.7244], [0.0205, -0.1203]], eta: [0.0488, 0.0510],"
      " phi: [1, 1], H_F_klb: [19.9, 0]}\n";
  const fs::path dir = test_support::TempPath("replicate_shard_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir / "scenarios");
  std::ofstream(dir / "scenarios/t15.yaml") << text;
  return dir;
}

// Every number and word of a report but its provenance.
std::string EnsembleReportNumbers(const fs::path& report) {
  nlohmann::json j = nlohmann::json::parse(ReadWhole(report / "result.json"));
  j.erase("provenance");
  std::istringstream md(ReadWhole(report / "table.md"));
  std::string text, line;
  while (std::getline(md, line))
    if (line.find("Revision ") == std::string::npos) text += line + "\n";  // the header's revision, time, host
  return j.dump() + ReadWhole(report / "replicates.csv") + ReadWhole(report / "table.csv") + text;
}

TEST(ReplicateShards, MergedShardsAndMpiRanksEqualTheThreadedRunBitForBit) {
  const fs::path dir = ScenarioFolder("identity");
  const std::string sc = (dir / "scenarios").string();
  ASSERT_EQ(
      RunRepro("reproduce --jobs 1 --scenarios " + sc + " --out " + (dir / "threaded").string(),
               dir / "t.log"),
      0)
      << ReadWhole(dir / "t.log");
  for (int i = 0; i < 2; ++i)
    ASSERT_EQ(RunRepro("replicates --threads 1 --shard " + std::to_string(i) + "/2 --scenarios " +
                           sc + " --out " + (dir / "shards").string(),
                       dir / "s.log"),
              0)
        << ReadWhole(dir / "s.log");
  // 2 protocols x replicates 1, 2: four searches, two per shard (round robin), plus the header.
  const std::string s0 = ReadWhole(dir / "shards/replicates-shard-0-of-2.jsonl");
  EXPECT_EQ(std::count(s0.begin(), s0.end(), '\n'), 3) << s0;
  ASSERT_EQ(RunRepro("merge --scenarios " + sc + " --out " + (dir / "merged").string() + " " +
                         (dir / "shards/replicates-shard-1-of-2.jsonl").string() + " " +
                         (dir / "shards/replicates-shard-0-of-2.jsonl").string(),
                     dir / "m.log"),
            0)
      << ReadWhole(dir / "m.log");
  const std::string mpi =
      "OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1 "
      "mpirun -np 2 --oversubscribe " + std::string(SMC_REPRO_BIN) + " replicates --threads 1 --scenarios " + sc +
      " --out " + (dir / "mpi").string() + " > " + (dir / "mpi.log").string() + " 2>&1";
  ASSERT_EQ(WEXITSTATUS(std::system(mpi.c_str())), 0) << ReadWhole(dir / "mpi.log");
  ASSERT_EQ(RunRepro("merge --scenarios " + sc + " --out " + (dir / "mpi-merged").string() + " " +
                         (dir / "mpi/replicates-shard-0-of-2.jsonl").string() + " " +
                         (dir / "mpi/replicates-shard-1-of-2.jsonl").string(),
                     dir / "mm.log"),
            0)
      << ReadWhole(dir / "mm.log");
  const std::string reference = EnsembleReportNumbers(dir / "threaded/t15");
  EXPECT_NE(reference.find("\"replicates\":3"), std::string::npos);
  EXPECT_EQ(EnsembleReportNumbers(dir / "merged/t15"), reference);
  EXPECT_EQ(EnsembleReportNumbers(dir / "mpi-merged/t15"), reference);
  EXPECT_EQ(ReadWhole(dir / "mpi/replicates-shard-0-of-2.jsonl"), s0);
  // The merge takes the saved searches as they are (it does not search again): a saved ratio
  // changed by hand is the one the merged report prints.
  std::string edited = s0;
  const auto at = edited.find("\"ratio\":");
  ASSERT_NE(at, std::string::npos);
  edited.replace(at, edited.find(',', at) - at, "\"ratio\":0.123456789");
  std::ofstream(dir / "edited.jsonl") << edited;
  ASSERT_EQ(RunRepro("merge --scenarios " + sc + " --out " + (dir / "edited").string() + " " +
                         (dir / "edited.jsonl").string() + " " +
                         (dir / "shards/replicates-shard-1-of-2.jsonl").string(),
                     dir / "e.log"),
            0)
      << ReadWhole(dir / "e.log");
  EXPECT_NE(ReadWhole(dir / "edited/t15/replicates.csv").find(",0.123456789,"), std::string::npos);
  fs::remove_all(dir);
}

TEST(ReplicateShards, ShardFilesThatMissOrDoubleASearchAreBadInput) {
  const fs::path dir = ScenarioFolder("coverage");
  const std::string sc = (dir / "scenarios").string();
  ASSERT_EQ(RunRepro("replicates --threads 1 --shard 0/2 --scenarios " + sc + " --out " +
                         (dir / "shards").string(),
                     dir / "s.log"),
            0)
      << ReadWhole(dir / "s.log");
  const std::string s0 = (dir / "shards/replicates-shard-0-of-2.jsonl").string();
  EXPECT_EQ(RunRepro("merge --scenarios " + sc + " --out " + (dir / "m1").string() + " " + s0,
                     dir / "m1.log"),
            2);
  EXPECT_NE(ReadWhole(dir / "m1.log").find("missing: table case protocol replicate '15 ss3_head"),
            std::string::npos)
      << ReadWhole(dir / "m1.log");
  EXPECT_EQ(
      RunRepro("merge --scenarios " + sc + " --out " + (dir / "m2").string() + " " + s0 + " " + s0,
               dir / "m2.log"),
      2);
  EXPECT_NE(ReadWhole(dir / "m2.log").find("each search once"), std::string::npos)
      << ReadWhole(dir / "m2.log");
  EXPECT_FALSE(fs::exists(dir / "m1"));
  EXPECT_FALSE(fs::exists(dir / "m2"));
  EXPECT_EQ(RunRepro("replicates --shard 2/2 --scenarios " + sc + " --out " + (dir / "bad").string(), dir / "bad.log"), 2);
  EXPECT_FALSE(fs::exists(dir / "bad"));
  EXPECT_NE(ReadWhole(dir / "bad.log").find("--shard"), std::string::npos)
      << ReadWhole(dir / "bad.log");
  fs::remove_all(dir);
}

}  // namespace
}  // namespace smc::runner
