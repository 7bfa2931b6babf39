#include "pipeline/waves/hull_profile.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include "models/model_loader.h"
#include "pipeline/waves/sea_spectrum.h"
#include "tests/support/model_fixture.h"

namespace smc::waves {
namespace {

using test_support::Model6kt;

TEST(WavesHull, CylinderQuadratureIsExact) {
  const HullProfile h = HullProfile::Cylinder(100.0, 5.0);
  EXPECT_NEAR(h.volume_ft3(), kPi * 25.0 * 100.0, 1e-9);
  EXPECT_NEAR(h.centroid_ft(), 0.0, 1e-12);
  double x2 = 0.0;
  for (std::size_t j = 0; j < h.nodes_ft().size(); ++j)
    x2 += h.area_weights_ft3()[j] * h.nodes_ft()[j] * h.nodes_ft()[j];
  EXPECT_NEAR(x2 / (kPi * 25.0 * 100.0 * 100.0 * 100.0 / 12.0), 1.0, 1e-12);
}

TEST(WavesHull, SuboffOffsetsAreContinuous) {
  EXPECT_DOUBLE_EQ(SuboffModelRadiusFraction(0.0), 0.0);
  EXPECT_NEAR(SuboffModelRadiusFraction(3.333333 - 1e-9), 1.0, 1e-6);
  EXPECT_NEAR(SuboffModelRadiusFraction(10.645833 + 1e-9), 1.0, 1e-6);
  // Afterbody meets the cap at rh = 0.1175; the cap closes at the stern.
  EXPECT_NEAR(SuboffModelRadiusFraction(13.979167 - 1e-9), 0.1175, 1e-6);
  EXPECT_NEAR(SuboffModelRadiusFraction(13.979167 + 1e-9), 0.1175, 1e-6);
  EXPECT_NEAR(SuboffModelRadiusFraction(14.291667 - 1e-9), 0.0, 1e-3);
  for (double x = 0.01; x < 14.29; x += 0.01) {
    const double r = SuboffModelRadiusFraction(x);
    EXPECT_GE(r, 0.0);
    EXPECT_LE(r, 1.0 + 1e-12) << x;
  }
}

// 2 rho V = disturbance_inertia(0, 0) = 8.6e5 slug (docs/model.md, docs/rebuilt.md) gives a hull
// of about 295 ft with L/D = 8.6 and its centre of buoyancy at the station origin.
TEST(WavesHull, SuboffSizedToTheHeaveInertia) {
  const SuboffModel m = Model6kt();
  const HullProfile h = HullProfile::SuboffForHeaveInertia(m.hull, m.disturbance_inertia(0, 0));
  const double rho = m.hull.water_density_slug_ft3;
  EXPECT_NEAR(2.0 * rho * h.volume_ft3() / 8.6e5, 1.0, 1e-12);
  EXPECT_NEAR(h.length_ft(), 295.3, 0.1);
  EXPECT_NEAR(h.length_ft() / (2.0 * h.max_radius_ft()), 8.6, 1e-9);
  EXPECT_NEAR(h.centroid_ft(), 0.0, 1e-9 * h.length_ft());
  // Parallel middle body from 23 % to 74 % of the length aft of the nose.
  const double L = h.length_ft(), nose = h.x_fwd_ft();
  EXPECT_NEAR(h.RadiusFt(nose - 0.5 * L), h.max_radius_ft(), 1e-12);
  EXPECT_NEAR(h.RadiusFt(nose - 0.2301 * L), h.max_radius_ft(), 1e-3);
  EXPECT_LT(h.RadiusFt(nose - 0.20 * L), h.max_radius_ft());
  EXPECT_LT(h.RadiusFt(nose - 0.75 * L), h.max_radius_ft());
  EXPECT_DOUBLE_EQ(h.RadiusFt(nose + 1.0), 0.0);
}

TEST(WavesHull, BadGeometryThrowsWithASentence) {
  try {
    HullProfile::Cylinder(-1.0, 2.0);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("length -1 ft"), std::string::npos) << e.what();
  }
  HullShape bad;
  bad.bow_end_fraction = 0.8;
  EXPECT_THROW(HullProfile::Suboff(bad, 100.0), std::invalid_argument);
}

}  // namespace
}  // namespace smc::waves
