// One schema per options struct (pipeline/common/schema.h, docs/conventions.md): for every
// options struct, changing any field changes the cache key (schema::Key; a kNotInKey field
// provably does not), and every field that is a scenario key is read from its key and shows,
// defaulted or stated, in the document `resolved` (result.json) is built from
// (tests/support/schema_fields.h). The fields that are not scenario keys are listed, so a new
// one is a decision. Then the chapter's scenarios: their resolved form holds every field the
// parsed structs carry.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "pipeline/compare/approach_claims.h"
#include "pipeline/optimise/optimiser.h"
#include "pipeline/periscope/approach.h"
#include "pipeline/periscope/calibration.h"
#include "pipeline/periscope/evaluate.h"
#include "pipeline/periscope/optimise_design.h"
#include "pipeline/periscope/periscope_case.h"
#include "pipeline/periscope/realisation_spread.h"
#include "pipeline/periscope/replicates.h"
#include "pipeline/scenario/scenario.h"
#include "pipeline/simulate/crosscheck.h"
#include "pipeline/simulate/integrator.h"
#include "pipeline/waves/sea_spectrum.h"
#include "pipeline/waves/wave_field.h"
#include "tests/support/schema_fields.h"

namespace smc {
namespace {

using test_support::ExpectEveryFieldReaches;
using Fields = std::vector<std::string>;

TEST(OptionsSchema, IntegratorOptions) {
  EXPECT_EQ(ExpectEveryFieldReaches(sim::IntegratorOptions{}, {.keys = {{"t_end_s", "duration_s"}}}), Fields{});
}

TEST(OptionsSchema, OptimiserOptions) {
  EXPECT_EQ(ExpectEveryFieldReaches(opt::Options{}, {.keys = {{"algorithm", "optimiser"}}}), Fields{});
}

TEST(OptionsSchema, OptimisationSetup) {
  EXPECT_EQ(ExpectEveryFieldReaches(periscope::OptimisationSetup{}, {.keys = {{"algorithm", "optimiser"}}}),
            Fields{"label"});  // the progress line's label: neither a key nor a result
}

TEST(OptionsSchema, Protocol) {
  EXPECT_EQ(ExpectEveryFieldReaches(periscope::Protocol{}), Fields{});
}

TEST(OptionsSchema, Case) {
  // The sea state and heading follow from the case's name; the scales are calibrated.
  EXPECT_EQ(ExpectEveryFieldReaches(periscope::CaseByName("ss3_head"), {.keys = {{"name", "case"}}}),
            (Fields{"sea_state", "heading_deg", "scales.first_order", "scales.suction"}));
}

TEST(OptionsSchema, SeaStructure) {  // waves.structure (docs/sea_study.md)
  EXPECT_EQ(ExpectEveryFieldReaches(periscope::SeaStructure{}), Fields{});
}

TEST(OptionsSchema, JointOptions) {  // calibration.joint
  EXPECT_EQ(ExpectEveryFieldReaches(periscope::JointOptions{}), Fields{});
}

TEST(OptionsSchema, ScoreOptions) {  // calibration.score
  // approach_from is optional without a default (read by the parser when stated).
  EXPECT_EQ(ExpectEveryFieldReaches(scenario::SeaSpec::ScoreOptions{}, {.skip = {"approach_from"}}),
            Fields{"approach_from"});
}

TEST(OptionsSchema, RealisationOptions) {
  EXPECT_EQ(ExpectEveryFieldReaches(waves::RealisationOptions{}), Fields{});
}

TEST(OptionsSchema, CalibrationOptions) {
  // The start point is placed by the scenario's parser (the box's centre for Figures 35-36).
  EXPECT_EQ(ExpectEveryFieldReaches(periscope::CalibrationOptions{}),
            (Fields{"start.first_order", "start.suction"}));
}

TEST(OptionsSchema, CalibrationTarget) {
  EXPECT_EQ(ExpectEveryFieldReaches(periscope::CalibrationTarget{53.46, 1.48},
                                    {.keys = {{"rms_about_mean_ft", "rms_error_ft"}}}),
            Fields{});
}

TEST(OptionsSchema, SpreadOptions) {
  EXPECT_EQ(ExpectEveryFieldReaches(periscope::SpreadOptions{}), Fields{});
}

TEST(OptionsSchema, ReplicateOptions) {
  const periscope::ReplicateOptions r{4, {periscope::SeaPerEvaluation::kFixed, periscope::SeaPerEvaluation::kRedraw}, 2};
  // The thread count is the optimisation's, and not in the key (results do not depend on it).
  EXPECT_EQ(ExpectEveryFieldReaches(r, {.keys = {{"replicates", "count"}}}), Fields{"threads"});
}

TEST(OptionsSchema, ApproachSpec) {
  EXPECT_EQ(ExpectEveryFieldReaches(periscope::ApproachSpec{}), Fields{});
}

TEST(OptionsSchema, CrossCheckTolerance) {
  EXPECT_EQ(ExpectEveryFieldReaches(sim::CrossCheckTolerance{}), Fields{});
}

TEST(OptionsSchema, ApproachPrinted) {
  EXPECT_EQ(ExpectEveryFieldReaches(compare::ApproachPrinted{10.0, 2.0, 50.75, 0.25}), Fields{});
}

// Not scenario sections (a sea state is chosen by number, a wave field's options follow from
// the case), but their keys and YAML forms come from the same field lists.
TEST(OptionsSchema, SeaStateAndWaveFieldOptions) {
  EXPECT_EQ(ExpectEveryFieldReaches(waves::SeaStateByNumber(3)), Fields{});
  EXPECT_EQ(ExpectEveryFieldReaches(waves::WaveFieldOptions{}), Fields{});
}

// Every scenario field of `value` (as schema::Read spells it in this section) is in `resolved`
// with the value the parsed struct holds.
template <class S>
void ExpectResolvedHolds(const nlohmann::json& resolved, const S& value, schema::ReadOptions how = {}) {
  how.required.clear();
  const nlohmann::json fields = test_support::NodeJson(test_support::ScenarioYaml(value, how));
  ASSERT_FALSE(fields.empty());
  for (const auto& [key, v] : fields.items()) {
    SCOPED_TRACE(key);
    ASSERT_TRUE(resolved.contains(key)) << resolved.dump();
    if (v.is_object()) {
      for (const auto& [k2, v2] : v.items()) EXPECT_EQ(resolved[key][k2], v2) << k2;
    } else {
      EXPECT_EQ(resolved[key], v);
    }
  }
}

std::string Scenarios() { return std::string(SMC_SOURCE_ROOT) + "/scenarios/"; }

TEST(OptionsSchema, TheResolvedScenarioHoldsEveryFieldTheRunUses) {
  const scenario::Scenario t15 = scenario::LoadScenario(Scenarios() + "table15.yaml");
  const auto& o = t15.Spec<scenario::OptimisationScenario>();
  const nlohmann::json& r = t15.resolved();
  ExpectResolvedHolds(r["optimisation"], o.setup, {.keys = {{"algorithm", "optimiser"}}, .skip = {"objective"}});
  EXPECT_EQ(r["optimisation"]["objective"], "rms_about_mean");
  ExpectResolvedHolds(r["optimisation"]["search_protocol"], o.setup.search);
  ExpectResolvedHolds(r["calibration"]["protocol"], o.sea.calibration_protocol);
  ExpectResolvedHolds(r["calibration"], o.sea.calibration_options);
  ExpectResolvedHolds(r["waves"], o.sea.cases.front(),
                      {.keys = {{"seed", "seed_base"}}, .skip = {"name"}});  // case 0 has seed seed_base
  ExpectResolvedHolds(r["realisation_spread"], o.spread);
  ExpectResolvedHolds(r["replicates"], o.replicates, {.keys = {{"replicates", "count"}}});

  const scenario::Scenario f35 = scenario::LoadScenario(Scenarios() + "figure35.yaml");
  const auto& a = f35.Spec<scenario::ApproachScenario>();
  const nlohmann::json& ra = f35.resolved();
  ExpectResolvedHolds(ra["approach"], a.approach);
  ExpectResolvedHolds(ra["chapter_claims"], a.claims);
  // Figure 35 takes its sea from a table (sea_from): its resolved form names that table and the
  // case, and the table's resolved form holds the case, the calibration and its target.
  ASSERT_FALSE(a.sea_from.empty());
  EXPECT_EQ(ra["sea_from"], "table15.yaml");
  EXPECT_EQ(ra["case"], a.sea_case.name);
  const scenario::Scenario sea = scenario::LoadScenario(a.sea_from);
  const nlohmann::json& rs = sea.resolved();
  const auto& cases = sea.Spec<scenario::OptimisationScenario>().sea.cases;
  ASSERT_FALSE(cases.empty());
  ASSERT_EQ(cases.front().name, a.sea_case.name);  // case 0: its seed is seed_base
  ExpectResolvedHolds(rs["waves"], a.sea_case, {.keys = {{"seed", "seed_base"}}, .skip = {"name"}});
  ExpectResolvedHolds(rs["calibration"]["protocol"], a.calibration.protocol);
  ExpectResolvedHolds(rs["calibration"], a.calibration.options);
  ExpectResolvedHolds(rs["calibration"]["designs"][a.sea_case.name], a.calibration.target,
                      {.keys = {{"rms_about_mean_ft", "rms_error_ft"}}});

  const scenario::Scenario f28 = scenario::LoadScenario(Scenarios() + "figure28.yaml");
  const auto& s = f28.Spec<scenario::SimulationSpec>();
  ExpectResolvedHolds(f28.resolved()["simulation"], s.integrator, {.keys = {{"t_end_s", "duration_s"}}});
  ExpectResolvedHolds(f28.resolved()["crosscheck"], s.crosscheck);
}

}  // namespace
}  // namespace smc
