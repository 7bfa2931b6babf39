#pragma once
// `smc_repro diff --published TREE [NEW]`: per report, the cells outside tolerance against
// the thesis, as the report itself judged them (result.json `summary.cells_compared` and
// `cells_outside_tolerance`), with the rows that carry the verdict: the rows of table.csv
// (or, without one, of the tables in table.md) whose `flag` or `verdict` column starts with
// a word in capitals (EXCEEDS, MISPRINT, DIFFERS: the reports' flags for a cell outside
// tolerance). With a second tree, each count is shown old -> new.
#include <string>
#include <vector>

namespace smc::diff {

struct PublishedTable {
  std::string name;         // the report folder
  int cells_compared = 0;
  int cells_outside = 0;
  std::string summary;      // result.json summary.text
  std::vector<std::string> flagged_rows;  // "table.csv line 8: quantity=z_ss, ..., flag=EXCEEDS"
};

// InputError when `dir` is not a folder or a result.json cannot be read.
std::vector<PublishedTable> SummarisePublished(const std::string& dir);

// `old_tables` may be empty (one tree).
std::string FormatPublished(const std::vector<PublishedTable>& tables, const std::vector<PublishedTable>& old_tables);

}  // namespace smc::diff
