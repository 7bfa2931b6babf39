#pragma once
// kind: ensemble (pipeline/ensemble/): Monte Carlo over uncertain plants, every design on
// the same member plants. The report is assembled from the members alone, in member
// order, so one process, threads, shards merged by `smc_repro merge`, or MPI ranks
// gathered on rank 0 give the same report (provenance aside).
#include <cstdint>
#include <string>
#include <vector>

#include "pipeline/ensemble/ensemble.h"
#include "pipeline/runner/job.h"
#include "pipeline/runner/report_store.h"
#include "pipeline/scenario/ensemble_spec.h"
#include "pipeline/scenario/ensemble_speed_spec.h"

namespace smc::runner {

// Threads used by RunEnsembleJob (the `run` and `reproduce` path): min(2, hardware).
int DefaultEnsembleThreads();

// table.md, table.csv, members.jsonl and the numbers of result.json from every member
// 0 .. members-1 (in order; a missing or repeated member is a std::invalid_argument).
JobOutput AssembleEnsembleReport(const scenario::Scenario& s, const scenario::EnsembleSpec& spec,
                                 const ensemble::PreparedEnsemble& e,
                                 const std::vector<ensemble::MemberResult>& members);

// The ensemble's speed, a timing: members per second per core = members run / CPU seconds of
// the threads that ran them (each member runs every design in every case, runs_per_member
// simulations). Adds `members_per_second_per_core`, `member_runs_per_second_per_core` and the
// sentence `ensemble_speed` to out.provenance (result.json's provenance, which smc_repro diff
// never compares) and that sentence to table.md, where the diff masks it as a provenance
// string. No members run or no CPU time: the numbers are null and the sentence says so.
void AddEnsembleSpeed(JobOutput& out, std::uint64_t members_run, std::uint64_t runs_per_member,
                      double cpu_s, int threads,
                      const std::string& none_computed_because = "merged from members files");
std::uint64_t RunsPerMember(const ensemble::PreparedEnsemble& e);  // cases x designs

// `smc_repro ensemble`: the scenario's members (or `members` when given, >= 1) on `threads` local
// threads (0: DefaultEnsembleThreads), one shard of them ("i/n": members
// [floor(i N / n), floor((i + 1) N / n)) into <out>/shard-i-of-n.jsonl), or under MPI (`mpi`,
// or started by mpirun / srun) every rank its share, gathered on rank 0 which writes the
// report. A shard file is its own checkpoint; `checkpoint` names one for the other modes
// (per rank: FILE.rank-r-of-K). Resuming skips the members already there; rerun_failed
// re-runs those with a numerical failure. Progress and the time left go to stderr.
// Returns the exit status; bad input is an InputError (exit 2 in main).
// --wave-loads / --sea-redraw (scenario/ensemble_speed_spec.h): the resolved scenario (and so
// the shard fingerprint) holds the values used, the provenance `command_line_overrides` says
// which came from the command line.
using SpeedOverrides = scenario::EnsembleSpeedOverrides;
struct EnsembleCommand {
  std::string scenario_file, out_dir, shard, checkpoint;
  SpeedOverrides speed;
  // A local run (no --shard, --checkpoint or MPI) keeps its members in the result store and
  // takes them from there when the same members were run before (report_store.h).
  StoreChoice store{false, ""};
  int threads = 0;
  long long members = -1;  // --members; -1: the scenario's count
  bool mpi = false, rerun_failed = false, quiet = false;
};
int RunEnsembleCommand(const EnsembleCommand& command);

// `smc_repro merge`: the report from shard files (any order, every member exactly once).
// `speed`: the overrides the shards were run with (their fingerprint includes them).
int MergeEnsembleCommand(const std::string& scenario_file, const std::vector<std::string>& shard_files,
                         const std::string& out_dir, const SpeedOverrides& speed = {});

}  // namespace smc::runner
