#pragma once
// The working tree's git revision and dirty state, read in-process (no git subprocess).
//
// Revision: the checkout's HEAD (.git/HEAD, or the worktree's gitdir named by a .git
// file), followed through a symbolic ref to the loose ref file or packed-refs.
//
// Dirty state, with the meaning of `git status --porcelain --untracked-files=no --
// <paths>` being non-empty (staged or unstaged changes to tracked files under paths):
//   staged:   the index entries under paths (path, mode, blob id) differ from HEAD's
//             tree under paths. HEAD's tree is not read from the object store (packed
//             objects would need zlib and delta decoding); the build records it with
//             `git ls-tree` whenever HEAD moves (HeadTreeSnapshot below).
//   unstaged: a tracked file is missing, or its stat data (mtime, ctime, size, inode)
//             differ from the index entry's, or the entry is racy (mtime not older than
//             the index file), and its content's blob id (SHA-1 of "blob <size>\0" +
//             bytes) differs from the entry's. This is git's own check.
// When the snapshot is missing or was recorded at another revision (HEAD moved and
// nothing was built since), or the index has a form this reader does not know (a split
// index, SHA-256 object ids), ReadGitState says so and the caller may fall back to git.
#include <optional>
#include <string>
#include <vector>

namespace smc::report {

struct GitState {
  enum class Status { kKnown, kNoCheckout, kNeedsGit };
  Status status = Status::kNoCheckout;
  std::string revision;  // 40 hex digits of HEAD (also set with kNeedsGit when HEAD was read)
  bool dirty = false;    // meaningful with kKnown only
  std::string why;       // for kNeedsGit: what this reader could not decide
};

// One tracked file of HEAD's tree: `git ls-tree -r HEAD` line "<mode> blob <id>\t<path>".
struct TreeEntry {
  unsigned mode = 0;   // octal file mode, e.g. 0100644
  std::string id_hex;  // 40 hex digits
  std::string path;    // relative to the repository root
  bool operator==(const TreeEntry&) const = default;
};

// HEAD's tree under the tracked paths, as recorded by the build (record_git_tree.cmake):
// first line the 40-digit revision, then `git ls-tree -r` lines.
struct HeadTreeSnapshot {
  std::string revision;
  std::vector<TreeEntry> entries;  // sorted by path
};

// Parses a snapshot file; nullopt when it is missing or malformed.
std::optional<HeadTreeSnapshot> ReadHeadTreeSnapshot(const std::string& path);

// root: the repository's top-level folder; paths: folders or files relative to it
// (a path matches itself and everything below it).
GitState ReadGitState(const std::string& root, const std::vector<std::string>& paths,
                      const std::optional<HeadTreeSnapshot>& snapshot);

}  // namespace smc::report
