// The `periscope:` section of an ensemble scenario (docs/robustness.md): what it accepts
// and the errors it gives (file, key, what was expected).
#include <gtest/gtest.h>

#include <string>

#include "pipeline/common/input_error.h"
#include "pipeline/scenario/ensemble_spec.h"
#include "pipeline/scenario/scenario.h"
#include "pipeline/scenario/study_spec.h"
#include "tests/ensemble/reduced_ensemble.h"

namespace smc::ensemble {
namespace {

using test_support::TempDir;
using test_support::WriteFile;

std::string PeriscopeYaml(const std::string& spread, const std::string& claim_quantity,
                          const std::string& design, bool approach = false) {
  const std::string root = SMC_SOURCE_ROOT;
  std::string y = "name: p\nkind: ensemble\ndescription: d\nmodel: " + root + "/models/suboff_6kt.yaml\n"
                  "ensemble:\n  members: 2\n  full_size_members: 2\n  seed: 1\n"
                  "  periscope:\n    summary_from: " + root + "/scenarios/table18.yaml\n    case: ss3_head\n";
  if (approach)
    y += "    approach: {start_depth_ft: 140, target_depth_ft: 50, step_time_s: 20, t_end_s: 700,\n"
         "               mean_from_s: 400, heavy_klb: 25, shift_aft_klb: 0, sample_dt_s: 0.25,\n"
         "               rtol: 1.0e-6, max_step_s: 0.5}\n";
  y += "  metrics: {window_from_s: 100, within_band_ft: 1.0, within_required_fraction: 0.95,\n"
       "            settle_window_s: 100, settle_band_ft: 0.05, divergence_ft: 1000}\n"
       "  cases:\n    - {label: a, spread: {distribution: normal, " + spread + "}}\n"
       "  claims:\n    - {text: t, quantity: " + claim_quantity + ", at_least: 0.9, designs: [d]}\n"
       "  designs:\n    - {label: d, mimo: " + design + "}\n";
  return y;
}

scenario::EnsembleSpec Parse(const std::string& name, const std::string& yaml) {
  return scenario::LoadScenario(WriteFile(TempDir(name) / "s.yaml", yaml)).Spec<scenario::EnsembleSpec>();
}

// The error of a scenario written to a neutral folder (the path must not spell the key).
std::string ErrorOf(const std::string& name, const std::string& yaml) {
  static int n = 0;
  (void)name;
  try {
    Parse("periscope_spec_" + std::to_string(++n), yaml);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(PeriscopeSpec, ParsesTheCaseDesignsAndProtocol) {
  const scenario::EnsembleSpec s =
      Parse("ok", PeriscopeYaml("blanket: 0.1", "within", "{table: 16, design: printed_optimised}"));
  ASSERT_TRUE(s.periscope.enabled);
  ASSERT_TRUE(s.plan.periscope);
  EXPECT_EQ(s.plan.periscope->sea.name, "ss3_head");
  EXPECT_TRUE(s.plan.periscope->sea_per_member);
  EXPECT_FALSE(s.plan.periscope->approach);
  ASSERT_EQ(s.periscope.designs.size(), 1u);
  EXPECT_EQ(s.periscope.designs[0].table, 16);
  EXPECT_EQ(s.periscope.designs[0].scheme, periscope::Scheme::kSmcFeedforward);
  EXPECT_EQ(s.plan.designs[0].variant, Variant::kMimo);
  // Table 15's reporting protocol by default.
  EXPECT_EQ(s.plan.integrator.t_end_s, s.periscope.summary.sources[0].setup.reporting.t_end_s);
}

TEST(PeriscopeSpec, RefusesATrimSpreadAnUnknownTableAndNoOvershootWithoutAnApproach) {
  const std::string ok = "{table: 15, design: initial}";
  EXPECT_NE(ErrorOf("trim", PeriscopeYaml("blanket: 0.1, trim: 0.1", "within", ok)).find("trim"),
            std::string::npos);
  EXPECT_NE(ErrorOf("table", PeriscopeYaml("blanket: 0.1", "within", "{table: 14, design: initial}"))
                .find("table"),
            std::string::npos);
  EXPECT_NE(ErrorOf("fs", PeriscopeYaml("blanket: 0.1", "within",
                                        "{table: 18, scheme: full_state, design: printed_optimised}"))
                .find("design"),
            std::string::npos);
  EXPECT_NE(ErrorOf("no_overshoot", PeriscopeYaml("blanket: 0.1", "no_overshoot", ok)).find("approach"),
            std::string::npos);
  EXPECT_NE(ErrorOf("settled", PeriscopeYaml("blanket: 0.1", "settled", ok, true)).find("no_overshoot"),
            std::string::npos);
  EXPECT_EQ(ErrorOf("approach", PeriscopeYaml("blanket: 0.1", "no_overshoot", ok, true)), "");
}

// The declared speed choices of the members (docs/robustness.md): libm and full redraws by
// default (the committed reports), the others only as named, phases only with a sea per member.
TEST(PeriscopeSpec, WaveLoadsAndSeaRedrawAreDeclaredChoices) {
  const std::string ok = "{table: 15, design: initial}";
  const auto with = [&](const std::string& keys) {
    std::string y = PeriscopeYaml("blanket: 0.1", "within", ok);
    const std::string at = "    case: ss3_head\n";
    return y.replace(y.find(at), at.size(), at + keys);
  };
  const scenario::EnsembleSpec plain = Parse("plain", PeriscopeYaml("blanket: 0.1", "within", ok));
  EXPECT_FALSE(plain.periscope.setup.vectorised_loads);
  EXPECT_FALSE(plain.periscope.setup.phases_only);
  const scenario::EnsembleSpec fast =
      Parse("fast", with("    wave_loads: vectorised\n    sea_redraw: phases\n"));
  EXPECT_TRUE(fast.plan.periscope->vectorised_loads);
  EXPECT_TRUE(fast.plan.periscope->phases_only);
  EXPECT_NE(ErrorOf("loads", with("    wave_loads: fast\n")).find("wave_loads"), std::string::npos);
  EXPECT_NE(ErrorOf("redraw", with("    sea_per_member: false\n    sea_redraw: phases\n")).find("sea_redraw"),
            std::string::npos);
}

// Which design a reference names is the scenario's (scenario/study_spec.h) and costs nothing: a
// printed design is taken as it is, an optimum is a request in the case's calibrated sea, and
// the sea is that of the Table 15 initial design of the case. Computing them is the stage's.
TEST(PeriscopeSpec, TheDesignsAreRequestsNamedByTheScenario) {
  const auto load = [](const std::string& name, const std::string& design) {
    return scenario::LoadScenario(
        WriteFile(TempDir("periscope_designs_" + name) / "s.yaml", PeriscopeYaml("blanket: 0.1", "within", design)));
  };
  const auto case_index = [](const scenario::SeaSpec& sea) {
    for (std::size_t j = 0; j < sea.cases.size(); ++j)
      if (sea.cases[j].name == "ss3_head") return j;
    return sea.cases.size();
  };
  const scenario::Scenario printed = load("printed", "{table: 16, design: printed_optimised}");
  const scenario::PeriscopeEnsembleSpec& p = printed.Spec<scenario::EnsembleSpec>().periscope;
  const scenario::OptimisationScenario& t16 = p.summary.sources[1];
  const std::size_t j16 = case_index(t16.sea);
  ASSERT_LT(j16, t16.printed_optimised.size());
  const std::vector<scenario::EnsembleDesign> d = scenario::PeriscopeEnsembleDesigns(printed, p);
  ASSERT_EQ(d.size(), 1u);
  EXPECT_FALSE(d[0].request.optimised);
  EXPECT_EQ(periscope::DesignKey(d[0].request.design), periscope::DesignKey(t16.printed_optimised[j16]));
  EXPECT_EQ(d[0].source, "Table 16, printed optimised");

  const scenario::EnsembleSea sea = scenario::PeriscopeEnsembleSea(printed, p);
  const scenario::OptimisationScenario& t15 = p.summary.sources[0];
  EXPECT_EQ(sea.sea.name, "ss3_head");
  EXPECT_EQ(periscope::DesignKey(sea.calibration.design), periscope::DesignKey(t15.initial[case_index(t15.sea)]));

  const scenario::Scenario optimum =
      load("optimum", "{table: 18, scheme: full_state_integral, design: optimised}");
  const scenario::PeriscopeEnsembleSpec& q = optimum.Spec<scenario::EnsembleSpec>().periscope;
  const std::vector<scenario::EnsembleDesign> o = scenario::PeriscopeEnsembleDesigns(optimum, q);
  ASSERT_EQ(o.size(), 1u);
  EXPECT_TRUE(o[0].request.optimised);
  EXPECT_EQ(o[0].request.design.scheme, periscope::Scheme::kFullStateIntegral);
  EXPECT_EQ(o[0].request.sea.name, "ss3_head");
  EXPECT_EQ(o[0].source, "Table 18 full_state_integral, the pipeline's optimum");
  EXPECT_EQ(o[0].request.setup.label, optimum.name + " ss3_head full_state_integral");
}

}  // namespace
}  // namespace smc::ensemble
