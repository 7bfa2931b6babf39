#pragma once
// `smc_repro reproduce`: every scenario of a folder into its report under one output folder, and
// reports/index.md; the pieces `smc_repro watch` (watch.h) shares with it.
#include <string>
#include <vector>

#include "pipeline/runner/job.h"
#include "pipeline/runner/report_store.h"

namespace smc::runner {

// The first line of the index this tool writes (CheckFileTarget refuses any other file there).
inline constexpr const char* kIndexHeading = "# Reproduction of the sliding mode depth-control chapter\n";

// The *.yaml files of `dir`, sorted; InputError when it is not a folder or holds none.
std::vector<std::string> ScenarioFiles(const std::string& dir);

// reports/index.md: one line per report (name, kind, title, summary), then every figure.
std::string IndexMarkdown(const std::vector<scenario::Scenario>& scenarios,
                          const std::vector<JobOutput>& outputs);

// InputError when two scenarios have one name.
void CheckUniqueNames(const std::vector<scenario::Scenario>& scenarios);

// Runs every scenario of `dir` (on `jobs` threads, sharing `session`, through `store`) and
// commits their reports and the index into `out`; every output is checked before anything is
// computed and again before the first is committed. The exit status (cli_outcome.h).
int Reproduce(const std::string& dir, const std::string& out, int jobs, bool strict,
              periscope::Session& session, const ReportStore& store);

}  // namespace smc::runner
