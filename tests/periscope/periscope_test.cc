#include <gtest/gtest.h>

#include <cmath>

#include "models/model_loader.h"
#include "pipeline/common/parallel_map.h"
#include "pipeline/periscope/evaluate.h"
#include "tests/periscope/printed_designs.h"

namespace smc::periscope {
namespace {

const SuboffModel& Model() {
  static const SuboffModel m = LoadModel(std::string(SMC_SOURCE_ROOT) + "/models/suboff_6kt.yaml");
  return m;
}

const SeaCase& Sea() {  // ss3_head, built once and shared (immutable)
  static const SeaCase s = [] {
    waves::RealisationOptions ro;
    ro.components = 32;
    return MakeSeaCase(Model(), ChapterCases(ro, 1)[0]);
  }();
  return s;
}

Protocol Short() {
  Protocol p;
  p.settle_s = 100.0;
  p.t_end_s = 250.0;
  return p;
}

TEST(Trim, HeavyTrimSinksRelativeToNeutral) {
  SeaCase calm{Sea().spec, nullptr};
  Protocol p = Short();
  p.start = StartCondition::kRest;
  Design neutral = PrintedInitialDesign(Scheme::kSmcBasic);
  neutral.trim = {0.0, 0.0};
  Design heavy = neutral;
  heavy.trim = {20.0, 0.0};
  const Evaluation en = Evaluate(Model(), calm, neutral, p);
  const Evaluation eh = Evaluate(Model(), calm, heavy, p);
  ASSERT_TRUE(en.ok() && eh.ok()) << en.message << eh.message;
  EXPECT_NEAR(en.metrics.mean_depth_ft, 55.0, 1e-6);
  EXPECT_GT(eh.metrics.mean_depth_ft, en.metrics.mean_depth_ft + 0.1);
  // Ballast moved aft: bow-up moment, positive M_d.
  const TrimWaveDisturbance aft(Model(), nullptr, {0.0, 5.0}, {});
  const double x[5] = {0, 0, 0, 55, 0};
  EXPECT_GT(aft.Accelerations(0.0, x)(1), 0.0);
  const TrimWaveDisturbance down(Model(), nullptr, {20.0, 0.0}, {});
  EXPECT_GT(down.Accelerations(0.0, x)(0), 0.0);
}

TEST(Trim, SuctionPullsTheBoatUp) {
  SeaCase only_suction = Sea();
  only_suction.spec.scales = {0.0, 0.0};
  const Evaluation e0 = Evaluate(Model(), only_suction, PrintedInitialDesign(Scheme::kSmcBasic), Short());
  only_suction.spec.scales = {0.0, 30.0};
  const Evaluation e1 = Evaluate(Model(), only_suction, PrintedInitialDesign(Scheme::kSmcBasic), Short());
  ASSERT_TRUE(e0.ok() && e1.ok());
  EXPECT_LT(e1.metrics.mean_depth_ft, e0.metrics.mean_depth_ft - 0.1);
}

TEST(Disturbance, MatchesWaveFieldPlusTrimByHand) {
  const WaveScales sc{2.5, 7.0};
  const TrimLoads trim{20.0, 1.5};
  const TrimWaveDisturbance src(Model(), Sea().field, trim, sc);
  for (double t : {0.0, 13.7, 250.0}) {
    const double z = 57.0, th = 0.05;
    const waves::WaveLoads l = Sea().field->Loads(t, z, th);
    const double force = 20000.0 + sc.first_order * l.force_down_lb - sc.suction * l.suction_up_lb;
    const double moment = 1500.0 * Model().trim_shift_lever_ft +
                          sc.first_order * l.moment_bow_up_lb_ft +
                          sc.suction * l.suction_moment_bow_up_lb_ft;
    const Eigen::Vector2d want = Model().DisturbanceFromLoads(force, moment);
    const double x[5] = {0.1, 0.0, th, z, 0.0};
    const Eigen::Vector2d got = src.Accelerations(t, x);
    EXPECT_NEAR(got(0), want(0), 1e-12 * (1 + std::abs(want(0))));
    EXPECT_NEAR(got(1), want(1), 1e-12 * (1 + std::abs(want(1))));
  }
}

TEST(Feedforward, GainZeroesTheLinearSteadyDepthError) {
  const Eigen::Vector2d d(0.03, -0.0007);
  const BuiltScheme basic = BuildScheme(Model(), Sea(), PrintedInitialDesign(Scheme::kSmcBasic), Short());
  const BuiltScheme ff = BuildScheme(Model(), Sea(), PrintedInitialDesign(Scheme::kSmcFeedforward), Short());
  ASSERT_TRUE(basic.ok && ff.ok);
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
  BuiltScheme b = BuildScheme(Model(), Sea(), PrintedInitialDesign(Scheme::kFullStateFeedforward), Short());
  ASSERT_TRUE(b.ok) << b.message;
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
  auto run = [](const Design& d) { return Evaluate(Model(), Sea(), d, Short()).metrics; };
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
  EXPECT_NO_THROW(e = Evaluate(Model(), Sea(), unstable, Short()));
  EXPECT_GT(e.max_real_eigenvalue, 0.0);
  EXPECT_FALSE(e.ok());
  EXPECT_TRUE(std::isnan(e.metrics.rms_about_mean_ft));

  Design bad_size = PrintedInitialDesign(Scheme::kSmcIntegral);
  bad_size.S_lower.resize(2, 2);
  EXPECT_NO_THROW(e = Evaluate(Model(), Sea(), bad_size, Short()));
  EXPECT_EQ(e.status, EvalStatus::kInvalidInput);
  EXPECT_NE(e.message.find("3 x 2"), std::string::npos);

  Design ff = PrintedInitialDesign(Scheme::kSmcFeedforward);
  ff.w_co_rad_s = -1.0;
  EXPECT_NO_THROW(e = Evaluate(Model(), Sea(), ff, Short()));
  EXPECT_EQ(e.status, EvalStatus::kInvalidInput);

  SeaCase rough = Sea();
  rough.spec.scales = {40.0, 0.0};
  EXPECT_NO_THROW(e = Evaluate(Model(), rough, PrintedInitialDesign(Scheme::kSmcBasic), Short()));
  EXPECT_FALSE(e.ok());
}

TEST(Evaluate, PlaneSaturationFractionSeparatesLinearFromBangBang) {
  // The printed initial law's gains (K from S) are stiff: in a gentle sea (scale 0.003) the
  // planes never reach their limit; in the calibrated order of the sea (scale 3) they sit at
  // it most of the window.
  SeaCase gentle = Sea(), rough = Sea();
  gentle.spec.scales = {0.003, 0.0};
  rough.spec.scales = {3.0, 0.0};
  const Design d = PrintedInitialDesign(Scheme::kSmcBasic);
  const Evaluation g = Evaluate(Model(), gentle, d, Short());
  const Evaluation r = Evaluate(Model(), rough, d, Short());
  ASSERT_TRUE(g.ok()) << g.message;
  ASSERT_TRUE(r.ok()) << r.message;
  EXPECT_EQ(g.plane_saturation_fraction, 0.0);
  EXPECT_LT(g.max_abs_plane_rad, Model().delta_max_rad);
  EXPECT_GT(r.plane_saturation_fraction, 0.5);
  EXPECT_EQ(r.max_abs_plane_rad, Model().delta_max_rad);  // bang-bang: the planes reach their limit
  SeaCase broken = Sea();
  broken.spec.scales = {400.0, 0.0};
  EXPECT_TRUE(std::isnan(Evaluate(Model(), broken, d, Short()).plane_saturation_fraction));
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
