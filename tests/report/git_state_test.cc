// The in-process git reader agrees with git itself: a scratch repository is put
// through the states a working tree goes through (clean, edited, touched, staged,
// deleted, committed) and ReadGitState is compared with `git status` each time.
#include "pipeline/report/git_state.h"
#include "tests/support/scratch_dir.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

namespace smc::report {
namespace {

namespace fs = std::filesystem;

const std::vector<std::string> kPaths = {"pipeline", "CMakeLists.txt"};

class GitStateTest : public testing::Test {
 protected:
  void SetUp() override {
    root_ = test_support::TempPath("git_state_test");
    fs::remove_all(root_);
    fs::create_directories(root_ / "pipeline" / "stage");
    Git("init -q");
    Write("CMakeLists.txt", "project(x)\n");
    Write("pipeline/stage/a.cc", "int a;\n");
    Write("pipeline/stage/b.cc", "int b;\n");
    Write("README.md", "outside the tracked paths\n");
    Git("add -A");
    Git("-c user.name=t -c user.email=t@t commit -q -m first");
  }
  void TearDown() override { fs::remove_all(root_); }

  void Git(const std::string& args) const {
    ASSERT_EQ(std::system(("git -C '" + root_.string() + "' " + args + " >/dev/null 2>&1").c_str()), 0)
        << args;
  }
  void Write(const std::string& file, const std::string& text) const {
    std::ofstream(root_ / file, std::ios::binary) << text;
  }
  // What record_git_tree.cmake records at build time.
  std::optional<HeadTreeSnapshot> Snapshot() const {
    const std::string file = (root_ / "head_tree.txt").string();
    const std::string git = "git -C '" + root_.string() + "' ";
    std::system(("(" + git + "rev-parse HEAD && " + git +
                 "ls-tree -r HEAD -- pipeline CMakeLists.txt) > '" + file + "'").c_str());
    return ReadHeadTreeSnapshot(file);
  }
  bool GitSaysDirty() const {
    const std::string command = "git -C '" + root_.string() +
                                "' status --porcelain --untracked-files=no -- pipeline CMakeLists.txt";
    FILE* pipe = popen(command.c_str(), "r");
    char buf[256];
    const bool any = fgets(buf, sizeof buf, pipe) != nullptr;
    pclose(pipe);
    return any;
  }
  // Asserts that the reader knows the state and agrees with git; returns the state.
  bool Dirty() const {
    const GitState g = ReadGitState(root_.string(), kPaths, Snapshot());
    EXPECT_EQ(g.status, GitState::Status::kKnown) << g.why;
    EXPECT_EQ(g.dirty, GitSaysDirty());
    return g.dirty;
  }

  fs::path root_;
};

TEST_F(GitStateTest, FreshCommitIsClean) {
  EXPECT_FALSE(Dirty());
  const GitState g = ReadGitState(root_.string(), kPaths, Snapshot());
  EXPECT_EQ(g.revision, Snapshot()->revision);
  EXPECT_EQ(g.revision.size(), 40u);
}

TEST_F(GitStateTest, EditedTrackedFileIsDirtyAndRevertingItIsClean) {
  Write("pipeline/stage/a.cc", "int a = 1;\n");
  EXPECT_TRUE(Dirty());
  Write("pipeline/stage/a.cc", "int a;\n");  // same bytes, new stat data
  EXPECT_FALSE(Dirty());
}

TEST_F(GitStateTest, SameSizeEditIsDirty) {
  Write("pipeline/stage/b.cc", "int c;\n");
  EXPECT_TRUE(Dirty());
}

TEST_F(GitStateTest, StagedChangeIsDirty) {
  Write("CMakeLists.txt", "project(y)\n");
  Git("add CMakeLists.txt");
  EXPECT_TRUE(Dirty());
}

TEST_F(GitStateTest, DeletedAndExecutableFilesAreDirty) {
  fs::remove(root_ / "pipeline/stage/b.cc");
  EXPECT_TRUE(Dirty());
  Git("checkout -- pipeline/stage/b.cc");
  EXPECT_FALSE(Dirty());
  fs::permissions(root_ / "pipeline/stage/a.cc", fs::perms::owner_exec, fs::perm_options::add);
  EXPECT_TRUE(Dirty());
}

TEST_F(GitStateTest, ChangesOutsideThePathsAndUntrackedFilesAreClean) {
  Write("README.md", "edited\n");
  Write("pipeline/stage/new.cc", "untracked\n");
  EXPECT_FALSE(Dirty());
}

TEST_F(GitStateTest, IndexVersion4IsRead) {
  Git("update-index --index-version 4");
  EXPECT_FALSE(Dirty());
  Write("pipeline/stage/b.cc", "int b = 2;\n");
  EXPECT_TRUE(Dirty());
}

TEST_F(GitStateTest, CommitFollowsTheBranchAndAStaleSnapshotNeedsGit) {
  const auto before = Snapshot();
  Write("pipeline/stage/a.cc", "int a = 3;\n");
  Git("-c user.name=t -c user.email=t@t commit -q -am second");
  const GitState stale = ReadGitState(root_.string(), kPaths, before);
  EXPECT_EQ(stale.status, GitState::Status::kNeedsGit);
  EXPECT_NE(stale.revision, before->revision);
  EXPECT_FALSE(Dirty());
  Git("pack-refs --all");  // the branch now lives in packed-refs only
  EXPECT_EQ(ReadGitState(root_.string(), kPaths, Snapshot()).revision, Snapshot()->revision);
}

TEST_F(GitStateTest, WorktreeIsFollowedThroughItsGitFile) {
  const fs::path other = root_.string() + "_worktree";
  fs::remove_all(other);
  Git("worktree add -q '" + other.string() + "' -b other");
  const GitState g = ReadGitState(other.string(), kPaths, std::nullopt);
  EXPECT_EQ(g.status, GitState::Status::kNeedsGit);
  EXPECT_EQ(g.revision, Snapshot()->revision);
  fs::remove_all(other);
}

TEST_F(GitStateTest, OutsideACheckoutThereIsNoRevision) {
  const fs::path plain = root_.string() + "_plain";
  fs::create_directories(plain);
  EXPECT_EQ(ReadGitState(plain.string(), kPaths, std::nullopt).status,
            GitState::Status::kNoCheckout);
  fs::remove_all(plain);
}

}  // namespace
}  // namespace smc::report
