// Running the built smc_repro from a test: the whole text of a file, and one command line with
// its output in a log file. Needs SMC_REPRO_BIN (a compile definition of the test target).
#pragma once

#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace smc::test_support {

inline std::string ReadWhole(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// Exit status of `smc_repro ARGS`, stdout and stderr into `log`.
inline int RunRepro(const std::string& args, const std::filesystem::path& log) {
  const std::string cmd = std::string(SMC_REPRO_BIN) + " " + args + " > " + log.string() + " 2>&1";
  return WEXITSTATUS(std::system(cmd.c_str()));
}

}  // namespace smc::test_support
