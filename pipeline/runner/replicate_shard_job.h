#pragma once
// The replicate searches of Tables 15-17 (docs/periscope_depth.md) as ensemble-style members,
// split over shards or MPI ranks, and merged back into the reports without searching again.
//
// A member ("task") is one replicate search r >= 1 of one table scenario, case and protocol
// (replicates.h); replicate 0 is the table's own search and is always computed with the table.
// Tasks are numbered in a fixed order (scenario files sorted by name, then case, protocol and
// replicate, as in the scenarios), and task t belongs to shard t mod n (round robin: every shard
// gets its share of the costlier `redraw` searches).
//
//   smc_repro replicates --scenarios DIR --shard i/n --out SHARDS [--threads N]
//     calibrates each case (as the tables do), runs the tasks of shard i and writes
//     SHARDS/replicates-shard-i-of-n.jsonl (format: ensemble/replicate_shard_file.h). Under
//     mpirun / srun without --shard (ensemble::ParseShardText), rank r of K runs shard r of K.
//   smc_repro merge --scenarios DIR --out REPORTS SHARDS/replicates-shard-*.jsonl
//     checks that the files cover every task of DIR exactly once, preloads them into the
//     session (Session::PreloadReplicates, required) and runs `reproduce` on DIR: the tables and
//     Table 18 are assembled from the saved searches, bit-identical to a threaded `reproduce`
//     (tests/runner/replicate_shard_test.cc). A later change of the report format therefore
//     needs no replicate search again, only the tables' own computations.
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "pipeline/periscope/replicates.h"
#include "pipeline/periscope/session.h"
#include "pipeline/scenario/scenario.h"

namespace smc::runner {

struct ReplicateTask {
  int table = 0;
  std::string case_name;
  periscope::SeaPerEvaluation protocol = periscope::SeaPerEvaluation::kFixed;
  int replicate = 0;
  // Index of the scenario (in the list given) and of the case in its sea.
  std::size_t scenario = 0, case_index = 0;
  // "15 ss3_head redraw 7": how a task is named in messages and matched in the merge.
  std::string Name() const;
};

// Every task of the table scenarios of `scenarios` that run replicates, in task order (above).
std::vector<ReplicateTask> ReplicateTasks(const std::vector<scenario::Scenario>& scenarios);

struct ReplicateShardCommand {
  std::string scenarios_dir = "scenarios";
  std::string out_dir;   // folder of the shard file (default: the current folder)
  std::string shard;     // "i/n"; "" = 0/1, or the MPI rank under mpirun / srun
  int threads = 2;
};
// Runs one shard (see above); exit status as cli_outcome.h.
int RunReplicateShardCommand(const ReplicateShardCommand& c);

// The saved searches of shard files, keyed by ReplicateKey, after checking that they cover
// `tasks` (of `scenarios`) exactly and that every record is one its search can have produced
// (protocol and replicate, evaluations within the search's bound, the best seen index and
// design of the right size): ensemble::ReadReplicateShardFiles with these tasks' bounds.
std::map<std::string, periscope::ReplicateSearch> ReadReplicateShards(const std::vector<std::string>& files,
                                                                      const std::vector<ReplicateTask>& tasks,
                                                                      const std::vector<scenario::Scenario>& scenarios);

}  // namespace smc::runner
