// The control law of the chapter (pipeline/control/control_law.h) on a hand-made two-plane
// law: surfaces, the boundary-layer saturation (Eq. 147), the switching term, the plane
// limit (Eq. 188) and the two ways a feedforward enters (Eq. 189 / 222 vs u = K e + u_ff).
#include "pipeline/control/control_law.h"

#include <gtest/gtest.h>

#include <cstring>
#include <random>

#include "pipeline/control/compact_law.h"

namespace smc {
namespace {

ControlLaw TwoPlaneLaw() {
  ControlLaw law;
  law.family = LawFamily::kSlidingMode;
  law.planes = {kBow, kStern};
  law.S = Eigen::MatrixXd(4, 2);
  law.S << 1.0, 0.0,
           0.0, 2.0,
           0.5, 0.0,
           0.0, -1.0;
  law.K = Eigen::MatrixXd(2, 4);
  law.K << 0.1, 0.0, 0.0, 0.0,
           0.0, 0.0, 0.0, 0.2;
  law.Ks = Eigen::MatrixXd(2, 2);
  law.Ks << 1.0, 0.5,
            0.0, -2.0;
  law.eta = Eigen::Vector2d(0.3, 0.1);
  law.phi = Eigen::Vector2d(1.0, 0.5);
  law.delta_max_rad = 0.4;
  return law;
}

TEST(ControlLaw, SatSignIsLinearInsideTheLayerAndTheSignOutside) {
  EXPECT_EQ(SatSign(0.25), 0.25);
  EXPECT_EQ(SatSign(-1.0), -1.0);
  EXPECT_EQ(SatSign(3.0), 1.0);
  EXPECT_EQ(SatSign(-1e9), -1.0);
}

TEST(ControlLaw, SurfacesAreSTransposeEPlusTheOffset) {
  const ControlLaw law = TwoPlaneLaw();
  const double e[4] = {1.0, 2.0, 4.0, 3.0};
  double sigma[2];
  SlidingSurfaces(law, e, static_cast<const double*>(nullptr), sigma);
  EXPECT_DOUBLE_EQ(sigma[0], 1.0 + 0.5 * 4.0);  // 3
  EXPECT_DOUBLE_EQ(sigma[1], 2.0 * 2.0 - 3.0);  // 1
  const double offset[2] = {-0.5, 0.25};
  SlidingSurfaces(law, e, offset, sigma);
  EXPECT_DOUBLE_EQ(sigma[0], 2.5);
  EXPECT_DOUBLE_EQ(sigma[1], 1.25);
}

TEST(ControlLaw, ControlIsKePlusKsEtaSatSign) {
  const ControlLaw law = TwoPlaneLaw();
  const double e[4] = {1.0, 0.0, 0.0, 2.0};
  const double sigma[2] = {0.5, -4.0};  // inside the first layer, saturated in the second
  double u[2];
  UnclippedControl(law, e, sigma, u);
  // sat = [0.5 / 1, sign(-4 / 0.5)] = [0.5, -1]; Ks diag(eta) sat = [0.3*0.5 + 0.5*0.1*-1, -2*0.1*-1]
  EXPECT_DOUBLE_EQ(u[0], 0.1 * 1.0 + (0.15 - 0.05));
  EXPECT_DOUBLE_EQ(u[1], 0.2 * 2.0 + 0.2);
  const double branch[2] = {1.0, 1.0};  // the saturated steady-state branch replaces satsign
  UnclippedControl(law, e, sigma, u, branch);
  EXPECT_DOUBLE_EQ(u[0], 0.1 + 0.3 + 0.05);
  EXPECT_DOUBLE_EQ(u[1], 0.4 - 0.2);
}

TEST(ControlLaw, PlanesAreClippedToDeltaMax) {
  EXPECT_EQ(ClipPlane(0.5, 0.4), 0.4);
  EXPECT_EQ(ClipPlane(-0.5, 0.4), -0.4);
  EXPECT_EQ(ClipPlane(0.1, 0.4), 0.1);
  const ControlLaw law = TwoPlaneLaw();
  const double e[4] = {10.0, 0.0, 0.0, -10.0};  // large errors: both planes at the limit
  double planes[2];
  PlaneCommands(law, e, static_cast<const double*>(nullptr), planes);
  EXPECT_EQ(planes[kBow], 0.4);
  EXPECT_EQ(planes[kStern], -0.4);
}

TEST(ControlLaw, OneControlDrivesItsPlaneAndLeavesTheOtherAtZero) {
  ControlLaw law;
  law.family = LawFamily::kSlidingMode;
  law.planes = {kStern};
  law.S = Eigen::MatrixXd::Zero(4, 1);
  law.S(3, 0) = 1.0;
  law.K = Eigen::MatrixXd::Zero(1, 4);
  law.Ks = Eigen::MatrixXd::Constant(1, 1, -1.0);
  law.eta = Eigen::VectorXd::Constant(1, 0.2);
  law.phi = Eigen::VectorXd::Constant(1, 1.0);
  const double e[4] = {0.0, 0.0, 0.0, 0.5};
  double planes[2] = {9.0, 9.0};
  PlaneCommands(law, e, static_cast<const double*>(nullptr), planes);
  EXPECT_EQ(planes[kBow], 0.0);
  EXPECT_DOUBLE_EQ(planes[kStern], -0.2 * 0.5);
}

TEST(ControlLaw, FeedforwardEntersTheSurfaceForSlidingModeAndTheControlForStateFeedback) {
  ControlLaw smc = TwoPlaneLaw();
  smc.eta = Eigen::Vector2d(0.3, 0.0);
  const double e[4] = {0.0, 0.0, 0.0, 0.0};
  const double offset[2] = {0.25, 0.0};
  double planes[2];
  PlaneCommands(smc, e, offset, planes);
  EXPECT_DOUBLE_EQ(planes[kBow], 0.3 * 0.25);  // through sigma and satsign, not added to u
  ControlLaw sf = TwoPlaneLaw();
  sf.family = LawFamily::kStateFeedback;
  PlaneCommands(sf, e, offset, planes);
  EXPECT_DOUBLE_EQ(planes[kBow], 0.25);       // u = K e + u_ff
  EXPECT_DOUBLE_EQ(planes[kStern], 0.0);
}

// CompactLaw (compact_law.h), the simulator's copy of a law in fixed arrays, gives bit for bit
// the planes and surfaces of PlaneCommands<double> on random laws and errors: 1 and 2
// controls, 4 and 5 states, sliding mode and state feedback, with and without an offset.
ControlLaw RandomLaw(std::mt19937_64& rng, int controls, int states, LawFamily family) {
  std::uniform_real_distribution<double> any(-3.0, 3.0), positive(0.1, 2.0);
  ControlLaw law;
  law.family = family;
  law.planes = controls == 2 ? std::vector<int>{kBow, kStern} : std::vector<int>{kStern};
  law.S = Eigen::MatrixXd::NullaryExpr(states, controls, [&] { return any(rng); });
  law.K = Eigen::MatrixXd::NullaryExpr(controls, states, [&] { return any(rng); });
  law.Ks = Eigen::MatrixXd::NullaryExpr(controls, controls, [&] { return any(rng); });
  law.eta = Eigen::VectorXd::NullaryExpr(controls, [&] { return positive(rng); });
  law.phi = Eigen::VectorXd::NullaryExpr(controls, [&] { return positive(rng); });
  law.delta_max_rad = positive(rng);
  return law;
}

bool SameBits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

TEST(CompactLaw, GivesBitForBitThePlanesAndSurfacesOfPlaneCommands) {
  std::mt19937_64 rng(23);
  std::uniform_real_distribution<double> any(-3.0, 3.0);
  for (LawFamily family : {LawFamily::kSlidingMode, LawFamily::kStateFeedback})
    for (int controls : {1, 2})
      for (int states : {4, 5})
        for (int trial = 0; trial < 200; ++trial) {
          const ControlLaw law = RandomLaw(rng, controls, states, family);
          const CompactLaw compact(law);
          double e[5], offset[2] = {any(rng), any(rng)};
          for (double& v : e) v = any(rng);
          const double* offsets[2] = {nullptr, offset};
          for (const double* off : offsets) {
            double planes[2], planes_compact[2], sigma[2] = {0.0, 0.0}, sigma_compact[2] = {0.0, 0.0};
            PlaneCommands(law, e, off, planes);
            if (family == LawFamily::kSlidingMode) SlidingSurfaces(law, e, off, sigma);
            compact.PlaneCommands(e, off, planes_compact, sigma_compact);
            for (int j = 0; j < 2; ++j) {
              EXPECT_TRUE(SameBits(planes[j], planes_compact[j])) << planes[j] << " vs " << planes_compact[j];
              EXPECT_TRUE(SameBits(sigma[j], sigma_compact[j])) << sigma[j] << " vs " << sigma_compact[j];
            }
          }
        }
}

// A power-of-two phi (1 included) is applied by its exact inverse in CompactLaw: still bit for
// bit PlaneCommands<double>, with sigma / phi inside the boundary layer (|sigma / phi| < 1).
TEST(CompactLaw, GivesBitForBitThePlanesOfPlaneCommandsForPowerOfTwoPhi) {
  std::mt19937_64 rng(29);
  std::uniform_real_distribution<double> any(-3.0, 3.0);
  for (double phi : {1.0, 0.5, 2.0, 0.25, 4.0, 0.0009765625, 1024.0})
    for (int controls : {1, 2})
      for (int states : {4, 5})
        for (int trial = 0; trial < 100; ++trial) {
          ControlLaw law = RandomLaw(rng, controls, states, LawFamily::kSlidingMode);
          law.phi = Eigen::VectorXd::Constant(controls, phi);
          const CompactLaw compact(law);
          double e[5];
          for (double& v : e) v = any(rng) * phi / 50.0;  // |sigma| < phi mostly
          double planes[2], planes_compact[2], sigma[2] = {0.0, 0.0}, sigma_compact[2];
          const double* no_offset = nullptr;
          PlaneCommands(law, e, no_offset, planes);
          SlidingSurfaces(law, e, no_offset, sigma);
          compact.PlaneCommands(e, no_offset, planes_compact, sigma_compact);
          for (int j = 0; j < controls; ++j) {
            EXPECT_TRUE(SameBits(planes[j], planes_compact[j])) << planes[j] << " vs " << planes_compact[j];
            EXPECT_TRUE(SameBits(sigma[j], sigma_compact[j])) << sigma[j] << " vs " << sigma_compact[j];
          }
        }
}

}  // namespace
}  // namespace smc
