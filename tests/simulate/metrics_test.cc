// Window statistics, settling and drift on signals whose answers are known.
#include "pipeline/simulate/metrics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace smc::sim {
namespace {

// z = z0 + a sin(2 pi t / T) on a grid with an integer number of periods.
Samples Sine(double z0, double a, double z_cmd) {
  Samples s;
  const int n = 1000;  // 10 periods of 100 samples
  for (int k = 0; k <= n; ++k) {
    const double t = 0.1 * k;
    s.t_s.push_back(t);
    s.z_ft.push_back(z0 + a * std::sin(2.0 * std::numbers::pi * t / 10.0));
    s.z_cmd_ft.push_back(z_cmd);
  }
  return s;
}

TEST(SimulateMetrics, DepthStatisticsOfASine) {
  const Samples s = Sine(50.75, 2.0, 50.0);
  const DepthMetrics m = ComputeDepthMetrics(s, 0.0, 99.95);  // 10 whole periods
  EXPECT_EQ(m.samples, 1000u);
  EXPECT_NEAR(m.mean_depth_ft, 50.75, 1e-12);
  EXPECT_NEAR(m.rms_about_mean_ft, 2.0 / std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(m.rms_about_command_ft, std::sqrt(0.75 * 0.75 + 2.0), 1e-12);
  EXPECT_NEAR(m.max_abs_about_mean_ft, 2.0, 1e-12);
  EXPECT_NEAR(m.max_abs_about_command_ft, 2.75, 1e-12);
  const DepthMetrics empty = ComputeDepthMetrics(s, 200.0, 300.0);
  EXPECT_EQ(empty.samples, 0u);
  EXPECT_TRUE(std::isnan(empty.mean_depth_ft));
}

TEST(SimulateMetrics, SettlingFindsTheFinalRunWithinTolerance) {
  Samples s;
  // w decays as exp(-t) to 0 (absolute tolerance 1e-4); theta to -0.137 (relative 1e-3).
  for (int k = 0; k <= 200; ++k) {
    const double t = 0.1 * k;
    s.t_s.push_back(t);
    s.w_ft_s.push_back(std::exp(-t));
    s.theta_rad.push_back(-0.137 + 0.137 * std::exp(-t));
  }
  SteadyTarget target;
  target.w_ft_s = 0.0;
  target.theta_rad = -0.137;
  const SettleResult r = FindSettling(s, target);
  ASSERT_TRUE(r.settled);
  // w: exp(-t) <= 1e-4 from t = 9.21; theta: 0.137 exp(-t) <= 1.37e-4 from t = 6.91.
  EXPECT_NEAR(r.settled_from_s, 9.3, 1e-9);
  EXPECT_EQ(r.worst_quantity, "w_ft_s");
  // At the last sample (t = 20) w is furthest inside its tolerance: |w| / 1e-4.
  EXPECT_DOUBLE_EQ(r.worst_ratio, std::exp(-s.t_s.back()) / 1e-4);
  target.theta_rad = -0.2;
  const SettleResult off = FindSettling(s, target);
  EXPECT_FALSE(off.settled);
  EXPECT_TRUE(std::isnan(off.settled_from_s));
  EXPECT_EQ(off.worst_quantity, "theta_rad");
  EXPECT_GT(off.worst_ratio, 1.0);
}

TEST(SimulateMetrics, DriftOfALateRamp) {
  Samples s;
  for (int k = 0; k <= 1000; ++k) {
    const double t = 1.0 * k;
    s.t_s.push_back(t);
    s.z_ft.push_back(k < 500 ? 0.0 : -0.41 * t + 3.0);
  }
  const DriftEstimate d = EstimateDepthDrift(s, 0.2);
  EXPECT_NEAR(d.dz_dt_ft_s, -0.41, 1e-12);
  EXPECT_NEAR(d.residual_rms_ft, 0.0, 1e-9);
  EXPECT_EQ(d.samples, 201u);
  EXPECT_DOUBLE_EQ(d.t_from_s, 800.0);
}

}  // namespace
}  // namespace smc::sim
