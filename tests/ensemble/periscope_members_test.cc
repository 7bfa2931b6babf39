// Periscope-depth ensemble members (docs/robustness.md): two-plane designs of Tables
// 15-18 on member plants in per-member seas (pipeline/ensemble/periscope_members.h).
#include "pipeline/ensemble/periscope_members.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "models/model_loader.h"
#include "pipeline/common/units.h"
#include "pipeline/ensemble/ensemble.h"
#include "pipeline/ensemble/member_json.h"
#include "pipeline/periscope/replicates.h"
#include "tests/support/model_fixture.h"

namespace smc::ensemble {
namespace {

using test_support::Model6kt;

// A short station-keeping protocol in a light sea of few components (test speed).
PeriscopeSetup ShortSetup(bool sea_per_member) {
  PeriscopeSetup s;
  s.sea = periscope::CaseByName("ss3_head");
  s.sea.realisation.components = 8;
  s.sea.realisation.seed = 5;
  s.sea.scales = {2.0, 0.5};
  s.sea_per_member = sea_per_member;
  s.protocol.settle_s = 40.0;
  s.protocol.t_end_s = 120.0;
  s.protocol.rtol = 1e-5;
  return s;
}

// The printed Table 15 initial design of ss3_head (a test input).
periscope::Design Table15Initial() {
  periscope::Design d = periscope::EmptyDesign(periscope::Scheme::kSmcBasic);
  d.S_lower.resize(2, 2);
  d.S_lower << -0.0985, 1.7281, 0.0170, -0.0985;
  d.eta = {0.05, 0.05};
  d.trim = {20.0, 0.0};
  return d;
}

periscope::Design FullState() {
  periscope::Design d = periscope::EmptyDesign(periscope::Scheme::kFullState);
  d.log10_Q = {2, 2, 2, 0};
  d.trim = {20.0, 0.0};
  return d;
}

EnsemblePlan Plan(bool sea_per_member, double spread, std::uint64_t members = 3) {
  EnsemblePlan p;
  p.nominal = Model6kt();
  p.seed = 77;
  p.members = members;
  auto setup = std::make_shared<PeriscopeSetup>(ShortSetup(sea_per_member));
  p.periscope = setup;
  p.integrator = PeriscopeIntegrator(*setup);
  p.metrics.window_from_s = setup->protocol.settle_s;
  PlantCase c;
  c.label = "case";
  c.spread = SpreadSpec::Blanket(SpreadDistribution::kNormal, spread);
  p.cases = {c};
  DesignSpec smc{"smc", Variant::kMimo, {}, -1.0, Table15Initial(), "test"};
  DesignSpec fs{"fs", Variant::kMimo, {}, -1.0, FullState(), "test"};
  p.designs = {smc, fs};
  return p;
}

TEST(PeriscopeMembers, NominalPlantInTheCaseSeaIsTheTableEvaluation) {
  // Zero spread and the case's own realisation: each member's run is periscope::Evaluate of the
  // design in that sea (what Tables 15-18 report), to rounding of the two RMS formulas.
  const PreparedEnsemble e = PrepareEnsemble(Plan(false, 0.0, 1));
  ASSERT_TRUE(e.ok()) << e.Failures();
  const MemberResult m = RunMember(e, 0);
  const SuboffModel model = Model6kt();
  const periscope::SeaCase sea = periscope::MakeSeaCase(model, e.plan.periscope->sea);
  for (std::size_t d = 0; d < 2; ++d) {
    const periscope::Evaluation ev =
        periscope::Evaluate(model, sea, e.plan.designs[d].mimo, e.plan.periscope->protocol);
    ASSERT_TRUE(ev.ok()) << ev.message;
    const MemberMetrics& r = m.records[0][d].metrics;
    ASSERT_FALSE(r.diverged) << r.StatusText();
    EXPECT_TRUE(r.ok()) << r.StatusText();
    EXPECT_NEAR(r.rms_about_mean_ft, ev.metrics.rms_about_mean_ft, 1e-9 * ev.metrics.rms_about_mean_ft);
    EXPECT_NEAR(r.rms_about_command_ft, ev.metrics.rms_about_command_ft,
                1e-9 * ev.metrics.rms_about_command_ft);
    EXPECT_NEAR(r.saturation_fraction, ev.plane_saturation_fraction, 1e-12);
    EXPECT_EQ(m.records[0][d].rhs_evaluations, ev.rhs_evaluations);
  }
}

TEST(PeriscopeMembers, EachMemberHasItsOwnSeaKeyedOnSeedAndMember) {
  EXPECT_EQ(MemberSeaSeed(77, 4), MemberSeaSeed(77, 4));
  EXPECT_NE(MemberSeaSeed(77, 4), MemberSeaSeed(77, 5));
  EXPECT_NE(MemberSeaSeed(77, 4), MemberSeaSeed(78, 4));
  const PreparedEnsemble e = PrepareEnsemble(Plan(true, 0.0, 2));
  ASSERT_TRUE(e.ok()) << e.Failures();
  const MemberResult a = RunMember(e, 0), b = RunMember(e, 1);
  EXPECT_EQ(a.sea_seed, MemberSeaSeed(77, 0));
  // Same (nominal) plant, different seas: different runs.
  EXPECT_NE(a.records[0][0].metrics.rms_about_mean_ft, b.records[0][0].metrics.rms_about_mean_ft);
}

TEST(PeriscopeMembers, SameNumbersOnAnyThreadCountAndThroughJson) {
  const PreparedEnsemble e = PrepareEnsemble(Plan(true, 0.2, 3));
  ASSERT_TRUE(e.ok()) << e.Failures();
  const auto one = RunMembers(e, 0, 3, 1), two = RunMembers(e, 0, 3, 2);
  ASSERT_EQ(one.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(ToJson(one[i]).dump(), ToJson(two[i]).dump());
    EXPECT_EQ(ToJson(one[i]).dump(), ToJson(RunMember(e, i)).dump());  // member alone
    EXPECT_EQ(ToJson(MemberFromJson(ToJson(one[i]))).dump(), ToJson(one[i]).dump());
    EXPECT_EQ(MemberFromJson(ToJson(one[i])).sea_seed, MemberSeaSeed(77, i));
  }
}

// The declared speed choices (docs/robustness.md): with phases_only a member's sea has the case's
// frequencies and amplitudes and the phases of its own realisation, its table shared with the
// case's field; the numbers are the same on any thread count and member by member; vectorised
// loads give another sample of the same runs (never the libm numbers bit for bit).
TEST(PeriscopeMembers, PhasesOnlyMembersKeepTheCaseFrequenciesAndShareItsTable) {
  EnsemblePlan plan = Plan(true, 0.2, 3);
  PeriscopeSetup setup = ShortSetup(true);
  setup.phases_only = true;
  setup.vectorised_loads = true;
  plan.periscope = std::make_shared<PeriscopeSetup>(setup);
  const PreparedEnsemble e = PrepareEnsemble(plan);
  ASSERT_TRUE(e.ok()) << e.Failures();
  ASSERT_TRUE(e.phase_base);
  const periscope::SeaCase sea = MemberSea(plan.nominal, setup, 77, 2, e.phase_base);
  periscope::Case own = setup.sea;
  own.realisation.seed = MemberSeaSeed(77, 2);
  EXPECT_EQ(sea.spec.realisation.seed, own.realisation.seed);
  const auto drawn = waves::RealiseSea(waves::SeaStateByNumber(own.sea_state), own.realisation,
                                       plan.nominal.hull.gravity_ft_s2);
  const auto& base = e.phase_base->components();
  ASSERT_EQ(sea.field->components().size(), base.size());
  for (std::size_t i = 0; i < base.size(); ++i) {
    EXPECT_EQ(sea.field->components()[i].omega_rad_s, base[i].omega_rad_s);
    EXPECT_EQ(sea.field->components()[i].amplitude_ft, base[i].amplitude_ft);
    EXPECT_EQ(sea.field->components()[i].phase_rad, drawn[i].phase_rad);
    EXPECT_NE(drawn[i].omega_rad_s, base[i].omega_rad_s);  // a full redraw would move them
  }
  EXPECT_TRUE(sea.field->options().vectorised_loads);
  const auto one = RunMembers(e, 0, 3, 1), two = RunMembers(e, 0, 3, 2);
  const PreparedEnsemble libm = PrepareEnsemble(Plan(true, 0.2, 3));
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(ToJson(one[i]).dump(), ToJson(two[i]).dump());
    EXPECT_EQ(ToJson(one[i]).dump(), ToJson(RunMember(PrepareEnsemble(plan), i)).dump());
    EXPECT_NE(one[i].records[0][0].metrics.rms_about_mean_ft,
              RunMember(libm, i).records[0][0].metrics.rms_about_mean_ft);
  }
}

TEST(PeriscopeMembers, DesignedOnTheNominalModelRunOnTheMembersPlant) {
  const PreparedEnsemble e = PrepareEnsemble(Plan(true, 0.2, 2));
  ASSERT_TRUE(e.ok()) << e.Failures();
  const MemberPlant plant = DrawMemberPlant(e.plan.nominal, 0, 0, e.plan.cases[0].spread, 77, 1);
  const sim::Problem p = MemberProblem(e.plan, e.designs[0][0], plant);
  // The law is the nominal design's (K from S and the nominal A, B) ...
  EXPECT_EQ((p.law.K - e.designs[0][0].law.K).norm(), 0.0);
  // ... the plant the member's.
  EXPECT_EQ((p.model.A - plant.model.A).norm(), 0.0);
  EXPECT_GT((p.model.A - e.plan.nominal.A).norm(), 0.0);
  // And the spread changes the run of a member in the same sea.
  const MemberResult spread = RunMember(e, 1);
  const MemberResult nominal = RunMember(PrepareEnsemble(Plan(true, 0.0, 2)), 1);
  EXPECT_EQ(spread.sea_seed, nominal.sea_seed);
  EXPECT_NE(spread.records[0][0].metrics.rms_about_mean_ft, nominal.records[0][0].metrics.rms_about_mean_ft);
}

TEST(PeriscopeMembers, ApproachMembersScoreTheChaptersOvershootAndTrim) {
  EnsemblePlan p = Plan(false, 0.0, 1);
  PeriscopeSetup s = ShortSetup(false);
  s.approach = true;
  s.approach_spec.t_end_s = 500.0;
  s.approach_spec.mean_from_s = 300.0;
  p.periscope = std::make_shared<PeriscopeSetup>(s);
  p.integrator = PeriscopeIntegrator(s);
  p.metrics.window_from_s = 300.0;
  const PreparedEnsemble e = PrepareEnsemble(p);
  ASSERT_TRUE(e.ok()) << e.Failures();
  const MemberResult m = RunMember(e, 0);
  const SuboffModel model = Model6kt();
  const periscope::ApproachResult a = periscope::RunApproach(
      model, periscope::MakeSeaCase(model, s.sea), p.designs[0].mimo, s.approach_spec);
  ASSERT_TRUE(a.ok) << a.message;
  const MemberMetrics& r = m.records[0][0].metrics;
  EXPECT_EQ(r.overshoot_ft, a.overshoot_ft);
  EXPECT_EQ(r.settled, a.no_overshoot);
  EXPECT_NEAR(r.max_abs_pitch_rad * units::kRadToDeg, a.max_theta_deg, 1e-12);
  EXPECT_EQ(r.time_to_reach_s, a.time_to_band_s);
}

TEST(PeriscopeMembers, SternDesignsAreRefusedInAPeriscopeEnsemble) {
  EnsemblePlan p = Plan(true, 0.0, 1);
  p.designs[1].variant = Variant::kBasic;
  EXPECT_FALSE(PrepareEnsemble(p).ok());
}

// docs/periscope_depth.md: a redraw search's best-seen design out of sample, paired with the initial.
TEST(BestSeenOutOfSample, PairsTheTwoSpreadsAndStatesTheSurvivingGain) {
  periscope::DesignSpread initial, best;
  for (double x : {2.0, 1.0, 4.0, 1.0}) initial.members.push_back({0.0, x, 0.0});
  for (double y : {1.5, 1.5, 2.0, double(NAN)}) best.members.push_back({0.0, y, 0.0});
  periscope::ReplicateSearch search;
  search.ok = true;
  search.ratio = 0.5;  // in the search: half the first draw
  search.replicate = 0;
  const periscope::OutOfSample o = periscope::BestSeenOutOfSample(search, initial, best);
  ASSERT_TRUE(o.ok);
  ASSERT_EQ(o.ratios.size(), 4u);
  EXPECT_DOUBLE_EQ(o.ratios[0], 0.75);
  EXPECT_DOUBLE_EQ(o.ratios[1], 1.5);
  EXPECT_DOUBLE_EQ(o.ratios[2], 0.5);
  EXPECT_TRUE(std::isnan(o.ratios[3]));  // a failed run is not paired
  EXPECT_EQ(o.paired, 3);
  EXPECT_EQ(o.lower, 2);
  EXPECT_NEAR(o.ratio.mean, 2.75 / 3.0, 1e-15);
  EXPECT_NEAR(o.surviving_gain, (1.0 - 2.75 / 3.0) / 0.5, 1e-15);
  // The best-seen design is rebuilt from the search's variables on the initial design's scheme.
  search.best_seen_x = {0.1, 1.2, 0.02, -0.1, 0.05, 0.04, 19.0, 0.5};
  periscope::Design d0 = periscope::EmptyDesign(periscope::Scheme::kSmcBasic);
  const auto d = periscope::BestSeenDesign(search, d0);
  ASSERT_TRUE(d.has_value());
  EXPECT_EQ(periscope::ToVector(*d), search.best_seen_x);
  search.ok = false;
  EXPECT_FALSE(periscope::BestSeenDesign(search, d0).has_value());
}

}  // namespace
}  // namespace smc::ensemble
