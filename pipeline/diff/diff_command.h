#pragma once
// The `diff` subcommand of smc_repro (its command line: diff_cli.h, which the runner adds with
// one line):
//   smc_repro diff OLD NEW               every changed cell; exit 0 equal, 1 changed
//   smc_repro diff --published TREE [NEW]  per report, the cells outside tolerance against
//                                          the thesis (exit 0)
// Bad input (a tree that is not a folder, an unreadable result.json, a wrong number of
// trees) throws InputError, which the runner turns into exit status 2.
#include <iosfwd>
#include <string>
#include <vector>

namespace smc::diff {

// The whole command without the command line: what `Run` does with its parsed arguments.
int RunDiff(const std::vector<std::string>& trees, bool published, std::ostream& out);

}  // namespace smc::diff
