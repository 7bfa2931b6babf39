// Feedforward offsets (feedforward_offsets.h): each offset must make the settled law's
// steady-state equation (Eq. 178 with S_f) hold, checked by putting the numbers back into
// delta = K_w w + K_th theta + K_z z + Ks eta (S_w w + S_th theta + S_z z + S_f) / phi.
#include "pipeline/simulate/feedforward_offsets.h"

#include <gtest/gtest.h>

namespace smc::sim {
namespace {

ControlLaw HandLaw() {
  ControlLaw law;
  law.planes = {1};
  law.S = Eigen::MatrixXd(4, 1);
  law.S << 0.7, 0.9, -2.0, 0.05;  // w, q, theta, z
  law.K = Eigen::MatrixXd(1, 4);
  law.K << 0.3, 1.1, -0.8, 0.02;
  law.Ks = Eigen::MatrixXd::Constant(1, 1, -1.6);
  law.eta = Eigen::VectorXd::Constant(1, 1.0);
  law.phi = Eigen::VectorXd::Constant(1, 0.25);
  return law;
}

// delta the settled law commands at (w, theta, z) with offset S_f (q = 0).
double LawDelta(const ControlLaw& l, double eta, double w, double theta, double z, double S_f) {
  const double sigma = l.S(0, 0) * w + l.S(2, 0) * theta + l.S(3, 0) * z + S_f;
  return l.K(0, 0) * w + l.K(0, 2) * theta + l.K(0, 3) * z + l.Ks(0, 0) * eta * sigma / l.phi(0);
}

TEST(FeedforwardOffsets, NonlinearOffsetHoldsTheSettledStateAtZeroDepth) {
  const ControlLaw law = HandLaw();
  const SteadyStateValues settled{0.12, -0.03, 0.08, 0.0, 0.0};
  const double eta = 0.9;
  const FeedforwardOffset f = NonlinearFeedforward(law, eta, settled);
  EXPECT_EQ(f.kind, FeedforwardKind::kConstantOffset);
  EXPECT_NEAR(LawDelta(law, eta, settled.w_ft_s, settled.theta_rad, 0.0, f.S_f),
              settled.delta_stern_rad, 1e-12);
  EXPECT_EQ(f.z_settled_ft, 0.0);
  // A different gain needs a different offset (S_f scales the switching term).
  EXPECT_NE(NonlinearFeedforward(law, 2 * eta, settled).S_f, f.S_f);
  const Feedforward sim = f.ToFeedforward();
  EXPECT_EQ(sim.kind, FeedforwardKind::kConstantOffset);
  ASSERT_EQ(sim.sigma_offset.size(), 1);
  EXPECT_EQ(sim.sigma_offset(0), f.S_f);
}

TEST(FeedforwardOffsets, SettledDepthSolvesTheLawForZ) {
  const ControlLaw law = HandLaw();
  const SteadyStateValues settled{0.12, -0.03, 0.08, 0.0, 0.0};
  const double eta = 0.9, S_f = 0.011;
  const double z = SettledDepthWithOffset_ft(law, eta, settled, S_f);
  EXPECT_NEAR(LawDelta(law, eta, settled.w_ft_s, settled.theta_rad, z, S_f),
              settled.delta_stern_rad, 1e-12);
  // With the nonlinear offset the settled depth is zero.
  EXPECT_NEAR(SettledDepthWithOffset_ft(law, eta, settled, OffsetFromSettled(law, eta, settled)),
              0.0, 1e-12);
}

TEST(FeedforwardOffsets, LinearFormIsTheOffsetPerUnitDisturbance) {
  const ControlLaw law = HandLaw();
  const SteadyStateValues unit_F{0.4, -0.01, 0.02, 0.0, 0.0}, unit_M{-0.2, 0.3, -0.5, 0.0, 0.0};
  const SteadyStateValues settled{0.12, -0.03, 0.08, 0.0, 0.0};
  const double eta = 0.9, F_d = 0.03, M_d = -0.002;
  const FeedforwardOffset f = LinearFeedforward(law, eta, unit_F, unit_M, F_d, M_d, settled);
  EXPECT_EQ(f.kind, FeedforwardKind::kDisturbanceGain);
  EXPECT_EQ(f.G(0), OffsetFromSettled(law, eta, unit_F));  // Eq. 192
  EXPECT_EQ(f.G(1), OffsetFromSettled(law, eta, unit_M));  // Eq. 193
  EXPECT_NEAR(f.S_f, f.G(0) * F_d + f.G(1) * M_d, 1e-15);  // Eq. 191
  ASSERT_TRUE(f.z_settled_ft.has_value());
  EXPECT_NEAR(LawDelta(law, eta, settled.w_ft_s, settled.theta_rad, *f.z_settled_ft, f.S_f),
              settled.delta_stern_rad, 1e-12);
  EXPECT_FALSE(LinearFeedforward(law, eta, unit_F, unit_M, F_d, M_d, std::nullopt)
                   .z_settled_ft.has_value());
  const Feedforward sim = f.ToFeedforward();
  ASSERT_EQ(sim.gain.rows(), 1);
  ASSERT_EQ(sim.gain.cols(), 2);
  EXPECT_EQ(sim.gain(0, 1), f.G(1));
}

}  // namespace
}  // namespace smc::sim
