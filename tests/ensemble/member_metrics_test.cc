#include "pipeline/ensemble/member_metrics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace smc::ensemble {
namespace {

constexpr double kPi = std::numbers::pi;

// A run sampled at dt on [0, T] with z(t), theta(t), delta(t) given.
template <typename Z, typename D>
sim::SimulationResult Synthetic(double T, double dt, Z z, D delta, double z_cmd_after = 0,
                                double t_step = 1e300, double z_cmd_before = 0) {
  sim::SimulationResult r;
  sim::Samples& s = r.samples;
  for (double t = 0; t <= T + 1e-9; t += dt) {
    s.t_s.push_back(t);
    s.z_ft.push_back(z(t));
    s.z_cmd_ft.push_back(t >= t_step ? z_cmd_after : z_cmd_before);
    s.theta_rad.push_back(0.01 * std::sin(t));
    s.delta_stern_rad.push_back(delta(t));
    s.delta_bow_rad.push_back(0.0);
  }
  return r;
}

sim::Problem SternProblem() {
  sim::Problem p;
  p.law.planes = {kStern};
  p.law.delta_max_rad = 0.4;
  return p;
}

TEST(MemberMetrics, SinusoidAboutTheCommand) {
  // z = 50 + a sin(2 pi t / P) over whole periods: rms about command = rms about mean =
  // a / sqrt(2), mean error 0, max |e| = a; |e| <= 1 ft for the fraction
  // (2/pi) asin(1/a) of the time (a = 2: 1/3 exactly, since asin(1/2) = pi/6).
  const double a = 2.0, P = 100.0;
  const auto run = Synthetic(
      1000, 0.01, [&](double t) { return 50 + a * std::sin(2 * kPi * t / P); },
      [](double t) { return 0.1 * std::sin(0.5 * t); }, 50, -1);
  const MemberMetrics m = ComputeMemberMetrics(run, SternProblem(), MetricOptions{});
  EXPECT_FALSE(m.diverged);
  EXPECT_NEAR(m.rms_about_command_ft, a / std::sqrt(2.0), 1e-3);
  EXPECT_NEAR(m.rms_about_mean_ft, a / std::sqrt(2.0), 1e-3);
  EXPECT_NEAR(m.mean_error_ft, 0.0, 1e-3);
  EXPECT_NEAR(m.max_abs_error_ft, a, 1e-6);
  EXPECT_NEAR(m.within_fraction, 1.0 / 3.0, 1e-3);
  // delta = 0.1 sin(0.5 t): rate 0.05 cos(0.5 t), RMS 0.05 / sqrt(2).
  EXPECT_NEAR(m.rms_plane_rate_rad_s, 0.05 / std::sqrt(2.0), 1e-4);
  EXPECT_EQ(m.saturation_fraction, 0.0);
  EXPECT_FALSE(m.settled);  // still oscillating by 2 ft
  EXPECT_TRUE(std::isnan(m.overshoot_ft));
}

TEST(MemberMetrics, SaturationFractionAndBroach) {
  // delta at the limit whenever sin(t) > 0: half of the time.
  const auto run = Synthetic(
      200 * kPi, 0.01, [](double t) { return 5 - 10 * std::exp(-t); },
      [](double t) { return std::sin(t) > 0 ? 0.4 : 0.1; });
  MetricOptions o;
  o.broach_depth_ft = 0.0;
  const MemberMetrics m = ComputeMemberMetrics(run, SternProblem(), o);
  EXPECT_NEAR(m.saturation_fraction, 0.5, 1e-3);
  EXPECT_TRUE(m.broached);  // z(0) = -5 ft < 0
  EXPECT_DOUBLE_EQ(m.min_depth_ft, -5.0);
  EXPECT_TRUE(m.settled);
  EXPECT_NEAR(m.steady_error_ft, 5.0, 1e-9);
}

TEST(MemberMetrics, StepResponseReachAndOvershoot) {
  // Step 140 -> 50 ft at t = 10 s; z = 50 + 90 e^{-s} (cos s - 0.5 sin s)-like shape:
  // here a piecewise path: linear descent to 48 ft by t = 100, back to 50 by t = 200.
  sim::Problem p = SternProblem();
  p.depth_commands = {{0, 140}, {10, 50}};
  auto z = [](double t) {
    if (t < 10) return 140.0;
    if (t < 100) return 140.0 - 92.0 * (t - 10) / 90.0;
    if (t < 200) return 48.0 + 2.0 * (t - 100) / 100.0;
    return 50.0;
  };
  const auto run = Synthetic(600, 0.5, z, [](double) { return 0.0; }, 50, 10, 140);
  const MemberMetrics m = ComputeMemberMetrics(run, p, MetricOptions{});
  EXPECT_NEAR(m.overshoot_ft, 2.0, 1e-9);
  // |z - 50| <= 1 first when 140 - 92 (t - 10)/90 <= 51: t - 10 = 89 * 90 / 92 = 87.07, grid 87.5.
  EXPECT_NEAR(m.time_to_reach_s, 87.5, 1e-9);
  EXPECT_TRUE(m.settled);
  EXPECT_NEAR(m.steady_error_ft, 0.0, 1e-12);
}

TEST(MemberMetrics, DivergenceIsCountedNotAveraged) {
  auto run = Synthetic(100, 1, [](double t) { return t * t * t; }, [](double) { return 0.0; });
  const MemberMetrics m = ComputeMemberMetrics(run, SternProblem(), MetricOptions{});
  EXPECT_TRUE(m.diverged);
  EXPECT_EQ(m.status, MemberStatus::kDiverged);
  EXPECT_EQ(m.StatusText(), "diverged");
  EXPECT_FALSE(m.ok());
  EXPECT_TRUE(std::isnan(m.rms_about_command_ft));
  run.status = sim::RunStatus::kPitchPast90Deg;
  const MemberMetrics s = ComputeMemberMetrics(run, SternProblem(), MetricOptions{});
  EXPECT_TRUE(s.diverged);
  EXPECT_EQ(s.status, MemberStatus::kRunFailed);
  EXPECT_EQ(s.message, std::string(sim::ToString(sim::RunStatus::kPitchPast90Deg)));
  EXPECT_EQ(s.StatusText(), s.message);  // the member line spells the run's own status
}

// A diverged member never shallower than the broach depth still counts as broached when a
// broach depth is set (it left the model's range), and as not broached when none is set.
TEST(MemberMetrics, DivergedCountsAsBroachedOnlyWhenBroachIsScored) {
  auto run = Synthetic(100, 1, [](double t) { return t * t * t; }, [](double) { return 0.0; });
  EXPECT_FALSE(ComputeMemberMetrics(run, SternProblem(), MetricOptions{}).broached);
  MetricOptions o;
  o.broach_depth_ft = -100.0;  // the run only goes deeper: never shallower than this
  const MemberMetrics deep = ComputeMemberMetrics(run, SternProblem(), o);
  EXPECT_TRUE(deep.diverged);
  EXPECT_TRUE(deep.broached);
  run.status = sim::RunStatus::kPitchPast90Deg;
  EXPECT_TRUE(ComputeMemberMetrics(run, SternProblem(), o).broached);
  EXPECT_FALSE(ComputeMemberMetrics(run, SternProblem(), MetricOptions{}).broached);
}

}  // namespace
}  // namespace smc::ensemble
