// The cross-check of a run against its steady state (crosscheck.h) on hand-made samples
// whose verdicts are known: settled, drifting and winding-up runs that match their targets
// or miss them, runs still converging, runs oscillating at the plane limit, and runs that
// cannot be checked.
#include "pipeline/simulate/crosscheck.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>

namespace smc::sim {
namespace {

using Signal = std::function<double(double)>;
Signal Constant(double v) { return [v](double) { return v; }; }

// 100 s sampled every 0.1 s (t = k / 10 exactly, so the 80-s window edge is a sample).
SimulationResult Record(Signal w, Signal theta, Signal delta, Signal z, Signal zI = nullptr) {
  SimulationResult r;
  Samples& s = r.samples;
  for (int k = 0; k <= 1000; ++k) {
    const double t = k / 10.0;
    s.t_s.push_back(t);
    s.w_ft_s.push_back(w(t));
    s.q_rad_s.push_back(0.0);
    s.theta_rad.push_back(theta(t));
    s.delta_stern_rad.push_back(delta(t));
    s.z_ft.push_back(z(t));
    if (zI) s.z_integral_ft_s.push_back(zI(t));
  }
  r.t_stopped_s = 100.0;
  return r;
}

CrossCheckTarget Settled(double z_ft) {
  CrossCheckTarget t;
  t.ok = true;
  t.kind = CrossCheckTarget::Kind::kSettled;
  t.state = {0.5, 0.0, -0.1, std::nullopt, -0.05, z_ft};
  return t;
}

CrossCheckTarget Drifting(double zdot_ft_s) {
  CrossCheckTarget t = Settled(0.0);
  t.kind = CrossCheckTarget::Kind::kDrifting;
  t.state.z_ft.reset();
  t.zdot_ft_s = zdot_ft_s;
  return t;
}

constexpr double kDeltaMaxRad = 0.4;
const CrossCheckTolerance kTol{};  // 1e-3 relative, 1e-4 absolute, last 20 % of the run

TEST(CrossCheck, SettledRunPassesFromTheTimeItEntersTheTolerance) {
  // w = 0.5 + 0.5 exp(-t) is within 0.5e-3 of 0.5 from t = ln(1000) = 6.91 s on.
  const auto r = Record([](double t) { return 0.5 + 0.5 * std::exp(-t); }, Constant(-0.1),
                     Constant(-0.05), Constant(3.0));
  const CrossCheck c = CrossCheckRun(r, Settled(3.0), kTol, kDeltaMaxRad);
  EXPECT_EQ(c.status, CrossCheckStatus::kPass);
  EXPECT_EQ(c.finding, CrossCheckFinding::kSettled);
  EXPECT_NEAR(c.settled_from_s, 7.0, 1e-9);
  EXPECT_LE(c.max_relative_deviation, kTol.relative);
  EXPECT_TRUE(c.rate_name.empty());
  EXPECT_TRUE(std::isnan(c.measured_rate));
}

TEST(CrossCheck, SettledRunOnTheWrongDepthIsNotAPass) {
  const auto r = Record(Constant(0.5), Constant(-0.1), Constant(-0.05), Constant(3.5));
  const CrossCheck c = CrossCheckRun(r, Settled(3.0), kTol, kDeltaMaxRad);
  EXPECT_NE(c.status, CrossCheckStatus::kPass);
  EXPECT_EQ(c.finding, CrossCheckFinding::kNotSettled);
  EXPECT_EQ(c.worst_quantity, "z");
  EXPECT_EQ(c.samples_at_limit, 0);
}

TEST(CrossCheck, DriftAtTheSteadyRatePassesAndAtAnotherRateFails) {
  const auto r = Record(Constant(0.5), Constant(-0.1), Constant(-0.05),
                     [](double t) { return -0.4 * t; });
  const CrossCheck agree = CrossCheckRun(r, Drifting(-0.4), kTol, kDeltaMaxRad);
  EXPECT_EQ(agree.status, CrossCheckStatus::kPass);
  EXPECT_EQ(agree.rate_name, "dz/dt");
  EXPECT_NEAR(agree.measured_rate, -0.4, 1e-12);
  EXPECT_DOUBLE_EQ(agree.expected_rate, -0.4);

  const CrossCheck off = CrossCheckRun(r, Drifting(-0.5), kTol, kDeltaMaxRad);
  EXPECT_EQ(off.status, CrossCheckStatus::kFail);
  EXPECT_EQ(off.finding, CrossCheckFinding::kSettled);
  EXPECT_EQ(off.worst_quantity, "dz/dt");
  EXPECT_NEAR(off.max_relative_deviation, 0.1 / 0.5, 1e-9);  // |-0.4 + 0.5| / 0.5
}

TEST(CrossCheck, WindupIsCheckedOnTheSlopeOfTheIntegralState) {
  const auto r = Record(Constant(0.5), Constant(-0.1), Constant(-0.05), Constant(2.0),
                     [](double t) { return 2.0 * t; });
  CrossCheckTarget t = Settled(2.0);
  t.kind = CrossCheckTarget::Kind::kWindup;
  t.zIdot_ft_s = 2.0;
  const CrossCheck agree = CrossCheckRun(r, t, kTol, kDeltaMaxRad);
  EXPECT_EQ(agree.status, CrossCheckStatus::kPass);
  EXPECT_EQ(agree.rate_name, "dzI/dt");
  EXPECT_NEAR(agree.measured_rate, 2.0, 1e-9);
  t.zIdot_ft_s = 1.0;
  const CrossCheck off = CrossCheckRun(r, t, kTol, kDeltaMaxRad);
  EXPECT_EQ(off.status, CrossCheckStatus::kFail);
  EXPECT_EQ(off.worst_quantity, "dzI/dt");
}

TEST(CrossCheck, StillConvergingIsTooShort) {
  // 0.5 exp(-t/20): 18x its tolerance at t = 80 s, 50x at t = 60 s (shrinking by > 2).
  const auto r = Record([](double t) { return 0.5 + 0.5 * std::exp(-t / 20.0); }, Constant(-0.1),
                     Constant(-0.05), Constant(3.0));
  const CrossCheck c = CrossCheckRun(r, Settled(3.0), kTol, kDeltaMaxRad);
  EXPECT_EQ(c.status, CrossCheckStatus::kTooShort);
  EXPECT_EQ(c.finding, CrossCheckFinding::kNotSettled);
  EXPECT_EQ(c.worst_quantity, "w");
  EXPECT_DOUBLE_EQ(c.window_from_s, 80.0);
  EXPECT_DOUBLE_EQ(c.window_length_s, 20.0);
  EXPECT_NEAR(c.last_window_worst_ratio, 1000.0 * std::exp(-4.0), 1e-9);
  EXPECT_NEAR(c.previous_window_worst_ratio, 1000.0 * std::exp(-3.0), 1e-9);
}

TEST(CrossCheck, OscillationAtThePlaneLimitFails) {
  auto bang = [](double t) { return std::sin(t) >= 0.0 ? kDeltaMaxRad : -kDeltaMaxRad; };
  const auto r = Record([](double t) { return 0.5 + 0.1 * std::sin(t); }, Constant(-0.1), bang,
                     Constant(3.0));
  const CrossCheck c = CrossCheckRun(r, Settled(3.0), kTol, kDeltaMaxRad);
  EXPECT_EQ(c.status, CrossCheckStatus::kFail);
  EXPECT_EQ(c.finding, CrossCheckFinding::kNotSettled);
  EXPECT_EQ(c.samples_at_limit, 201);  // every sample of t in [80, 100]
  EXPECT_GE(c.last_window_worst_ratio, 0.5 * c.previous_window_worst_ratio);
  EXPECT_TRUE(std::isnan(c.settled_from_s));
}

TEST(CrossCheck, StoppedRunsUnsolvedTargetsAndShortRecordsAreNotChecked) {
  auto r = Record(Constant(0.5), Constant(-0.1), Constant(-0.05), Constant(3.0));
  CrossCheck c = CrossCheckRun(r, Settled(3.0), kTol, kDeltaMaxRad);
  ASSERT_EQ(c.status, CrossCheckStatus::kPass);  // the same samples, checked

  CrossCheckTarget unsolved = Settled(3.0);
  unsolved.ok = false;
  c = CrossCheckRun(r, unsolved, kTol, kDeltaMaxRad);
  EXPECT_EQ(c.status, CrossCheckStatus::kNotChecked);
  EXPECT_EQ(c.finding, CrossCheckFinding::kTargetNotSolved);

  r.status = RunStatus::kPitchPast90Deg;
  c = CrossCheckRun(r, Settled(3.0), kTol, kDeltaMaxRad);
  EXPECT_EQ(c.status, CrossCheckStatus::kNotChecked);
  EXPECT_EQ(c.finding, CrossCheckFinding::kRunStopped);

  r.status = RunStatus::kOk;
  for (auto* v : {&r.samples.t_s, &r.samples.w_ft_s, &r.samples.q_rad_s, &r.samples.theta_rad,
                  &r.samples.delta_stern_rad, &r.samples.z_ft})
    v->resize(2);
  c = CrossCheckRun(r, Settled(3.0), kTol, kDeltaMaxRad);
  EXPECT_EQ(c.status, CrossCheckStatus::kNotChecked);
  EXPECT_EQ(c.finding, CrossCheckFinding::kTooFewSamples);
}

TEST(CrossCheckTarget, KindFollowsTheGainAndTheLaw) {
  const SteadyStateValues v{0.5, -0.1, -0.05, 3.0, -0.4};
  const CrossCheckTarget settled = ClassifyTarget(v, 2.0, 1.0, false, std::nullopt);
  EXPECT_EQ(settled.kind, CrossCheckTarget::Kind::kSettled);
  EXPECT_TRUE(settled.ok);
  EXPECT_EQ(settled.state.z_ft, 3.0);
  EXPECT_EQ(settled.state.q_rad_s, 0.0);
  EXPECT_EQ(ClassifyTarget(v, 2.0, 1.0, false, 0.0).state.z_ft, 0.0);  // feedforward: z = 0

  const CrossCheckTarget drifting = ClassifyTarget(v, 0.5, 1.0, false, 0.0);
  EXPECT_EQ(drifting.kind, CrossCheckTarget::Kind::kDrifting);
  EXPECT_FALSE(drifting.state.z_ft.has_value());
  EXPECT_EQ(drifting.zdot_ft_s, -0.4);
  // eta = 0 never settles, even with eta_crit = 0.
  EXPECT_EQ(ClassifyTarget(v, 0.0, 0.0, false, std::nullopt).kind,
            CrossCheckTarget::Kind::kDrifting);

  const CrossCheckTarget windup = ClassifyTarget(v, 0.5, 1.0, true, std::nullopt);
  EXPECT_EQ(windup.kind, CrossCheckTarget::Kind::kWindup);
  EXPECT_EQ(windup.state.z_ft, 3.0);  // Eq. 199
  EXPECT_EQ(windup.zIdot_ft_s, 3.0);  // zI' = z_ss - z_cmd
  EXPECT_EQ(ClassifyTarget(v, 2.0, 1.0, true, std::nullopt).kind,
            CrossCheckTarget::Kind::kSettled);
}

}  // namespace
}  // namespace smc::sim
