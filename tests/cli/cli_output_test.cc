// The command line and its output folders: exit status 0/1/2/3, a non-report --out left
// untouched, scenario names that would escape --out, inputs that used to abort.
#include <gtest/gtest.h>

#include "tests/cli/cli_helpers.h"

namespace smc::cli_test {
namespace {

class CliOutput : public testing::Test {
 protected:
  void SetUp() override {
    dir_ = Scratch(testing::UnitTest::GetInstance()->current_test_info()->name());
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string Table13() { return Variant(dir_, "table13", "table13"); }
  fs::path dir_;
};

TEST_F(CliOutput, RunWritesAMarkedReportAndReplacesIt) {
  const std::string s = Table13();
  const fs::path out = dir_ / "out";
  Result r = Repro("run --scenario " + s + " --out " + out.string(), dir_);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(fs::exists(out / ".smc-report"));
  EXPECT_TRUE(fs::exists(out / "table.md"));
  r = Repro("run --scenario " + s + " --out " + out.string(), dir_);
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(fs::exists(out / "result.json"));
}

TEST_F(CliOutput, NonReportFolderIsLeftByteForByteUntouched) {
  const fs::path home = dir_ / "home";
  fs::create_directories(home / "docs");
  std::ofstream(home / "thesis.tex") << "\\chapter{mine}\n";
  std::ofstream(home / "docs" / "a.bin") << std::string("\0\xff\x10", 3);
  const auto before = Snapshot(home);
  const Result r = Repro("run --scenario " + Table13() + " --out " + home.string(), dir_);
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find(home.string()), std::string::npos) << r.err;
  EXPECT_EQ(Snapshot(home), before);
}

TEST_F(CliOutput, PlainFileAsOutIsRefused) {
  const fs::path f = dir_ / "file.txt";
  std::ofstream(f) << "keep me";
  const Result r = Repro("run --scenario " + Table13() + " --out " + f.string(), dir_);
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find(f.string()), std::string::npos) << r.err;
  EXPECT_EQ(Read(f), "keep me");
}

TEST_F(CliOutput, ReproduceRefusesAForeignIndexBeforeRunning) {
  fs::create_directories(dir_ / "scen");
  Variant(dir_ / "scen", "table13", "table13");
  fs::create_directories(dir_ / "out");
  std::ofstream(dir_ / "out" / "index.md") << "# my own index\n";
  const Result r = Repro("reproduce --scenarios " + (dir_ / "scen").string() + " --out " +
                             (dir_ / "out").string(), dir_);
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find("index.md"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir_ / "out" / "table13"));
  EXPECT_EQ(Read(dir_ / "out" / "index.md"), "# my own index\n");
}

TEST_F(CliOutput, ReproduceWritesReportsAndIndex) {
  fs::create_directories(dir_ / "scen");
  Variant(dir_ / "scen", "table13", "table13");
  const fs::path out = dir_ / "out";
  Result r = Repro("reproduce --jobs 1 --scenarios " + (dir_ / "scen").string() + " --out " + out.string(), dir_);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(fs::exists(out / "table13" / ".smc-report"));
  EXPECT_TRUE(fs::exists(out / "index.md"));
  r = Repro("reproduce --jobs 1 --scenarios " + (dir_ / "scen").string() + " --out " + out.string(), dir_);
  EXPECT_EQ(r.status, 0) << r.err;
}

TEST_F(CliOutput, AUsersFileInAReportFolderIsKeptAndRefusesRunAndReproduce) {
  fs::create_directories(dir_ / "scen");
  Variant(dir_ / "scen", "table13", "table13");
  const fs::path out = dir_ / "out";
  const std::string reproduce = "reproduce --jobs 1 --scenarios " + (dir_ / "scen").string() + " --out " + out.string();
  ASSERT_EQ(Repro(reproduce, dir_).status, 0);
  std::ofstream(out / "table13" / "my_notes.md") << "my own notes\n";
  const auto before = Snapshot(out);
  for (const std::string& cmd : {reproduce, "run --scenario " + (dir_ / "scen" / "table13.yaml").string() +
                                                " --out " + (out / "table13").string()}) {
    SCOPED_TRACE(cmd);
    const Result r = Repro(cmd, dir_);
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_NE(r.err.find("holds my_notes.md, which smc_repro did not write"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("move it out of"), std::string::npos) << r.err;
    EXPECT_EQ(Snapshot(out), before);
  }
}

struct NameCase {
  std::string label, name;
};

class UnsafeName : public CliOutput, public testing::WithParamInterface<NameCase> {};

TEST_P(UnsafeName, IsBadInputInRunReproduceAndCheck) {
  const std::string s = Variant(dir_, "bad", "table13", "name: table13", "name: " + GetParam().name);
  ASSERT_FALSE(s.empty());
  for (const std::string& cmd : {"run --scenario " + s + " --out " + (dir_ / "o").string(),
                                "check --scenario " + s,
                                "reproduce --scenarios " + dir_.string() + " --out " + (dir_ / "o").string()}) {
    SCOPED_TRACE(cmd);
    const Result r = Repro(cmd, dir_);
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_NE(r.err.find("bad.yaml:1: key 'name'"), std::string::npos) << r.err;
  }
  EXPECT_FALSE(fs::exists(dir_ / "o"));
  EXPECT_FALSE(fs::exists(dir_ / "x"));
}

INSTANTIATE_TEST_SUITE_P(Names, UnsafeName,
                         testing::Values(NameCase{"dotdot", "\"..\""}, NameCase{"dot", "\".\""},
                                         NameCase{"parent", "../x"}, NameCase{"absolute", "/tmp/x"},
                                         NameCase{"slash", "a/b"}, NameCase{"space", "\"a b\""},
                                         NameCase{"hidden", ".x"},
                                         NameCase{"long", std::string(65, 'a')}),
                         [](const auto& info) { return info.param.label; });

TEST_F(CliOutput, FolderAsScenarioIsBadInput) {
  const Result r = Repro("run --scenario " + dir_.string() + " --out " + (dir_ / "out").string(), dir_);
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find("a file, got a folder"), std::string::npos) << r.err;
}

TEST_F(CliOutput, FolderAsModelIsBadInput) {
  const std::string s = Variant(dir_, "m", "table13", "models/suboff_6kt.yaml", "models");
  const Result r = Repro("check --scenario " + s, dir_);
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find("key 'model'"), std::string::npos) << r.err;
}

TEST_F(CliOutput, UnwritableOutputIsAnIoFailure) {
  const Result r = Repro("run --scenario " + Table13() + " --out /proc/smc_x/report", dir_);
  EXPECT_EQ(r.status, 3) << r.err;
  EXPECT_NE(r.err.find("/proc/smc_x"), std::string::npos) << r.err;
}

TEST_F(CliOutput, FullFileSystemGivesTheSystemsReason) {
  // A 64 KiB tmpfs in a private mount namespace; skipped where namespaces are not allowed.
  const fs::path mnt = dir_ / "small";
  fs::create_directories(mnt);
  const std::string probe = "unshare -m sh -c 'mount -t tmpfs -o size=64k tmpfs " + mnt.string() +
                            "' >/dev/null 2>&1";
  if (std::system(probe.c_str()) != 0) GTEST_SKIP() << "cannot mount a small tmpfs here (unshare -m)";
  // Fill it, then run into it: the report cannot be written.
  const std::string prefix = "unshare -m sh -c 'mount -t tmpfs -o size=64k tmpfs " + mnt.string() +
                             " && { cat /dev/zero > " + mnt.string() + "/filler 2>/dev/null; exec ";
  const Result r = Repro("run --scenario " + Table13() + " --out " + (mnt / "r").string() + "; }'", dir_, prefix);
  EXPECT_EQ(r.status, 3) << r.err;
  EXPECT_NE(r.err.find("No space left on device"), std::string::npos) << r.err;
}

TEST_F(CliOutput, VersionAndHelp) {
  Result r = Repro("--version", dir_);
  EXPECT_EQ(r.status, 0);
  EXPECT_NE(r.out.find("smc_repro "), std::string::npos) << r.out;
  r = Repro("--help", dir_);
  EXPECT_EQ(r.status, 0);
  for (const char* s : {"Exit status", "  3  an I/O", "Examples", "--jobs 2", "reports/<scenario name>"})
    EXPECT_NE(r.out.find(s), std::string::npos) << s << "\n" << r.out;
  r = Repro("run --no-such-flag", dir_);
  EXPECT_EQ(r.status, 2);
}

}  // namespace
}  // namespace smc::cli_test
