// The scenario keys of the search choices (docs/periscope_depth.md): optimisation.optimiser, fd_step_scaled, sea_per_evaluation and
// calibration.mode (scenarios/README_periscope.md), from the variants and as bad input.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "pipeline/common/input_error.h"
#include "pipeline/scenario/optimisation_spec.h"
#include "pipeline/scenario/scenario.h"
#include "tests/support/referenced_scenarios.h"
#include "tests/support/scratch_dir.h"

namespace smc::scenario {
namespace {
namespace fs = std::filesystem;

const std::string kRoot = SMC_SOURCE_ROOT;

OptimisationScenario Parse(const std::string& path) {
  return LoadScenario(path).Spec<OptimisationScenario>();
}

TEST(SearchChoices, DefaultsAreTodaysProtocol) {
  const OptimisationScenario o = Parse(kRoot + "/scenarios/table15.yaml");
  EXPECT_EQ(o.setup.options.algorithm, opt::Algorithm::kCobyla);
  EXPECT_EQ(o.setup.sea_per_evaluation, periscope::SeaPerEvaluation::kFixed);
  // The chapter's sea is the one the sea study chose (docs/sea_study.md): no calibration, the
  // law's output held over 0.1-s steps; a scenario that does not say keeps the old per_case.
  EXPECT_EQ(o.sea.calibration_mode, periscope::CalibrationMode::kNone);
  ASSERT_EQ(o.sea.cases.size(), 4u);
  for (const auto& c : o.sea.cases) EXPECT_DOUBLE_EQ(c.structure.control_hold_s, 0.1) << c.name;
  const OptimisationScenario old_sea = Parse(kRoot + "/scenarios/variants/sea_per_case/table15.yaml");
  EXPECT_EQ(old_sea.sea.calibration_mode, periscope::CalibrationMode::kPerCase);
  EXPECT_EQ(o.replicates.replicates, 2);  // make reproduce's reduced study
  ASSERT_EQ(o.replicates.protocols.size(), 2u);
  EXPECT_EQ(o.replicates.protocols[1], periscope::SeaPerEvaluation::kRedraw);
}

TEST(SearchChoices, VariantsSetEachChoice) {
  const std::string v = kRoot + "/scenarios/variants/";
  EXPECT_EQ(Parse(v + "table15_redraw.yaml").setup.sea_per_evaluation, periscope::SeaPerEvaluation::kRedraw);
  const OptimisationScenario sqp = Parse(v + "table15_sqp.yaml");
  EXPECT_EQ(sqp.setup.options.algorithm, opt::Algorithm::kSlsqp);
  EXPECT_DOUBLE_EQ(sqp.setup.options.fd_step_scaled, 0.01);
  const OptimisationScenario shared = Parse(v + "table15_calibration_shared.yaml");
  EXPECT_EQ(shared.sea.calibration_mode, periscope::CalibrationMode::kShared);
  const periscope::CaseCalibration c = CaseCalibrationOf(shared.sea, "ss4_head");
  ASSERT_EQ(c.peers.size(), 4u);  // every case of the fit
  EXPECT_EQ(c.peers[2].spec.name, "ss4_head");
  EXPECT_EQ(Parse(v + "table15_calibration_none.yaml").sea.calibration_mode, periscope::CalibrationMode::kNone);
  EXPECT_TRUE(CaseCalibrationOf(Parse(kRoot + "/scenarios/table15.yaml").sea, "ss3_head").peers.empty());
}

// The full-size study and the calibration-mode folders load, and carry what they are for.
TEST(SearchChoices, StudyFoldersLoad) {
  const std::string v = kRoot + "/scenarios/variants/";
  for (const char* t : {"table15", "table16", "table17"})
    EXPECT_EQ(Parse(v + "replicates/" + t + ".yaml").replicates.replicates, 64) << t;
  for (const char* mode : {"shared", "none"}) {
    const std::string d = v + "calibration_" + mode + "/";
    const SummaryScenario t18 = LoadScenario(d + "table18.yaml").Spec<SummaryScenario>();
    EXPECT_STREQ(periscope::ToString(t18.sea.calibration_mode), mode);
    for (const auto& src : t18.sources) EXPECT_STREQ(periscope::ToString(src.sea.calibration_mode), mode);
  }
  EXPECT_TRUE(LoadScenario(v + "replicates/table18.yaml").Spec<SummaryScenario>().protocol_verdict);
  EXPECT_TRUE(LoadScenario(kRoot + "/scenarios/table18.yaml").Spec<SummaryScenario>().protocol_verdict);
  EXPECT_FALSE(LoadScenario(v + "calibration_shared/table18.yaml").Spec<SummaryScenario>().protocol_verdict);
}

// table15 with `from` replaced by `to`, in a temporary folder with absolute model/reference paths.
std::string Table15Variant(const std::string& name, const std::string& from,
                           const std::string& to) {
  std::ifstream in(kRoot + "/scenarios/table15.yaml");
  std::string text(std::istreambuf_iterator<char>(in), {});
  auto replace = [&](const std::string& a, const std::string& b) {
    const auto pos = text.find(a);
    EXPECT_NE(pos, std::string::npos) << a;
    if (pos != std::string::npos) text.replace(pos, a.size(), b);
  };
  replace("name: table15", "name: " + name);
  replace("model: ../models", "model: " + kRoot + "/models");
  replace("reference: ../reference", "reference: " + kRoot + "/reference");
  replace(from, to);
  const fs::path dir = test_support::TempPath("search_choices_test");
  fs::create_directories(dir);
  const std::string path = (dir / (name + ".yaml")).string();
  std::ofstream(path) << text;
  // The scenarios it names (calibration.score.approach_from, that one's sea_from), beside it.
  test_support::CopyReferencedScenarios(kRoot + "/scenarios/table15.yaml", path, [](std::string s) {
    for (std::size_t p; (p = s.find(": ../")) != std::string::npos;) s.replace(p, 5, ": " + kRoot + "/");
    return s;
  });
  return path;
}

void ExpectKeyError(const std::string& path, const std::string& key, const std::string& words) {
  try {
    Parse(path);
    FAIL() << "expected an InputError for " << key;
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), path);
    EXPECT_EQ(e.key(), key) << e.what();
    EXPECT_GT(e.line(), 0);
    EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
  }
}

TEST(SearchChoices, UnknownChoicesNameTheKeyAndTheAllowedValues) {
  ExpectKeyError(
      Table15Variant("bad_sea", "  threads: 2", "  threads: 2\n  sea_per_evaluation: sometimes"),
      "optimisation.sea_per_evaluation", "redraw");
  ExpectKeyError(
      Table15Variant("bad_optimiser", "  threads: 2", "  threads: 2\n  optimiser: newton"),
      "optimisation.optimiser", "sqp");
  ExpectKeyError(Table15Variant("bad_step", "  threads: 2", "  threads: 2\n  fd_step_scaled: -1"),
                 "optimisation.fd_step_scaled", "positive");
  ExpectKeyError(
      Table15Variant("bad_mode", "  mode: none", "  mode: sometimes"),
      "calibration.mode", "shared");
}

}  // namespace
}  // namespace smc::scenario
