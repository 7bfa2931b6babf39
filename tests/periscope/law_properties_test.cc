// Issue 20, item 4: property tests of the two-plane laws against the chapter's own linear
// analysis, without waves. Under a constant force and moment, in the linear unsaturated regime
// (both surfaces inside their boundary layers, both planes inside their limits), the nonlinear
// closed loop (Eq. 204-208) must settle
//   - with the basic law (Eq. 209-219) at the depth offset of Eq. 223,
//     z_ss - z_cmd = G_F F_d + G_M M_d, [G_F, G_M] the z row of -A_cl^-1 [I2; 0];
//   - with the disturbance feedforward inside the surfaces (Eq. 222-227) at the command;
//   - with the depth integral (Eq. 230-232) at the command.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "pipeline/periscope/evaluate.h"
#include "pipeline/simulate/disturbance.h"
#include "tests/periscope/printed_designs.h"
#include "tests/support/periscope_fixtures.h"

namespace smc::periscope {
namespace law_properties {  // named: the test sources are one unity translation unit

using test_support::Model6kt;

constexpr double kCommandFt = 55.0;

SeaCase Calm() {  // no waves: the disturbance is set per test
  waves::RealisationOptions ro;
  ro.components = 16;
  return SeaCase{ChapterCases(ro, 1)[0], nullptr};
}

Protocol RestAtCommand() {
  Protocol p;
  p.z_cmd_ft = kCommandFt;
  p.start = StartCondition::kRest;
  p.settle_s = 100.0;
  p.t_end_s = 1500.0;  // slowest closed-loop pole of the integral law: about -0.03 1/s
  p.rtol = 1e-9;
  p.atol = 1e-11;
  p.max_steps = 200000;
  return p;
}

struct Settled {
  BuiltScheme built;
  sim::SimulationResult run;
  double z_offset_ft = NAN;          // z(t_end) - z_cmd
  double linear_offset_ft = NAN;     // Eq. 223 for the basic law's gains
  double max_abs_sigma_over_phi = 0.0;  // at the end: < 1 inside the boundary layers
  double max_abs_plane_rad = 0.0;       // at the end: < delta_max unsaturated
};

// The design of `scheme` (trim 0) under the constant disturbance `source`, from rest at z_cmd.
Settled Settle(Scheme scheme, std::shared_ptr<const sim::DisturbanceSource> source,
               const Eigen::Vector2d& d, bool filter_starts_at_disturbance = true) {
  Design design = PrintedInitialDesign(scheme);
  design.trim = {0.0, 0.0};
  Settled s;
  s.built = BuildScheme(Model6kt(), Calm(), design, RestAtCommand());
  EXPECT_TRUE(s.built.ok()) << s.built.message;
  if (!s.built.ok()) return s;
  s.built.problem.disturbance = source;
  s.built.problem.feedforward.filter_starts_at_disturbance = filter_starts_at_disturbance;
  s.run = sim::Simulate(s.built.problem, ProtocolIntegrator(RestAtCommand()));
  EXPECT_TRUE(s.run.ok()) << s.run.message;
  const sim::Samples& out = s.run.samples;
  const std::size_t last = out.size() - 1;
  s.z_offset_ft = out.z_ft[last] - kCommandFt;
  for (int j = 0; j < 2; ++j)
    s.max_abs_sigma_over_phi = std::max(s.max_abs_sigma_over_phi,
                                        std::abs(out.sigma[j][last]) / design.phi(j));
  s.max_abs_plane_rad = std::max(std::abs(out.delta_bow_rad[last]), std::abs(out.delta_stern_rad[last]));
  const BuiltScheme basic =
      BuildScheme(Model6kt(), Calm(), PrintedInitialDesign(Scheme::kSmcBasic), RestAtCommand());
  if (const auto e = LinearSteadyError(basic, d)) s.linear_offset_ft = (*e)(kZ);
  return s;
}

// Disturbances of both signs and both kinds (force, moment, both), small enough that the
// steady state is linear and unsaturated (checked in each test).
const std::vector<Eigen::Vector2d>& Disturbances() {
  static const std::vector<Eigen::Vector2d> d = {
      {0.004, 0.0}, {0.0, -0.0004}, {-0.003, 0.0003}, {0.005, -0.00005}};
  return d;
}

void ExpectUnsaturated(const Settled& s) {
  EXPECT_LT(s.max_abs_sigma_over_phi, 1.0) << "a surface left its boundary layer";
  EXPECT_LT(s.max_abs_plane_rad, Model6kt().delta_max_rad) << "a plane at its limit";
}

TEST(LawProperties, BasicLawSettlesAtTheOffsetOfEq223) {
  for (const Eigen::Vector2d& d : Disturbances()) {
    const Settled s = Settle(Scheme::kSmcBasic, std::make_shared<sim::ConstantDisturbance>(d(0), d(1)), d);
    ExpectUnsaturated(s);
    ASSERT_TRUE(std::isfinite(s.linear_offset_ft));
    EXPECT_GT(std::abs(s.linear_offset_ft), 0.05) << "d = " << d.transpose();
    // The nonlinear loop differs from the linear one by O(theta^2) (sin, cos, z' = w cos - u sin).
    EXPECT_NEAR(s.z_offset_ft, s.linear_offset_ft, 0.01 * std::abs(s.linear_offset_ft))
        << "d = " << d.transpose();
  }
}

TEST(LawProperties, FeedforwardLawSettlesAtTheCommand) {
  for (const Eigen::Vector2d& d : Disturbances()) {
    for (bool warm_filter : {true, false}) {
      const Settled s = Settle(Scheme::kSmcFeedforward,
                               std::make_shared<sim::ConstantDisturbance>(d(0), d(1)), d, warm_filter);
      ExpectUnsaturated(s);
      // It removes the offset the basic law has under the same disturbance, to O(theta^2).
      EXPECT_LT(std::abs(s.z_offset_ft), 0.01 * std::abs(s.linear_offset_ft))
          << "d = " << d.transpose() << ", filter started " << (warm_filter ? "at d" : "at 0")
          << ": offset " << s.z_offset_ft << " ft, basic " << s.linear_offset_ft << " ft";
    }
  }
}

TEST(LawProperties, IntegralLawSettlesAtTheCommand) {
  for (const Eigen::Vector2d& d : Disturbances()) {
    const Settled s = Settle(Scheme::kSmcIntegral, std::make_shared<sim::ConstantDisturbance>(d(0), d(1)), d);
    ExpectUnsaturated(s);
    EXPECT_NEAR(s.z_offset_ft, 0.0, 1e-5) << "d = " << d.transpose();
  }
}

// The same through the trim model (H klb heavy, F klb moved aft; no waves): the force and
// moment of the periscope-depth runs, not accelerations typed in.
TEST(LawProperties, TrimLoadsGiveTheSameSteadyDepths) {
  const TrimLoads trim{4.0, 0.5};
  auto source = std::make_shared<TrimWaveDisturbance>(Model6kt(), nullptr, trim, WaveScales{});
  const double x[5] = {0.0, 0.0, 0.0, kCommandFt, 0.0};
  const Eigen::Vector2d d = source->Accelerations(0.0, x);
  const Settled basic = Settle(Scheme::kSmcBasic, source, d);
  const Settled ff = Settle(Scheme::kSmcFeedforward, source, d);
  const Settled integral = Settle(Scheme::kSmcIntegral, source, d);
  for (const Settled* s : {&basic, &ff, &integral}) ExpectUnsaturated(*s);
  EXPECT_GT(basic.linear_offset_ft, 0.05);  // heavy: deeper than the command
  EXPECT_NEAR(basic.z_offset_ft, basic.linear_offset_ft, 0.01 * basic.linear_offset_ft);
  EXPECT_LT(std::abs(ff.z_offset_ft), 0.01 * basic.linear_offset_ft);
  EXPECT_NEAR(integral.z_offset_ft, 0.0, 1e-5);
}

// In waves gentle enough that the planes stay off their limits (first-order scale 0.01 of the
// rebuilt sea, suction and 20 klb of trim as in the tables), the feedforward brings the mean depth
// to the command and the basic law sits at its offset: the feedforward's mean shift in the
// calibrated seas (issue 20) is the saturated, bang-bang motion there, not a sign of the law.
TEST(LawProperties, InGentleWavesTheFeedforwardRemovesTheMeanOffset) {
  waves::RealisationOptions ro;
  ro.components = 16;
  SeaCase sea = MakeSeaCase(Model6kt(), ChapterCases(ro, 1)[0]);
  sea.spec.scales = {0.01, 1.0};
  Protocol p;
  p.z_cmd_ft = kCommandFt;
  const Evaluation basic = Evaluate(Model6kt(), sea, PrintedInitialDesign(Scheme::kSmcBasic), p);
  const Evaluation ff = Evaluate(Model6kt(), sea, PrintedInitialDesign(Scheme::kSmcFeedforward), p);
  const Evaluation integral = Evaluate(Model6kt(), sea, PrintedInitialDesign(Scheme::kSmcIntegral), p);
  ASSERT_TRUE(basic.ok() && ff.ok() && integral.ok()) << basic.message << ff.message << integral.message;
  for (const Evaluation* e : {&basic, &ff, &integral}) EXPECT_LT(e->plane_saturation_fraction, 0.01);
  const double offset = basic.metrics.mean_depth_ft - kCommandFt;
  EXPECT_GT(offset, 0.3);  // 20 klb heavy less the suction: deeper than the command
  EXPECT_LT(std::abs(ff.metrics.mean_depth_ft - kCommandFt), 0.05 * offset);
  EXPECT_LT(std::abs(integral.metrics.mean_depth_ft - kCommandFt), 0.05 * offset);
}

}  // namespace law_properties
}  // namespace smc::periscope
