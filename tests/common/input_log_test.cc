// The input log (pipeline/common/input_log.h): reads and looked-for-but-absent files are
// dependencies, each with the digest the result store compares against.
#include "pipeline/common/input_log.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

namespace smc {
namespace {

std::string Normal(const std::string& path) {
  return std::filesystem::absolute(path).lexically_normal().string();
}

TEST(InputLog, AnAbsentFileIsADependencyWithTheEmptyDigest) {
  InputLog log;
  {
    ScopedInputLog attach(&log);
    NoteInputAbsent("studies/none_yet/study.json");
    NoteInputRead("scenarios/table15.yaml", "");
  }
  const auto reads = log.reads();
  ASSERT_EQ(reads.size(), 2u);
  EXPECT_EQ(reads.at(Normal("studies/none_yet/study.json")), "");
  // An empty file that appears is not the absent one: its digest is the SHA-256 of no bytes.
  EXPECT_EQ(reads.at(Normal("scenarios/table15.yaml")),
            "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
}

TEST(InputLog, AFileAbsentThenReadInOneRunIsNeverTrusted) {
  InputLog log;
  {
    ScopedInputLog attach(&log);
    NoteInputAbsent("studies/arriving/study.json");
    NoteInputRead("studies/arriving/study.json", "{}");
  }
  EXPECT_EQ(log.reads().at(Normal("studies/arriving/study.json")), "changed-during-run");
}

}  // namespace
}  // namespace smc
