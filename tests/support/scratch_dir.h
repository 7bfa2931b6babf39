#pragma once
// The one way a test names or makes a temporary folder (docs/building.md, "Tests"):
// TempPath(name) is <system temporary folder>/smc_<name>_<pid>, a name of the test's own with
// the process id, so that tests run in parallel (ctest -j runs each in its own process) never
// share a folder, and a test removes nothing but what its own process made. ScratchDir creates
// that folder empty and removes it when it goes out of scope.
#include <unistd.h>

#include <filesystem>
#include <string>
#include <system_error>

namespace smc::test_support {

inline std::filesystem::path TempPath(const std::string& name) {
  return std::filesystem::temp_directory_path() / ("smc_" + name + "_" + std::to_string(::getpid()));
}

class ScratchDir {
 public:
  explicit ScratchDir(const std::string& name) : path_(TempPath(name)) {
    std::filesystem::remove_all(path_);  // a leftover of this very process (its pid is in the name)
    std::filesystem::create_directories(path_);
  }
  ~ScratchDir() {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;

  const std::filesystem::path& path() const { return path_; }
  std::filesystem::path operator/(const std::string& child) const { return path_ / child; }

 private:
  std::filesystem::path path_;
};

}  // namespace smc::test_support
