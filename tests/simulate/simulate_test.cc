// The closed loop: sliding-surface invariance, integral and filter states,
// feedforward, statuses, determinism, and the steady states of Table 13.
#include "pipeline/simulate/simulate.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <unsupported/Eigen/MatrixFunctions>

#include "models/model_loader.h"
#include "pipeline/common/units.h"
#include "pipeline/simulate/metrics.h"

namespace smc::sim {
namespace {

SuboffModel Suboff() { return LoadModel(std::string(SMC_SOURCE_ROOT) + "/models/suboff_6kt.yaml"); }

// Stern-plane law of Eq. 186-187 with Ks = -(S^T B)^-1 and eta = ratio * 0.0661 (Table 13).
Problem SternProblem(double eta_over_eta_crit, double M_d) {
  Problem p;
  p.model = Suboff();
  p.law.name = "simo_eq186";
  p.law.planes = {kStern};
  p.law.S.resize(4, 1);
  p.law.S << 1.0, -67.5592, -15.4082, 0.0830;
  p.law.K.resize(1, 4);
  p.law.K << -0.2803, 84.8578, 7.06, 0.0;
  p.law.Ks.resize(1, 1);
  p.law.Ks(0, 0) = -1.0 / p.law.S.col(0).dot(p.model.B.col(kStern));
  p.law.eta = Eigen::VectorXd::Constant(1, eta_over_eta_crit * 0.0661);
  p.law.phi = Eigen::VectorXd::Ones(1);
  p.law.delta_max_rad = 0.4;
  p.disturbance = std::make_shared<ConstantDisturbance>(0.0, M_d);
  return p;
}

// Integral law of Eq. 201-202 (5 states).
Problem IntegralProblem() {
  Problem p = SternProblem(2.0, 0.001);
  p.law.S.resize(5, 1);
  p.law.S << 1.0, -49.8158, -12.772, 0.1058, 0.0035;
  p.law.K.resize(1, 5);
  p.law.K << -1.6009, 161.0589, 24.8185, -0.0984, 0.0;
  p.law.Ks(0, 0) = -1.0 / p.law.S.col(0).head<4>().dot(p.model.B.col(kStern));
  p.law.eta(0) = 2.0 * 0.0484;
  return p;
}

TEST(SimulateRun, LinearPlantStartedOnItsSlidingSurfaceStaysOnIt) {
  // K = -(S^T B)^-1 S^T A makes S^T (A + B K) = 0: on sigma = 0 the switching term
  // vanishes and x' = (A + B K) x, whose restriction to the surface is the sliding
  // dynamics. Small angles make the nonlinear model its linear part to ~1e-7.
  Problem p = SternProblem(1.0, 0.0);
  p.disturbance = std::make_shared<ConstantDisturbance>(0.0, 0.0);
  const Eigen::Matrix4d A = p.model.A;
  const Eigen::Vector4d B = p.model.B.col(kStern);
  const Eigen::Vector4d S = p.law.S.col(0);
  p.law.K = -(S.transpose() * A) / S.dot(B);
  const Eigen::Matrix4d Acl = A + B * p.law.K;
  ASSERT_LT((S.transpose() * Acl).norm(), 1e-12);

  Eigen::Vector4d x0(0.01, 0.0, 0.001, 0.0);
  x0(3) = -S.head<3>().dot(x0.head<3>()) / S(3);  // sigma(0) = 0
  for (int i = 0; i < 4; ++i) p.initial_plant[i] = x0(i);

  IntegratorOptions opt;
  opt.t_end_s = 60.0;
  opt.sample_dt_s = 1.0;
  opt.rtol = 1e-10;
  opt.atol = 1e-13;
  const SimulationResult r = Simulate(p, opt);
  ASSERT_TRUE(r.ok()) << r.BriefReport();
  double worst_sigma = 0.0, worst_state = 0.0;
  for (std::size_t k = 0; k < r.samples.size(); ++k) {
    worst_sigma = std::max(worst_sigma, std::abs(r.samples.sigma[0][k]));
    const Eigen::Vector4d lin = (Acl * r.samples.t_s[k]).exp() * x0;
    const Eigen::Vector4d sim(r.samples.w_ft_s[k], r.samples.q_rad_s[k], r.samples.theta_rad[k],
                              r.samples.z_ft[k]);
    worst_state = std::max(worst_state, (sim - lin).norm());
  }
  EXPECT_LT(worst_sigma, 1e-8);
  EXPECT_LT(worst_state, 1e-6 * x0.norm());
  // The motion decays along the (stable) surface eigen-dynamics.
  const Eigen::Vector4d end(r.final_state[kW], r.final_state[kQ], r.final_state[kTheta],
                            r.final_state[kZ]);
  EXPECT_LT(end.norm(), 0.5 * x0.norm());
}

TEST(SimulateRun, IntegralStateIntegratesDepthErrorOfAStepSchedule) {
  // Zero gains and a boat at rest: z stays at 3 ft, so zI = integral of (3 - z_cmd).
  Problem p = IntegralProblem();
  p.law.K.setZero();
  p.law.eta.setZero();
  p.disturbance = std::make_shared<ConstantDisturbance>(0.0, 0.0);
  p.initial_plant[kZ] = 3.0;
  p.depth_commands = {{0.0, 1.0}, {4.0, 5.0}};
  IntegratorOptions opt;
  opt.t_end_s = 10.0;
  opt.sample_dt_s = 0.5;
  const SimulationResult r = Simulate(p, opt);
  ASSERT_TRUE(r.ok()) << r.BriefReport();
  ASSERT_EQ(r.samples.z_integral_ft_s.size(), r.samples.size());
  for (std::size_t k = 0; k < r.samples.size(); ++k) {
    const double t = r.samples.t_s[k];
    const double expected = t <= 4.0 ? 2.0 * t : 8.0 - 2.0 * (t - 4.0);
    EXPECT_NEAR(r.samples.z_integral_ft_s[k], expected, 1e-9) << "t = " << t;
    EXPECT_EQ(r.samples.z_cmd_ft[k], t < 4.0 ? 1.0 : 5.0) << "t = " << t;
  }
}

TEST(SimulateRun, IntegralStateMatchesTrapezoidOfSampledDepthError) {
  Problem p = IntegralProblem();
  p.depth_commands = {{0.0, 0.0}, {20.0, 10.0}};
  IntegratorOptions opt;
  opt.t_end_s = 200.0;
  opt.sample_dt_s = 0.02;
  const SimulationResult r = Simulate(p, opt);
  ASSERT_TRUE(r.ok()) << r.BriefReport();
  const Samples& s = r.samples;
  double trapezoid = 0.0, worst = 0.0, scale = 0.0;
  for (std::size_t k = 1; k < s.size(); ++k) {
    trapezoid += 0.5 * (s.t_s[k] - s.t_s[k - 1]) *
                 ((s.z_ft[k] - s.z_cmd_ft[k]) + (s.z_ft[k - 1] - s.z_cmd_ft[k - 1]));
    // The command jumps at t = 20: the trapezoid across it uses the wrong side's command.
    if (s.t_s[k] > 20.0 && s.t_s[k - 1] < 20.0) trapezoid = s.z_integral_ft_s[k];
    worst = std::max(worst, std::abs(trapezoid - s.z_integral_ft_s[k]));
    scale = std::max(scale, std::abs(s.z_integral_ft_s[k]));
  }
  EXPECT_GT(scale, 10.0);
  EXPECT_LT(worst, 1e-4 * scale);
}

TEST(SimulateRun, FilterFollowsConstantDisturbanceWithTimeConstantOneOverCutoff) {
  Problem p = SternProblem(2.0, 0.001);
  p.disturbance = std::make_shared<ConstantDisturbance>(0.01, 0.001);
  p.feedforward.kind = FeedforwardKind::kFilteredDisturbanceGain;
  p.feedforward.gain = Eigen::MatrixXd::Zero(1, 2);
  p.feedforward.cutoff_rad_s = 0.2;
  p.feedforward.filter_starts_at_disturbance = false;
  IntegratorOptions opt;
  opt.t_end_s = 40.0;
  opt.sample_dt_s = 0.5;
  const SimulationResult r = Simulate(p, opt);
  ASSERT_TRUE(r.ok()) << r.BriefReport();
  ASSERT_EQ(r.samples.F_d_filtered_ft_s2.size(), r.samples.size());
  for (std::size_t k = 0; k < r.samples.size(); ++k) {
    const double lag = 1.0 - std::exp(-0.2 * r.samples.t_s[k]);
    EXPECT_NEAR(r.samples.F_d_filtered_ft_s2[k], 0.01 * lag, 1e-8);
    EXPECT_NEAR(r.samples.M_d_filtered_rad_s2[k], 0.001 * lag, 1e-9);
  }
  // Started at the disturbance, the filter stays there.
  p.feedforward.filter_starts_at_disturbance = true;
  const SimulationResult steady = Simulate(p, opt);
  EXPECT_NEAR(steady.final_state[kFdFiltered], 0.01, 1e-12);
}

TEST(SimulateRun, FeedforwardOffsetsEnterTheSlidingSurface) {
  auto sigma_without_offset = [](const Problem& p, const Samples& s, std::size_t k) {
    const ControlLaw& law = p.law;
    return law.S(0, 0) * s.w_ft_s[k] + law.S(1, 0) * s.q_rad_s[k] + law.S(2, 0) * s.theta_rad[k] +
           law.S(3, 0) * (s.z_ft[k] - s.z_cmd_ft[k]);
  };
  IntegratorOptions opt;
  opt.t_end_s = 50.0;
  opt.sample_dt_s = 5.0;
  Problem constant = SternProblem(2.0, 0.001);
  constant.feedforward.kind = FeedforwardKind::kConstantOffset;
  constant.feedforward.sigma_offset = Eigen::VectorXd::Constant(1, 0.25);
  const SimulationResult rc = Simulate(constant, opt);
  Problem gain = SternProblem(2.0, 0.001);
  gain.disturbance = std::make_shared<ConstantDisturbance>(0.02, 0.001);
  gain.feedforward.kind = FeedforwardKind::kDisturbanceGain;
  gain.feedforward.gain = Eigen::MatrixXd(1, 2);
  gain.feedforward.gain << 3.0, 100.0;  // offset = 3 * 0.02 + 100 * 0.001 = 0.16
  const SimulationResult rg = Simulate(gain, opt);
  ASSERT_TRUE(rc.ok() && rg.ok());
  for (std::size_t k = 0; k < rc.samples.size(); ++k) {
    EXPECT_NEAR(rc.samples.sigma[0][k] - sigma_without_offset(constant, rc.samples, k), 0.25,
                1e-12);
    EXPECT_NEAR(rg.samples.sigma[0][k] - sigma_without_offset(gain, rg.samples, k), 0.16, 1e-12);
  }
}

TEST(SimulateRun, DepthStepWithoutDisturbanceSettlesOnTheCommand) {
  Problem p = SternProblem(2.0, 0.0);
  p.initial_plant[kZ] = 140.0;
  p.depth_commands = {{0.0, 140.0}, {10.0, 50.0}};
  IntegratorOptions opt;
  opt.t_end_s = 800.0;
  const SimulationResult r = Simulate(p, opt);
  ASSERT_TRUE(r.ok()) << r.BriefReport();
  SteadyTarget level;
  level.w_ft_s = 0.0;
  level.theta_rad = 0.0;
  level.delta_stern_rad = 0.0;
  level.z_ft = 50.0;
  const SettleResult settled = FindSettling(r.samples, level);
  EXPECT_TRUE(settled.settled) << settled.worst_quantity << " " << settled.worst_ratio;
  EXPECT_GT(settled.settled_from_s, 10.0);
  // At the step the command jumps by 90 ft: the plane saturates.
  double max_delta = 0.0;
  for (double d : r.samples.delta_stern_rad) max_delta = std::max(max_delta, std::abs(d));
  EXPECT_DOUBLE_EQ(max_delta, 0.4);
}

TEST(SimulateRun, HugeDisturbanceReportsPitchPast90Deg) {
  Problem p = SternProblem(2.0, 1.0);  // 1 rad/s^2: about 1000 times what the stern can hold
  IntegratorOptions opt;
  opt.t_end_s = 100.0;
  opt.sample_dt_s = 0.1;
  const SimulationResult r = Simulate(p, opt);
  EXPECT_EQ(r.status, RunStatus::kPitchPast90Deg) << r.BriefReport();
  EXPECT_LT(r.t_stopped_s, 5.0);
  EXPECT_GE(std::abs(r.final_state[kTheta]), 90.0 * units::kDegToRad);
  ASSERT_GT(r.samples.size(), 0u);
  EXPECT_LE(r.samples.t_s.back(), r.t_stopped_s);
  EXPECT_NE(r.message.find("deg"), std::string::npos);
}

TEST(SimulateRun, NanInitialStateReportsNonFiniteState) {
  Problem p = SternProblem(2.0, 0.001);
  p.initial_plant[kW] = NAN;
  const SimulationResult r = Simulate(p, IntegratorOptions{});
  EXPECT_EQ(r.status, RunStatus::kNonFiniteState);
  EXPECT_EQ(r.t_stopped_s, 0.0);
  EXPECT_EQ(r.steps, 0);
  EXPECT_EQ(r.samples.size(), 0u);
  EXPECT_TRUE(std::isnan(r.final_state[kW]));
}

TEST(SimulateRun, InvalidOptionsThrowNamingTheField) {
  IntegratorOptions opt;
  opt.rtol = 0.0;
  try {
    Simulate(SternProblem(2.0, 0.001), opt);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("IntegratorOptions.rtol = 0"), std::string::npos)
        << e.what();
  }
}

TEST(SimulateRun, InvalidProblemNamesTheField) {
  Problem p = SternProblem(2.0, 0.001);
  EXPECT_EQ(ValidateProblem(p), "");
  Problem bad_s = p;
  bad_s.law.S.resize(3, 1);
  EXPECT_NE(ValidateProblem(bad_s).find("law.S is 3 x 1 but must be 4 x 1"), std::string::npos);
  Problem bad_ff = p;
  bad_ff.feedforward.kind = FeedforwardKind::kFilteredDisturbanceGain;
  bad_ff.feedforward.gain = Eigen::MatrixXd::Zero(1, 2);
  EXPECT_NE(ValidateProblem(bad_ff).find("feedforward.cutoff_rad_s"), std::string::npos);
  Problem bad_order = p;
  bad_order.depth_commands = {{10.0, 1.0}, {5.0, 2.0}};
  EXPECT_NE(ValidateProblem(bad_order).find("depth_commands[1].t_start_s"), std::string::npos);
  Problem no_source = p;
  no_source.disturbance.reset();
  EXPECT_THROW(Simulate(no_source, IntegratorOptions{}), std::invalid_argument);
}

TEST(SimulateRun, TwoRunsAreBitIdentical) {
  Problem p = IntegralProblem();
  p.depth_commands = {{0.0, 0.0}, {30.0, 20.0}};
  IntegratorOptions opt;
  opt.t_end_s = 300.0;
  const SimulationResult a = Simulate(p, opt);
  const SimulationResult b = Simulate(p, opt);
  EXPECT_EQ(a.steps, b.steps);
  EXPECT_EQ(a.rhs_evaluations, b.rhs_evaluations);
  EXPECT_EQ(a.final_state, b.final_state);
  EXPECT_EQ(a.samples.z_ft, b.samples.z_ft);
  EXPECT_EQ(a.samples.theta_rad, b.samples.theta_rad);
  EXPECT_EQ(a.samples.delta_stern_rad, b.samples.delta_stern_rad);
  EXPECT_EQ(a.samples.z_integral_ft_s, b.samples.z_integral_ft_s);
}

// Steady states of the nonlinear model (Eq. 174-184) for the stern law, computed
// here independently of the simulator, by bisection / Newton on the force equations.
struct Equilibrium {
  double w, theta, delta, z, zdot;
};

Equilibrium AboveCritical(const Problem& p, double M_d) {
  const SuboffModel& m = p.model;
  const double u = m.speed_ft_s;
  auto residual = [&](double th, double* w, double* d) {  // q' with w' = 0, z' = 0 imposed
    *w = u * std::tan(th);
    *d = -(m.A(0, 0) * *w + m.A(0, 2) * std::sin(th)) / m.B(0, kStern);
    return m.A(1, 0) * *w + m.A(1, 2) * std::sin(th) + m.B(1, kStern) * *d + M_d * std::cos(th);
  };
  double lo = -0.5, hi = 0.5, w = 0, d = 0;
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    if ((residual(lo, &w, &d) > 0) == (residual(mid, &w, &d) > 0))
      lo = mid;
    else
      hi = mid;
  }
  const double th = 0.5 * (lo + hi);
  residual(th, &w, &d);
  const ControlLaw& law = p.law;
  const double sigma =
      law.phi(0) * (d - law.K(0, 0) * w - law.K(0, 2) * th) / (law.Ks(0, 0) * law.eta(0));
  const double z = (sigma - law.S(0, 0) * w - law.S(2, 0) * th) / law.S(3, 0);
  return {w, th, d, z, 0.0};
}

Equilibrium BelowCritical(const Problem& p, double M_d, double sign_sigma) {
  const SuboffModel& m = p.model;
  const ControlLaw& law = p.law;
  auto f = [&](const Eigen::Vector2d& v) {  // [w', q'] at q = 0 with the saturated law
    const double w = v(0), th = v(1);
    const double d = law.K(0, 0) * w + law.K(0, 2) * th + law.Ks(0, 0) * law.eta(0) * sign_sigma;
    return Eigen::Vector2d(
        m.A(0, 0) * w + m.A(0, 2) * std::sin(th) + m.B(0, kStern) * d,
        m.A(1, 0) * w + m.A(1, 2) * std::sin(th) + m.B(1, kStern) * d + M_d * std::cos(th));
  };
  Eigen::Vector2d v(-1.0, -0.05);
  for (int it = 0; it < 50; ++it) {
    Eigen::Matrix2d J;
    for (int j = 0; j < 2; ++j) {
      Eigen::Vector2d h = Eigen::Vector2d::Zero();
      h(j) = 1e-7;
      J.col(j) = (f(v + h) - f(v - h)) / 2e-7;
    }
    v -= J.lu().solve(f(v));
  }
  const double d = law.K(0, 0) * v(0) + law.K(0, 2) * v(1) + law.Ks(0, 0) * law.eta(0) * sign_sigma;
  return {v(0), v(1), d, NAN, v(0) * std::cos(v(1)) - m.speed_ft_s * std::sin(v(1))};
}

TEST(SimulateTable13, AboveCriticalGainSettlesOnTheNonlinearEquilibrium) {
  // Row eta/eta_crit = 2 of Table 13 (reference/thesis_tables.yaml): M_d = 0.001.
  const Problem p = SternProblem(2.0, 0.001);
  IntegratorOptions opt;
  opt.t_end_s = 1000.0;
  const SimulationResult r = Simulate(p, opt);
  ASSERT_TRUE(r.ok()) << r.BriefReport();
  const Equilibrium eq = AboveCritical(p, 0.001);
  SteadyTarget target;
  target.w_ft_s = eq.w;
  target.theta_rad = eq.theta;
  target.delta_stern_rad = eq.delta;
  target.z_ft = eq.z;
  const SettleResult settled = FindSettling(r.samples, target);
  EXPECT_TRUE(settled.settled) << settled.worst_quantity << " ratio " << settled.worst_ratio;
  EXPECT_LT(settled.settled_from_s, 500.0);
  // Printed row: w -1.3965, theta -7.8518 deg, z -14.6467, delta 0.2208. The printed
  // coefficients are rounded; docs/steady_states.md puts the gap at up to about 3 %.
  EXPECT_NEAR(r.final_state[kW], -1.3965, 0.03 * 1.3965);
  EXPECT_NEAR(r.final_state[kTheta] / units::kDegToRad, -7.8518, 0.03 * 7.8518);
  EXPECT_NEAR(r.final_state[kZ], -14.6467, 0.03 * 14.6467);
  EXPECT_NEAR(r.samples.delta_stern_rad.back(), 0.2208, 0.03 * 0.2208);
}

TEST(SimulateTable13, BelowCriticalGainDriftsAtTheSaturatedRate) {
  // Rows eta/eta_crit = 0 and 0.5: the depth drifts at z'_ss (-0.8143, -0.4094 printed).
  for (const auto& [ratio, printed_zdot] : {std::pair{0.0, -0.8143}, std::pair{0.5, -0.4094}}) {
    const Problem p = SternProblem(ratio, 0.001);
    IntegratorOptions opt;
    opt.t_end_s = 1000.0;
    const SimulationResult r = Simulate(p, opt);
    ASSERT_TRUE(r.ok()) << r.BriefReport();
    const Equilibrium eq = BelowCritical(p, 0.001, -1.0);  // z -> -inf, so sigma -> -inf
    const DriftEstimate drift = EstimateDepthDrift(r.samples, 0.2);
    EXPECT_NEAR(drift.dz_dt_ft_s, eq.zdot, 1e-4 * std::abs(eq.zdot)) << "eta/eta_crit " << ratio;
    EXPECT_LT(drift.residual_rms_ft, 1e-3);
    EXPECT_NEAR(drift.dz_dt_ft_s, printed_zdot, 0.04 * std::abs(printed_zdot)) << ratio;
    EXPECT_NEAR(r.final_state[kW], eq.w, 1e-4 * std::abs(eq.w));
    EXPECT_NEAR(r.final_state[kTheta], eq.theta, 1e-4 * std::abs(eq.theta));
  }
}

}  // namespace
}  // namespace smc::sim
