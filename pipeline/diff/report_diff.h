#pragma once
// `smc_repro diff OLD NEW`: compares two report trees (what `smc_repro reproduce` writes)
// cell by cell and lists every change. See docs/report_diff.md.
//
// - result.json: every leaf by its JSON path; numbers within the tolerance of their class
//   (tolerance.h, chosen by the report's scenario kind and the leaf's key), text, booleans
//   and nulls exactly. The provenance (git revision, start time, host, library versions,
//   wall and process time) is ignored, wherever it sits.
// - *.csv: rows aligned by their text (cells.h), numbers per column within tolerance plus
//   one unit of the printed digit.
// - other text files (table.md, index.md, *.svg): lines aligned the same way, numbers
//   within tolerance, text exactly; the provenance values of the report's result.json are
//   masked first (table.md prints the revision, time and host). The markers .smc-report
//   (the list of a folder's files) are left out.
// - a text file holding a NUL byte: equal only when byte-identical; *.png: both PNGs of the
//   same size and format (the pixels depend on the rasteriser; the plotted data is in the
//   CSV beside); any other file: byte for byte. The execution facts of result.json
//   (`execution`: workers, members computed here) are ignored like the provenance.
// - a file present on one side only is a change ("added file" / "removed file"), and so is
//   a cell or row present on one side only; a changed row is shown old -> new where it differs.
#include <string>
#include <vector>

namespace smc::diff {

struct Change {
  std::string file;      // relative to the tree, e.g. "table13/table.csv"
  std::string where;     // JSON path, "row 4 [w_ss], column Published", "line 12", or ""
  std::string old_text;  // "" when absent on the old side
  std::string new_text;  // "" when absent on the new side
  std::string tolerance; // class name for numbers outside tolerance, "" otherwise
  enum class Type { kNumber, kText, kAdded, kRemoved, kAddedFile, kRemovedFile } type = Type::kText;
};

struct TreeDiff {
  int files_compared = 0;  // present on both sides
  int cells_compared = 0;  // numbers and text cells compared on both sides
  std::vector<Change> changes;
  bool Equal() const { return changes.empty(); }
};

// InputError when a tree is not a folder, or a result.json or CSV file cannot be read.
TreeDiff DiffTrees(const std::string& old_dir, const std::string& new_dir);

// One line per change, then a summary line.
std::string FormatDiff(const TreeDiff& diff);

}  // namespace smc::diff
