#pragma once
// Splitting an ensemble's members over shards (or MPI ranks) and keeping their results in
// member files that double as checkpoints.
//
// Shard i of n holds members [floor(i N / n), floor((i + 1) N / n)). A member file is JSON
// lines (version 2): a header {"ensemble_members_file": 2, "scenario", "fingerprint", "seed",
// "members", "shard", "shards", "cases", "designs"} and then one line per finished member
// (member_json.h) in the order they finished, each with "check": the fingerprint of the
// header's fingerprint and the line's own text, so a line copied from another run (another
// scenario, seed or member count) or edited is refused. Lines are appended with one write
// each, every write checked (a failure is an OutputIoError, exit 3, and the file keeps the
// members written before it), so a killed run leaves every finished member on disk: a last
// line without its newline is torn and ignored on reading; started again on the same file it
// skips them. Merging reads any set of files and orders the members by index.
//
// Everything read back is validated against the header and the scenario: the header's
// fields (members >= 1, shard < shards, cases and designs >= 1, no unknown key), each line's
// check, its member index (within the shard's range), its case and design counts, and each
// member once. A mismatch is an InputError (exit 2) naming the file and the line. Only a
// regular file is read (a FIFO or a device is refused), of at most kMaxMembersFileBytes.
#include <cstdint>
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

inline constexpr std::uint64_t kMaxMembersFileBytes = 4ull << 30;

struct MembersFileHeader {
  std::string scenario;
  std::string fingerprint;  // of the resolved scenario (member count included)
  std::uint64_t seed = 0, members = 0, shard = 0, shards = 1;
  std::uint64_t cases = 0, designs = 0;  // of each member's records
};

// Hex digest of a text (SplitMix64 over its bytes; for matching, not security).
std::string Fingerprint(const std::string& text);

struct MembersFile {
  MembersFileHeader header;
  std::vector<MemberResult> members;  // as stored (finish order)
  std::vector<std::uint64_t> lines;   // the line of each member (1-based)
  bool torn_last_line = false;
  std::uint64_t good_bytes = 0;       // the length without the torn last line
};
// Throws InputError (file, key, line, what) on a bad header or a bad member line.
MembersFile ReadMembersFile(const std::string& path);
// The same from the file's text (`path` names it in messages).
MembersFile ParseMembersFile(const std::string& path, const std::string& text);

// "" when `file` is a members file of the run `want` (scenario, fingerprint, seed, members,
// cases, designs; with `same_shard` also shard and shards), else why not.
std::string OtherRun(const MembersFileHeader& file, const MembersFileHeader& want, bool same_shard);

// True when a record of the member ended in a numerical failure of the integrator (step-size
// collapse, too many steps), as opposed to a divergence of the loop (non-finite state, pitch
// past 90 deg, depth error beyond divergence_ft): such members are re-run only on request.
bool MemberFailed(const MemberResult& m);

// The member line as written (with its check, without the newline).
std::string MemberLine(const MembersFileHeader& header, const MemberResult& m);
// A whole members file: the header line, then one line per member (the result store keeps an
// ensemble's members so; ParseMembersFile reads it back).
std::string MembersFileText(const MembersFileHeader& header, const std::vector<MemberResult>& members);

// Appends finished members to a members file, creating it with its header when absent
// (O_EXCL) and checking its header when present. A symbolic link is written through (it
// stays a link; a link to nothing is refused). The file is locked (flock) while it is
// written, so two runs never append to one file. Resuming keeps the file in place: a torn
// last line is cut off (ftruncate); only dropping failed members (rerun_failed) rewrites it,
// through a temporary of this tool's (owned_temporary.h) renamed over the file, so the old
// file is intact until the new one is complete. Thread-safe.
class MembersWriter {
 public:
  // Returns the members already in the file (to skip), minus failed ones when
  // rerun_failed. Throws InputError when the file belongs to another run or is not a
  // members file, OutputRefused / OutputIoError when it cannot be written.
  MembersWriter(const std::string& path, const MembersFileHeader& header, bool rerun_failed,
                std::vector<MemberResult>* already_done);
  ~MembersWriter();
  MembersWriter(const MembersWriter&) = delete;
  MembersWriter& operator=(const MembersWriter&) = delete;
  // Appends one member; an OutputIoError when the write fails (then and after: the file
  // holds the members appended before, every one complete).
  void Append(const MemberResult& m);
  // True once a write failed (the members still to run need not run).
  bool failed() const;
  // fsync and close; an OutputIoError when that fails.
  void Close();
  bool resumed() const { return resumed_; }          // the file existed
  std::size_t dropped_failed() const { return rerun_; }  // failed members dropped to re-run
  const std::string& path() const { return path_; }

 private:
  void Open(bool rerun_failed, std::vector<MemberResult>* already_done);
  void Create(const std::string& path, const MembersFileHeader& header);  // a new file, locked
  // The members file rewritten whole as `kept` (failed members dropped), through a temporary of
  // this tool's beside the file itself (a link is followed, and stays a link); mode as `mode`.
  void Rewrite(const std::string& path, const std::string& kept, unsigned mode);

  std::string path_;
  MembersFileHeader header_;
  bool resumed_ = false;
  std::size_t rerun_ = 0;
  int fd_ = -1;
  std::uint64_t size_ = 0;  // bytes in the file, all of them complete lines
  std::string failure_;     // the first write failure
  mutable std::mutex mutex_;
};

// Members 0 .. N-1 of the run `want` from several files, ordered by index; throws
// InputError on a header of another run, a duplicate with different numbers, or a missing
// member (naming the files).
std::vector<MemberResult> MergeMembers(const std::vector<std::string>& paths,
                                       const std::vector<MembersFile>& files,
                                       const MembersFileHeader& want);

}  // namespace smc::ensemble
