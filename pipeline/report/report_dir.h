#pragma once
// A report is assembled in memory and committed at once. The tool writes only what it
// owns and never deletes what it did not write: a run replaces a folder only when it is
// absent, empty, or a previous report holding nothing but the files that report wrote.
// Anything else — a plain file, a folder of other files, or a report folder holding one
// entry its report did not write (a user's reports/table13/my_notes.md, a sub-folder) —
// is refused (OutputRefused, exit 2) naming the foreign entry and saying to move it out,
// and nothing is written.
//
// What a report wrote is listed in its marker file `.smc-report`, written last into every
// report (report_marker.h). Two older kinds of report folder are still recognised, whose
// files were not listed ("legacy"): a marker of one line (reports written before the list),
// and a folder with no marker whose result.json is a JSON object carrying this tool's
// provenance (`provenance.git_revision`, `provenance.libraries`) and the resolved
// `scenario`. A legacy folder is treated as owning its marker, its result.json and the
// files of the same names as those the new report writes; any other entry is foreign and
// refuses it. Before the report is computed (CheckReportTarget) a legacy folder's plain
// files are accepted provisionally; the names are checked when the report is known
// (ReportDir::CheckTarget, and again under the lock by Commit).
//
// Commit, in order (each step is a point the test hook below can stop at):
//   1. lock: flock() on the parent folder serialises concurrent writers of that folder;
//      the target is checked again; the leftovers of killed runs that are proved to be
//      this tool's (owned_temporary.h: a token in their name and in their proof) are
//      removed, or the old report they moved aside restored; anything that merely looks
//      like a temporary is left alone and named on stderr;
//   2. make the temporary `.NAME.smc-tmp-PID-TOKEN/` (mkdir) and its proof, which lists the
//      new report's files and the old report's; write every file into its `report/`, each
//      fsync'ed (step "temp_partial" after the first file, "temp_written" after the last);
//   3. write the marker listing them, fsync the folder ("temp_marked");
//   4. swap it in with renameat2(RENAME_EXCHANGE) (or a plain rename when there was no
//      folder), fsync the parent ("exchanged": the old report is now the temporary's
//      `report/`);
//   5. remove from the old report the files it owned, one by one, then the empty folders
//      ("removed"), unlock. Should anything else have appeared in the old folder after the
//      check (the lock is advisory), that folder is kept as `NAME.smc-kept-PID`, said on
//      stderr, and never removed; the next run after a kill does the same.
// A kill at any instant leaves the old report or the new one, complete; the next commit
// removes what the killed one left behind, and only what its proof lists.
//
// Test hook: with SMC_TEST_STOP_AT=<step> in the environment the process prints
// "smc test hook: stopped at <step>" on stderr and stops itself (SIGSTOP) at that step.
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "pipeline/report/report_marker.h"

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

class ReportDir {
 public:
  // A plain file name (no '/', not the marker), once per report. Binary content (PNG):
  // the same call, bytes in a string.
  void Add(std::string name, std::string content);
  // The content of the file `name` added before; false when there is none.
  bool Replace(const std::string& name, std::string content);
  // Throws OutputRefused unless `out_dir` may receive this report (see above): `reproduce`
  // checks every report so before it commits the first, so that a refusal writes nothing.
  void CheckTarget(const std::string& out_dir) const;
  void Commit(const std::string& out_dir) const;
  const std::vector<std::pair<std::string, std::string>>& files() const { return files_; }

 private:
  std::vector<std::pair<std::string, std::string>> files_;
};

// True when `dir` is a folder this tool wrote (its marker, or a legacy result.json),
// whatever else it now holds.
bool IsReportFolder(const std::string& dir);

// Throws OutputRefused unless `dir` may receive a report: absent, an empty folder, or a
// report folder holding only what its marker lists (a legacy folder: only plain files).
// Run before any computation; the message names the foreign entries.
void CheckReportTarget(const std::string& dir);

// Throws OutputRefused unless `path` is absent or a plain file whose text starts with
// `own_prefix` (a file this tool wrote, e.g. reports/index.md).
void CheckFileTarget(const std::string& path, const std::string& own_prefix);

// Writes one file through a fsync'ed file in an owned temporary and a rename (under the
// parent's lock; proved leftovers of this name are removed). Checks nothing about the
// target's ownership (CheckFileTarget does).
void WriteFileAtomically(const std::string& path, const std::string& content);

}  // namespace smc::report
