#pragma once
// Running a shard's members (or a rank's, or a checkpointed run's) on local threads: the
// members of a range not yet done, each appended to the members file as it finishes
// (shards.h), with progress on stderr.
#include <cstdint>
#include <string>
#include <vector>

#include "pipeline/ensemble/ensemble.h"
#include "pipeline/ensemble/shards.h"

namespace smc::ensemble {

// Members [range) not in `done`, run on `threads` threads; each finished one goes to `writer`
// (when given; closed at the end: an OutputIoError when a write failed, and the members still
// to run are not run). Progress ("members 120/1000 (12 %), 3.1 s elapsed, about 22 s left", at
// most once a second and at the end; the resumed count first) on stderr after `prefix`, unless
// quiet. Returns `done` and the new members, ordered by index.
std::vector<MemberResult> RunRange(const PreparedEnsemble& e, ShardRange range,
                                   std::vector<MemberResult> done, int threads,
                                   MembersWriter* writer, const std::string& prefix, bool quiet);

}  // namespace smc::ensemble
