// `run` and `reproduce` agree on a calibration that does not converge: a note on stderr
// (which case, which solver, why), exit 0; --strict makes both exit 1. The report records
// it (result.json summary.not_converged). A reduced Figure 35 whose calibration cannot
// meet an impossibly tight target keeps it cheap and certain.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "tests/cli/cli_helpers.h"

namespace smc::cli_test {
namespace {

std::string ReducedUnreachable(const fs::path& dir) {
  std::string path = Variant(dir, "figure35", "figure35");
  std::string t = Read(path);
  for (const auto& [from, to] : std::vector<std::pair<std::string, std::string>>{
           {"components: 32", "components: 12"}, {"a_points: 10", "a_points: 2"},
           {"b_points: 4", "b_points: 2"}, {"refine_starts: 2", "refine_starts: 0"},
           {"realisations: 16", "realisations: 2"},
           {"mean_tolerance_ft: 0.01", "mean_tolerance_ft: 1.0e-9"}}) {
    const auto pos = t.find(from);
    if (pos == std::string::npos) return "";
    t.replace(pos, from.size(), to);
  }
  std::ofstream(path) << t;
  return path;
}

TEST(CliOutcome, CalibrationNotConvergedIsANoteAndStrictMakesItAFailure) {
  const fs::path dir = Scratch("outcome");
  const std::string s = ReducedUnreachable(dir);
  ASSERT_FALSE(s.empty());
  const std::string note =
      "note: figure35: case ss3_head: the calibration of the wave-force scales (grid search, "
      "then NLopt COBYLA) did not converge: ";
  Result r = Repro("run --scenario " + s + " --out " + (dir / "r").string(), dir);
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find(note), std::string::npos) << r.err;
  auto j = nlohmann::json::parse(Read(dir / "r" / "result.json"));
  EXPECT_EQ(j.at("summary").at("not_converged").size(), 1u);
  const std::string md = WithoutProvenance(Read(dir / "r" / "table.md"));
  j.erase("provenance");

  r = Repro("run --strict --scenario " + s + " --out " + (dir / "r").string(), dir);
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_NE(r.err.find(note), std::string::npos) << r.err;
  // The same report again, apart from provenance (no addresses, no timing in the text).
  auto j2 = nlohmann::json::parse(Read(dir / "r" / "result.json"));
  j2.erase("provenance");
  EXPECT_EQ(j2.dump(1), j.dump(1));
  EXPECT_EQ(WithoutProvenance(Read(dir / "r" / "table.md")), md);

  fs::create_directories(dir / "one");
  fs::copy_file(s, dir / "one" / "figure35.yaml");
  r = Repro("reproduce --jobs 1 --scenarios " + (dir / "one").string() + " --out " + (dir / "all").string(), dir);
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find(note), std::string::npos) << r.err;
  r = Repro("reproduce --strict --jobs 1 --scenarios " + (dir / "one").string() + " --out " +
                (dir / "all").string(), dir);
  EXPECT_EQ(r.status, 1) << r.err;
  fs::remove_all(dir);
}

}  // namespace
}  // namespace smc::cli_test
