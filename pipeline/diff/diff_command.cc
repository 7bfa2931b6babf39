#include "pipeline/diff/diff_command.h"

#include <CLI/CLI.hpp>
#include <ostream>

#include "pipeline/common/input_error.h"
#include "pipeline/diff/published_summary.h"
#include "pipeline/diff/report_diff.h"

namespace smc::diff {

int RunDiff(const std::vector<std::string>& trees, bool published, std::ostream& out) {
  if (published) {
    if (trees.empty() || trees.size() > 2)
      throw InputError("command line", "diff --published", 0, "one report tree, or two (OLD NEW)");
    const auto newest = SummarisePublished(trees.back());
    const auto old = trees.size() == 2 ? SummarisePublished(trees.front()) : std::vector<PublishedTable>{};
    out << FormatPublished(newest, old);
    return 0;
  }
  if (trees.size() != 2) throw InputError("command line", "diff", 0, "two report trees: OLD NEW");
  const TreeDiff d = DiffTrees(trees[0], trees[1]);
  out << FormatDiff(d);
  return d.Equal() ? 0 : 1;
}

DiffCommand::DiffCommand(CLI::App& app) {
  command_ = app.add_subcommand("diff", "compare two report trees cell by cell (exit 1 on a change)");
  command_->add_option("trees", trees_, "OLD NEW report folders (one or two with --published)")->expected(1, 2);
  command_->add_flag("--published", published_, "per report, the cells outside tolerance against the thesis");
}

bool DiffCommand::Chosen() const { return command_->parsed(); }

}  // namespace smc::diff
