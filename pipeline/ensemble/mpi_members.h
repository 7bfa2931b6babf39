#pragma once
// MPI for ensembles (OpenMPI, Debian openmpi-bin / libopenmpi-dev): rank r of K runs shard
// r of K (shards.h) and rank 0 gathers every member, in member order, to write the report.
// Members travel as their exact JSON lines (member_json.h), so the report equals the one of
// a single process.
#include <string>
#include <vector>

#include "pipeline/ensemble/ensemble.h"

namespace smc::ensemble {

struct MpiContext {
  bool active = false;
  int rank = 0, size = 1;
};

// True when the process was started by mpirun / srun (OMPI_COMM_WORLD_SIZE, PMI_SIZE or
// PMIX_RANK in the environment).
bool LaunchedByMpi();
// MPI_Init on the world communicator.
MpiContext MpiStart();
void MpiStop(const MpiContext& c);
// Aborts every rank (a failure on one rank must not leave the others waiting).
[[noreturn]] void MpiAbort(const MpiContext& c, int code);

// Every rank passes its members; rank 0 receives all of them ordered by member index (the
// other ranks receive an empty vector).
std::vector<MemberResult> GatherMembers(const MpiContext& c, const std::vector<MemberResult>& local);

}  // namespace smc::ensemble
