#pragma once
// `smc_repro watch`: one long-lived process that keeps the scenarios' reports up to date. It
// writes every report once (through the result store, so an unchanged one is only rewritten),
// then waits for a scenario, model or any other file a report read to be saved
// (common/file_watch.h: inotify, or polling) and re-runs the reports that read it, and only
// those, printing for each which files and cells changed and the cells that moved most (as
// `smc_repro diff` counts them). OSMesa/LLVM, Graphviz and the store stay loaded between saves.
// Bad input in an edited file prints the usual error and the watch goes on. SIGINT or SIGTERM
// ends it after the pass in progress (exit 0).
#include <iosfwd>
#include <string>

#include "pipeline/runner/report_store.h"

namespace smc::runner {

struct WatchOptions {
  std::string scenarios_dir = "scenarios";
  std::string out = "reports";
  int jobs = 2;
  bool poll = false;    // poll the folders instead of inotify
  int max_passes = 0;   // > 0: end after this many passes after the first (tests)
};

// The exit status (cli_outcome.h): 2 when the first pass finds bad input in the folder itself
// (not a folder, no scenario, an output it may not write); errors after that are printed and
// watched past.
int RunWatch(const WatchOptions& options, const ReportStore& store, std::ostream& out);

}  // namespace smc::runner
