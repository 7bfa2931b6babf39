#pragma once
// Two small report trees in a fresh temporary folder, for the report diff tests.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>

#include "tests/support/scratch_dir.h"

namespace smc::diff {

// Whether `text` contains `part`.
inline bool Has(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

class Trees : public testing::Test {
 protected:
  void SetUp() override {
    const auto* info = testing::UnitTest::GetInstance()->current_test_info();
    root_ = test_support::TempPath("diff_test_" + std::string(info->name()));
    std::filesystem::remove_all(root_);
  }
  void TearDown() override { std::filesystem::remove_all(root_); }

  std::string Old() const { return (root_ / "old").string(); }
  std::string New() const { return (root_ / "new").string(); }

  // Writes `text` to `file` (relative to the tree) in the old tree, the new tree or both.
  void Write(const std::string& tree, const std::string& file, const std::string& text) {
    const auto path = root_ / tree / file;
    std::filesystem::create_directories(path.parent_path());
    std::ofstream(path, std::ios::binary) << text;
  }
  void Both(const std::string& file, const std::string& text) {
    Write("old", file, text);
    Write("new", file, text);
  }

  // A result.json of scenario kind `kind` with one number and one verdict text.
  static std::string Result(const std::string& kind, const std::string& number, const std::string& flag = "ok",
                            const std::string& revision = "b96f9d2bddf6", const std::string& host = "vm") {
    return "{\"provenance\": {\"git_revision\": \"" + revision + "\", \"host\": \"" + host +
           "\", \"started_utc\": \"2026-12-13T03:34:20Z\", \"wall_time_s\": 0.25, \"libraries\": {\"ceres\": \"2.1.0\"}},\n"
           " \"scenario\": {\"kind\": \"" + kind + "\", \"name\": \"t\"},\n"
           " \"rows\": [{\"quantity\": \"w_ss\", \"value\": " + number + ", \"flag\": \"" + flag + "\"}],\n"
           " \"summary\": {\"cells_compared\": 3, \"cells_outside_tolerance\": 1, \"text\": \"3 cells\"}}\n";
  }

 private:
  std::filesystem::path root_;
};

}  // namespace smc::diff
