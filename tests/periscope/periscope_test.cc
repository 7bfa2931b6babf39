#include <gtest/gtest.h>

#include <cmath>

#include "models/model_loader.h"
#include "pipeline/common/parallel_map.h"
#include "pipeline/periscope/evaluate.h"
#include "tests/periscope/printed_designs.h"
#include "tests/support/periscope_fixtures.h"

namespace smc::periscope {
namespace {

using test_support::Model6kt;

const SeaCase& Ss3Head32() {  // ss3_head, built once and shared (immutable)
  static const SeaCase s = [] {
    waves::RealisationOptions ro;
    ro.components = 32;
    return MakeSeaCase(Model6kt(), ChapterCases(ro, 1)[0]);
  }();
  return s;
}

Protocol Settle100To250s() {
  Protocol p;
  p.settle_s = 100.0;
  p.t_end_s = 250.0;
  return p;
}

TEST(Trim, HeavyTrimSinksRelativeToNeutral) {
  SeaCase calm{Ss3Head32().spec, nullptr};
  Protocol p = Settle100To250s();
  p.start = StartCondition::kRest;
  Design neutral = PrintedInitialDesign(Scheme::kSmcBasic);
  neutral.trim = {0.0, 0.0};
  Design heavy = neutral;
  heavy.trim = {20.0, 0.0};
  const Evaluation en = Evaluate(Model6kt(), calm, neutral, p);
  const Evaluation eh = Evaluate(Model6kt(), calm, heavy, p);
  ASSERT_TRUE(en.ok() && eh.ok()) << en.message << eh.message;
  EXPECT_NEAR(en.metrics.mean_depth_ft, 55.0, 1e-6);
  EXPECT_GT(eh.metrics.mean_depth_ft, en.metrics.mean_depth_ft + 0.1);
  // Ballast moved aft: bow-up moment, positive M_d.
  const TrimWaveDisturbance aft(Model6kt(), nullptr, {0.0, 5.0}, {});
  const double x[5] = {0, 0, 0, 55, 0};
  EXPECT_GT(aft.Accelerations(0.0, x)(1), 0.0);
  const TrimWaveDisturbance down(Model6kt(), nullptr, {20.0, 0.0}, {});
  EXPECT_GT(down.Accelerations(0.0, x)(0), 0.0);
}

TEST(Trim, SuctionPullsTheBoatUp) {
  SeaCase only_suction = Ss3Head32();
  only_suction.spec.scales = {0.0, 0.0};
  const Evaluation e0 = Evaluate(Model6kt(), only_suction, PrintedInitialDesign(Scheme::kSmcBasic),
                                 Settle100To250s());
  only_suction.spec.scales = {0.0, 30.0};
  const Evaluation e1 = Evaluate(Model6kt(), only_suction, PrintedInitialDesign(Scheme::kSmcBasic),
                                 Settle100To250s());
  ASSERT_TRUE(e0.ok() && e1.ok());
  EXPECT_LT(e1.metrics.mean_depth_ft, e0.metrics.mean_depth_ft - 0.1);
}

TEST(Disturbance, MatchesWaveFieldPlusTrimByHand) {
  const WaveScales sc{2.5, 7.0};
  const TrimLoads trim{20.0, 1.5};
  const TrimWaveDisturbance src(Model6kt(), Ss3Head32().field, trim, sc);
  for (double t : {0.0, 13.7, 250.0}) {
    const double z = 57.0, th = 0.05;
    const waves::WaveLoads l = Ss3Head32().field->Loads(t, z, th);
    const double force = 20000.0 + sc.first_order * l.force_down_lb - sc.suction * l.suction_up_lb;
    const double moment = 1500.0 * Model6kt().trim_shift_lever_ft +
                          sc.first_order * l.moment_bow_up_lb_ft +
                          sc.suction * l.suction_moment_bow_up_lb_ft;
    const Eigen::Vector2d want = Model6kt().DisturbanceFromLoads(force, moment);
    const double x[5] = {0.1, 0.0, th, z, 0.0};
    const Eigen::Vector2d got = src.Accelerations(t, x);
    EXPECT_NEAR(got(0), want(0), 1e-12 * (1 + std::abs(want(0))));
    EXPECT_NEAR(got(1), want(1), 1e-12 * (1 + std::abs(want(1))));
  }
}

TEST(Feedforward, GainZeroesTheLinearSteadyDepthError) {
  const Eigen::Vector2d d(0.03, -0.0007);
  const BuiltScheme basic = BuildScheme(Model6kt(), Ss3Head32(),
                                        PrintedInitialDesign(Scheme::kSmcBasic), Settle100To250s());
  const BuiltScheme ff = BuildScheme(
      Model6kt(), Ss3Head32(), PrintedInitialDesign(Scheme::kSmcFeedforward), Settle100To250s());
  ASSERT_TRUE(basic.ok() && ff.ok());
  const auto eb = LinearSteadyError(basic, d);
  const auto ef = LinearSteadyError(ff, d);
  ASSERT_TRUE(eb && ef);
  EXPECT_GT(std::abs((*eb)(kZ)), 0.1);
  EXPECT_NEAR((*ef)(kZ), 0.0, 1e-9);
  // w, theta unchanged: the offset only moves z.
  EXPECT_NEAR((*ef)(kW), (*eb)(kW), 1e-9);
  EXPECT_NEAR((*ef)(kTheta), (*eb)(kTheta), 1e-12);
}

TEST(Feedforward, FullStateCancelsAConstantDisturbance) {
  BuiltScheme b =
      BuildScheme(Model6kt(), Ss3Head32(), PrintedInitialDesign(Scheme::kFullStateFeedforward),
                  Settle100To250s());
  ASSERT_TRUE(b.ok()) << b.message;
  const Eigen::Vector2d d(0.01, -0.0003);  // needs planes -B1^-1 d inside +-0.4 rad
  const auto e = LinearSteadyError(b, d);
  ASSERT_TRUE(e);
  EXPECT_LT(e->norm(), 1e-12);
  b.problem.disturbance = std::make_shared<sim::ConstantDisturbance>(d(0), d(1));
  b.problem.initial_plant = {0.0, 0.0, 0.0, 50.0, 0.0};
  sim::IntegratorOptions o;
  o.t_end_s = 400.0;
  const sim::SimulationResult r = sim::Simulate(b.problem, o);
  ASSERT_TRUE(r.ok()) << r.message;
  EXPECT_NEAR(r.final_state[kZ], 55.0, 1e-3);
  EXPECT_NEAR(r.final_state[kTheta], 0.0, 1e-5);
}

TEST(Determinism, RepeatAndParallelAreBitIdentical) {
  std::vector<Design> designs;
  for (Scheme s : {Scheme::kSmcBasic, Scheme::kSmcFeedforward, Scheme::kSmcIntegral,
                   Scheme::kFullState, Scheme::kFullStateFeedforward, Scheme::kFullStateIntegral})
    designs.push_back(PrintedInitialDesign(s));
  auto run = [](const Design& d) {
    return Evaluate(Model6kt(), Ss3Head32(), d, Settle100To250s()).metrics;
  };
  const auto serial = ParallelMap(designs, 1, run);
  const auto parallel = ParallelMap(designs, 2, run);
  for (std::size_t i = 0; i < designs.size(); ++i) {
    EXPECT_EQ(serial[i].mean_depth_ft, parallel[i].mean_depth_ft);
    EXPECT_EQ(serial[i].rms_about_mean_ft, parallel[i].rms_about_mean_ft);
    EXPECT_EQ(serial[i].max_abs_about_command_ft, parallel[i].max_abs_about_command_ft);
  }
  EXPECT_EQ(run(designs[0]).rms_about_command_ft, serial[0].rms_about_command_ft);
}

TEST(Evaluate, FailingDesignsAreStatusesNotThrows) {
  Design unstable = PrintedInitialDesign(Scheme::kSmcBasic);
  unstable.S_lower << 0.0985, -1.7281, -0.0170, 0.0985;  // sliding dynamics unstable
  Evaluation e;
  EXPECT_NO_THROW(e = Evaluate(Model6kt(), Ss3Head32(), unstable, Settle100To250s()));
  EXPECT_GT(e.max_real_eigenvalue, 0.0);
  EXPECT_FALSE(e.ok());
  EXPECT_TRUE(std::isnan(e.metrics.rms_about_mean_ft));

  Design bad_size = PrintedInitialDesign(Scheme::kSmcIntegral);
  bad_size.S_lower.resize(2, 2);
  EXPECT_NO_THROW(e = Evaluate(Model6kt(), Ss3Head32(), bad_size, Settle100To250s()));
  EXPECT_EQ(e.status, EvalStatus::kInvalidInput);
  EXPECT_NE(e.message.find("3 x 2"), std::string::npos);

  Design ff = PrintedInitialDesign(Scheme::kSmcFeedforward);
  ff.w_co_rad_s = -1.0;
  EXPECT_NO_THROW(e = Evaluate(Model6kt(), Ss3Head32(), ff, Settle100To250s()));
  EXPECT_EQ(e.status, EvalStatus::kInvalidInput);

  SeaCase rough = Ss3Head32();
  rough.spec.scales = {40.0, 0.0};
  EXPECT_NO_THROW(
      e = Evaluate(Model6kt(), rough, PrintedInitialDesign(Scheme::kSmcBasic), Settle100To250s()));
  EXPECT_FALSE(e.ok());
}

TEST(Evaluate, PlaneSaturationFractionSeparatesLinearFromBangBang) {
  // The printed initial law's gains (K from S) are stiff: in a gentle sea (scale 0.003) the
  // planes never reach their limit; in the calibrated order of the sea (scale 3) they sit at
  // it most of the window.
  SeaCase gentle = Ss3Head32(), rough = Ss3Head32();
  gentle.spec.scales = {0.003, 0.0};
  rough.spec.scales = {3.0, 0.0};
  const Design d = PrintedInitialDesign(Scheme::kSmcBasic);
  const Evaluation g = Evaluate(Model6kt(), gentle, d, Settle100To250s());
  const Evaluation r = Evaluate(Model6kt(), rough, d, Settle100To250s());
  ASSERT_TRUE(g.ok()) << g.message;
  ASSERT_TRUE(r.ok()) << r.message;
  EXPECT_EQ(g.plane_saturation_fraction, 0.0);
  EXPECT_LT(g.max_abs_plane_rad, Model6kt().delta_max_rad);
  EXPECT_GT(r.plane_saturation_fraction, 0.5);
  EXPECT_EQ(r.max_abs_plane_rad,
            Model6kt().delta_max_rad);  // bang-bang: the planes reach their limit
  SeaCase broken = Ss3Head32();
  broken.spec.scales = {400.0, 0.0};
  EXPECT_TRUE(
      std::isnan(Evaluate(Model6kt(), broken, d, Settle100To250s()).plane_saturation_fraction));
}

TEST(Design, VectorRoundTrip) {
  for (Scheme s : {Scheme::kSmcIntegral, Scheme::kFullStateFeedforward}) {
    const Design d = PrintedInitialDesign(s);
    const std::vector<double> v = ToVector(d);
    EXPECT_EQ(v.size(), VariableNames(s).size());
    EXPECT_EQ(ToVector(FromVector(d, v)), v);
  }
  EXPECT_THROW(FromVector(PrintedInitialDesign(Scheme::kSmcBasic), {1.0}), std::invalid_argument);
}

}  // namespace
}  // namespace smc::periscope
