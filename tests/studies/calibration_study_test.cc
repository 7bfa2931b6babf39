// Table 18 cites the committed calibration studies' verdicts on the claims that compare cases
// (studies/calibration_study_report.h), read from their table18/result.json.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "pipeline/common/input_error.h"
#include "pipeline/compare/table18_claims.h"
#include "pipeline/studies/calibration_study_report.h"
#include "tests/support/scratch_dir.h"

namespace smc::studies {
namespace {

const std::vector<std::string> kCases = {"ss3_head", "ss3_beam", "ss4_head", "ss4_beam"};

// RMS per case growing with the case index (head < beam, ss3 < ss4), as the thesis prints; the
// reproduced ones of the sliding mode rows reversed when `reversed` (so their cross-case claims fail).
nlohmann::json ResultJson(const std::string& mode, bool reversed) {
  nlohmann::json rows = nlohmann::json::array();
  for (const Table18RowPair& p : Table18RowPairs())
    for (const char* key : {p.full_state, p.sliding_mode}) {
      nlohmann::json r = {{"row", key}};
      const bool smc = std::string(key) == p.sliding_mode;
      for (std::size_t c = 0; c < kCases.size(); ++c) {
        const double published = 1.0 + c;
        const double reproduced = smc && reversed ? 10.0 - c : 2.0 + c;
        r["cases"][kCases[c]] = {{"published_rms_error_ft", published},
                                 {"optimised", {{"rms_error_ft", reproduced}}},
                                 {"calibration_converged", c == 3},
                                 {"realisation_spread", {{"rms_error_ft_mean", reproduced}}}};
      }
      rows.push_back(r);
    }
  return {{"comparison", {{"calibration_mode", mode}, {"rows", rows}}}};
}

std::filesystem::path WriteStudy(const std::string& name, const std::string& study_json, const nlohmann::json& result) {
  const std::filesystem::path dir =
      test_support::TempPath("calibration_study") / name;
  std::filesystem::create_directories(dir / "table18");
  std::ofstream(dir / "study.json") << study_json;
  std::ofstream(dir / "table18" / "result.json") << result.dump();
  return dir;
}

TEST(CalibrationStudy, ReadsTheCrossCaseClaimsOfTheStudyAndJudgesThemAsTheReportDoes) {
  const auto shared = WriteStudy("shared", R"({"commit": "0123456789abcdef"})", ResultJson("shared", false));
  const auto none = WriteStudy("none", R"({"commit": "fedcba9876543210"})", ResultJson("none", true));
  const CalibrationStudy s = ReadCalibrationStudy(shared.string());
  ASSERT_TRUE(s.present);
  EXPECT_EQ(s.commit, "0123456789abcdef");
  EXPECT_EQ(s.calibration_mode, "shared");
  // 3 variants x 2 rows x (2 beam-vs-head + 2 sea-state) claims.
  ASSERT_EQ(s.cross_case.size(), 24u);
  EXPECT_EQ(s.count.agree, 24);
  EXPECT_EQ(s.count.total, 24);
  const CalibrationStudy n = ReadCalibrationStudy(none.string());
  EXPECT_EQ(n.count.agree, 12);  // the sliding mode rows' claims reversed
  EXPECT_EQ(n.count.total, 24);

  // The report's own claims (here: those of the `none` inputs judged directly) beside both studies.
  const std::vector<compare::Claim> own = compare::Table18Claims(ClaimInputsFromResult(ResultJson("per_case", true)));
  nlohmann::json j;
  const std::string md = CalibrationStudiesSection(own, {periscope::CalibrationMode::kPerCase, 1, 4}, {s, n}, &j);
  EXPECT_NE(md.find("calibration `per_case` (this report)"), std::string::npos) << md;
  EXPECT_NE(md.find("calibration `shared` (commit 0123456789ab)"), std::string::npos) << md;
  EXPECT_NE(md.find("12 of 24 under `per_case` (this report); 24 of 24 under `shared`, from the committed study at "
                    "commit 0123456789ab (`" + shared.string() + "`); 12 of 24 under `none`"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("| beam seas harder than head (basic_sliding_mode) | ss3 | yes | no, DIFFERS | yes, agrees | no, DIFFERS |"),
            std::string::npos)
      << md;
  EXPECT_EQ(j.at("own").at("agree"), 12);
  EXPECT_EQ(j.at("studies")[0].at("commit"), "0123456789abcdef");
  EXPECT_EQ(j.at("studies")[1].at("agree"), 12);
  std::filesystem::remove_all(shared.parent_path());
}

TEST(CalibrationStudy, AMissingFolderIsASentenceAndAMalformedStudyIsBadInput) {
  const std::string missing = test_support::TempPath("no_such_calibration_study").string();
  const CalibrationStudy s = ReadCalibrationStudy(missing);
  EXPECT_FALSE(s.present);
  nlohmann::json j;
  const std::string md = CalibrationStudiesSection({}, {periscope::CalibrationMode::kPerCase, 1, 4}, {s}, &j);
  EXPECT_NE(md.find("(`" + missing + "`) is not in this checkout: no verdict from it here"), std::string::npos) << md;
  EXPECT_TRUE(j.at("studies").empty());
  EXPECT_EQ(CalibrationStudiesSection({}, {}, {}, &j), "");

  const auto no_commit = WriteStudy("no_commit", R"({"replicates": 1})", ResultJson("shared", false));
  EXPECT_THROW(ReadCalibrationStudy(no_commit.string()), InputError);
  nlohmann::json rowless = ResultJson("shared", false);
  rowless["comparison"].erase("rows");
  const auto no_rows = WriteStudy("no_rows", R"({"commit": "abc"})", rowless);
  EXPECT_THROW(ReadCalibrationStudy(no_rows.string()), InputError);
  // A case that is not one of the chapter's four has no sea state and heading to compare by.
  nlohmann::json renamed = ResultJson("shared", false);
  for (auto& row : renamed["comparison"]["rows"]) {
    row["cases"]["ss5_head"] = row["cases"]["ss3_head"];
    row["cases"].erase("ss3_head");
  }
  const auto odd_case = WriteStudy("odd_case", R"({"commit": "abc"})", renamed);
  try {
    ReadCalibrationStudy(odd_case.string());
    ADD_FAILURE() << "a study with case ss5_head was read";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("ss5_head"), std::string::npos) << e.what();
  }
  std::filesystem::remove_all(no_commit.parent_path());
}

TEST(CalibrationStudy, OnlyCountedClaimsThatCompareCasesAreCrossCase) {
  using compare::ClaimKind;
  EXPECT_TRUE(IsCrossCaseClaim({"beam seas harder than head (full_state)", "ss3", {}, {}, {}, true,
                                ClaimKind::kBeamHarderThanHead}));
  EXPECT_TRUE(IsCrossCaseClaim({"sea state 4 harder than 3 (sliding_mode_integral)", "beam", {}, {}, {}, true,
                                ClaimKind::kSeaState4HarderThan3}));
  EXPECT_FALSE(IsCrossCaseClaim({"full state below sliding mode (basic)", "ss3_head", {}, {}, {}, true,
                                 ClaimKind::kFullStateBelowSlidingMode}));
  EXPECT_FALSE(IsCrossCaseClaim({"beam seas harder than head (x)", "ss3", {}, {}, {}, false,
                                 ClaimKind::kBeamHarderThanHead}));
  // The kind classifies a claim, never its words.
  EXPECT_FALSE(IsCrossCaseClaim({"beam seas harder than head (worded so)", "ss3", {}, {}, {}, true,
                                 ClaimKind::kOptimisationLowers}));
  EXPECT_TRUE(IsCrossCaseClaim({"reworded", "ss3", {}, {}, {}, true, ClaimKind::kBeamHarderThanHead}));
  // Table18Claims gives each claim its kind.
  const auto claims = compare::Table18Claims(ClaimInputsFromResult(ResultJson("per_case", false)));
  int cross = 0;
  for (const compare::Claim& c : claims) {
    cross += IsCrossCaseClaim(c);
    EXPECT_EQ(compare::ComparesCases(c.kind), c.what.find("harder than") != std::string::npos) << c.what;
  }
  EXPECT_EQ(cross, 24);
}

// The committed studies of the repository (reports/studies/calibration_*/, README: every claim that
// compares cases holds under both modes) read back as the shipped Table 18 cites them.
TEST(CalibrationStudy, TheCommittedStudiesReadBack) {
  for (const char* mode : {"shared", "none"}) {
    const std::string folder = std::string(SMC_SOURCE_ROOT) + "/reports/studies/calibration_" + mode;
    // Committed with the repository (reports/studies/): a checkout without it is broken, not
    // a reason to skip.
    ASSERT_TRUE(std::filesystem::exists(folder)) << folder << " is missing from this checkout";
    const CalibrationStudy s = ReadCalibrationStudy(folder);
    ASSERT_TRUE(s.present) << folder;
    EXPECT_EQ(s.calibration_mode, mode);
    EXPECT_EQ(s.count.total, 24) << folder;
    EXPECT_EQ(s.count.agree, 24) << folder;
  }
}

}  // namespace
}  // namespace smc::studies
