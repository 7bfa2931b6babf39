// The simulator's options of the sea study (issue 20, docs/sea_study.md): the held control (H4),
// the plane rate limit (H5), the water-relative measurement (H1) and the feedforward's own input
// (H3). Each is off by default, and each has a limit in which it is the default loop.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "models/model_loader.h"
#include "pipeline/simulate/simulate.h"

namespace smc::sim {
namespace sea_study_options {  // named: the test sources are one unity translation unit

SuboffModel Model() { return LoadModel(std::string(SMC_SOURCE_ROOT) + "/models/suboff_6kt.yaml"); }

// The stern-plane law of Eq. 186-187 under a moment that keeps it inside its boundary layer.
Problem Stern(double M_d) {
  Problem p;
  p.model = Model();
  p.law.planes = {kStern};
  p.law.S.resize(4, 1);
  p.law.S << 1.0, -67.5592, -15.4082, 0.0830;
  p.law.K.resize(1, 4);
  p.law.K << -0.2803, 84.8578, 7.06, 0.0;
  p.law.Ks.resize(1, 1);
  p.law.Ks(0, 0) = -1.0 / p.law.S.col(0).dot(p.model.B.col(kStern));
  p.law.eta = Eigen::VectorXd::Constant(1, 2.0 * 0.0661);
  p.law.phi = Eigen::VectorXd::Ones(1);
  p.law.delta_max_rad = 0.4;
  p.disturbance = std::make_shared<ConstantDisturbance>(0.0, M_d);
  p.depth_commands = {{0.0, 0.0}, {10.0, 5.0}};  // a step: the planes move, then settle
  return p;
}

IntegratorOptions Options(double t_end) {
  IntegratorOptions o;
  o.t_end_s = t_end;
  o.sample_dt_s = 0.5;
  o.rtol = 1e-9;
  o.atol = 1e-11;
  o.max_step_s = 0.5;
  return o;
}

TEST(SeaStudyOptions, ShortHoldConvergesToTheContinuousLaw) {
  const Problem cont = Stern(0.0005);
  const SimulationResult rc = Simulate(cont, Options(120.0));
  ASSERT_TRUE(rc.ok()) << rc.message;
  double previous = INFINITY;
  for (double h : {0.2, 0.05, 0.0125}) {
    Problem held = cont;
    held.control_hold_s = h;
    const SimulationResult r = Simulate(held, Options(120.0));
    ASSERT_TRUE(r.ok()) << r.message;
    ASSERT_EQ(r.samples.size(), rc.samples.size());
    double err = 0.0;
    for (std::size_t i = 0; i < r.samples.size(); ++i)
      err = std::max(err, std::abs(r.samples.z_ft[i] - rc.samples.z_ft[i]));
    EXPECT_LT(err, previous) << "h = " << h;  // the hold error shrinks with h (first order)
    previous = err;
  }
  EXPECT_LT(previous, 0.01);
}

TEST(SeaStudyOptions, HeldCommandIsConstantBetweenHoldTimes) {
  Problem p = Stern(0.0005);
  p.control_hold_s = 1.0;  // samples every 0.5 s: two per hold
  const SimulationResult r = Simulate(p, Options(40.0));
  ASSERT_TRUE(r.ok()) << r.message;
  int changed_mid_hold = 0, changed_at_hold = 0;
  for (std::size_t i = 1; i < r.samples.size(); ++i) {
    const bool changed = r.samples.delta_stern_rad[i] != r.samples.delta_stern_rad[i - 1];
    const double t = r.samples.t_s[i];
    const bool hold_time = std::abs(t - std::round(t)) < 1e-9;
    (hold_time ? changed_at_hold : changed_mid_hold) += changed;
  }
  EXPECT_EQ(changed_mid_hold, 0);
  EXPECT_GT(changed_at_hold, 10);
}

TEST(SeaStudyOptions, RateLimitBoundsThePlaneRate) {
  Problem p = Stern(0.0005);
  p.plane_rate_limit_rad_s = 2.0 * 3.14159265358979 / 180.0;  // 2 deg/s
  const SimulationResult r = Simulate(p, Options(120.0));
  ASSERT_TRUE(r.ok()) << r.message;
  double max_rate = 0.0;
  for (std::size_t i = 1; i < r.samples.size(); ++i)
    max_rate = std::max(max_rate, std::abs(r.samples.delta_stern_rad[i] - r.samples.delta_stern_rad[i - 1]) /
                                      (r.samples.t_s[i] - r.samples.t_s[i - 1]));
  EXPECT_LE(max_rate, p.plane_rate_limit_rad_s * (1 + 1e-6));
  EXPECT_GT(max_rate, 0.9 * p.plane_rate_limit_rad_s);  // the step makes it reach the limit
}

TEST(SeaStudyOptions, FastUnlimitedServoIsTheDefaultLoop) {
  Problem p = Stern(0.0005);
  p.plane_rate_limit_rad_s = 1e3;
  p.plane_servo_time_constant_s = 1e-3;
  const SimulationResult r = Simulate(p, Options(60.0));
  const SimulationResult d = Simulate(Stern(0.0005), Options(60.0));
  ASSERT_TRUE(r.ok() && d.ok());
  for (std::size_t i = 0; i < r.samples.size(); ++i) EXPECT_NEAR(r.samples.z_ft[i], d.samples.z_ft[i], 2e-3);
}

class ConstantWater final : public WaterMotionSource {
 public:
  explicit ConstantWater(double w) : w_(w) {}
  Eigen::Vector2d WaterVelocity(double, const double*) const override { return {w_, 0.0}; }

 private:
  double w_;
};

TEST(SeaStudyOptions, WaterRelativeMeasurementShiftsTheMeasuredHeave) {
  // A constant downward water velocity w0 measured relative to the water: the law regulates
  // w - w0 instead of w, as if the error state carried -w0; with zero it is the default loop.
  Problem zero = Stern(0.0005);
  zero.water_motion = std::make_shared<ConstantWater>(0.0);
  const SimulationResult r0 = Simulate(zero, Options(60.0));
  const SimulationResult d = Simulate(Stern(0.0005), Options(60.0));
  ASSERT_TRUE(r0.ok() && d.ok());
  EXPECT_EQ(r0.samples.z_ft, d.samples.z_ft);
  Problem moving = Stern(0.0005);
  moving.water_motion = std::make_shared<ConstantWater>(0.002);
  const SimulationResult r1 = Simulate(moving, Options(60.0));
  ASSERT_TRUE(r1.ok());
  EXPECT_GT(std::abs(r1.final_state[kZ] - d.final_state[kZ]), 1e-3);
}

TEST(SeaStudyOptions, FeedforwardSeesItsOwnInput) {
  Problem p = Stern(0.0005);
  p.feedforward.kind = FeedforwardKind::kFilteredDisturbanceGain;
  p.feedforward.gain = Eigen::MatrixXd::Constant(1, 2, 10.0);
  p.feedforward.cutoff_rad_s = 0.5;
  Problem same = p;
  same.feedforward.input = std::make_shared<ConstantDisturbance>(0.0, 0.0005);  // equals d
  Problem none = p;
  none.feedforward.input = std::make_shared<ConstantDisturbance>(0.0, 0.0);
  const SimulationResult a = Simulate(p, Options(60.0));
  const SimulationResult b = Simulate(same, Options(60.0));
  const SimulationResult c = Simulate(none, Options(60.0));
  ASSERT_TRUE(a.ok() && b.ok() && c.ok());
  EXPECT_EQ(a.samples.z_ft, b.samples.z_ft);
  EXPECT_EQ(c.samples.M_d_filtered_rad_s2.back(), 0.0);
  EXPECT_NE(a.samples.z_ft.back(), c.samples.z_ft.back());
}

TEST(SeaStudyOptions, InvalidOptionsAreRejected) {
  Problem p = Stern(0.0);
  p.control_hold_s = -1.0;
  EXPECT_THROW(Simulate(p, Options(10.0)), std::invalid_argument);
  p = Stern(0.0);
  p.plane_rate_limit_rad_s = NAN;
  EXPECT_THROW(Simulate(p, Options(10.0)), std::invalid_argument);
  p = Stern(0.0);
  p.plane_servo_time_constant_s = 0.0;
  EXPECT_THROW(Simulate(p, Options(10.0)), std::invalid_argument);
}

}  // namespace sea_study_options
}  // namespace smc::sim
