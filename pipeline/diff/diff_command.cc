#include "pipeline/diff/diff_command.h"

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

}  // namespace smc::diff
