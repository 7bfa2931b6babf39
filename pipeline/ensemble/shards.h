#pragma once
// Splitting an ensemble's members over shards (or MPI ranks) and keeping their results in
// member files that double as checkpoints.
//
// Shard i of n holds members [floor(i N / n), floor((i + 1) N / n)). A member file is JSON
// lines: a header {"ensemble_members_file": 1, "scenario", "fingerprint", "seed", "members",
// "shard", "shards"} and then one line per finished member (member_json.h) in the order they
// finished. Lines are appended and flushed as members finish, so a killed run leaves every
// finished member on disk (a torn last line is ignored on reading); started again on the same
// file it skips them. Merging reads any set of files and orders the members by index.
#include <cstdint>
#include <fstream>
#include <mutex>
#include <set>
#include <string>
#include <vector>

#include "pipeline/ensemble/ensemble.h"

namespace smc::ensemble {

struct ShardRange {
  std::uint64_t first = 0, last = 0;  // [first, last)
};
ShardRange ShardMembers(std::uint64_t members, std::uint64_t shard, std::uint64_t shards);

// "i/n" with 0 <= i < n; throws std::invalid_argument otherwise.
void ParseShard(const std::string& text, std::uint64_t* shard, std::uint64_t* shards);

struct MembersFileHeader {
  std::string scenario;
  std::string fingerprint;  // of the resolved scenario (member count included)
  std::uint64_t seed = 0, members = 0, shard = 0, shards = 1;
};

// Hex digest of a text (SplitMix64 over its bytes; for matching, not security).
std::string Fingerprint(const std::string& text);

struct MembersFile {
  MembersFileHeader header;
  std::vector<MemberResult> members;  // as stored (finish order)
  bool torn_last_line = false;
};
// Throws std::invalid_argument (file, line, what) on a bad header or a bad record before
// the last line.
MembersFile ReadMembersFile(const std::string& path);

// True when a record of the member ended in a numerical failure of the integrator (step-size
// collapse, too many steps), as opposed to a divergence of the loop (non-finite state, pitch
// past 90 deg, depth error beyond divergence_ft): such members are re-run only on request.
bool MemberFailed(const MemberResult& m);

// Appends finished members to a members file (creating it with its header when absent;
// checking the header when present). Thread-safe.
class MembersWriter {
 public:
  // Returns the members already in the file (to skip), minus failed ones when
  // rerun_failed. Throws std::invalid_argument when the file belongs to another run.
  MembersWriter(const std::string& path, const MembersFileHeader& header, bool rerun_failed,
                std::vector<MemberResult>* already_done);
  void Append(const MemberResult& m);
  bool resumed() const { return resumed_; }          // the file existed
  std::size_t dropped_failed() const { return rerun_; }  // failed members dropped to re-run

 private:
  bool resumed_ = false;
  std::size_t rerun_ = 0;
  std::ofstream out_;
  std::mutex mutex_;
};

// Members 0 .. N-1 from several files, ordered by index; throws std::invalid_argument on a
// header mismatch, a duplicate with different numbers, or a missing member.
std::vector<MemberResult> MergeMembers(const std::vector<MembersFile>& files);

}  // namespace smc::ensemble
