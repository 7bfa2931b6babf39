// The result store through the command line (docs/result_store.md): a reused report equals a
// recomputed one cell for cell; a changed input recomputes exactly the reports that read it; a
// corrupted or truncated entry is recomputed; two reproduces sharing a store both finish with
// correct reports; a --store that is not a store is refused and left as it was.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <future>
#include <nlohmann/json.hpp>
#include <set>
#include <string>

#include "pipeline/diff/report_diff.h"
#include "tests/cli/cli_helpers.h"

namespace smc::cli_test {
namespace {

// A stand-alone copy of three scenarios (the diagram of Figure 27 draws Figure 28's loop), the
// model and the reference, so that a test may edit any of them.
fs::path Fixture(const std::string& name) {
  const fs::path dir = Scratch("store_" + name);
  const fs::path src(SMC_SOURCE_ROOT);
  fs::create_directories(dir / "scenarios");
  fs::create_directories(dir / "models");
  fs::create_directories(dir / "reference");
  for (const char* s : {"figure27.yaml", "figure28.yaml", "table13.yaml"})
    fs::copy_file(src / "scenarios" / s, dir / "scenarios" / s);
  fs::copy_file(src / "models" / "suboff_6kt.yaml", dir / "models" / "suboff_6kt.yaml");
  fs::copy_file(src / "reference" / "thesis_tables.yaml", dir / "reference" / "thesis_tables.yaml");
  return dir;
}

// The tests' environment has SMC_NO_STORE=1 (no test touches the build's store): these clear it.
constexpr const char* kStoreOn = "SMC_NO_STORE=0 ";

// Runs `reproduce` of the fixture into dir/<out>, its logs in `logs` (default: dir).
Result Reproduce(const fs::path& dir, const std::string& out, const std::string& store_args,
                 const fs::path& logs = {}) {
  return Repro("reproduce --scenarios " + (dir / "scenarios").string() + " --out " + (dir / out).string() +
                   " --jobs 2 " + store_args,
               logs.empty() ? dir : logs, kStoreOn);
}

std::string StoreArgs(const fs::path& dir) { return "--store " + (dir / "store").string(); }

// The reports said to be computed in `err` (reproduce's log: "NAME (kind): computed: why").
std::set<std::string> Computed(const std::string& err) {
  std::set<std::string> names;
  for (const char* name : {"figure27", "figure28", "table13"}) {
    const std::size_t at = err.find(std::string("\n") + name + " (");
    if (at == std::string::npos) continue;
    const std::string line = err.substr(at + 1, err.find('\n', at + 1) - at - 1);
    if (line.find("): computed") != std::string::npos) names.insert(name);
  }
  return names;
}

void ReplaceInFile(const fs::path& file, const std::string& from, const std::string& to) {
  std::string text = Read(file);
  const std::size_t at = text.find(from);
  ASSERT_NE(at, std::string::npos) << from << " not in " << file;
  text.replace(at, from.size(), to);
  std::ofstream(file, std::ios::binary) << text;
}

// Every file of two report trees byte for byte, except result.json's provenance.store.
void ExpectSameBytes(const fs::path& a, const fs::path& b) {
  int files = 0;
  for (const auto& e : fs::recursive_directory_iterator(a)) {
    if (!e.is_regular_file()) continue;
    const fs::path rel = fs::relative(e.path(), a);
    ASSERT_TRUE(fs::exists(b / rel)) << rel;
    ++files;
    if (rel.filename() == "result.json") {
      nlohmann::json ja = nlohmann::json::parse(Read(e.path())), jb = nlohmann::json::parse(Read(b / rel));
      ja["provenance"].erase("store");
      jb["provenance"].erase("store");
      EXPECT_EQ(ja.dump(2), jb.dump(2)) << rel;
    } else {
      EXPECT_EQ(Read(e.path()), Read(b / rel)) << rel;
    }
  }
  EXPECT_GT(files, 10);
}

TEST(StoreCli, ReusedReportEqualsRecomputedCellForCell) {
  const fs::path dir = Fixture("reuse");
  const Result first = Reproduce(dir, "first", StoreArgs(dir));
  ASSERT_EQ(first.status, 0) << first.err;
  EXPECT_EQ(Computed(first.err), (std::set<std::string>{"figure27", "figure28", "table13"}));
  const Result second = Reproduce(dir, "second", StoreArgs(dir));
  ASSERT_EQ(second.status, 0) << second.err;
  EXPECT_TRUE(Computed(second.err).empty()) << second.err;
  EXPECT_NE(second.err.find("0 reports computed, 3 reused from the store"), std::string::npos) << second.err;
  const Result fresh = Reproduce(dir, "fresh", "--no-store");
  ASSERT_EQ(fresh.status, 0) << fresh.err;
  const diff::TreeDiff d = diff::DiffTrees((dir / "fresh").string(), (dir / "second").string());
  EXPECT_TRUE(d.Equal()) << diff::FormatDiff(d);
  EXPECT_GT(d.cells_compared, 1000);
  ExpectSameBytes(dir / "first", dir / "second");  // the stored report, rewritten
  const nlohmann::json reused = nlohmann::json::parse(Read(dir / "second" / "table13" / "result.json"));
  EXPECT_TRUE(reused["provenance"]["store"]["reused"].get<bool>());
  EXPECT_EQ(reused["provenance"]["store"]["key"].get<std::string>().size(), 64u);
  const nlohmann::json computed = nlohmann::json::parse(Read(dir / "first" / "table13" / "result.json"));
  EXPECT_FALSE(computed["provenance"]["store"]["reused"].get<bool>());
  EXPECT_EQ(computed["provenance"]["store"]["key"], reused["provenance"]["store"]["key"]);
  EXPECT_FALSE(nlohmann::json::parse(Read(dir / "fresh" / "table13" / "result.json"))["provenance"].contains("store"));

  // Reused again into the same folder: a report already in place is left as it is, one whose file
  // was altered is rewritten from the store.
  const fs::path table = dir / "second" / "table13" / "table.md";
  const auto written = fs::last_write_time(table);
  std::ofstream(dir / "second" / "figure28" / "table.md", std::ios::trunc) << "edited by hand\n";
  ASSERT_EQ(Reproduce(dir, "second", StoreArgs(dir)).status, 0);
  EXPECT_EQ(fs::last_write_time(table), written) << "an unchanged report in place is not rewritten";
  EXPECT_EQ(Read(dir / "second" / "figure28" / "table.md"), Read(dir / "first" / "figure28" / "table.md"));
}

TEST(StoreCli, AChangedInputRecomputesExactlyTheReportsThatReadIt) {
  const fs::path dir = Fixture("dependents");
  ASSERT_EQ(Reproduce(dir, "r", StoreArgs(dir)).status, 0);
  // An edit undone: the stored reports of the first inputs are found again.
  ReplaceInFile(dir / "scenarios/figure28.yaml", "sample_dt_s: 0.5", "sample_dt_s: 0.4");
  ASSERT_EQ(Computed(Reproduce(dir, "r", StoreArgs(dir)).err), (std::set<std::string>{"figure27", "figure28"}));
  ReplaceInFile(dir / "scenarios/figure28.yaml", "sample_dt_s: 0.4", "sample_dt_s: 0.5");
  const Result undone = Reproduce(dir, "r", StoreArgs(dir));
  EXPECT_TRUE(Computed(undone.err).empty()) << undone.err;
  struct Edit {
    std::string file, from, to;
    std::set<std::string> recomputed;
  };
  const std::vector<Edit> edits = {
      {"scenarios/figure28.yaml", "sample_dt_s: 0.5", "sample_dt_s: 0.25", {"figure27", "figure28"}},
      {"scenarios/figure27.yaml", "run: 3 ", "run: 2 ", {"figure27"}},
      {"scenarios/table13.yaml", "name: table13", "name: table13\n# a comment", {"table13"}},
      // figure27 reads the reference too: loading figure28.yaml (its diagram.of) loads it.
      {"reference/thesis_tables.yaml", "\n", "\n# a comment\n", {"figure27", "figure28", "table13"}},
      {"models/suboff_6kt.yaml", "\n", "\n# a comment\n", {"figure27", "figure28", "table13"}},
  };
  for (const Edit& e : edits) {
    ReplaceInFile(dir / e.file, e.from, e.to);
    const Result r = Reproduce(dir, "r", StoreArgs(dir));
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(Computed(r.err), e.recomputed) << e.file << "\n" << r.err;
    EXPECT_NE(r.err.find(e.file + " changed"), std::string::npos) << r.err;
  }
}

TEST(StoreCli, ACorruptedOrTruncatedEntryIsRecomputed) {
  const fs::path dir = Fixture("corrupt");
  ASSERT_EQ(Reproduce(dir, "first", StoreArgs(dir)).status, 0);
  int damaged = 0;
  for (const auto& e : fs::recursive_directory_iterator(dir / "store" / "entries")) {
    if (!e.is_regular_file()) continue;
    std::string text = Read(e.path());
    if (text.find("\n\nsmc-report-output 1\n") == std::string::npos) continue;  // the reports, not the indexes
    if (damaged % 2 == 0) {
      text.resize(text.size() / 2);  // torn
    } else {
      text[text.size() - 10] ^= 0x20;  // one flipped bit
    }
    std::ofstream(e.path(), std::ios::binary | std::ios::trunc) << text;
    ++damaged;
  }
  ASSERT_GE(damaged, 2);
  const Result r = Reproduce(dir, "second", StoreArgs(dir));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find("cannot be used"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("it is recomputed"), std::string::npos) << r.err;
  EXPECT_EQ(static_cast<int>(Computed(r.err).size()), damaged) << r.err;
  const diff::TreeDiff d = diff::DiffTrees((dir / "first").string(), (dir / "second").string());
  EXPECT_TRUE(d.Equal()) << diff::FormatDiff(d);
  const Result again = Reproduce(dir, "third", StoreArgs(dir));  // the entries were written anew
  EXPECT_TRUE(Computed(again.err).empty()) << again.err;
}

TEST(StoreCli, TwoConcurrentReproducesSharingAStoreBothFinishCorrectly) {
  const fs::path dir = Fixture("concurrent");
  ASSERT_EQ(Reproduce(dir, "fresh", "--no-store").status, 0);
  auto a = std::async(std::launch::async, [&] { return Reproduce(dir, "a", StoreArgs(dir)); });
  const fs::path b_logs = Scratch("store_concurrent_b");
  auto b = std::async(std::launch::async, [&] { return Reproduce(dir, "b", StoreArgs(dir), b_logs); });
  const Result ra = a.get(), rb = b.get();
  ASSERT_EQ(ra.status, 0) << ra.err;
  ASSERT_EQ(rb.status, 0) << rb.err;
  for (const char* out : {"a", "b"}) {
    const diff::TreeDiff d = diff::DiffTrees((dir / "fresh").string(), (dir / out).string());
    EXPECT_TRUE(d.Equal()) << out << "\n" << diff::FormatDiff(d);
  }
  EXPECT_TRUE(fs::is_empty(dir / "store" / "tmp"));
  const Result c = Reproduce(dir, "c", StoreArgs(dir));
  EXPECT_TRUE(Computed(c.err).empty()) << c.err;
}

TEST(StoreCli, AStoreFlagNamingAFolderOfOtherFilesIsRefusedAndLeftAlone) {
  const fs::path dir = Fixture("refused");
  fs::create_directories(dir / "mine");
  std::ofstream(dir / "mine" / "thesis.tex") << "my thesis\n";
  const Result r = Reproduce(dir, "out", "--store " + (dir / "mine").string());
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find("not a result store"), std::string::npos) << r.err;
  EXPECT_EQ(Read(dir / "mine" / "thesis.tex"), "my thesis\n");
  EXPECT_EQ(std::distance(fs::directory_iterator(dir / "mine"), fs::directory_iterator()), 1);
  EXPECT_FALSE(fs::exists(dir / "out"));
}

TEST(StoreCli, SmcNoStoreTurnsTheStoreOff) {
  const fs::path dir = Fixture("env_off");
  const Result r = Repro("run --scenario " + (dir / "scenarios" / "table13.yaml").string() + " --out " +
                             (dir / "t13").string() + " " + StoreArgs(dir),
                         dir, "SMC_NO_STORE=1 ");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_FALSE(fs::exists(dir / "store"));
  const Result s = Repro("run --scenario " + (dir / "scenarios" / "table13.yaml").string() + " --out " +
                             (dir / "t13").string() + " " + StoreArgs(dir),
                         dir, "SMC_NO_STORE=0 ");
  ASSERT_EQ(s.status, 0) << s.err;
  EXPECT_TRUE(fs::exists(dir / "store" / ".smc-store"));
  const Result t = Repro("run --scenario " + (dir / "scenarios" / "table13.yaml").string() + " --out " +
                             (dir / "t13").string() + " " + StoreArgs(dir),
                         dir, "SMC_NO_STORE=0 ");
  EXPECT_NE(t.err.find("table13: reused"), std::string::npos) << t.err;
}

TEST(StoreCli, PruneRemovesOnlyTheStoresEntries) {
  const fs::path dir = Fixture("prune");
  ASSERT_EQ(Reproduce(dir, "out", StoreArgs(dir)).status, 0);
  std::ofstream(dir / "store" / "entries" / "notes.txt") << "mine\n";
  const Result none = Repro("store prune --store " + (dir / "store").string(), dir, kStoreOn);
  EXPECT_EQ(none.status, 2) << none.err;
  const Result kept = Repro("store prune --keep-days 1 --store " + (dir / "store").string(), dir, kStoreOn);
  ASSERT_EQ(kept.status, 0) << kept.err;
  EXPECT_NE(kept.out.find("removed 0 entries"), std::string::npos) << kept.out;
  const Result all = Repro("store prune --keep-days 0 --store " + (dir / "store").string(), dir, kStoreOn);
  ASSERT_EQ(all.status, 0) << all.err;
  EXPECT_NE(all.out.find("kept 0 entries"), std::string::npos) << all.out;
  EXPECT_NE(all.out.find("left alone 1 files"), std::string::npos) << all.out;
  EXPECT_EQ(Read(dir / "store" / "entries" / "notes.txt"), "mine\n");
  const Result r = Reproduce(dir, "out", StoreArgs(dir));
  EXPECT_EQ(Computed(r.err).size(), 3u) << r.err;
}

}  // namespace
}  // namespace smc::cli_test

namespace smc::cli_test {
namespace {

// `smc_repro ensemble`, run locally, keeps its members in the store: the same run again takes
// them from there (and gives the same report); another member count is another entry.
TEST(StoreCli, AnEnsemblesMembersAreKeptAndTakenBack) {
  const fs::path dir = Scratch("store_ensemble");
  const std::string scenario = Variant(dir, "robustness_stern.yaml", "robustness_stern");
  ASSERT_FALSE(scenario.empty());
  const auto run = [&](const std::string& out, const std::string& members) {
    return Repro("ensemble --scenario " + scenario + " --members " + members + " --threads 2 --out " +
                     (dir / out / "robustness_stern").string() + " " + StoreArgs(dir),
                 dir, kStoreOn);
  };
  const Result first = run("a", "12");
  ASSERT_EQ(first.status, 0) << first.err;
  EXPECT_EQ(first.err.find("from the result store"), std::string::npos) << first.err;
  const Result second = run("b", "12");
  ASSERT_EQ(second.status, 0) << second.err;
  EXPECT_NE(second.err.find("12 members from the result store"), std::string::npos) << second.err;
  const diff::TreeDiff d = diff::DiffTrees((dir / "a").string(), (dir / "b").string());
  EXPECT_TRUE(d.Equal()) << diff::FormatDiff(d);
  EXPECT_EQ(Read(dir / "a" / "robustness_stern" / "members.jsonl"), Read(dir / "b" / "robustness_stern" / "members.jsonl"));
  const Result other = run("c", "13");
  ASSERT_EQ(other.status, 0) << other.err;
  EXPECT_EQ(other.err.find("from the result store"), std::string::npos) << other.err;
}

}  // namespace
}  // namespace smc::cli_test
