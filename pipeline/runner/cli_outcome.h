#pragma once
// What the command line makes of a run: the exit status, what goes to stderr, the
// --help footer and --version text, and the guard that turns every exception into a
// message and an exit status (no input ends in an uncaught exception or a signal).
//
// Exit status:
//   0 done (a calibration that did not converge is a documented outcome: a note on
//     stderr names the case, the solver and why; --strict makes it 1)
//   1 a numerical failure recorded in the report (its reason on stderr)
//   2 bad input: scenario, model, flag or output path (nothing written)
//   3 an I/O or resource failure: cannot write, disk full, out of memory (the system's
//     reason on stderr)
#include <functional>
#include <string>
#include <vector>

#include "pipeline/runner/job.h"

namespace smc::periscope {
struct CalibrationResult;
}

namespace smc::runner {

enum ExitCode : int { kExitDone = 0, kExitFailure = 1, kExitBadInput = 2, kExitIo = 3 };

// Failures and notes of one or more jobs.
struct Outcome {
  int failures = 0;       // reports with a true solver failure
  int not_converged = 0;  // notes (calibrations that did not converge)
  void Add(const Outcome& o) { failures += o.failures; not_converged += o.not_converged; }
  int ExitCode(bool strict) const {
    return failures > 0 || (strict && not_converged > 0) ? kExitFailure : kExitDone;
  }
};

// Prints a job's notes and failure reason on stderr ("note: NAME: ..." / "error: NAME:
// ..."), and returns what it counted.
Outcome Announce(const std::string& name, const JobOutput& o, const std::string& report_dir);

// Records a calibration that did not converge as a note of `out` (nothing when it did).
void NoteCalibration(JobOutput& out, const periscope::CalibrationResult& cal);

// One line on stderr, written at once (parallel jobs do not mix lines).
void Milestone(const std::string& line);

// Runs `body`; InputError and OutputRefused -> 2, OutputIoError, filesystem errors and
// bad_alloc -> 3, any other exception -> 1; each with "error: ..." on stderr.
int Guarded(const std::function<int()>& body);
// The same for the exception being handled (call inside a catch block): prints
// "error: <prefix><what>" and returns its exit status. The commands that must act before
// they end (an MPI rank aborts the others with it) use it; Guarded is built on it.
int ExitForCurrentException(const std::string& prefix = "");

// Ends the process with `exit_code` once the command is done: flushes stdout and stderr,
// then std::_Exit, skipping the static destructors of the libraries loaded on demand
// (OSMesa's llvmpipe joins its rasteriser threads and LLVM tears down its globals: 10-60 ms
// of a figure's whole-process time, make bench-process). Nothing is lost by it: every report
// file is committed (fsync'ed and renamed) before the command returns, MPI is finalised by the
// command that started it, and no thread of a job outlives the job. Builds with a sanitizer
// exit normally, so that LeakSanitizer's end-of-process check still runs.
[[noreturn]] void EndProcess(int exit_code);

// Quiets glog (used by Ceres): errors only, to stderr, no log files.
void QuietLibraries(const char* argv0);

std::string VersionText();
// Defaults, exit status and examples for --help.
std::string HelpFooter();

}  // namespace smc::runner
