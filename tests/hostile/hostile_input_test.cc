// The hostile inputs (README.md, exit status), replayed through smc_repro as a process: each case builds its
// files in a scratch "home" (the user's files), runs the command, and checks the documented
// exit status (never 133, 134 or 139: no abort, no signal), the sentence on stderr, and that
// every file of the user's is byte for byte what it was (a checksum of every file before and
// after; only the output the run was asked for may appear). The cases follow the issue's
// numbering (1 data loss beside the output ... 7 other files read back).
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <random>
#include <sstream>

#include "pipeline/ensemble/shards.h"
#include "tests/cli/cli_helpers.h"
#include "tests/ensemble/reduced_ensemble.h"
#include "tests/runner/reduced_scenarios.h"
#include "tests/support/kill_at_step.h"
#include "tests/support/sanitizer.h"

namespace smc::hostile {
namespace {

using cli_test::Read;
using cli_test::Repro;
using cli_test::Result;
using cli_test::Variant;
namespace fs = std::filesystem;
using Sums = std::map<std::string, std::string>;

// FNV-1a 64 of a file's bytes (a checksum, not a cryptographic digest).
std::string Checksum(const std::string& bytes) {
  std::uint64_t h = 1469598103934665603ull;
  for (unsigned char c : bytes) h = (h ^ c) * 1099511628211ull;
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

// Every entry under `dir` (not following links): relative path -> checksum, "<dir>", or
// "<link> target".
Sums Checksums(const fs::path& dir) {
  Sums s;
  if (!fs::exists(fs::symlink_status(dir))) return s;
  for (auto it = fs::recursive_directory_iterator(dir); it != fs::recursive_directory_iterator(); ++it) {
    const std::string rel = fs::relative(it->path(), dir).string();
    const auto st = it->symlink_status();
    if (fs::is_symlink(st)) s[rel] = "<link> " + fs::read_symlink(it->path()).string();
    else if (fs::is_directory(st)) s[rel] = "<dir>";
    else if (fs::is_regular_file(st)) s[rel] = Checksum(Read(it->path()));
    else s[rel] = "<special>";
  }
  return s;
}

// `after` without the entries under `output` (relative to the home), which the run may write.
Sums Without(Sums after, const std::string& output) {
  for (auto it = after.begin(); it != after.end();)
    it = output.empty() || !(it->first == output || it->first.rfind(output + "/", 0) == 0) ? std::next(it)
                                                                                          : after.erase(it);
  return after;
}

class Hostile : public testing::Test {
 protected:
  void SetUp() override {
    root_ = cli_test::Scratch(std::string("hostile_") + testing::UnitTest::GetInstance()->current_test_info()->name());
    home_ = root_ / "home";
    logs_ = root_ / "logs";
    fs::create_directories(home_);
    fs::create_directories(logs_);
  }
  void TearDown() override { fs::remove_all(root_); }

  // smc_repro ARGS with every path relative to the home; stdout and stderr into logs/.
  Result Smc(const std::string& args, const std::string& prefix = "") {
    return Repro(args, logs_, "cd " + home_.string() + " && " + prefix);
  }
  std::string Home(const std::string& rel) const { return (home_ / rel).string(); }
  void Write(const std::string& rel, const std::string& text) {
    fs::create_directories((home_ / rel).parent_path());
    std::ofstream(home_ / rel, std::ios::binary) << text;
  }
  // A shipped scenario variant in the home (absolute model and reference paths).
  std::string Scenario(const std::string& file, const std::string& base, const std::string& from = "",
                       const std::string& to = "") {
    fs::create_directories((home_ / file).parent_path());
    const std::string p = Variant(home_, file, base, from, to);
    EXPECT_FALSE(p.empty()) << base << ": '" << from << "' not found";
    return p;
  }
  std::string Ensemble(const std::string& file, int members, const std::string& from = "",
                       const std::string& to = "") {
    std::string yaml = test_support::ReducedEnsembleYaml(members);
    if (!from.empty()) {
      const auto at = yaml.find(from);
      EXPECT_NE(at, std::string::npos) << from;
      if (at != std::string::npos) yaml.replace(at, from.size(), to);
    }
    Write(file, yaml);
    return Home(file);
  }

  // Runs `args`, expects exit status `code` and `message` on stderr, and every file of the
  // home as it was, but under `output`.
  Result Expect(const std::string& args, int code, const std::string& message, const std::string& output = "",
                const std::string& prefix = "") {
    const Sums before = Checksums(home_);
    const Result r = Smc(args, prefix);
    EXPECT_EQ(r.status, code) << args << "\n" << r.err;
    EXPECT_TRUE(r.status != 133 && r.status != 134 && r.status != 139) << r.err;
    if (!message.empty()) {  // on stderr, or on stdout for diff's findings
      EXPECT_TRUE(r.err.find(message) != std::string::npos || r.out.find(message) != std::string::npos)
          << args << "\nstderr: " << r.err << "\nstdout: " << r.out.substr(0, 2000);
    }
    EXPECT_EQ(Without(Checksums(home_), output), Without(before, output)) << args;
    return r;
  }

  bool CanMountTmpfs() {
    return std::system(("unshare -m sh -c 'mount -t tmpfs -o size=64k tmpfs " + logs_.string() +
                        "' >/dev/null 2>&1").c_str()) == 0;
  }
  // Runs `script` (sh) in a private mount namespace where `mnt` is a tmpfs of `kib` KiB.
  int InSmallFileSystem(const fs::path& mnt, int kib, const std::string& script) {
    fs::create_directories(mnt);
    const std::string cmd = "unshare -m sh -c 'mount -t tmpfs -o size=" + std::to_string(kib) + "k tmpfs " +
                            mnt.string() + " && cd " + home_.string() + " && " + script + "' >" +
                            (logs_ / "ns.log").string() + " 2>&1";
    const int raw = std::system(cmd.c_str());
    return WIFEXITED(raw) ? WEXITSTATUS(raw) : 128 + WTERMSIG(raw);
  }

  fs::path root_, home_, logs_;
};

const std::string kRepro = SMC_REPRO_BIN;

// The 1-based line of the first `what` in the file at `path`.
std::string LineOf(const std::string& path, const std::string& what) {
  const std::string text = Read(path);
  const auto at = text.find(what);
  EXPECT_NE(at, std::string::npos) << what;
  return std::to_string(1 + std::count(text.begin(), text.begin() + static_cast<long>(std::min(at, text.size())), '\n'));
}

// ---- 1. Data loss beside the output folder ----------------------------------------------------

TEST_F(Hostile, Item1_ALookAlikeTemporaryBesideTheOutputIsLeftAloneAndNamed) {
  Write("results/keep.tmp-99999999/thesis.tex", "\\chapter{mine}\n");
  Write("results/.keep.smc-tmp-99999999/notes.md", "mine");
  Write("results/keep.old.tmp-99999999/notes.md", "mine");
  const std::string s = Scenario("t13", "table13");
  const Result r = Expect("run --scenario " + s + " --out results/keep", 0, "", "results/keep");
  EXPECT_NE(r.err.find("left alone " + Home("results/keep.tmp-99999999") + ": its name looks like a temporary"),
            std::string::npos) << r.err;
  EXPECT_TRUE(fs::exists(home_ / "results/keep/table.md"));
}

TEST_F(Hostile, Item1_ReproduceLeavesTheUsersDraftsAndIndexTemporaryAlone) {
  Scenario("scenarios/table13", "table13");
  Write("reports/table13.tmp-20240101/draft.md", "my draft");
  Write("reports/index.md.tmp-4100000", "my index draft");
  const Sums before = Checksums(home_ / "reports");
  const Result r = Smc("reproduce --scenarios scenarios --out reports --jobs 1");
  ASSERT_EQ(r.status, 0) << r.err;
  Sums after = Checksums(home_ / "reports");
  for (const std::string mine : {"table13.tmp-20240101", "table13.tmp-20240101/draft.md", "index.md.tmp-4100000"})
    EXPECT_EQ(after[mine], before.at(mine)) << mine;
}

TEST_F(Hostile, Item1_AScenarioNamedLikeATemporaryKeepsItsReport) {
  const std::string odd = Scenario("odd", "table13", "name: table13", "name: t.tmp-4000000");
  const std::string t = Scenario("t", "table13", "name: table13", "name: t");
  ASSERT_EQ(Smc("run --scenario " + odd + " --out reports/t.tmp-4000000").status, 0);
  const Sums before = Checksums(home_ / "reports/t.tmp-4000000");
  ASSERT_EQ(Smc("run --scenario " + t + " --out reports/t").status, 0);
  ASSERT_EQ(Smc("run --scenario " + t + " --out reports/t").status, 0);
  EXPECT_EQ(Checksums(home_ / "reports/t.tmp-4000000"), before);
}

TEST_F(Hostile, Item1_AnOldLookingFolderIsNeverRenamedIntoTheReportsPlace) {
  Write("reports/.r.smc-old-99999999/draft.md", "mine");
  const std::string s = Scenario("r", "table13");
  Expect("run --scenario " + s + " --out reports/r", 0, "left alone", "reports/r");
  EXPECT_EQ(Read(home_ / "reports/r/.smc-report").find("smc_repro report folder"), 0u);
  EXPECT_FALSE(fs::exists(home_ / "reports/r/draft.md"));
}

TEST_F(Hostile, Item1_AFileLandingInTheOldReportBeforeAKillIsKeptByTheNextRun) {
  const std::string s = Scenario("r", "table13");
  ASSERT_EQ(Smc("run --scenario " + s + " --out reports/r").status, 0);
  pid_t child = 0;
  ASSERT_TRUE(test_support::KillAtStep("exchanged", [&] {
    const std::string out = Home("reports/r");
    execl(kRepro.c_str(), kRepro.c_str(), "run", "--scenario", s.c_str(), "--out", out.c_str(),
          static_cast<char*>(nullptr));
    _exit(127);
  }, &child));
  fs::path old_report;
  for (const auto& e : fs::directory_iterator(home_ / "reports"))
    if (e.path().filename().string().rfind(".r.smc-tmp-", 0) == 0) old_report = e.path() / "report";
  ASSERT_TRUE(fs::exists(old_report / "table.md"));
  std::ofstream(old_report / "late.md") << "late notes";
  const Result r = Smc("run --scenario " + s + " --out reports/r");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(Read(home_ / ("reports/r.smc-kept-" + std::to_string(child)) / "late.md"), "late notes") << r.err;
  EXPECT_NE(r.err.find("they are kept in"), std::string::npos) << r.err;
}

// ---- 2. Success over a torn file; the checkpoint wiped on resume -------------------------------

TEST_F(Hostile, Item2_AShardOnAFullDiskIsAnIoFailureAndKeepsCompleteLines) {
  if (!CanMountTmpfs()) GTEST_SKIP() << "cannot mount a small tmpfs here (unshare -m)";
  const std::string s = Ensemble("s.yaml", 60);
  const fs::path mnt = root_ / "small";
  const int rc = InSmallFileSystem(mnt, 24, kRepro + " ensemble --quiet --threads 1 --shard 0/1 --scenario " + s +
                                                 " --out " + mnt.string() + " 2>" + (logs_ / "e.log").string() +
                                                 "; echo $? > " + (logs_ / "rc").string() + "; cp " + mnt.string() +
                                                 "/shard-0-of-1.jsonl " + (logs_ / "copy.jsonl").string());
  ASSERT_EQ(rc, 0) << Read(logs_ / "ns.log");
  EXPECT_EQ(Read(logs_ / "rc"), "3\n") << Read(logs_ / "e.log");
  EXPECT_NE(Read(logs_ / "e.log").find("No space left on device"), std::string::npos) << Read(logs_ / "e.log");
  const ensemble::MembersFile f = ensemble::ReadMembersFile((logs_ / "copy.jsonl").string());
  EXPECT_FALSE(f.torn_last_line);
  EXPECT_GT(f.members.size(), 0u);
  EXPECT_LT(f.members.size(), 60u);
}

TEST_F(Hostile, Item2_ResumingOnAFullDiskKeepsTheCheckpointWhole) {
  if (!CanMountTmpfs()) GTEST_SKIP() << "cannot mount a small tmpfs here (unshare -m)";
  // Failed members (max_steps 20) so that --rerun-failed must rewrite the file.
  const std::string s = Ensemble("s.yaml", 3, "atol: 1.0e-8}", "atol: 1.0e-8, max_steps: 20}");
  ASSERT_EQ(Smc("ensemble --quiet --threads 1 --checkpoint ck.jsonl --scenario " + s + " --out r1").status, 0);
  const std::string before = Checksum(Read(home_ / "ck.jsonl"));
  const fs::path mnt = root_ / "small";
  const int rc = InSmallFileSystem(
      mnt, 64, "cp ck.jsonl " + mnt.string() + "/ck.jsonl && (cat /dev/zero > " + mnt.string() +
                   "/filler 2>/dev/null; true) && " + kRepro + " ensemble --quiet --threads 1 --rerun-failed --checkpoint " +
                   mnt.string() + "/ck.jsonl --scenario " + s + " --out " + Home("r2") + " 2>" +
                   (logs_ / "e.log").string() + "; echo $? > " + (logs_ / "rc").string() + "; cp " + mnt.string() +
                   "/ck.jsonl " + (logs_ / "copy.jsonl").string());
  ASSERT_EQ(rc, 0) << Read(logs_ / "ns.log");
  EXPECT_EQ(Read(logs_ / "rc"), "3\n") << Read(logs_ / "e.log");
  EXPECT_EQ(Checksum(Read(logs_ / "copy.jsonl")), before) << "the checkpoint changed";
  EXPECT_FALSE(fs::exists(home_ / "r2"));
}

TEST_F(Hostile, Item2_AUsersFileBesideTheCheckpointAndALinkedCheckpointSurvive) {
  const std::string s = Ensemble("s.yaml", 3, "atol: 1.0e-8}", "atol: 1.0e-8, max_steps: 20}");
  ASSERT_EQ(Smc("ensemble --quiet --threads 1 --checkpoint data/ck.jsonl --scenario " + s + " --out r1").status, 0);
  Write("ck.jsonl.tmp", "my own file");
  Write("data/ck.jsonl.tmp", "my own file too");
  fs::create_symlink(home_ / "data/ck.jsonl", home_ / "ck.jsonl");
  const Result r = Smc("ensemble --quiet --threads 1 --rerun-failed --checkpoint ck.jsonl --scenario " + s + " --out r2");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(fs::is_symlink(home_ / "ck.jsonl"));
  EXPECT_EQ(Read(home_ / "ck.jsonl.tmp"), "my own file");
  EXPECT_EQ(Read(home_ / "data/ck.jsonl.tmp"), "my own file too");
  EXPECT_EQ(ensemble::ReadMembersFile(Home("data/ck.jsonl")).members.size(), 3u);
}

// ---- 3. Segfaults on input ------------------------------------------------------------------------

TEST_F(Hostile, Item3_ScenarioReferencesThatComeBackAreBadInputNamingTheCycle) {
  struct Case {
    std::string file, base, from, to;
  };
  for (const Case& c : {Case{"self16", "table16", "sea_from: table15.yaml", "sea_from: self16.yaml"},
                        Case{"self27", "figure27", "of: figure28.yaml", "of: self27.yaml"},
                        Case{"self37", "figure37", "sources: [table15.yaml]", "sources: [self37.yaml]"},
                        Case{"selfrp", "robustness_periscope", "summary_from: table18.yaml", "summary_from: selfrp.yaml"},
                        Case{"a", "table16", "sea_from: table15.yaml", "sea_from: b.yaml"}}) {
    SCOPED_TRACE(c.file);
    const std::string p = Scenario(c.file, c.base, c.from, c.to);
    if (c.file == "a") Scenario("b", "table17", "sea_from: table15.yaml", "sea_from: a.yaml");
    const std::string chain = c.file == "a" ? "a.yaml -> b.yaml -> a.yaml" : c.file + ".yaml -> " + c.file + ".yaml";
    Expect("check --scenario " + p, 2, "(a cycle: " + chain + ")");
    Expect("run --scenario " + p + " --out out", 2, "cycle");
  }
}

// A members file of `scenario`'s shard 0/1 with its member lines replaced by `lines` (built
// by `edit` from the header and the members of a real run).
TEST_F(Hostile, Item3_EmptyOrExtraCasesInAMemberLineAreBadInputNamingTheLine) {
  const std::string s = Ensemble("s.yaml", 3);
  ASSERT_EQ(Smc("ensemble --quiet --threads 1 --shard 0/1 --scenario " + s + " --out shards").status, 0);
  const std::string path = Home("shards/shard-0-of-1.jsonl");
  const ensemble::MembersFile f = ensemble::ReadMembersFile(path);
  const std::string header = Read(path).substr(0, Read(path).find('\n') + 1);
  struct Case {
    std::string name;
    ensemble::MemberResult m;
    std::string message;
  };
  ensemble::MemberResult no_cases = f.members[1], no_designs = f.members[1], more = f.members[1];
  no_cases.records.clear();
  no_cases.factors.clear();
  for (auto& row : no_designs.records) row.clear();
  more.records.push_back(more.records[0]);
  more.factors.push_back(more.factors[0]);
  for (const Case& c : {Case{"cases", no_cases, ":3: key 'cases': 2 cases (the scenario's), got 0"},
                        Case{"designs", no_designs, ":3: key 'designs': 2 designs in each case"},
                        Case{"more", more, ":3: key 'cases': 2 cases (the scenario's), got 3"}}) {
    SCOPED_TRACE(c.name);
    Write("bad/" + c.name + ".jsonl", header + ensemble::MemberLine(f.header, f.members[0]) + "\n" +
                                          ensemble::MemberLine(f.header, c.m) + "\n");
    Expect("merge --scenario " + s + " --out merged bad/" + c.name + ".jsonl", 2, c.name + ".jsonl" + c.message);
    EXPECT_FALSE(fs::exists(home_ / "merged"));
    // ... and as a checkpoint to resume.
    Expect("ensemble --quiet --threads 1 --checkpoint bad/" + c.name + ".jsonl --scenario " + s + " --out r", 2,
           c.name + ".jsonl" + c.message);
  }
}

TEST_F(Hostile, Item3_AResultJsonNested50000DeepIsBadInputInDiff) {
  Write("a/t/result.json", std::string(50000, '[') + std::string(50000, ']'));
  Write("b/t/result.json", "[]");
  Expect("diff a b", 2, "a/t/result.json:1: key 'json': JSON nested at most 256 levels deep");
  Expect("diff b a", 2, "nested at most 256 levels deep");
}

// ---- 4. Wrong data accepted silently ---------------------------------------------------------------

TEST_F(Hostile, Item4_AMemberLineOfAnotherScenarioIsRefusedNamingFileAndLine) {
  const std::string a = Ensemble("a.yaml", 3), b = Ensemble("b.yaml", 3, "seed: 7", "seed: 8");
  ASSERT_EQ(Smc("ensemble --quiet --threads 1 --shard 0/1 --scenario " + a + " --out sa").status, 0);
  ASSERT_EQ(Smc("ensemble --quiet --threads 1 --shard 0/1 --scenario " + b + " --out sb").status, 0);
  std::istringstream la(Read(home_ / "sa/shard-0-of-1.jsonl")), lb(Read(home_ / "sb/shard-0-of-1.jsonl"));
  std::string h, a1, a2, b1, b2;
  std::getline(la, h), std::getline(la, a1), std::getline(la, a2);
  std::getline(lb, b1), std::getline(lb, b1), std::getline(lb, b2);
  Write("mixed.jsonl", h + "\n" + a1 + "\n" + b2 + "\n");
  Expect("merge --scenario " + a + " --out merged mixed.jsonl", 2,
         "mixed.jsonl:3: key 'check': a member line written for this file's run");
}

TEST_F(Hostile, Item4_ReplicateRecordsThatNoSearchProducedAreRefused) {
  const std::string root = SMC_SOURCE_ROOT, p = test_support::kReducedProtocol;
  Write("scenarios/t15.yaml",
        "name: t15\nkind: optimisation\ndescription: reduced Table 15 with replicates\n"
        "model: " + root + "/models/suboff_6kt.yaml\nreference: " + root + "/reference/thesis_tables.yaml\n"
        "table: 15\nscheme: smc_basic\nwaves:\n  components: 12\n  seed_base: 1\n  cases: [ss3_head]\n"
        "calibration:\n  protocol:" + p + "  mean_tolerance_ft: 0.01\n  rms_tolerance_ft: 0.01\n  max_iterations: 2\n"
        "  designs:\n    ss3_head: {S_lower: [[-0.0985, 1.7281], [0.0170, -0.0985]], eta: [0.05, 0.05], phi: [1, 1],"
        " H_F_klb: [20, 0], mean_depth_ft: 53.46, rms_error_ft: 1.48}\n"
        "optimisation:\n  objective: rms_about_mean\n  max_real_eigenvalue: -0.01\n"
        "  search_protocol:" + p + "  reporting_protocol:" + p +
        "  max_evaluations: 5\n  xtol_rel_scaled: 1.0e-3\n  initial_step_scaled: 1.0\n  threads: 2\n"
        "replicates:\n  count: 2\n  protocols: [fixed]\n"
        "initial_designs:\n  ss3_head: {S_lower: [[-0.0985, 1.7281], [0.0170, -0.0985]], eta: [0.05, 0.05], phi: [1, 1],"
        " H_F_klb: [20, 0]}\n"
        "printed_optimised_designs:\n  ss3_head: {S_lower: [[-0.0816, 1.7244], [0.0205, -0.1203]], eta: [0.0488, 0.0510],"
        " phi: [1, 1], H_F_klb: [19.9, 0]}\n");
  const auto record = [](const std::string& x, int evaluations, int best) {
    return "{\"case\":\"ss3_head\",\"key\":\"k\",\"protocol\":\"fixed\",\"replicate\":1,\"table\":15,\"search\":"
           "{\"protocol\":\"fixed\",\"replicate\":1,\"stream_seed\":5,\"ok\":true,\"first_draw_rms_ft\":1.0,"
           "\"best_seen_rms_ft\":0.9,\"ratio\":0.9,\"scaled_distance\":0.1,\"evaluations\":" + std::to_string(evaluations) +
           ",\"best_seen_index\":" + std::to_string(best) + ",\"best_seen_seed\":5,\"best_seen_x\":" + x +
           ",\"status\":\"done\"}}\n";
  };
  std::string many = "[";
  for (int i = 0; i < 10000; ++i) many += (i ? ",0.5" : "0.5");
  many += "]";
  const std::string head = "{\"replicate_searches_file\":1,\"shard\":0,\"shards\":1,\"tasks\":1}\n";
  struct Case {
    std::string name, line, message;
  };
  for (const Case& c : {Case{"empty_x", record("[]", 5, 2), "search.best_seen_x of "},
                        Case{"many_x", record(many, 5, 2), "search.best_seen_x of 8 design variables, got 10000"},
                        Case{"negative", record("[0.1]", -5, 2), "search.evaluations from 0 to the search's max_evaluations 5, got -5"}}) {
    SCOPED_TRACE(c.name);
    Write("shards/" + c.name + ".jsonl", head + c.line);
    Expect("merge --scenarios scenarios --out reports shards/" + c.name + ".jsonl", 2,
           c.name + ".jsonl:2: key 'search': a replicate record of this search: " + c.message);
  }
}

TEST_F(Hostile, Item4_AMisspeltToleranceKeyAndASecondDocumentAreBadInput) {
  const std::string s = Scenario("tol", "table13", "w_ss: 3,", "wss: 0.0001,");
  Expect("check --scenario " + s, 2,
         "tol.yaml:" + LineOf(s, "wss") + ": key 'compare.tolerance_percent.wss': a quantity of table13");
  Expect("run --scenario " + s + " --out out", 2, "unknown key 'wss'");
  const std::string two = Scenario("two", "table13");
  std::ofstream(two, std::ios::app) << "---\nname: second\n";
  Expect("check --scenario " + two, 2, "one YAML document");
}

// ---- 5. diff can be fooled --------------------------------------------------------------------------

TEST_F(Hostile, Item5_NulBytesRandomBytesAndZeroFilledFilesAreChanges) {
  const std::string s = Scenario("t13", "table13");
  ASSERT_EQ(Smc("run --scenario " + s + " --out a/table13").status, 0);
  const auto copy = [&](const std::string& to) {
    fs::remove_all(home_ / to);
    fs::copy(home_ / "a", home_ / to, fs::copy_options::recursive);
  };
  copy("b");
  EXPECT_EQ(Smc("diff a b").status, 0);
  // table.csv: a changed number and one NUL byte.
  std::string csv = Read(home_ / "b/table13/table.csv");
  const auto digit = csv.find_first_of("123456789", csv.find('\n'));
  csv[digit] = csv[digit] == '9' ? '8' : char(csv[digit] + 1);
  Write("b/table13/table.csv", csv + std::string(1, '\0'));
  Expect("diff a b", 1, "NUL byte");
  // table.md replaced by random bytes; result.json zero-filled by a crash.
  copy("b");
  std::mt19937 gen(22);
  std::string noise(Read(home_ / "a/table13/table.md").size(), ' ');
  for (char& c : noise) c = static_cast<char>(gen());
  Write("b/table13/table.md", noise);
  Expect("diff a b", 1, "");
  copy("b");
  Write("b/table13/table.md", std::string(Read(home_ / "a/table13/table.md").size(), '\0'));
  Expect("diff a b", 1, "NUL byte");
  copy("b");
  Write("b/table13/extra.bin", "x");
  Write("a/table13/extra.bin", "y");
  Expect("diff a b", 1, "compared byte for byte");
}

TEST_F(Hostile, Item5_ThreadsShardsAndRunVersusEnsembleAreEqualInDiff) {
  const std::string s = Ensemble("s.yaml", 5);
  ASSERT_EQ(Smc("ensemble --quiet --threads 1 --scenario " + s + " --out t1").status, 0);
  ASSERT_EQ(Smc("ensemble --quiet --threads 5 --scenario " + s + " --out t5").status, 0);
  ASSERT_EQ(Smc("ensemble --quiet --threads 1 --shard 0/2 --scenario " + s + " --out sh").status, 0);
  ASSERT_EQ(Smc("ensemble --quiet --threads 1 --shard 1/2 --scenario " + s + " --out sh").status, 0);
  ASSERT_EQ(Smc("merge --scenario " + s + " --out merged sh/shard-0-of-2.jsonl sh/shard-1-of-2.jsonl").status, 0);
  ASSERT_EQ(Smc("run --scenario " + s + " --out ran").status, 0);
  for (const std::string other : {"t5", "merged", "ran"}) {
    fs::remove_all(home_ / "x"), fs::remove_all(home_ / "y");
    fs::create_directories(home_ / "x"), fs::create_directories(home_ / "y");
    fs::copy(home_ / "t1", home_ / "x/ens", fs::copy_options::recursive);
    fs::copy(home_ / other, home_ / "y/ens", fs::copy_options::recursive);
    const Result r = Smc("diff x y");
    EXPECT_EQ(r.status, 0) << other << "\n" << r.out;
  }
}

// ---- 6. Exit codes and messages -----------------------------------------------------------------------

TEST_F(Hostile, Item6_EnsembleOnAFullDiskIsAnIoFailure) {
  if (!CanMountTmpfs()) GTEST_SKIP() << "cannot mount a small tmpfs here (unshare -m)";
  const std::string s = Ensemble("s.yaml", 3);
  const fs::path mnt = root_ / "small";
  ASSERT_EQ(InSmallFileSystem(mnt, 64, "(cat /dev/zero > " + mnt.string() + "/filler 2>/dev/null; true) && " + kRepro +
                                           " ensemble --quiet --threads 1 --scenario " + s + " --out " + mnt.string() +
                                           "/r 2>" + (logs_ / "e.log").string() + "; echo $? > " + (logs_ / "rc").string()),
            0);
  EXPECT_EQ(Read(logs_ / "rc"), "3\n") << Read(logs_ / "e.log");
  EXPECT_NE(Read(logs_ / "e.log").find("No space left on device"), std::string::npos) << Read(logs_ / "e.log");
}

TEST_F(Hostile, Item6_AnOutputPathThroughAFileIsBadInputInEveryCommand) {
  Write("plain", "my file");
  const std::string t13 = Scenario("t13", "table13"), ens = Ensemble("s.yaml", 2);
  Scenario("scenarios/table13", "table13");
  Expect("run --scenario " + t13 + " --out plain/x", 2, "plain exists and is not a folder");
  Expect("ensemble --scenario " + ens + " --out plain/x", 2, "plain exists and is not a folder");
  Expect("ensemble --quiet --shard 0/1 --scenario " + ens + " --out plain/x", 2, "exists and is not a folder");
  Expect("reproduce --scenarios scenarios --out plain/x", 2, "exists and is not a folder");
  ASSERT_EQ(Smc("ensemble --quiet --shard 0/1 --scenario " + ens + " --out sh").status, 0);
  Expect("merge --scenario " + ens + " --out plain/x sh/shard-0-of-1.jsonl", 2, "exists and is not a folder", "sh");
}

TEST_F(Hostile, Item6_NumbersPastTheirRangeAndAnEmptyHeaderNameTheFile) {
  Write("a/t/result.json", "{\"scenario\": {\"kind\": \"simulation\"},\n \"x\": 1e999999}\n");
  Write("b/t/result.json", "{\"scenario\": {\"kind\": \"simulation\"}, \"x\": 1}\n");
  Expect("diff a b", 2, "a/t/result.json:2: key 'json': valid JSON whose numbers are within the range of a double");
  const std::string s = Ensemble("s.yaml", 2);
  Write("zero.jsonl", "{\"cases\":2,\"designs\":2,\"ensemble_members_file\":2,\"fingerprint\":\"0\",\"members\":0,"
                      "\"scenario\":\"ens_test\",\"seed\":7,\"shard\":0,\"shards\":1}\n");
  Expect("merge --scenario " + s + " --out merged zero.jsonl", 2, "zero.jsonl:1: key 'members': a whole number >= 1");
}

TEST_F(Hostile, Item6_TheRightKeyAndLineAndWholeNumbersOverTheFullRange) {
  const std::string jitter = Scenario("jitter", "table15", "  components: 32\n", "  components: 32\n  jitter_fraction: 2\n");
  Expect("check --scenario " + jitter, 2,
         "jitter.yaml:" + LineOf(jitter, "jitter_fraction") +
             ": key 'waves.jitter_fraction': a fraction in [0, 1]");
  const std::string big = Scenario("big", "robustness_stern", "seed: 20261214", "seed: 18446744073709551615");
  const Result r = Smc("check --scenario " + big);
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("18446744073709551615"), std::string::npos);
  const std::string past = Scenario("past", "robustness_stern", "seed: 20261214", "seed: 18446744073709551616");
  Expect("check --scenario " + past, 2, "a whole number from 0 to 18446744073709551615");
}

TEST_F(Hostile, Item6_OutputNamesAreCheckedBeforeComputing) {
  const std::string index = Scenario("index", "table13", "name: table13", "name: index.md");
  Expect("check --scenario " + index, 2,
         "index.yaml:" + LineOf(index, "name: index.md") + ": key 'name': a name other than index.md");
  const std::string labels = Ensemble("labels.yaml", 2, "label: basic", "label: \"x y\"");
  std::string text = Read(labels);
  text.replace(text.find("label: LQR"), 10, "label: x_y");
  Write("labels.yaml", text);
  Expect("check --scenario " + labels, 2, "key 'ensemble.designs[1].label': a label whose file name no other design's has");
  const std::string cases = Ensemble("cases.yaml", 2, "label: nominal", "label: spread");
  Expect("check --scenario " + cases, 2, "key 'ensemble.cases[1].label': a label no other case has");
}

TEST_F(Hostile, Item6_EnsembleChecksItsOutputBeforeComputing) {
  Write("mine/notes.md", "mine");
  const std::string s = Ensemble("s.yaml", 200);
  const Result r = Expect("ensemble --threads 1 --scenario " + s + " --out mine", 2, "is a folder that is not a report");
  EXPECT_EQ(r.err.find("members 1/"), std::string::npos) << "computed before refusing:\n" << r.err;
}

TEST_F(Hostile, Item6_UnderAnAddressSpaceLimitFiguresAndDiagramsFailCleanly) {
#ifdef SMC_ASAN
  GTEST_SKIP() << "AddressSanitizer reserves its shadow memory: no ulimit -v under it";
#endif
  // Without the headroom check these limits ended in fontconfig's segfault (139, via pango in
  // Graphviz) or GLib's "Error creating thread" (133) for figure28, whose diagram is laid out
  // while llvmpipe starts; an ensemble's diagrams after its threads the same.
  // llvmpipe starts a rasteriser thread per CPU, each with its stack and malloc arena: a
  // machine with more CPUs than this one is what LP_NUM_THREADS=8 and 32 stand for (the
  // 8-thread ensemble at 850 MiB segfaulted while the headroom was a 2-CPU constant).
  const std::string f28 = Scenario("f28", "figure28"), ens = Ensemble("s.yaml", 4);
  for (const std::string threads : {"", "export LP_NUM_THREADS=8; ", "export LP_NUM_THREADS=32; "})
  for (const int mib : {100, 200, 300, 500, 550, 700, 750, 850, 1100, 1500}) {
    for (const std::string& args : {"run --scenario " + f28 + " --out out", "ensemble --quiet --scenario " + ens + " --out out"}) {
      SCOPED_TRACE(threads + std::to_string(mib) + " MiB: " + args);
      fs::remove_all(home_ / "out");
      const Result r = Smc(args, threads + "ulimit -v " + std::to_string(mib * 1024) + "; ");
      EXPECT_TRUE(r.status == 0 || r.status == 3) << r.status << "\n" << r.err;
      if (r.status == 3) {
        EXPECT_TRUE(r.err.find("address space") != std::string::npos ||
                    r.err.find("out of memory") != std::string::npos ||
                    r.err.find("Cannot allocate memory") != std::string::npos ||
                    r.err.find("the system refused a resource") != std::string::npos) << r.err;
        EXPECT_FALSE(fs::exists(home_ / "out"));
      }
    }
  }
  // The headroom asked for 8 threads is what they take, not a refusal of every limit.
  fs::remove_all(home_ / "out");
  const Result eight = Smc("run --no-store --scenario " + f28 + " --out out", "export LP_NUM_THREADS=8; ulimit -v " +
                                                                               std::to_string(2500 * 1024) + "; ");
  EXPECT_EQ(eight.status, 0) << eight.err;
}

// ---- 7. Other files it reads back ------------------------------------------------------------------------

TEST_F(Hostile, Item7_FifosDevicesAndMeaninglessFlagsAreBadInput) {
  const std::string s = Ensemble("s.yaml", 2);
  ASSERT_EQ(mkfifo(Home("fifo.jsonl").c_str(), 0600), 0);
  Expect("merge --scenario " + s + " --out merged fifo.jsonl", 2, "a regular file, got a FIFO", "", "timeout 60 ");
  Expect("ensemble --quiet --checkpoint /dev/zero --scenario " + s + " --out r", 2, "a regular members file", "",
         "timeout 60 ");
  Expect("ensemble --members 0 --scenario " + s + " --out r", 2, "key '--members': a member count >= 1");
  Expect("ensemble --shard 0/18446744073709551616 --scenario " + s + " --out r", 2, "0 <= i < n < 2^64");
  Expect("ensemble --shard 0/2 --checkpoint ck.jsonl --scenario " + s + " --out r", 2, "no --checkpoint with --shard");
  Expect("ensemble --rerun-failed --scenario " + s + " --out r", 2, "a members file to re-run failed members of");
}

TEST_F(Hostile, Item7_EscapeSequencesAndBinaryScenariosGiveOneShortPrintableLine) {
  const std::string esc = Scenario("esc", "table13", "name: table13", "name: \"\x1b[31mred\x1b[0m\"");
  const Result r = Expect("check --scenario " + esc, 2, "\\x1b[31mred");
  EXPECT_EQ(r.err.find('\x1b'), std::string::npos);
  std::mt19937 gen(37);
  std::string binary(37000, ' ');
  for (char& c : binary) c = static_cast<char>(gen());
  Write("binary.yaml", "name: " + binary);
  const Result b = Expect("check --scenario binary.yaml", 2, "");
  EXPECT_LT(b.err.size(), 2200u) << b.err.size();
  EXPECT_EQ(b.err.find('\x1b'), std::string::npos);
}

}  // namespace
}  // namespace smc::hostile
