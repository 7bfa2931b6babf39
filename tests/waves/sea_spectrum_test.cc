#include "pipeline/waves/sea_spectrum.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>
#include <string>

#include "pipeline/common/units.h"

namespace smc::waves {
namespace {

// Integral of S over (0, inf) by the composite Simpson rule in omega on [0.05, 40] rad/s.
double IntegrateSpectrum(const SeaState& sea) {
  const int n = 200000;
  const double a = 0.05, b = 40.0, h = (b - a) / n;
  double sum = SpectralDensityM2S(sea, a) + SpectralDensityM2S(sea, b);
  for (int i = 1; i < n; ++i) sum += (i % 2 ? 4.0 : 2.0) * SpectralDensityM2S(sea, a + i * h);
  return sum * h / 3.0;
}

TEST(WavesSpectrum, SeaStatesOfBales1983) {
  const SeaState s3 = SeaStateByNumber(3), s4 = SeaStateByNumber(4);
  EXPECT_EQ(s3.number, 3);
  EXPECT_DOUBLE_EQ(s3.hs_m, 0.88);
  EXPECT_DOUBLE_EQ(s3.modal_period_s, 7.5);
  EXPECT_EQ(s4.number, 4);
  EXPECT_DOUBLE_EQ(s4.hs_m, 1.88);
  EXPECT_DOUBLE_EQ(s4.modal_period_s, 8.8);
}

TEST(WavesSpectrum, UnknownSeaStateNamesTheNumber) {
  try {
    SeaStateByNumber(6);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("sea state 6 is not tabulated"), std::string::npos);
  }
}

TEST(WavesSpectrum, VarianceIntegratesToHsSquaredOver16) {
  for (int n : {3, 4}) {
    const SeaState sea = SeaStateByNumber(n);
    const double m0 = sea.hs_m * sea.hs_m / 16.0;
    EXPECT_NEAR(IntegrateSpectrum(sea) / m0, 1.0, 0.01) << "sea state " << n;
    EXPECT_DOUBLE_EQ(SpectrumVarianceM2(sea), m0);
  }
  const SeaState custom{0, 3.0, 11.0};
  EXPECT_NEAR(IntegrateSpectrum(custom) / (9.0 / 16.0), 1.0, 0.01);
}

// The printed constants are (5/16)(2 pi)^4 = 487.05 and (5/4)(2 pi)^4 = 1948.2 rounded (the
// printed 1949 is 0.8 high); the printed pair gives m0 = 0.99949 Hs^2 / 16, and S within 0.2 %
// of the exact one over the energetic band omega_p .. 3 omega_p.
TEST(WavesSpectrum, PrintedConstantsAreTheRoundedExactOnes) {
  const double two_pi4 = std::pow(2.0 * kPi, 4);
  EXPECT_NEAR(5.0 / 16.0 * two_pi4, 487.0, 0.06);
  EXPECT_NEAR(5.0 / 4.0 * two_pi4, 1949.0, 0.9);
  EXPECT_NEAR(487.0 / (4.0 * 1949.0) * 16.0, 0.99949, 1e-5);
  const SeaState sea = SeaStateByNumber(4);
  const double t4 = std::pow(sea.modal_period_s, 4);
  const double wp = sea.PeakFrequencyRadS();
  for (double w = wp; w <= 3.0 * wp; w += 0.1 * wp) {
    const double printed = 487.0 * sea.hs_m * sea.hs_m / t4 * std::pow(w, -5) *
                           std::exp(-1949.0 / t4 * std::pow(w, -4));
    EXPECT_NEAR(SpectralDensityM2S(sea, w) / printed, 1.0, 2e-3) << "omega " << w;
  }
}

TEST(WavesSpectrum, CumulativeFractionIsTheIntegral) {
  const SeaState sea = SeaStateByNumber(3);
  const double w = 1.1, n = 100000, h = w / n;
  double sum = 0.0;
  for (int i = 0; i < n; ++i) sum += SpectralDensityM2S(sea, (i + 0.5) * h) * h;
  EXPECT_NEAR(sum / SpectrumVarianceM2(sea), SpectrumCumulativeFraction(sea, w), 1e-6);
}

TEST(WavesRealisation, ComponentVarianceIsExactlyHsSquaredOver16) {
  for (int n : {3, 4}) {
    const SeaState sea = SeaStateByNumber(n);
    const auto comps = RealiseSea(sea, RealisationOptions{}, units::kStandardGravityFtS2);
    ASSERT_EQ(comps.size(), 64u);
    const double m0_ft2 = SpectrumVarianceM2(sea) * kFeetPerMetre * kFeetPerMetre;
    EXPECT_NEAR(RealisedVarianceFt2(comps) / m0_ft2, 1.0, 1e-12);
    for (const WaveComponent& c : comps) {
      EXPECT_DOUBLE_EQ(c.wavenumber_per_ft, c.omega_rad_s * c.omega_rad_s / units::kStandardGravityFtS2);
      EXPECT_GE(c.phase_rad, 0.0);
      EXPECT_LT(c.phase_rad, 2.0 * kPi);
    }
  }
}

// Frequencies are ordered, inside [0.5, 4] omega_p, and no closer than 0.2 bin widths.
TEST(WavesRealisation, FrequenciesStayInTheCentreOfTheirBins) {
  const SeaState sea = SeaStateByNumber(3);
  const RealisationOptions o;
  const auto comps = RealiseSea(sea, o, units::kStandardGravityFtS2);
  const double wp = sea.PeakFrequencyRadS();
  const double dw = (o.band_high_over_peak - o.band_low_over_peak) * wp / o.components;
  for (std::size_t i = 0; i < comps.size(); ++i) {
    const double centre = o.band_low_over_peak * wp + (i + 0.5) * dw;
    EXPECT_LE(std::abs(comps[i].omega_rad_s - centre), 0.4 * dw + 1e-12) << i;
    if (i > 0) {
      EXPECT_GE(comps[i].omega_rad_s - comps[i - 1].omega_rad_s, 0.2 * dw - 1e-12);
    }
  }
}

// A long record at one point has the variance Hs^2 / 16. The sample variance of a sum of
// sinusoids differs from sum a_i^2 / 2 by cross terms of order a_i a_j / (|w_i - w_j| T);
// with N = 64 the closest pair is >= 0.2 bin widths (9e-3 rad/s for sea state 3) apart, so
// over T = 20000 s each such term is below 1 % of a_i a_j and the sum stays well inside 2 %.
// Sampling at 0.25 s is far below the Nyquist interval of the highest component (0.9 s).
TEST(WavesRealisation, SampledElevationVarianceIsHsSquaredOver16) {
  for (int n : {3, 4}) {
    const SeaState sea = SeaStateByNumber(n);
    const auto comps = RealiseSea(sea, RealisationOptions{}, units::kStandardGravityFtS2);
    const double dt = 0.25;
    const int samples = 80000;
    double sum = 0.0, sum2 = 0.0;
    for (int i = 0; i < samples; ++i) {
      const double eta = SurfaceElevationFt(comps, 0.0, i * dt);
      sum += eta;
      sum2 += eta * eta;
    }
    const double mean = sum / samples;
    const double var = sum2 / samples - mean * mean;
    const double m0_ft2 = SpectrumVarianceM2(sea) * kFeetPerMetre * kFeetPerMetre;
    EXPECT_NEAR(var / m0_ft2, 1.0, 0.02) << "sea state " << n;
  }
}

TEST(WavesRealisation, SameSeedSameSeaOtherSeedOtherSea) {
  const SeaState sea = SeaStateByNumber(4);
  RealisationOptions o;
  o.seed = 7;
  const auto a = RealiseSea(sea, o, units::kStandardGravityFtS2);
  const auto b = RealiseSea(sea, o, units::kStandardGravityFtS2);
  o.seed = 8;
  const auto c = RealiseSea(sea, o, units::kStandardGravityFtS2);
  int differing_phases = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].omega_rad_s, b[i].omega_rad_s);
    EXPECT_EQ(a[i].phase_rad, b[i].phase_rad);
    EXPECT_EQ(a[i].amplitude_ft, b[i].amplitude_ft);
    if (a[i].phase_rad != c[i].phase_rad) ++differing_phases;
  }
  EXPECT_EQ(differing_phases, static_cast<int>(a.size()));
}

// std::mt19937_64 is fully specified: the first components for seed 1 are the same on every
// platform, so the realisation is portable.
TEST(WavesRealisation, PortableUniformMapping) {
  std::mt19937_64 rng(1);
  const double u0 = static_cast<double>(rng() >> 11) * 0x1.0p-53;
  const auto comps = RealiseSea(SeaStateByNumber(3), RealisationOptions{}, units::kStandardGravityFtS2);
  const double wp = SeaStateByNumber(3).PeakFrequencyRadS();
  const double dw = 3.5 * wp / 64;
  EXPECT_DOUBLE_EQ(comps[0].omega_rad_s, 0.5 * wp + (0.5 + 0.8 * (u0 - 0.5)) * dw);
}

TEST(WavesRealisation, InvalidOptionsNameTheField) {
  RealisationOptions o;
  o.components = 0;
  try {
    RealiseSea(SeaStateByNumber(3), o, units::kStandardGravityFtS2);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("components = 0"), std::string::npos) << e.what();
  }
  try {
    RealiseSea(SeaState{0, -1.0, 8.0}, RealisationOptions{}, units::kStandardGravityFtS2);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("hs_m = -1"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace smc::waves
