#pragma once
// The result store: results kept on disk under a content key, so that a second run of the same
// inputs with the same code reads what the first computed instead of computing it again (as
// Bazel's, Snakemake's or DVC's caches do). docs/result_store.md describes what is stored, the
// keys and the rules.
//
// A store is a folder that this tool made and owns:
//   DIR/.smc-store        the marker, written first (O_EXCL) with a random token; a folder
//                         without it is never used (StoreRefused), so a --store pointing at a
//                         folder of the user's cannot lose a file
//   DIR/entries/KK/KEY    one entry per key (KK its first two hex digits)
//   DIR/tmp/              entries being written
// An entry is a header and the payload:
//   "smc-store-entry 1\nkey KEY\nbytes N\nsha256 DIGEST\n\n" then N bytes
// and is read back whole and checked (the magic, the key, the length, the digest of the payload):
// an entry that fails any check is reported as a problem and treated as missing, and the next
// Put of its key replaces it. Writing is atomic: the entry is written and fsync'ed under an
// O_EXCL temporary name in tmp/ (a name carrying this process's pid and a random token) and
// renamed onto its key; two runs writing the same key write the same bytes, so concurrent
// runs sharing a store need no further lock. A reader sees the old entry or the new one.
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>

#include "pipeline/report/report_dir.h"

namespace smc::store {

// --store names a path that is not (and cannot become) a store of this tool: a refused output
// path, exit status 2.
class StoreRefused : public report::OutputRefused {
 public:
  using report::OutputRefused::OutputRefused;
};

struct PruneOptions {
  double keep_days = -1.0;          // remove entries not used for more than this (< 0: keep all)
  std::uint64_t max_bytes = 0;      // then the least recently used until the store fits (0: no cap)
};

struct PruneResult {
  std::uint64_t entries_kept = 0, entries_removed = 0;
  std::uint64_t bytes_kept = 0, bytes_removed = 0;
  std::uint64_t temporaries_removed = 0;
  std::uint64_t foreign_left = 0;  // files inside the store that are not its entries: left alone
};

class Store {
 public:
  // Opens the store in `dir`, creating it (and the marker) when `dir` is absent or an empty
  // folder. StoreRefused when `dir` is a file, or a non-empty folder without the marker, or a
  // marker that is not this tool's; report::OutputIoError when the system refuses.
  static Store Open(const std::string& dir);

  // The payload under `key` (64 hex digits). nullopt when there is none; nullopt with
  // `*problem` set to a sentence when an entry exists but fails to load (it is then as if
  // missing). A loaded entry's time stamp is renewed (the least recently used are pruned first).
  std::optional<std::string> Get(const std::string& key, std::string* problem) const;

  // Stores `payload` under `key` atomically. Returns "" or the system's reason when the write
  // failed (nothing half-written is left under the key).
  std::string Put(const std::string& key, std::string_view payload) const;

  // Removes entries by age and size (see PruneOptions), and temporaries of runs that are gone.
  PruneResult Prune(const PruneOptions& options) const;

  const std::string& dir() const { return dir_; }

 private:
  explicit Store(std::string dir) : dir_(std::move(dir)) {}
  std::string EntryPath(const std::string& key) const;
  std::string dir_;
};

// True when `key` is 64 lowercase hex digits.
bool IsKey(std::string_view key);

}  // namespace smc::store
