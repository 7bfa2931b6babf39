#include "pipeline/waves/sea_spectrum.h"

#include <cmath>
#include <random>
#include <sstream>
#include <stdexcept>

namespace smc::waves {
namespace {

// A = 5/16 omega_p^4 Hs^2 and B = 5/4 omega_p^4 (487.05 Hs^2/T0^4 and 1948.2/T0^4).
double CoefficientB(const SeaState& sea) {
  const double wp = sea.PeakFrequencyRadS();
  return 1.25 * wp * wp * wp * wp;
}

double CoefficientA(const SeaState& sea) {
  const double wp = sea.PeakFrequencyRadS();
  return 0.3125 * wp * wp * wp * wp * sea.hs_m * sea.hs_m;
}

// Portable uniform in [0, 1): the top 53 bits of one mt19937_64 draw.
double Uniform01(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

}  // namespace

std::string SeaState::Validate() const { return schema::Validate(*this); }

SeaState SeaStateByNumber(int number) {
  switch (number) {
    case 3:
      return SeaState{3, 0.88, 7.5};
    case 4:
      return SeaState{4, 1.88, 8.8};
    default:
      throw std::invalid_argument("sea state " + std::to_string(number) +
                                  " is not tabulated; the known sea states are 3 and 4");
  }
}

double SpectralDensityM2S(const SeaState& sea, double omega_rad_s) {
  if (omega_rad_s <= 0.0) return 0.0;
  const double w4 = omega_rad_s * omega_rad_s * omega_rad_s * omega_rad_s;
  return CoefficientA(sea) / (w4 * omega_rad_s) * std::exp(-CoefficientB(sea) / w4);
}

double SpectrumCumulativeFraction(const SeaState& sea, double omega_rad_s) {
  if (omega_rad_s <= 0.0) return 0.0;
  const double w4 = omega_rad_s * omega_rad_s * omega_rad_s * omega_rad_s;
  return std::exp(-CoefficientB(sea) / w4);
}

double SpectrumVarianceM2(const SeaState& sea) { return sea.hs_m * sea.hs_m / 16.0; }

std::string RealisationOptions::Validate() const { return schema::Validate(*this); }

std::vector<WaveComponent> RealiseSea(const SeaState& sea, const RealisationOptions& options,
                                      double gravity_ft_s2) {
  if (const std::string why = sea.Validate(); !why.empty()) throw std::invalid_argument(why);
  if (const std::string why = options.Validate(); !why.empty()) throw std::invalid_argument(why);
  if (!(gravity_ft_s2 > 0.0)) throw std::invalid_argument("gravity_ft_s2 must be > 0");

  const int n = options.components;
  const double wp = sea.PeakFrequencyRadS();
  const double w_lo = options.band_low_over_peak * wp;
  const double w_hi = options.band_high_over_peak * wp;
  const double dw = (w_hi - w_lo) / n;
  const double m0_ft2 = SpectrumVarianceM2(sea) * kFeetPerMetre * kFeetPerMetre;

  std::mt19937_64 rng(options.seed);
  std::vector<WaveComponent> out(n);
  for (int i = 0; i < n; ++i) {
    const double lower = (i == 0) ? 0.0 : SpectrumCumulativeFraction(sea, w_lo + i * dw);
    const double upper = (i == n - 1) ? 1.0 : SpectrumCumulativeFraction(sea, w_lo + (i + 1) * dw);
    const double jitter = options.jitter_fraction * (Uniform01(rng) - 0.5);
    const double phase = 2.0 * kPi * Uniform01(rng);
    WaveComponent& c = out[i];
    c.omega_rad_s = w_lo + (i + 0.5 + jitter) * dw;
    c.wavenumber_per_ft = c.omega_rad_s * c.omega_rad_s / gravity_ft_s2;
    c.amplitude_ft = std::sqrt(2.0 * m0_ft2 * (upper - lower));
    c.phase_rad = phase;
  }
  return out;
}

double SurfaceElevationFt(std::span<const WaveComponent> components, double x_ft, double t_s) {
  double eta = 0.0;
  for (const WaveComponent& c : components) {
    eta +=
        c.amplitude_ft * std::cos(c.wavenumber_per_ft * x_ft + c.omega_rad_s * t_s + c.phase_rad);
  }
  return eta;
}

double RealisedVarianceFt2(std::span<const WaveComponent> components) {
  double v = 0.0;
  for (const WaveComponent& c : components) v += 0.5 * c.amplitude_ft * c.amplitude_ft;
  return v;
}

}  // namespace smc::waves
