// WaveField::Orbital (issue 20, H1 of docs/sea_study.md): the volume-weighted fit of the incident
// vertical orbital velocity along the hull, against a direct sum over the hull's quadrature nodes.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "pipeline/common/units.h"
#include "pipeline/waves/wave_field.h"

namespace smc::waves {
namespace orbital {  // named: the test sources are one unity translation unit

TEST(WavesOrbital, MatchesTheDirectSumOverTheHull) {
  const double g = units::kStandardGravityFtS2;
  std::vector<WaveComponent> comps = {{0.7, 0.7 * 0.7 / g, 1.3, 0.4}, {1.1, 1.1 * 1.1 / g, 0.6, 2.1}};
  for (double heading : {kHeadSeasDeg, kBeamSeasDeg}) {
    WaveFieldOptions o;
    o.heading_deg = heading;
    o.speed_ft_s = 10.1269;
    const HullProfile hull = HullProfile::Cylinder(295.0, 17.0);
    const WaveField field(hull, comps, o, 1.9905, g);
    for (double theta : {0.0, 0.06}) {
      const double t = 17.3, z = 58.0;
      double up = 0.0, rot = 0.0, x2 = 0.0;
      for (std::size_t j = 0; j < hull.nodes_ft().size(); ++j) {
        const double x = hull.nodes_ft()[j], w = hull.area_weights_ft3()[j];
        double v = 0.0;
        for (const WaveComponent& c : comps) {
          const double kx = -c.wavenumber_per_ft * std::cos(heading * units::kDegToRad);
          const double psi = kx * (o.speed_ft_s.value() * t + x) + c.omega_rad_s * t + c.phase_rad;
          v -= c.omega_rad_s * c.amplitude_ft * std::exp(-c.wavenumber_per_ft * (z - x * std::sin(theta))) *
               std::sin(psi);
        }
        up += w * v;
        rot += w * x * v;
        x2 += w * x * x;
      }
      const OrbitalMotion m = field.Orbital(t, z, theta);
      EXPECT_NEAR(m.heave_up_ft_s, up / hull.volume_ft3(), 1e-6 * (std::abs(up / hull.volume_ft3()) + 1e-3));
      EXPECT_NEAR(m.pitch_bow_up_rad_s, rot / x2, 1e-6 * (std::abs(rot / x2) + 1e-5));
    }
  }
}

TEST(WavesOrbital, DecaysWithDepth) {
  const double g = units::kStandardGravityFtS2;
  WaveFieldOptions o;
  o.heading_deg = kBeamSeasDeg;
  o.speed_ft_s = 10.1269;
  const WaveField field(HullProfile::Cylinder(295.0, 17.0), {{0.8, 0.8 * 0.8 / g, 1.0, 1.0}}, o, 1.9905, g);
  const double k = 0.8 * 0.8 / g;
  const double a = field.Orbital(3.0, 50.0, 0.0).heave_up_ft_s, b = field.Orbital(3.0, 60.0, 0.0).heave_up_ft_s;
  EXPECT_NEAR(b / a, std::exp(-k * 10.0), 1e-9);
}

}  // namespace orbital
}  // namespace smc::waves
