// Figures 28-33 as the response stage runs them (response.h) and words them
// (figure_report.h): every run of the real scenarios ends on the steady state of the
// steady-state stage (or drifts at its rate), the integral-law critical gains match the
// printed ones, and failed runs are named and counted.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <map>

#include "pipeline/response/figure_report.h"
#include "pipeline/response/response.h"
#include "tests/support/figure_runs.h"

namespace smc::response {
namespace {

using sim::CrossCheckStatus;

using test_support::Figure;
using test_support::Simulated;
using test_support::SimulateScenario;

// Figure 32 at eta/eta_crit = 4: with the decoded coefficients the integral law under the
// moment disturbance keeps oscillating with the planes at +-0.4 rad (it also does at
// rtol 1e-9 over 6000 s); the thesis saw "excessive oscillation before settling". This is
// a finding of the reproduction, reported as a failed cross-check, not hidden.
bool KnownNotSettling(int n, double ratio) { return n == 32 && ratio == 4.0; }

class FigureRuns : public testing::TestWithParam<int> {};

TEST_P(FigureRuns, EveryRunEndsOnItsSteadyStateOrDriftsAtItsRate) {
  const int n = GetParam();
  const Simulated sim = SimulateScenario(n);
  ASSERT_TRUE(sim.figure.ok) << sim.figure.message;
  ASSERT_EQ(sim.runs.size(), sim.figure.runs.size());
  const double rel = sim.figure.spec.crosscheck.relative;
  const double abs_tol = sim.figure.spec.crosscheck.absolute;
  for (std::size_t i = 0; i < sim.runs.size(); ++i) {
    const PreparedRun& pr = sim.figure.runs[i];
    const RunOutcome& ro = sim.runs[i];
    SCOPED_TRACE("figure " + std::to_string(n) + " run " + pr.spec.label);
    ASSERT_TRUE(ro.result.ok()) << ro.result.BriefReport();
    ASSERT_TRUE(pr.target.ok) << pr.target.status;
    if (KnownNotSettling(n, pr.spec.eta_over_eta_crit)) {
      EXPECT_EQ(ro.check.status, CrossCheckStatus::kFail) << ro.check_detail;
      EXPECT_NE(ro.check_detail.find("sustained oscillation"), std::string::npos)
          << ro.check_detail;
      continue;
    }
    EXPECT_EQ(ro.check.status, CrossCheckStatus::kPass) << ro.check_detail;
    EXPECT_LE(ro.check.max_relative_deviation, rel) << ro.check.worst_quantity;
    const sim::Samples& s = ro.result.samples;
    const std::size_t k = s.size() - 1;
    auto near = [&](double v, double target) {
      return std::abs(v - target) <= std::max(rel * std::abs(target), abs_tol);
    };
    EXPECT_TRUE(near(s.w_ft_s[k], pr.target.row.w_ft_s)) << s.w_ft_s[k];
    EXPECT_TRUE(near(s.theta_rad[k], pr.target.row.theta_rad)) << s.theta_rad[k];
    EXPECT_TRUE(near(s.delta_stern_rad[k], pr.target.row.delta_rad)) << s.delta_stern_rad[k];
    switch (pr.target.kind) {
      case RunTarget::Kind::kSettled:
        EXPECT_GE(pr.eta, sim.figure.eta_crit_consistent.value);
        EXPECT_TRUE(near(s.z_ft[k], *pr.target.state.z_ft)) << s.z_ft[k];
        break;
      case RunTarget::Kind::kDrifting:
        EXPECT_LT(pr.eta, sim.figure.eta_crit_consistent.value);
        EXPECT_LE(std::abs(ro.check.measured_rate - pr.target.zdot_ft_s),
                  rel * std::abs(pr.target.zdot_ft_s))
            << ro.check.measured_rate << " vs " << pr.target.zdot_ft_s;
        break;
      case RunTarget::Kind::kWindup:
        EXPECT_LT(pr.eta, sim.figure.eta_crit_consistent.value);
        EXPECT_TRUE(near(s.z_ft[k], *pr.target.state.z_ft)) << s.z_ft[k];
        EXPECT_LE(std::abs(ro.check.measured_rate - pr.target.zIdot_ft_s),
                  rel * std::abs(pr.target.zIdot_ft_s))
            << ro.check.measured_rate << " vs " << pr.target.zIdot_ft_s;
        break;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Figures28To33, FigureRuns, testing::Range(28, 34),
                         [](const testing::TestParamInfo<int>& info) {
                           return "figure" + std::to_string(info.param);
                         });

TEST(FigureResponse, IntegralLawCriticalGainsMatchTheThesisWithinThreePercent) {
  // Figures 32-33 text: eta_crit = 0.0484 (moment) and 0.0466 (force).
  for (auto [n, printed] : {std::pair{32, 0.0484}, std::pair{33, 0.0466}}) {
    const PreparedFigure f = PrepareFigure(Figure(n));
    ASSERT_TRUE(f.ok) << f.message;
    ASSERT_TRUE(f.eta_crit_consistent.ok()) << f.eta_crit_consistent.message;
    EXPECT_EQ(f.law.law.states(), 5);
    EXPECT_NEAR(f.eta_crit_consistent.value, printed, 0.03 * printed) << "figure " << n;
    ASSERT_TRUE(f.published_eta_crit.has_value());
    EXPECT_DOUBLE_EQ(*f.published_eta_crit, printed);
    // The tolerance judgement is the stage's field: the checked mode against the published value.
    const steady::EtaCrit& checked = f.EtaCritOf(f.spec.checked_eta_crit_mode);
    ASSERT_TRUE(f.eta_crit_check.compared);
    EXPECT_DOUBLE_EQ(f.eta_crit_check.deviation_percent, 100.0 * (checked.value - printed) / printed);
    EXPECT_EQ(f.eta_crit_check.within,
              std::abs(f.eta_crit_check.deviation_percent) <= f.spec.eta_crit_tolerance_percent);
  }
}

TEST(FigureResponse, SettledDepthsAreThoseOfTables13And14) {
  // Table 13 (moment) and 14 (force), rows 1.1, 2, 4: z_ss within 3 % of the printed cells.
  const std::map<int, std::map<double, double>> printed = {
      {28, {{1.1, -19.5783}, {2.0, -14.6467}, {4.0, -11.6330}}},
      {29, {{1.1, 22.4107}, {2.0, 17.4792}, {4.0, 14.4654}}}};
  for (const auto& [n, rows] : printed) {
    const Simulated sim = SimulateScenario(n);
    int found = 0;
    for (std::size_t i = 0; i < sim.runs.size(); ++i) {
      const auto it = rows.find(sim.figure.runs[i].spec.eta_over_eta_crit);
      if (it == rows.end()) continue;
      ++found;
      EXPECT_NEAR(sim.runs[i].result.samples.z_ft.back(), it->second, 0.03 * std::abs(it->second))
          << "figure " << n << " eta/eta_crit " << it->first;
    }
    EXPECT_EQ(found, 3);
  }
}

TEST(FigureResponse, FeedforwardZeroesTheDepthErrorAndItsLinearFormNearly) {
  for (int n : {30, 31}) {
    const Simulated sim = SimulateScenario(n);
    int nonlinear = 0, linear = 0;
    for (std::size_t i = 0; i < sim.runs.size(); ++i) {
      const PreparedRun& pr = sim.figure.runs[i];
      if (pr.eta < sim.figure.eta_crit_consistent.value) continue;
      const double z = sim.runs[i].result.samples.z_ft.back();
      if (pr.spec.variant == scenario::Variant::kFeedforwardNonlinear) {
        ++nonlinear;
        EXPECT_LE(std::abs(z), 1e-4) << pr.spec.label;
      } else {
        ++linear;
        ASSERT_TRUE(pr.feedforward_G.has_value());
        EXPECT_GT(std::abs(z), 0.1) << "the linear S_f leaves a depth error: " << pr.spec.label;
        EXPECT_LT(std::abs(z), 5.0) << pr.spec.label;
      }
    }
    EXPECT_GE(nonlinear, 3);
    EXPECT_GE(linear, 1);
  }
}

TEST(FigureResponse, BlownUpRunsAreNamedAndTheOthersComplete) {
  const scenario::Scenario s = Figure(28);
  PreparedFigure f = PrepareFigure(s);
  ASSERT_TRUE(f.ok);
  f.runs[1].problem.initial_plant[kTheta] = std::numeric_limits<double>::quiet_NaN();
  f.runs[2].problem.initial_plant[kTheta] = 1.6;  // past 90 degrees
  const std::vector<RunOutcome> runs = SimulateFigure(f);
  ASSERT_EQ(runs.size(), f.runs.size());
  EXPECT_EQ(runs[1].result.status, sim::RunStatus::kNonFiniteState);
  EXPECT_EQ(runs[2].result.status, sim::RunStatus::kPitchPast90Deg);
  EXPECT_EQ(runs[1].check.status, CrossCheckStatus::kNotChecked);
  for (std::size_t i : {0u, 3u, 4u, 5u}) {
    EXPECT_TRUE(runs[i].result.ok()) << i;
    EXPECT_EQ(runs[i].check.status, CrossCheckStatus::kPass) << i;
  }
  const FigureReport out = FormatFigure(s, f, runs, FigureStem(f.spec));
  EXPECT_EQ(out.runs_failed, 2);
  // Golden text: the statuses are named in the runs table.
  EXPECT_NE(out.markdown.find("non-finite state"), std::string::npos);
  EXPECT_NE(out.markdown.find("pitch past 90 deg"), std::string::npos);
  EXPECT_EQ(out.simulations[2]["status"], "pitch past 90 deg");
  EXPECT_EQ(out.simulations[1]["crosscheck"]["status"], "not_checked");

  PreparedFigure collapse = PrepareFigure(s);
  collapse.spec.integrator.min_step_relative = 0.5;  // every step is "too short"
  const std::vector<RunOutcome> collapsed = SimulateFigure(collapse);
  for (const RunOutcome& r : collapsed)
    EXPECT_EQ(r.result.status, sim::RunStatus::kStepSizeCollapse) << r.result.BriefReport();
}

TEST(FigureResponse, ShortRunsSayTheyAreTooShortInsteadOfPassing) {
  const scenario::Scenario s = Figure(30);
  PreparedFigure f = PrepareFigure(s);
  ASSERT_TRUE(f.ok);
  f.spec.integrator.t_end_s = 150.0;  // the feedforward runs settle after about 250 s
  const std::vector<RunOutcome> runs = SimulateFigure(f);
  int too_short = 0;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    EXPECT_NE(runs[i].check.status, CrossCheckStatus::kPass) << f.runs[i].spec.label;
    too_short += runs[i].check.status == CrossCheckStatus::kTooShort;
  }
  EXPECT_GE(too_short, 3);
}

}  // namespace
}  // namespace smc::response
