#pragma once
// The command line of `smc_repro diff` (diff_command.h). Header-only and included only by the
// runner's main.cc: CLI11 is header-only and costs seconds to compile, so it is compiled in
// one translation unit of the build.
#include <CLI/CLI.hpp>
#include <ostream>
#include <string>
#include <vector>

#include "pipeline/diff/diff_command.h"

namespace smc::diff {

class DiffCommand {
 public:
  explicit DiffCommand(CLI::App& app)  // adds the subcommand to `app`
      : command_(app.add_subcommand("diff", "compare two report trees cell by cell (exit 1 on a change)")) {
    command_->add_option("trees", trees_, "OLD NEW report folders (one or two with --published)")->expected(1, 2);
    command_->add_flag("--published", published_, "per report, the cells outside tolerance against the thesis");
  }
  bool Chosen() const { return command_->parsed(); }
  int Run(std::ostream& out) const { return RunDiff(trees_, published_, out); }

 private:
  CLI::App* command_;
  std::vector<std::string> trees_;
  bool published_ = false;
};

}  // namespace smc::diff
