#pragma once
// The marker `.smc-report` of a report folder: the files of the folder that smc_repro
// wrote, and so the only ones a later run may replace (report_dir.h). Readable text:
//
//   smc_repro report folder: the next run writing here replaces it as a whole.
//   It writes only the files listed below and refuses this folder while it holds anything else.
//   result.json
//   table.csv
//   table.md
//
// The first line is the one every marker has carried; the second says what the list is;
// then one file name a line, sorted. A marker of the first line alone was written before
// the list existed (a "legacy" marker: which files it covers is not recorded).
#include <set>
#include <string>
#include <vector>

namespace smc::report {

inline constexpr const char* kReportMarker = ".smc-report";

// The marker of a report made of `names` (plain file names, without the marker itself).
std::string MarkerText(const std::vector<std::string>& names);

struct Marker {
  enum class Kind {
    kListed,   // this tool's marker with its list of files
    kLegacy,   // this tool's marker of one line, from before the list
    kForeign,  // a file named .smc-report that this tool did not write
  };
  Kind kind = Kind::kForeign;
  std::set<std::string> files;  // kListed: the listed names (the marker not among them)
};

Marker ParseMarker(const std::string& text);

}  // namespace smc::report
