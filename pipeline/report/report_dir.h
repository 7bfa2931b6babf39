#pragma once
// A report is assembled in memory and committed at once. Its output folder belongs to
// this tool: a run replaces only a folder that is a previous report (or is empty, or
// absent); an existing plain file or a folder of other files is refused (OutputRefused,
// exit 2) and left untouched.
//
// A report folder is recognised by the marker file `.smc-report`, written last into every
// report. Folders written before the marker existed (the committed reports/ until they
// are regenerated) are recognised by their result.json: a JSON object carrying this
// tool's provenance (`provenance.git_revision` and `provenance.libraries`) and the
// resolved `scenario`, in a folder holding plain files only.
//
// Commit, in order (each step is a point the test hook below can stop at):
//   1. lock: flock() on the parent folder serialises concurrent writers of that folder;
//      stale temporaries of killed runs (their process is gone) are removed;
//   2. write every file into the hidden sibling `.NAME.smc-tmp-PID`, each fsync'ed
//      (step "temp_partial" after the first file, "temp_written" after the last);
//   3. write the marker, fsync the folder ("temp_marked");
//   4. swap it in with renameat2(RENAME_EXCHANGE) (or a plain rename when there was no
//      folder), fsync the parent ("exchanged": the old report now has the temporary name);
//   5. remove the old report ("removed"), unlock.
// A kill at any instant leaves the old report or the new one, complete; the next commit
// removes what the killed one left behind.
//
// Test hook: with SMC_TEST_STOP_AT=<step> in the environment the process prints
// "smc test hook: stopped at <step>" on stderr and stops itself (SIGSTOP) at that step.
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace smc::report {

// The output path must not be written (exit status 2); the message names the path.
class OutputRefused : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The system refused a write (exit status 3); the message names the path and the
// system's reason (e.g. "No space left on device").
class OutputIoError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

inline constexpr const char* kReportMarker = ".smc-report";

class ReportDir {
 public:
  void Add(std::string name, std::string content);
  // Binary content (PNG): the same call, bytes in a string.
  void Commit(const std::string& out_dir) const;
  const std::vector<std::pair<std::string, std::string>>& files() const { return files_; }

 private:
  std::vector<std::pair<std::string, std::string>> files_;
};

// True when `dir` is a folder this tool wrote (the marker, or a legacy result.json).
bool IsReportFolder(const std::string& dir);

// Throws OutputRefused unless `dir` may receive a report: absent, an empty folder or a
// report folder. Run before any computation, and again under the lock by Commit.
void CheckReportTarget(const std::string& dir);

// Throws OutputRefused unless `path` is absent or a plain file whose text starts with
// `own_prefix` (a file this tool wrote, e.g. reports/index.md).
void CheckFileTarget(const std::string& path, const std::string& own_prefix);

// Writes one file through a fsync'ed temporary sibling and a rename (under the parent's
// lock; stale temporaries of this name are removed). Checks nothing about ownership.
void WriteFileAtomically(const std::string& path, const std::string& content);

}  // namespace smc::report
