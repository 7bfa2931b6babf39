#pragma once
// Test data shared by the runner tests on reduced periscope-depth scenarios: a short protocol
// (indented for a mapping two levels deep) and a writer into a per-test temporary folder.
#include <filesystem>
#include <fstream>
#include <string>

#include "tests/support/scratch_dir.h"

namespace smc::test_support {

// settle 50 s, window to 150 s, rtol 1e-4: cheap enough for a test, long enough to settle.
inline const char* kReducedProtocol = R"(
    z_cmd_ft: 55.0
    start: trimmed
    settle_s: 50.0
    t_end_s: 150.0
    sample_dt_s: 0.5
    rtol: 1.0e-4
    max_step_s: 1.0
)";

// Writes `text` to TempPath(folder)/<name> (scratch_dir.h) and returns the path.
inline std::filesystem::path WriteScenario(const std::string& folder, const std::string& name,
                                           const std::string& text) {
  const std::filesystem::path dir = TempPath(folder);
  std::filesystem::create_directories(dir);
  const std::filesystem::path p = dir / name;
  std::ofstream(p) << text;
  return p;
}

}  // namespace smc::test_support
