// The dense-output stepper wrapper against closed-form solutions, and its statuses.
#include "pipeline/simulate/advance_dense.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <numbers>
#include <vector>

namespace smc::sim {
namespace {

struct Trace {
  std::vector<double> t;
  std::vector<std::array<double, 2>> x;
};

auto NoGuard() {
  return [](const std::array<double, 2>&) { return RunStatus::kOk; };
}

auto Recorder(Trace* trace) {
  return [trace](double t, const std::array<double, 2>& x) {
    trace->t.push_back(t);
    trace->x.push_back(x);
  };
}

TEST(SimulateIntegrator, DecayMatchesClosedFormAcrossSegments) {
  // x' = -x, x(0) = 1: x = exp(-t). Two segments [0, 3] and [3, 10] must join seamlessly.
  IntegratorOptions opt;
  opt.t_end_s = 10.0;
  opt.sample_dt_s = 0.1;
  opt.rtol = 1e-10;
  opt.atol = 1e-12;
  const SampleGrid grid(opt.sample_dt_s, opt.t_end_s);
  auto rhs = [](const std::array<double, 2>& x, std::array<double, 2>& dx, double) {
    dx[0] = -x[0];
    dx[1] = 0.0;
  };
  std::array<double, 2> x = {1.0, 0.0};
  std::size_t next = 0;
  IntegrationCounters counters;
  Trace trace;
  for (auto [a, b] : {std::pair{0.0, 3.0}, std::pair{3.0, 10.0}}) {
    const SegmentOutcome out = AdvanceDense(rhs, &x, a, b, opt, grid, b == opt.t_end_s, &next,
                                            &counters, NoGuard(), Recorder(&trace));
    ASSERT_EQ(out.status, RunStatus::kOk);
    EXPECT_EQ(out.t_stopped_s, b);
  }
  ASSERT_EQ(trace.t.size(), 101u);
  for (std::size_t k = 0; k < trace.t.size(); ++k) {
    EXPECT_NEAR(trace.t[k], 0.1 * static_cast<double>(k), 1e-12);
    EXPECT_NEAR(trace.x[k][0], std::exp(-trace.t[k]), 1e-9 * std::exp(-trace.t[k]) + 1e-11)
        << "t = " << trace.t[k];
  }
  EXPECT_NEAR(x[0], std::exp(-10.0), 1e-8 * std::exp(-10.0));
  EXPECT_GT(counters.steps, 0);
  EXPECT_GE(counters.rhs_evaluations, 6 * counters.steps);
}

TEST(SimulateIntegrator, HarmonicOscillatorMatchesClosedForm) {
  // x'' = -omega^2 x, x(0) = 1, x'(0) = 0: x = cos(omega t), over 20 periods.
  const double omega = 2.0;
  IntegratorOptions opt;
  opt.t_end_s = 20.0 * 2.0 * std::numbers::pi / omega;
  opt.sample_dt_s = 0.05;
  opt.rtol = 1e-9;
  opt.atol = 1e-11;
  const SampleGrid grid(opt.sample_dt_s, opt.t_end_s);
  auto rhs = [omega](const std::array<double, 2>& x, std::array<double, 2>& dx, double) {
    dx[0] = x[1];
    dx[1] = -omega * omega * x[0];
  };
  std::array<double, 2> x = {1.0, 0.0};
  std::size_t next = 0;
  IntegrationCounters counters;
  Trace trace;
  const SegmentOutcome out = AdvanceDense(rhs, &x, 0.0, opt.t_end_s, opt, grid, true, &next,
                                          &counters, NoGuard(), Recorder(&trace));
  ASSERT_EQ(out.status, RunStatus::kOk);
  ASSERT_EQ(trace.t.size(), grid.size());
  EXPECT_DOUBLE_EQ(trace.t.back(), opt.t_end_s);  // off-grid end time is sampled too
  double worst = 0.0;
  for (std::size_t k = 0; k < trace.t.size(); ++k) {
    worst = std::max(worst, std::abs(trace.x[k][0] - std::cos(omega * trace.t[k])));
    worst = std::max(worst, std::abs(trace.x[k][1] + omega * std::sin(omega * trace.t[k])));
  }
  EXPECT_LT(worst, 1e-7);
}

TEST(SimulateIntegrator, SampleGridIncludesOffGridEndTime) {
  const SampleGrid on(0.5, 2.0);
  EXPECT_EQ(on.size(), 5u);
  EXPECT_DOUBLE_EQ(on.time(4), 2.0);
  const SampleGrid off(0.5, 2.2);
  ASSERT_EQ(off.size(), 6u);
  EXPECT_DOUBLE_EQ(off.time(4), 2.0);
  EXPECT_DOUBLE_EQ(off.time(5), 2.2);
  const SampleGrid rounded(0.1, 0.3);  // 3 * 0.1 > 0.3 in binary: the last time is t_end
  ASSERT_EQ(rounded.size(), 4u);
  EXPECT_EQ(rounded.time(3), 0.3);
}

TEST(SimulateIntegrator, FiniteTimeBlowUpIsAStatusNotACrash) {
  // x' = x^2, x(0) = 1 explodes at t = 1.
  IntegratorOptions opt;
  opt.t_end_s = 2.0;
  const SampleGrid grid(opt.sample_dt_s, opt.t_end_s);
  auto rhs = [](const std::array<double, 2>& x, std::array<double, 2>& dx, double) {
    dx[0] = x[0] * x[0];
    dx[1] = 0.0;
  };
  std::array<double, 2> x = {1.0, 0.0};
  std::size_t next = 0;
  IntegrationCounters counters;
  Trace trace;
  const SegmentOutcome out = AdvanceDense(rhs, &x, 0.0, opt.t_end_s, opt, grid, true, &next,
                                          &counters, NoGuard(), Recorder(&trace));
  EXPECT_TRUE(out.status == RunStatus::kStepSizeCollapse ||
              out.status == RunStatus::kNonFiniteState)
      << ToString(out.status);
  EXPECT_NEAR(out.t_stopped_s, 1.0, 1e-5);  // the numerical solution lags the pole slightly
  EXPECT_GT(x[0], 1e6);
  EXPECT_TRUE(std::isfinite(x[0]));
  ASSERT_FALSE(trace.t.empty());
  EXPECT_LE(trace.t.back(), out.t_stopped_s);
}

TEST(SimulateIntegrator, NonFiniteStartAndMaxSteps) {
  IntegratorOptions opt;
  opt.t_end_s = 10.0;
  const SampleGrid grid(opt.sample_dt_s, opt.t_end_s);
  auto rhs = [](const std::array<double, 2>& x, std::array<double, 2>& dx, double) {
    dx[0] = x[1];
    dx[1] = -x[0];
  };
  {
    std::array<double, 2> x = {NAN, 0.0};
    std::size_t next = 0;
    IntegrationCounters counters;
    Trace trace;
    const SegmentOutcome out = AdvanceDense(rhs, &x, 0.0, 10.0, opt, grid, true, &next, &counters,
                                            NoGuard(), Recorder(&trace));
    EXPECT_EQ(out.status, RunStatus::kNonFiniteState);
    EXPECT_EQ(out.t_stopped_s, 0.0);
    EXPECT_EQ(counters.rhs_evaluations, 0);
    EXPECT_TRUE(trace.t.empty());
  }
  {
    opt.max_steps = 3;
    std::array<double, 2> x = {1.0, 0.0};
    std::size_t next = 0;
    IntegrationCounters counters;
    Trace trace;
    const SegmentOutcome out = AdvanceDense(rhs, &x, 0.0, 10.0, opt, grid, true, &next, &counters,
                                            NoGuard(), Recorder(&trace));
    EXPECT_EQ(out.status, RunStatus::kMaxStepsExceeded);
    EXPECT_EQ(counters.steps, 3);
    EXPECT_GT(out.t_stopped_s, 0.0);
    EXPECT_LT(out.t_stopped_s, 10.0);
  }
}

TEST(SimulateIntegrator, GuardStopsAtTheFirstFailingStepEnd) {
  IntegratorOptions opt;
  opt.t_end_s = 10.0;
  const SampleGrid grid(opt.sample_dt_s, opt.t_end_s);
  auto rhs = [](const std::array<double, 2>&, std::array<double, 2>& dx, double) {
    dx[0] = 1.0;
    dx[1] = 0.0;
  };
  auto guard = [](const std::array<double, 2>& x) {
    return x[0] >= 3.0 ? RunStatus::kPitchPast90Deg : RunStatus::kOk;
  };
  std::array<double, 2> x = {0.0, 0.0};
  std::size_t next = 0;
  IntegrationCounters counters;
  Trace trace;
  const SegmentOutcome out =
      AdvanceDense(rhs, &x, 0.0, 10.0, opt, grid, true, &next, &counters, guard, Recorder(&trace));
  EXPECT_EQ(out.status, RunStatus::kPitchPast90Deg);
  EXPECT_GE(x[0], 3.0);
  EXPECT_NEAR(x[0], out.t_stopped_s, 1e-12);
}

TEST(SimulateOptions, ValidateNamesTheField) {
  EXPECT_EQ(IntegratorOptions{}.Validate(), "");
  auto message = [](auto mutate) {
    IntegratorOptions o;
    mutate(o);
    return o.Validate();
  };
  EXPECT_NE(message([](auto& o) { o.t_end_s = 0; }).find("t_end_s = 0"), std::string::npos);
  EXPECT_NE(message([](auto& o) { o.sample_dt_s = -1; }).find("sample_dt_s"), std::string::npos);
  EXPECT_NE(message([](auto& o) { o.rtol = 1.5; }).find("rtol = 1.5: expected a relative tolerance with 0 < rtol < 1"),
            std::string::npos);
  EXPECT_NE(message([](auto& o) { o.rtol = NAN; }).find("rtol"), std::string::npos);
  EXPECT_NE(message([](auto& o) { o.atol = 0; }).find("atol"), std::string::npos);
  EXPECT_NE(message([](auto& o) { o.initial_step_s = 0; }).find("initial_step_s"),
            std::string::npos);
  EXPECT_NE(message([](auto& o) { o.max_step_s = -1; }).find("max_step_s"), std::string::npos);
  EXPECT_NE(message([](auto& o) { o.max_steps = 0; }).find("max_steps"), std::string::npos);
  EXPECT_NE(message([](auto& o) { o.min_step_relative = 0; }).find("min_step_relative"),
            std::string::npos);
}

TEST(SimulateOptions, StatusNames) {
  EXPECT_STREQ(ToString(RunStatus::kOk), "ok");
  EXPECT_STREQ(ToString(RunStatus::kPitchPast90Deg), "pitch past 90 deg");
  EXPECT_STREQ(ToString(RunStatus::kNonFiniteState), "non-finite state");
  EXPECT_STREQ(ToString(RunStatus::kStepSizeCollapse), "step size collapse");
  EXPECT_STREQ(ToString(RunStatus::kMaxStepsExceeded), "max steps exceeded");
}

}  // namespace
}  // namespace smc::sim
