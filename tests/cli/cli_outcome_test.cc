// `run` and `reproduce` agree on a calibration that does not converge: a note on stderr
// (which case, which solver, why), exit 0; --strict makes both exit 1. The report records
// it (result.json summary.not_converged). A reduced Figure 35 in a per_case sea whose
// calibration cannot meet an impossibly tight target keeps it cheap and certain.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <utility>
#include <vector>

#include "tests/cli/cli_helpers.h"

namespace smc::cli_test {
namespace {

// `text` with each (from, to) applied once; "" when a `from` is not there.
std::string Edited(std::string text, const std::vector<std::pair<std::string, std::string>>& edits) {
  for (const auto& [from, to] : edits) {
    const auto pos = text.find(from);
    if (pos == std::string::npos) return "";
    text.replace(pos, from.size(), to);
  }
  return text;
}

// Figure 35 in the old sea, whose wave scales are calibrated per case
// (scenarios/variants/sea_per_case/table15.yaml, calibration.mode absent: per_case), reduced:
// 12 components, a 2 x 2 grid without refinement, 2 realisations, and a mean-depth tolerance
// no calibration can meet. The default sea (calibration.mode none) calibrates nothing.
std::string ReducedUnreachable(const fs::path& dir) {
  const std::string root = std::string(SMC_SOURCE_ROOT) + "/";
  const fs::path sea = dir / "per_case_sea.yaml";
  std::string s = Edited(Read(fs::path(root) / "scenarios/variants/sea_per_case/table15.yaml"),
                         {{": ../../../", ": " + root}, {": ../../../", ": " + root},
                          {"components: 32", "components: 12"},
                          {"mean_tolerance_ft: 0.01", "mean_tolerance_ft: 1.0e-9"},
                          {"  max_iterations: 20", "  max_iterations: 20\n"
                                                   "  search: {a_points: 2, b_points: 2, refine_starts: 0}"}});
  if (s.empty() || s.find("mode:") != std::string::npos) return "";  // per_case by default
  std::ofstream(sea) << s;
  // sea_from names the sea by its absolute path, so that the copy under one/ below finds it too.
  const std::string path = Variant(dir, "figure35", "figure35", "sea_from: table15.yaml",
                                   "sea_from: " + sea.string());
  if (path.empty()) return "";
  const std::string f = Edited(Read(path), {{"realisations: 16", "realisations: 2"}});
  if (f.empty()) return "";
  std::ofstream(path) << f;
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


// The default sea (calibration.mode none) fits nothing, so it has no calibration to miss:
// no note, and --strict exits 0. Its reports say "uncalibrated", never "NOT converged".
TEST(CliOutcome, AnUncalibratedSeaIsNotANonConvergence) {
  const fs::path dir = Scratch("uncalibrated");
  const std::string s = VariantWithReferences(dir, "figure35", "figure35", "realisations: 16", "realisations: 2");
  ASSERT_FALSE(s.empty());
  const Result r = Repro("run --strict --scenario " + s + " --out " + (dir / "r").string(), dir);
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.err.find("did not converge"), std::string::npos) << r.err;
  const auto j = nlohmann::json::parse(Read(dir / "r" / "result.json"));
  EXPECT_TRUE(j.at("summary").at("not_converged").empty());
  EXPECT_EQ(j.at("calibration").at("status"), "uncalibrated") << j.at("calibration").dump(1).substr(0, 400);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace smc::cli_test
