#pragma once
// Test data for the scenario tests: copies of scenarios/*.yaml, edited, written under the
// system's temporary folder (never into the source tree). The folder mirrors the
// repository's layout one level down (<temp>/smc_<folder>_<pid>/scenarios/ beside links to
// models/ and reference/), so the copies' relative model and reference paths resolve.
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "tests/support/scratch_dir.h"

namespace smc::scenario::copies {

// TempPath(folder)/scenarios (scratch_dir.h), created with the links beside it.
inline std::filesystem::path ScenarioCopyDir(const std::string& folder) {
  namespace fs = std::filesystem;
  const fs::path root = test_support::TempPath(folder);
  fs::create_directories(root / "scenarios");
  for (const char* linked : {"models", "reference"}) {
    const fs::path link = root / linked, target = fs::path(SMC_SOURCE_ROOT) / linked;
    // A folder of the same name left by another checkout's run (its pid reused, e.g. in
    // another container sharing the temporary folder) links elsewhere: link this checkout.
    if (fs::is_symlink(fs::symlink_status(link)) && fs::read_symlink(link) != target)
      fs::remove(link);
    if (!fs::exists(fs::symlink_status(link))) fs::create_directory_symlink(target, link);
  }
  return root / "scenarios";
}

inline std::string ReadText(const std::string& path) {
  std::ifstream in(path);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

}  // namespace smc::scenario::copies
