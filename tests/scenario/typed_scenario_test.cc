// A loaded Scenario holds its kind's spec, parsed once (scenario.h); `resolved` shows every
// default the parsers used; a scenario named by another must be of the kind it expects.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "pipeline/common/input_error.h"
#include "pipeline/scenario/scenario.h"
#include "tests/support/scratch_dir.h"

namespace smc::scenario {
namespace {
namespace fs = std::filesystem;

std::string Scenarios() { return std::string(SMC_SOURCE_ROOT) + "/scenarios/"; }

TEST(TypedScenario, KindNamesFollowTheEnum) {
  ASSERT_EQ(KindNames().size(), std::variant_size_v<KindSpec>);
  for (std::size_t i = 0; i < KindNames().size(); ++i)
    EXPECT_EQ(ToString(static_cast<Kind>(i)), KindNames()[i]);
  EXPECT_EQ(ToString(Kind::kComparisonSummary), "comparison_summary");
}

TEST(TypedScenario, EveryScenarioHoldsTheSpecOfItsKind) {
  int n = 0;
  for (const auto& e : fs::directory_iterator(Scenarios())) {
    if (e.path().extension() != ".yaml") continue;
    const Scenario s = LoadScenario(e.path().string());
    EXPECT_EQ(s.resolved()["kind"], ToString(s.kind())) << e.path();
    EXPECT_EQ(s.spec.index(), static_cast<std::size_t>(s.kind())) << e.path();
    ++n;
  }
  EXPECT_GE(n, 19);  // the chapter's tables and figures
  const Scenario t13 = LoadScenario(Scenarios() + "table13.yaml");
  EXPECT_EQ(t13.kind(), Kind::kSteadyState);
  EXPECT_EQ(t13.Spec<SteadyStateSpec>().controller.variant, Variant::kBasic);
  EXPECT_THROW(t13.Spec<SimulationSpec>(), std::logic_error);
  const Scenario f30 = LoadScenario(Scenarios() + "figure30.yaml");
  EXPECT_EQ(f30.Spec<SimulationSpec>().controller.variant, Variant::kFeedforwardNonlinear);
  EXPECT_EQ(f30.Spec<SimulationSpec>().runs.back().variant, Variant::kFeedforwardLinear);
}

TEST(TypedScenario, ResolvedShowsTheDefaultsUsed) {
  const Scenario f28 = LoadScenario(Scenarios() + "figure28.yaml");
  const nlohmann::json& r = f28.resolved();
  EXPECT_EQ(r["simulation"]["max_step_s"].get<double>(), 0.0);
  EXPECT_EQ(r["controller"]["eta"], nlohmann::json::array({0.0}));
  const SimulationSpec& spec = f28.Spec<SimulationSpec>();
  ASSERT_EQ(r["runs"]["cases"].size(), spec.runs.size());
  for (std::size_t i = 0; i < spec.runs.size(); ++i) {
    EXPECT_EQ(r["runs"]["cases"][i]["variant"], ToString(spec.runs[i].variant));
    EXPECT_EQ(r["runs"]["cases"][i]["label"], spec.runs[i].label);
  }
  const Scenario t15 = LoadScenario(Scenarios() + "table15.yaml");
  EXPECT_EQ(t15.resolved()["waves"]["second_order"], "mean");
  EXPECT_EQ(t15.resolved()["optimisation"]["search_protocol"]["max_steps"].get<double>(),
            double(t15.Spec<OptimisationScenario>().setup.search.max_steps));
}

// A copy of scenarios/<base>.yaml in a temporary folder, relative paths made absolute.
std::string Copy(const std::string& base, const std::string& from, const std::string& to) {
  std::ifstream in(Scenarios() + base + ".yaml");
  std::string text(std::istreambuf_iterator<char>(in), {});
  for (const std::string rel : {"../models/", "../reference/"})
    for (auto p = text.find(rel); p != std::string::npos; p = text.find(rel))
      text.replace(p, rel.size(), std::string(SMC_SOURCE_ROOT) + "/" + rel.substr(3));
  const auto pos = text.find(from);
  EXPECT_NE(pos, std::string::npos) << from;
  if (pos != std::string::npos) text.replace(pos, from.size(), to);
  const fs::path dir = test_support::TempPath("typed_scenario_test");
  fs::create_directories(dir);
  const std::string path = (dir / (base + ".yaml")).string();
  std::ofstream(path) << text;
  return path;
}

TEST(TypedScenario, ANamedScenarioOfAnotherKindIsAnError) {
  const std::string path =
      Copy("table16", "sea_from: table15.yaml", "sea_from: " + Scenarios() + "figure28.yaml");
  try {
    LoadScenario(path);
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), path);
    EXPECT_EQ(e.key(), "sea_from") << e.what();
    EXPECT_NE(std::string(e.what()).find("a scenario of kind optimisation"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace smc::scenario
