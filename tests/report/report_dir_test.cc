// Ownership of output and atomic replacement (report_dir.h): a report replaces only a
// report; a kill -9 at each step of the replacement leaves the old report or the new
// one, complete; the next run removes what a killed one left; writers are serialised.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <thread>

#include "pipeline/report/atomic_fs.h"
#include "pipeline/report/owned_temporary.h"
#include "pipeline/report/report_dir.h"
#include "pipeline/report/report_marker.h"
#include "tests/support/kill_at_step.h"
#include "tests/support/scratch_dir.h"

namespace smc::report {
namespace {
namespace fs = std::filesystem;
using Tree = std::map<std::string, std::string>;

std::string Read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

// Every entry under `dir` (relative path -> content, "<dir>" for folders).
Tree Snapshot(const fs::path& dir) {
  Tree t;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    t[fs::relative(e.path(), dir).string()] = e.is_directory() ? "<dir>" : Read(e.path());
  return t;
}

class ReportDirTest : public testing::Test {
 protected:
  void SetUp() override {
    root_ = test_support::TempPath(std::string("report_dir_test_") +
                                   testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(root_);
    fs::create_directories(root_);
  }
  void TearDown() override { fs::remove_all(root_); }

  static ReportDir Report(const std::string& tag, int files) {
    ReportDir r;
    for (int i = 0; i < files; ++i)
      r.Add("file" + std::to_string(i) + ".txt", tag + " content " + std::to_string(i));
    return r;
  }
  static Tree Expected(const std::string& tag, int files) {
    Tree t;
    std::vector<std::string> names;
    for (int i = 0; i < files; ++i) {
      names.push_back("file" + std::to_string(i) + ".txt");
      t[names.back()] = tag + " content " + std::to_string(i);
    }
    t[kReportMarker] = MarkerText(names);
    return t;
  }
  // The message of the OutputRefused that `f` throws ("" and a failure when none).
  template <typename F>
  static std::string RefusalOf(F&& f) {
    try {
      f();
    } catch (const OutputRefused& e) {
      return e.what();
    }
    ADD_FAILURE() << "not refused";
    return "";
  }
  // Only `target` (no temporaries) in root_.
  void ExpectOnly(const std::string& name) {
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(root_)) names.push_back(e.path().filename().string());
    EXPECT_EQ(names, std::vector<std::string>{name});
  }
  fs::path root_;
};

TEST_F(ReportDirTest, NewReportCarriesTheMarker) {
  Report("new", 2).Commit((root_ / "r").string());
  EXPECT_EQ(Snapshot(root_ / "r"), Expected("new", 2));
  EXPECT_TRUE(IsReportFolder((root_ / "r").string()));
  ExpectOnly("r");
}

TEST_F(ReportDirTest, ReplacesAPreviousReport) {
  Report("old", 3).Commit((root_ / "r").string());
  Report("new", 2).Commit((root_ / "r").string());
  EXPECT_EQ(Snapshot(root_ / "r"), Expected("new", 2));
  ExpectOnly("r");
}

TEST_F(ReportDirTest, PlainFileIsRefusedAndUntouched) {
  const fs::path f = root_ / "notes.txt";
  std::ofstream(f) << "my own notes\n";
  try {
    Report("new", 1).Commit(f.string());
    FAIL() << "a plain file was replaced";
  } catch (const OutputRefused& e) {
    EXPECT_NE(std::string(e.what()).find(f.string()), std::string::npos) << e.what();
  }
  EXPECT_EQ(Read(f), "my own notes\n");
  ExpectOnly("notes.txt");
}

TEST_F(ReportDirTest, FolderOfOtherFilesIsRefusedAndUntouchedByteForByte) {
  const fs::path d = root_ / "home";
  fs::create_directories(d / "sub");
  std::ofstream(d / "a.txt") << "alpha";
  std::ofstream(d / "sub" / "b.bin") << std::string("\0\1\2", 3);
  std::ofstream(d / "result.json") << "{\"mine\": true}";  // a result.json, not ours
  const Tree before = Snapshot(d);
  EXPECT_THROW(Report("new", 1).Commit(d.string()), OutputRefused);
  EXPECT_THROW(CheckReportTarget(d.string()), OutputRefused);
  EXPECT_EQ(Snapshot(d), before);
  ExpectOnly("home");
}

TEST_F(ReportDirTest, EmptyFolderAndAbsentFolderAreAccepted) {
  fs::create_directories(root_ / "empty");
  Report("new", 1).Commit((root_ / "empty").string());
  EXPECT_EQ(Snapshot(root_ / "empty"), Expected("new", 1));
  Report("new", 1).Commit((root_ / "deeper" / "absent").string());
  EXPECT_EQ(Snapshot(root_ / "deeper" / "absent"), Expected("new", 1));
}

TEST_F(ReportDirTest, SymlinkDotAndRootAreRefused) {
  Report("old", 1).Commit((root_ / "r").string());
  fs::create_directory_symlink(root_ / "r", root_ / "link");
  EXPECT_THROW(Report("new", 1).Commit((root_ / "link").string()), OutputRefused);
  EXPECT_THROW(Report("new", 1).Commit("/"), OutputRefused);
  EXPECT_THROW(Report("new", 1).Commit((root_ / "r" / "..").string()), OutputRefused);
  EXPECT_EQ(Snapshot(root_ / "r"), Expected("old", 1));
}

// A report of the files of the shipped reports/table13 (but the marker), new content.
ReportDir LikeShippedTable13(const fs::path& shipped) {
  ReportDir r;
  for (const auto& e : fs::directory_iterator(shipped))
    if (e.path().filename() != kReportMarker) r.Add(e.path().filename().string(), "new");
  return r;
}

TEST_F(ReportDirTest, FolderWrittenBeforeTheMarkerIsAReport) {
  // A committed report of reports/ without its marker: its result.json carries provenance.
  const fs::path shipped = fs::path(SMC_SOURCE_ROOT) / "reports" / "table13";
  ASSERT_TRUE(fs::exists(shipped / "result.json"));
  fs::copy(shipped, root_ / "table13");
  fs::remove(root_ / "table13" / kReportMarker);
  EXPECT_TRUE(IsReportFolder((root_ / "table13").string()));
  LikeShippedTable13(shipped).Commit((root_ / "table13").string());
  EXPECT_TRUE(fs::exists(root_ / "table13" / kReportMarker));
  EXPECT_EQ(Read(root_ / "table13" / "table.md"), "new");
  // ... but a sub-folder in it is someone's own: refused before and after the computation.
  fs::copy(shipped, root_ / "other");
  fs::remove(root_ / "other" / kReportMarker);
  fs::create_directory(root_ / "other" / "mine");
  const Tree before = Snapshot(root_ / "other");
  const std::string why = RefusalOf([&] { CheckReportTarget((root_ / "other").string()); });
  EXPECT_NE(why.find("holds mine/, which smc_repro did not write"), std::string::npos) << why;
  EXPECT_THROW(LikeShippedTable13(shipped).Commit((root_ / "other").string()), OutputRefused);
  EXPECT_EQ(Snapshot(root_ / "other"), before);
}

TEST_F(ReportDirTest, TheMarkerListsTheFilesItsReportWrote) {
  Report("new", 2).Commit((root_ / "r").string());
  EXPECT_EQ(Read(root_ / "r" / kReportMarker),
            "smc_repro report folder: the next run writing here replaces it as a whole.\n"
            "It writes only the files listed below and refuses this folder while it holds anything else.\n"
            "file0.txt\nfile1.txt\n");
  const Marker m = ParseMarker(Read(root_ / "r" / kReportMarker));
  EXPECT_EQ(m.kind, Marker::Kind::kListed);
  EXPECT_EQ(m.files, (std::set<std::string>{"file0.txt", "file1.txt"}));
}

TEST_F(ReportDirTest, AForeignFileInAReportIsRefusedNamedAndSurvives) {
  const fs::path r = root_ / "r";
  Report("old", 2).Commit(r.string());
  std::ofstream(r / "my_notes.md") << "my own notes\n";
  const Tree before = Snapshot(r);
  const std::string why = RefusalOf([&] { Report("new", 2).Commit(r.string()); });
  EXPECT_NE(why.find(r.string() + " holds my_notes.md, which smc_repro did not write (its .smc-report "
                     "does not list it); move it out of " + r.string()),
            std::string::npos) << why;
  EXPECT_NE(why.find("nothing was written"), std::string::npos) << why;
  EXPECT_NE(RefusalOf([&] { CheckReportTarget(r.string()); }).find("my_notes.md"), std::string::npos);
  EXPECT_EQ(Snapshot(r), before);
  EXPECT_EQ(Read(r / "my_notes.md"), "my own notes\n");
  ExpectOnly("r");
  // A sub-folder and a second file are named too; once they are moved out, the run proceeds.
  fs::create_directory(r / "plots");
  EXPECT_NE(RefusalOf([&] { Report("new", 2).Commit(r.string()); }).find("holds my_notes.md and plots/"),
            std::string::npos);
  fs::remove(r / "my_notes.md");
  fs::remove(r / "plots");
  Report("new", 2).Commit(r.string());
  EXPECT_EQ(Snapshot(r), Expected("new", 2));
}

TEST_F(ReportDirTest, AFileTheReportNoLongerWritesIsStillItsOwn) {
  // Listed by the old report, not written by the new one: removed with the old report.
  const fs::path r = root_ / "r";
  Report("old", 3).Commit(r.string());
  Report("new", 1).Commit(r.string());
  EXPECT_EQ(Snapshot(r), Expected("new", 1));
}

TEST_F(ReportDirTest, AMarkerWithoutAListCoversOnlyTheFilesOfTheNewReport) {
  // Written before the marker listed its files: its own are result.json and the names the
  // new report writes; anything else is foreign.
  const fs::path r = root_ / "r";
  fs::create_directories(r);
  std::ofstream(r / kReportMarker) << "smc_repro report folder: the next run writing here replaces it as a whole.\n";
  std::ofstream(r / "result.json") << "{}";
  std::ofstream(r / "file0.txt") << "old";
  std::ofstream(r / "notes.txt") << "mine";
  EXPECT_TRUE(IsReportFolder(r.string()));
  EXPECT_NO_THROW(CheckReportTarget(r.string()));  // provisional: the report is not known yet
  const Tree before = Snapshot(r);
  const std::string why = RefusalOf([&] { Report("new", 1).CheckTarget(r.string()); });
  EXPECT_NE(why.find("holds notes.txt, which smc_repro did not write (not a file of this report)"),
            std::string::npos) << why;
  EXPECT_THROW(Report("new", 1).Commit(r.string()), OutputRefused);
  EXPECT_EQ(Snapshot(r), before);
  fs::remove(r / "notes.txt");
  Report("new", 1).Commit(r.string());
  EXPECT_EQ(Snapshot(r), Expected("new", 1));
}

TEST_F(ReportDirTest, AMarkerThisToolDidNotWriteIsRefused) {
  const fs::path r = root_ / "r";
  fs::create_directories(r);
  std::ofstream(r / kReportMarker) << "my own marker\n";
  std::ofstream(r / "file0.txt") << "mine";
  const Tree before = Snapshot(r);
  EXPECT_FALSE(IsReportFolder(r.string()));
  EXPECT_THROW(Report("new", 1).Commit(r.string()), OutputRefused);
  EXPECT_EQ(Snapshot(r), before);
}

TEST_F(ReportDirTest, ForeignIndexIsRefusedOwnIsAccepted) {
  std::ofstream(root_ / "index.md") << "# my index\n";
  EXPECT_THROW(CheckFileTarget((root_ / "index.md").string(), "# Ours\n"), OutputRefused);
  std::ofstream(root_ / "index.md") << "# Ours\nmore\n";
  EXPECT_NO_THROW(CheckFileTarget((root_ / "index.md").string(), "# Ours\n"));
  EXPECT_NO_THROW(CheckFileTarget((root_ / "absent.md").string(), "# Ours\n"));
  WriteFileAtomically((root_ / "index.md").string(), "# Ours\nnew\n");
  EXPECT_EQ(Read(root_ / "index.md"), "# Ours\nnew\n");
  ExpectOnly("index.md");
}

// A process that has exited (its pid is free).
pid_t DeadPid() {
  const pid_t pid = fork();
  if (pid == 0) _exit(0);
  waitpid(pid, nullptr, 0);
  return pid;
}

// Only what a run can prove it made is removed (owned_temporary.h): anything that merely
// looks like a temporary by its name is left alone, byte for byte, and named on stderr.
TEST_F(ReportDirTest, LookAlikesOfTemporariesAreLeftAloneAndNamed) {
  Report("old", 1).Commit((root_ / "r").string());
  const std::string dead = std::to_string(DeadPid());
  const std::string token(32, 'a');
  const std::vector<std::string> lookalikes = {".r.smc-tmp-" + dead, "r.tmp-" + dead, "r.tmp-99999999",
                                               "r.old.tmp-" + dead, ".r.smc-old-" + dead,
                                               ".r.smc-tmp-" + dead + "-" + token};
  for (const std::string& n : lookalikes) {
    fs::create_directories(root_ / n);
    std::ofstream(root_ / n / "thesis.tex") << "my thesis";
  }
  // A proof that does not match its folder's name (another token) proves nothing.
  std::ofstream(root_ / (".r.smc-tmp-" + dead + "-" + token) / fs_ops::kTemporaryProof)
      << "smc_repro temporary folder: made by the process below for the target below; the next smc_repro "
         "run writing that target removes only the files listed here.\ntoken " << std::string(32, 'b')
      << "\npid " << dead << "\ntarget r\nold-folder none\nnew thesis.tex\n";
  std::ofstream(root_ / ("r.md.tmp-" + dead)) << "a file";
  const Tree before = Snapshot(root_);
  testing::internal::CaptureStderr();
  Report("new", 1).Commit((root_ / "r").string());
  const std::string err = testing::internal::GetCapturedStderr();
  Tree after = Snapshot(root_), old_tree = before;
  for (Tree* t : {&after, &old_tree})
    for (auto it = t->begin(); it != t->end();) it = it->first.rfind("r/", 0) == 0 || it->first == "r" ? t->erase(it) : std::next(it);
  EXPECT_EQ(after, old_tree);  // every look-alike, byte for byte
  EXPECT_EQ(Snapshot(root_ / "r"), Expected("new", 1));
  for (const std::string& n : lookalikes)
    EXPECT_NE(err.find("left alone " + (root_ / n).string() + ": its name looks like a temporary"),
              std::string::npos) << n << "\n" << err;
}

TEST_F(ReportDirTest, AnOldReportAsideIsNeverAdoptedWithoutProof) {
  // `.NAME.smc-old-PID` of a dead process, the target absent: not renamed into its place.
  const std::string dead = std::to_string(DeadPid());
  const fs::path aside = root_ / (".r.smc-old-" + dead);
  fs::create_directories(aside);
  std::ofstream(aside / "draft.md") << "mine";
  Report("new", 1).Commit((root_ / "r").string());
  EXPECT_EQ(Snapshot(root_ / "r"), Expected("new", 1));
  EXPECT_EQ(Snapshot(aside), (Tree{{"draft.md", "mine"}}));
}

TEST_F(ReportDirTest, AReportNamedLikeATemporaryKeepsItsReport) {
  // A scenario named `r.tmp-4000000` is a report of its own, never a temporary of `r`.
  Report("other", 2).Commit((root_ / "r.tmp-4000000").string());
  Report("new", 1).Commit((root_ / "r").string());
  Report("new", 1).Commit((root_ / "r").string());
  EXPECT_EQ(Snapshot(root_ / "r.tmp-4000000"), Expected("other", 2));
}

TEST_F(ReportDirTest, IndexTemporariesOfTheUserAreLeftAlone) {
  std::ofstream(root_ / "index.md.tmp-4100000") << "my draft";
  WriteFileAtomically((root_ / "index.md").string(), "# Ours\n");
  WriteFileAtomically((root_ / "index.md").string(), "# Ours\nagain\n");
  EXPECT_EQ(Snapshot(root_), (Tree{{"index.md", "# Ours\nagain\n"}, {"index.md.tmp-4100000", "my draft"}}));
}

TEST_F(ReportDirTest, AProvedTemporaryOfALiveProcessIsKept) {
  // A child makes its temporary and stops: while it lives, another run leaves it alone.
  const fs::path r = root_ / "r";
  Report("old", 1).Commit(r.string());
  const pid_t pid = fork();
  if (pid == 0) {
    setenv("SMC_TEST_STOP_AT", "temp_written", 1);
    Report("new", 1).Commit(r.string());
    _exit(0);
  }
  int status = 0;
  waitpid(pid, &status, WUNTRACED);
  ASSERT_TRUE(WIFSTOPPED(status));
  // The lock is the child's: look without it, as a run of another folder would.
  fs_ops::RemoveStaleTemporaries(r);
  std::size_t temporaries = 0;
  for (const auto& e : fs::directory_iterator(root_))
    temporaries += e.path().filename().string().rfind(".r.smc-tmp-" + std::to_string(pid) + "-", 0) == 0;
  EXPECT_EQ(temporaries, 1u);
  kill(pid, SIGKILL);
  waitpid(pid, &status, 0);
  Report("next", 1).Commit(r.string());  // now its process is gone: removed
  ExpectOnly("r");
}

TEST_F(ReportDirTest, AnOldReportMovedAsideByAKilledRunIsRestored) {
  // Without RENAME_EXCHANGE the old report is moved into the temporary's old/ first; a run
  // killed before the second rename leaves no report: the next one puts it back (proved).
  const fs::path r = root_ / "r";
  Report("old", 2).Commit(r.string());
  const pid_t pid = fork();
  if (pid == 0) {
    auto* tmp = new fs_ops::OwnedTemporary(r, {"file0.txt"}, {"file0.txt", "file1.txt"});
    fs::rename(r, tmp->aside());
    _exit(0);  // killed: no destructor
  }
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_FALSE(fs::exists(r));
  testing::internal::CaptureStderr();
  fs_ops::RemoveStaleTemporaries(r);
  const std::string err = testing::internal::GetCapturedStderr();
  EXPECT_EQ(Snapshot(r), Expected("old", 2));
  EXPECT_NE(err.find("restored the previous " + r.string()), std::string::npos) << err;
  ExpectOnly("r");
}

TEST_F(ReportDirTest, AFileLandingInTheOldReportBeforeAKillIsKept) {
  // Killed right after the exchange: the old report is the temporary's report/. A file
  // saved into it meanwhile is not the old report's: the next run keeps it.
  const fs::path r = root_ / "r";
  Report("old", 2).Commit(r.string());
  pid_t child = 0;
  ASSERT_TRUE(test_support::KillAtStep("exchanged", [&] { Report("new", 1).Commit(r.string()); }, &child));
  fs::path old_report;
  for (const auto& e : fs::directory_iterator(root_))
    if (e.path().filename().string().rfind(".r.smc-tmp-", 0) == 0) old_report = e.path() / "report";
  ASSERT_TRUE(fs::exists(old_report / "file1.txt"));
  std::ofstream(old_report / "late.md") << "late notes";
  Report("next", 1).Commit(r.string());
  EXPECT_EQ(Snapshot(r), Expected("next", 1));
  const fs::path kept = root_ / ("r.smc-kept-" + std::to_string(child));
  EXPECT_EQ(Snapshot(kept), (Tree{{"late.md", "late notes"}}));
}

// Runs `commit` in a child stopped by the test hook at `step`, then kills it with SIGKILL.
// Returns false when the child never reached the step (it finished instead).
bool KillAt(const std::string& step, const std::function<void()>& child) {
  return test_support::KillAtStep(step, child);
}

TEST_F(ReportDirTest, KillAtEachStepLeavesOldOrNewComplete) {
  for (const std::string& step : std::vector<std::string>{"temp_partial", "temp_written", "temp_marked", "exchanged", "removed"}) {
    SCOPED_TRACE(step);
    const fs::path r = root_ / "r";
    fs::remove_all(r);
    Report("old", 3).Commit(r.string());
    ASSERT_TRUE(KillAt(step, [&] { Report("new", 2).Commit(r.string()); }));
    const Tree after = Snapshot(r);
    const bool is_new = step == "exchanged" || step == "removed";
    EXPECT_EQ(after, is_new ? Expected("new", 2) : Expected("old", 3));
    // The next run cleans up what the killed one left and replaces the report.
    Report("next", 1).Commit(r.string());
    EXPECT_EQ(Snapshot(r), Expected("next", 1));
    ExpectOnly("r");
  }
}

TEST_F(ReportDirTest, KillDuringFirstWriteLeavesNothingOrTheNewReport) {
  for (const std::string& step : std::vector<std::string>{"temp_partial", "temp_marked"}) {
    SCOPED_TRACE(step);
    const fs::path r = root_ / "r";
    fs::remove_all(r);
    ASSERT_TRUE(KillAt(step, [&] { Report("new", 2).Commit(r.string()); }));
    EXPECT_FALSE(fs::exists(r));
    Report("next", 1).Commit(r.string());
    ExpectOnly("r");
  }
}

TEST_F(ReportDirTest, KillDuringFileReplacementKeepsTheOldFile) {
  const fs::path f = root_ / "index.md";
  WriteFileAtomically(f.string(), "old index\n");
  ASSERT_TRUE(KillAt("file_written", [&] { WriteFileAtomically(f.string(), "new index\n"); }));
  EXPECT_EQ(Read(f), "old index\n");
  WriteFileAtomically(f.string(), "next index\n");
  EXPECT_EQ(Read(f), "next index\n");
  ExpectOnly("index.md");
}

TEST_F(ReportDirTest, AFileArrivingDuringTheReplacementIsKept) {
  // The check holds only against writers that take the lock: a file saved into the old
  // report between the check and the exchange is kept (NAME.smc-kept-PID), never removed.
  const fs::path r = root_ / "r";
  Report("old", 2).Commit(r.string());
  const pid_t pid = fork();
  if (pid == 0) {
    setenv("SMC_TEST_STOP_AT", "temp_marked", 1);
    Report("new", 1).Commit(r.string());
    _exit(0);
  }
  int status = 0;
  waitpid(pid, &status, WUNTRACED);
  ASSERT_TRUE(WIFSTOPPED(status));
  std::ofstream(r / "late.md") << "late notes";
  kill(pid, SIGCONT);
  waitpid(pid, &status, 0);
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
  EXPECT_EQ(Snapshot(r), Expected("new", 1));
  const fs::path kept = root_ / ("r.smc-kept-" + std::to_string(pid));
  EXPECT_EQ(Snapshot(kept), (Tree{{"late.md", "late notes"}}));
  Report("next", 1).Commit(r.string());  // not a temporary: the next run leaves it
  EXPECT_EQ(Snapshot(kept), (Tree{{"late.md", "late notes"}}));
}

// Whether this process waits for a file lock: /proc/locks marks a blocked request "->", with
// the pid of its process.
bool ThisProcessWaitsForALock() {
  std::ifstream locks("/proc/locks");
  const std::string pid = " " + std::to_string(getpid()) + " ";
  for (std::string line; std::getline(locks, line);)
    if (line.find("->") != std::string::npos && line.find(pid) != std::string::npos) return true;
  return false;
}

TEST_F(ReportDirTest, ConcurrentWritersAreSerialisedByTheLock) {
  // Another process holds the folder's lock until told to let go. A commit is seen waiting for
  // it, unfinished, and ends after the release: no sleep decides the order.
  int held[2], release[2];
  ASSERT_EQ(pipe(held), 0);
  ASSERT_EQ(pipe(release), 0);
  const pid_t holder = fork();
  if (holder == 0) {
    fs_ops::FolderLock lock(root_);
    char c = 1;
    if (write(held[1], &c, 1) != 1 || read(release[0], &c, 1) != 1) _exit(1);
    _exit(0);
  }
  char c = 0;
  ASSERT_EQ(read(held[0], &c, 1), 1);  // the holder has the lock
  std::atomic<bool> committed{false};
  std::thread writer([&] {
    Report("mine", 2).Commit((root_ / "r").string());
    committed = true;
  });
  const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(30);
  bool waiting = false;
  while (!(waiting = ThisProcessWaitsForALock()) && std::chrono::steady_clock::now() < give_up)
    std::this_thread::yield();
  EXPECT_TRUE(waiting) << "the commit was not seen waiting for the lock in /proc/locks";
  EXPECT_FALSE(committed) << "the commit did not wait for the lock";
  ASSERT_EQ(write(release[1], &c, 1), 1);
  writer.join();
  int status = 0;
  EXPECT_EQ(waitpid(holder, &status, 0), holder);
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
  EXPECT_TRUE(committed);
  EXPECT_EQ(Snapshot(root_ / "r"), Expected("mine", 2));
  for (int fd : {held[0], held[1], release[0], release[1]}) close(fd);
}

TEST_F(ReportDirTest, ManyConcurrentWritersEndWithOneCompleteReport) {
  const fs::path r = root_ / "r";
  std::vector<pid_t> kids;
  for (int k = 0; k < 4; ++k) {
    const pid_t pid = fork();
    if (pid == 0) {
      for (int i = 0; i < 10; ++i) Report("writer" + std::to_string(k), 2 + k).Commit(r.string());
      _exit(0);
    }
    kids.push_back(pid);
  }
  for (pid_t pid : kids) {
    int status = 0;
    waitpid(pid, &status, 0);
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
  }
  const Tree after = Snapshot(r);
  bool one_of_them = false;
  for (int k = 0; k < 4; ++k) one_of_them |= after == Expected("writer" + std::to_string(k), 2 + k);
  EXPECT_TRUE(one_of_them);
  ExpectOnly("r");
}

// The batched durable write of a report's files (atomic_fs.h): every file with its
// content, the hook once per file; a file that cannot be created ends in an OutputIoError
// naming it, after the files before it were written, and no descriptor is left open.
TEST_F(ReportDirTest, FilesWrittenTogetherAreAllWrittenWithTheHookOncePerFile) {
  const std::string a = "first", b(100000, 'b'), c;
  int hooks = 0;
  fs_ops::WriteFilesSynced({{root_ / "a.txt", &a}, {root_ / "b.bin", &b}, {root_ / "c", &c}},
                           [&hooks] { ++hooks; });
  EXPECT_EQ(hooks, 3);
  EXPECT_EQ(Snapshot(root_), (Tree{{"a.txt", a}, {"b.bin", b}, {"c", c}}));
}

TEST_F(ReportDirTest, AFileThatCannotBeCreatedEndsTheBatchWithItsName) {
  const std::string text = "x";
  std::ofstream(root_ / "exists.txt") << "mine";
  const auto open_fds = [] {
    return std::distance(fs::directory_iterator("/proc/self/fd"), fs::directory_iterator{});
  };
  const auto before = open_fds();
  try {
    fs_ops::WriteFilesSynced({{root_ / "new.txt", &text}, {root_ / "exists.txt", &text}}, [] {});
    FAIL() << "no OutputIoError";
  } catch (const OutputIoError& e) {
    EXPECT_NE(std::string(e.what()).find("exists.txt"), std::string::npos) << e.what();
  }
  EXPECT_EQ(open_fds(), before);
  EXPECT_EQ(Read(root_ / "exists.txt"), "mine");
  EXPECT_EQ(Read(root_ / "new.txt"), "x");
}

}  // namespace
}  // namespace smc::report
