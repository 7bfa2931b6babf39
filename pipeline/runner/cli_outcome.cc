#include "pipeline/runner/cli_outcome.h"

#include <glog/logging.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <new>
#include <system_error>

#include "pipeline/common/address_space.h"
#include "pipeline/common/input_error.h"
#include "pipeline/common/one_line.h"
#include "pipeline/common/progress.h"
#include "pipeline/periscope/calibration.h"
#include "pipeline/report/provenance.h"
#include "pipeline/report/report_dir.h"

namespace smc::runner {
namespace {

constexpr std::size_t kLongestMessage = 2000;

// A message as the terminal may show it, on one line: control characters (an ESC sequence
// copied from a scenario, a line break) as visible \xNN escapes, bytes that are not UTF-8 text as \xNN too, and at most
// kLongestMessage bytes (the quoted content of a binary file is cut).
std::string Printable(const std::string& text) {
  std::string out;
  char buf[8];
  for (std::size_t i = 0; i < text.size() && out.size() < kLongestMessage; ++i) {
    const unsigned char c = static_cast<unsigned char>(text[i]);
    if (c < 0x20 || c == 0x7f || c >= 0x80) {
      // A well-formed UTF-8 sequence passes unchanged.
      std::size_t len = c >= 0xf5 ? 0 : c >= 0xf0 ? 4 : c >= 0xe0 ? 3 : c >= 0xc2 ? 2 : 0;
      for (std::size_t k = 1; len && k < len; ++k)
        if (i + k >= text.size() || (static_cast<unsigned char>(text[i + k]) & 0xc0) != 0x80) len = 0;
      if (len) {
        out.append(text, i, len);
        i += len - 1;
        continue;
      }
      std::snprintf(buf, sizeof buf, "\\x%02x", c);
      out += buf;
    } else {
      out += static_cast<char>(c);
    }
  }
  if (out.size() >= kLongestMessage) out += "... (cut at " + std::to_string(kLongestMessage) + " bytes)";
  return out;
}

int Error(int code, const std::string& text) {
  Milestone("error: " + Printable(WithoutAddresses(text)));
  return code;
}

}  // namespace

void Milestone(const std::string& line) { ProgressBoard::For(stderr).Print(line); }

void NoteCalibration(JobOutput& out, const periscope::CalibrationResult& cal) {
  if (!cal.failed()) return;
  out.not_converged.push_back(
      "case " + cal.case_name +
      ": the calibration of the wave-force scales (grid search, then NLopt COBYLA) did not "
      "converge: " + OneLine(cal.message));
}

Outcome Announce(const std::string& name, const JobOutput& o, const std::string& report_dir) {
  Outcome r;
  for (const auto& note : o.not_converged) Milestone("note: " + name + ": " + note);
  r.not_converged = static_cast<int>(o.not_converged.size());
  if (o.solver_failures) {
    Milestone("error: " + name + ": a solver failed: " + OneLine(o.summary) + " (see " +
              report_dir + "/table.md)");
    r.failures = 1;
  }
  return r;
}

int ExitForCurrentException(const std::string& prefix) {
  try {
    throw;
  } catch (const InputError& e) {
    return Error(kExitBadInput, prefix + e.what());
  } catch (const report::OutputRefused& e) {
    return Error(kExitBadInput, prefix + e.what());
  } catch (const report::OutputIoError& e) {
    return Error(kExitIo, prefix + e.what());
  } catch (const std::filesystem::filesystem_error& e) {
    return Error(kExitIo, prefix + e.what());
  } catch (const ResourceError& e) {
    return Error(kExitIo, prefix + e.what());
  } catch (const std::bad_alloc&) {
    return Error(kExitIo, prefix + "out of memory (std::bad_alloc: the address space or the memory is exhausted)");
  } catch (const std::system_error& e) {  // e.g. a thread that cannot be started
    return Error(kExitIo, prefix + "the system refused a resource: " + e.what());
  } catch (const std::exception& e) {
    return Error(kExitFailure, prefix + "internal failure: " + e.what());
  } catch (...) {
    return Error(kExitFailure, prefix + "internal failure (an unknown exception)");
  }
}

int Guarded(const std::function<int()>& body) {
  try {
    return body();
  } catch (...) {
    return ExitForCurrentException();
  }
}

void EndProcess(int exit_code) {
  std::cout.flush();
  std::cerr.flush();
  std::fflush(stdout);
  std::fflush(stderr);
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
  std::exit(exit_code);
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer) || \
    __has_feature(memory_sanitizer)
  std::exit(exit_code);
#endif
#endif
  std::_Exit(exit_code);
}

void QuietLibraries(const char* argv0) {
  FLAGS_logtostderr = true;
  // Solver messages reach the report and stderr through our own lines; glog's (Ceres's
  // warnings and errors, with addresses) would only be noise. FATAL still aborts loudly.
  FLAGS_minloglevel = google::GLOG_FATAL;
  google::InitGoogleLogging(argv0);
}

std::string VersionText() {
  return "smc_repro 1.0 (revision " + report::CollectProvenance().git_revision + ")";
}

std::string HelpFooter() {
  return "Defaults: run --out reports/<scenario name>; reproduce --scenarios scenarios --out "
         "reports --jobs 2.\n"
         "An output folder is replaced only when it is absent, empty, or a report of this tool\n"
         "holding only the files its .smc-report marker lists; anything else (a file of yours\n"
         "in a report folder too) is refused (exit 2), naming it: move it out and run again.\n\n"
         "Exit status:\n"
         "  0  done (a calibration that did not converge is noted on stderr)\n"
         "  1  a numerical failure recorded in the report; with --strict also a calibration\n"
         "     that did not converge\n"
         "  2  bad input: scenario, model, flag or output path (nothing written)\n"
         "  3  an I/O or resource failure: cannot write, disk full, out of memory\n\n"
         "Examples:\n"
         "  smc_repro run --scenario scenarios/table13.yaml --out /tmp/table13\n"
         "  smc_repro reproduce --scenarios scenarios --out reports --jobs 2 --strict\n";
}

}  // namespace smc::runner
