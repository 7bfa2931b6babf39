#pragma once
// Temporaries whose ownership is proved, never guessed from a name (docs/output_folders.md).
//
// Everything this tool writes beside a target (a report folder, reports/index.md, a shard
// or checkpoint file) is first written inside a temporary folder of its own, beside the
// target:
//
//   .NAME.smc-tmp-PID-TOKEN/          made with mkdir (never an existing folder)
//     .smc-temporary                  the proof, written first (below)
//     report/                         the report being written (a report's commit)
//     old/                            the old report, moved aside (no RENAME_EXCHANGE)
//     file                            the file being written (one file's replacement)
//
// TOKEN is 32 hex digits from getrandom(2). The proof `.smc-temporary` repeats the token,
// the PID and the target's name, records the device and inode of the folder that the
// target was when the temporary was made, and lists the files the temporary's payload may
// hold: the new report's (`new NAME`) and the old report's (`old NAME`, the files the old
// report owned; after the exchange `report/` is the old report, recognised by its inode).
//
// A run removes or restores a leftover only when its proof is complete, names this target,
// matches the folder's name, and its process is gone; and then only the files the proof
// lists (a file that arrived later is kept: the folder is moved to NAME.smc-kept-PID, and
// the run says so on stderr). Anything else whose name merely looks like a temporary
// (`NAME.tmp-N`, `NAME.old.tmp-N`, `.NAME.smc-tmp-N`, `.NAME.smc-old-N`, a temporary
// without its proof) is left alone, and the run says so on stderr.
#include <filesystem>
#include <set>
#include <string>
#include <vector>

namespace smc::report::fs_ops {
namespace fs = std::filesystem;

inline constexpr const char* kTemporaryProof = ".smc-temporary";

// 32 hex digits from getrandom(2): the token of a temporary, and of the result store's marker
// and temporaries (pipeline/store/store.cc). OutputIoError when the system gives none.
std::string RandomToken();

// A temporary folder of this process beside `target` (see above); removed (only what it
// owns) by Dispose or by the destructor.
class OwnedTemporary {
 public:
  // Creates the folder and its proof. `new_files`: the names the payload will hold;
  // `old_files`: the files of the old report at `target` (empty for a file target).
  OwnedTemporary(const fs::path& target, const std::vector<std::string>& new_files,
                 const std::set<std::string>& old_files);
  ~OwnedTemporary();
  OwnedTemporary(const OwnedTemporary&) = delete;
  OwnedTemporary& operator=(const OwnedTemporary&) = delete;

  const fs::path& folder() const { return folder_; }
  fs::path report() const { return folder_ / "report"; }  // a report's payload
  fs::path aside() const { return folder_ / "old"; }      // the old report moved aside
  fs::path file() const { return folder_ / "file"; }      // a file's payload
  // Removes what the temporary owns (keeping anything else, said on stderr).
  void Dispose();

 private:
  fs::path folder_, target_;
  std::string token_;
  bool disposed_ = false;
};

// Removes (or restores) the leftovers of `target` proved to be this tool's whose process
// is gone; says on stderr which look-alikes it leaves alone. Call with the parent's lock.
void RemoveStaleTemporaries(const fs::path& target);

}  // namespace smc::report::fs_ops
