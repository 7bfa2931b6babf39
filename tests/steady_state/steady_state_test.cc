#include "pipeline/steady_state/steady_state.h"

#include <gtest/gtest.h>

#include "models/model_loader.h"
#include "pipeline/design/law_builder.h"

namespace smc::steady {
namespace {

SuboffModel Model() { return LoadModel(std::string(SMC_SOURCE_ROOT) + "/models/suboff_6kt.yaml"); }

ControlLaw PrintedLaw(const SuboffModel& m, bool integral) {  // Eq. 186-187 / 201-202
  design::LawRequest rq;
  rq.planes = {kStern};
  rq.integral = integral;
  rq.spec.source = design::LawSource::kPrinted;
  if (integral) {
    rq.spec.S_T = Eigen::RowVectorXd::Map(std::vector<double>{1.0, -49.8158, -12.772, 0.1058, 0.0035}.data(), 5);
    rq.spec.K = Eigen::RowVectorXd::Map(std::vector<double>{-1.6009, 161.0589, 24.8185, -0.0984, 0.0}.data(), 5);
  } else {
    rq.spec.S_T = Eigen::RowVectorXd::Map(std::vector<double>{1.0, -67.5592, -15.4082, 0.0830}.data(), 4);
    rq.spec.K = Eigen::RowVectorXd::Map(std::vector<double>{-0.2803, 84.8578, 7.06, 0.0}.data(), 4);
  }
  rq.phi = {1.0};
  rq.eta = {1.0};
  const design::BuiltLaw b = design::BuildLaw(m, rq);
  EXPECT_TRUE(b.ok) << b.message;
  return b.law;
}

// Residual of the nonlinear equations (Eq. 169-172) and of the law at a settled row.
double SettledResidual(const SuboffModel& m, const ControlLaw& law, const Request& rq, const Row& r) {
  const double x[5] = {r.w_ft_s, 0.0, r.theta_rad, r.z_ft, 0.0};
  const double planes[2] = {0.0, r.delta_rad};
  const double dist[2] = {rq.F_d, rq.M_d};
  double dx[5];
  VerticalPlaneDerivatives(m, x, planes, dist, dx);
  ControlLaw l = law;
  l.eta(0) = r.eta;
  const double e[5] = {r.w_ft_s, 0.0, r.theta_rad, law.states() == 5 ? 0.0 : r.z_ft,
                       law.states() == 5 ? r.zI_ft_s : 0.0};
  double sigma[1], u[1];
  SlidingSurfaces(l, e, static_cast<const double*>(nullptr), sigma);
  UnclippedControl(l, e, sigma, u);
  return std::max({std::abs(dx[kW]), std::abs(dx[kQ]), std::abs(dx[kZ]), std::abs(u[0] - r.delta_rad)});
}

TEST(SteadyState, ConsistentSettledRowsSatisfyTheEquationsTo1e10) {
  const SuboffModel m = Model();
  for (bool integral : {false, true}) {
    const ControlLaw law = PrintedLaw(m, integral);
    for (auto [F, M] : {std::pair{0.0, 0.001}, std::pair{0.05, 0.0}}) {
      const Request rq{m, law, F, M, {1.1, 2.0, 4.0}, -1};
      const Result res = SolveAll(rq);
      int checked = 0;
      for (const Row& r : res.rows) {
        if (r.mode != Mode::kConsistent) continue;
        ++checked;
        ASSERT_TRUE(r.ok()) << r.message;
        EXPECT_EQ(r.status, SolveStatus::kSolved);
        EXPECT_LT(SettledResidual(m, law, rq, r), 1e-10) << "integral " << integral << " F " << F;
      }
      EXPECT_EQ(checked, 3);
    }
  }
}

TEST(SteadyState, ConsistentDriftingRowsBalanceForcesAndDriftAtZdot) {
  const SuboffModel m = Model();
  const ControlLaw law = PrintedLaw(m, false);
  const Request rq{m, law, 0.05, 0.0, {0.0, 0.5}, -1};
  int checked = 0;
  for (const Row& r : SolveAll(rq).rows) {
    if (r.mode != Mode::kConsistent) continue;
    ++checked;
    ASSERT_TRUE(r.ok()) << r.message;
    EXPECT_EQ(r.status, SolveStatus::kSolved);
    EXPECT_TRUE(r.drifting);
    EXPECT_LT(r.max_equation_residual, 1e-10);
    const double zdot = r.w_ft_s * std::cos(r.theta_rad) - m.speed_ft_s * std::sin(r.theta_rad);
    EXPECT_NEAR(zdot, r.zdot_ft_s, 1e-12);
    // the switching term saturates at the sign the drift produces (S_z > 0)
    if (r.eta > 0) {
      EXPECT_EQ(r.sign_sigma, r.zdot_ft_s > 0 ? 1 : -1);
    }
  }
  EXPECT_EQ(checked, 2);
}

TEST(SteadyState, AsPrintedThetaIsLawIndependentAndMatchesConsistent) {
  // Eq. 174 does not depend on the law; with F_d = 0 as printed and consistent coincide.
  const SuboffModel m = Model();
  const Request rq{m, PrintedLaw(m, false), 0.0, 0.001, {2.0}, -1};
  const Result res = SolveAll(rq);
  EXPECT_NEAR(res.rows[0].theta_rad, res.rows[1].theta_rad, 1e-12);
  EXPECT_NEAR(res.rows[0].z_ft, res.rows[1].z_ft, 1e-9);
  EXPECT_NEAR(res.eta_crit_as_printed.value, res.eta_crit_consistent.value, 1e-12);
}

TEST(SteadyState, StatusesAreSpeltByToString) {
  EXPECT_STREQ(ToString(SolveStatus::kSolved), "solved");
  EXPECT_STREQ(ToString(SolveStatus::kNotConverged), "not_converged");
  EXPECT_STREQ(ToString(SolveStatus::kOffBranch), "off_branch");
  EXPECT_STREQ(ToString(SolveStatus::kNoConsistentSign), "no_consistent_sign");
  EXPECT_STREQ(ToString(SolveStatus::kCriticalGainFailed), "critical_gain_failed");
  const Row unsolved;
  EXPECT_FALSE(unsolved.ok());  // a row is unsolved until a solve says otherwise
  const EtaCrit none;
  EXPECT_FALSE(none.ok());
}

TEST(SteadyState, LinearModeIsTheLinearClosedForm) {
  // With the linear model: A x + B delta + d = 0, q = 0, z' = w - u theta = 0.
  const SuboffModel m = Model();
  const ControlLaw law = PrintedLaw(m, false);
  const Request rq{m, law, 0.05, 0.0, {2.0}, -1};
  const Row r = SolveSteadyState(rq, Mode::kLinear, 2.0 * CriticalGain(rq, Mode::kLinear).value);
  ASSERT_TRUE(r.ok());
  const double w = r.w_ft_s, th = r.theta_rad, d = r.delta_rad;
  EXPECT_NEAR(m.A(0, 0) * w + m.A(0, 2) * th + m.B(0, kStern) * d + 0.05, 0.0, 1e-14);
  EXPECT_NEAR(m.A(1, 0) * w + m.A(1, 2) * th + m.B(1, kStern) * d, 0.0, 1e-14);
  EXPECT_NEAR(w - m.speed_ft_s * th, 0.0, 1e-14);
  // eta_crit: |sigma/phi| = 1 exactly at eta = eta_crit
  const double crit = CriticalGain(rq, Mode::kLinear).value;
  const Row at = SolveSteadyState(rq, Mode::kLinear, crit);
  EXPECT_NEAR(std::abs(at.sigma), 1.0, 1e-12);
}

TEST(SteadyState, SettledDepthScalesInverselyWithEta) {
  // Eq. 178: sigma = phi (delta - K x) / (Ks eta); z = (sigma - S_w w - S_theta theta) / S_z
  const SuboffModel m = Model();
  const ControlLaw law = PrintedLaw(m, false);
  const Request rq{m, law, 0.0, 0.001, {2.0, 4.0}, -1};
  const Result res = SolveAll(rq);
  const Row& r2 = res.rows[1];
  const Row& r4 = res.rows[4];
  EXPECT_NEAR(r2.sigma, 2.0 * r4.sigma, 1e-9);
  EXPECT_NEAR(std::abs(r2.sigma), 0.5, 1e-9);
}

TEST(SteadyState, IntegralLawCriticalGainsOfFigures32And33) {
  const SuboffModel m = Model();
  const ControlLaw law = PrintedLaw(m, true);
  const Request moment{m, law, 0.0, 0.001, {}, -1};
  const Request force{m, law, 0.05, 0.0, {}, -1};
  EXPECT_NEAR(CriticalGain(moment, Mode::kConsistent).value, 0.0484, 0.03 * 0.0484);
  EXPECT_NEAR(CriticalGain(force, Mode::kConsistent).value, 0.0466, 0.03 * 0.0466);
  EXPECT_NEAR(CriticalGain(force, Mode::kAsPrinted).value, 0.0466, 0.03 * 0.0466);
}

}  // namespace
}  // namespace smc::steady
