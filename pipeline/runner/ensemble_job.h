#pragma once
// kind: ensemble (pipeline/ensemble/): Monte Carlo over uncertain plants, every design on
// the same member plants. The report is assembled from the members alone, in member
// order, so one process, threads, shards merged by `smc_repro merge`, or MPI ranks
// gathered on rank 0 give the same report (provenance aside).
#include <cstdint>
#include <vector>

#include "pipeline/ensemble/ensemble.h"
#include "pipeline/runner/job.h"
#include "pipeline/scenario/ensemble_spec.h"

namespace smc::runner {

// Threads used by RunEnsembleJob (the `run` and `reproduce` path): min(2, hardware).
int DefaultEnsembleThreads();

// table.md, table.csv, members.jsonl and the numbers of result.json from every member
// 0 .. members-1 (in order; a missing or repeated member is a std::invalid_argument).
JobOutput AssembleEnsembleReport(const scenario::Scenario& s, const scenario::EnsembleSpec& spec,
                                 const ensemble::PreparedEnsemble& e,
                                 const std::vector<ensemble::MemberResult>& members);

}  // namespace smc::runner
