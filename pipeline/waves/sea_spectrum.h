#pragma once
// The sea of the rebuilt wave model (docs/rebuilt.md; Chapter III of the thesis is not in
// the seed, so every choice below is a documented reconstruction).
//
// Spectrum: the two-parameter Bretschneider / ITTC spectrum in terms of the modal (peak)
// period T0 (ITTC 1978; Bales 1983 tabulates the sea states in the same form):
//   S(omega) = A omega^-5 exp(-B omega^-4)        [m^2 s],  omega in rad/s
//   A = (5/16) omega_p^4 Hs^2,  B = (5/4) omega_p^4,  omega_p = 2 pi / T0.
// Since (2 pi)^4 = 1558.55, A = 487.05 Hs^2 / T0^4 and B = 1948.2 / T0^4: the constants 487
// and 1949 of docs/rebuilt.md are these values rounded. The exact ones are used here
// because they make the variance exactly the definition of significant height:
//   m0 = integral_0^inf S d omega = A / (4 B) = Hs^2 / 16.
// (The rounded pair gives A/(4B) = 0.062468 Hs^2, 0.05 % low.) The cumulative distribution
// of the energy is closed form, which the realisation uses for exact bin energies:
//   integral_0^omega S d omega' / m0 = exp(-B omega^-4).
//
// Sea states (Bales 1983, North Atlantic, most probable modal period):
//   3: Hs = 0.88 m, T0 = 7.5 s;   4: Hs = 1.88 m, T0 = 8.8 s.
//
// Realisation: a random-phase sum of N components, deep water (k = omega^2 / g):
//   eta(X, t) = sum_i a_i cos(k_i X + omega_i t + phi_i)      [ft]
// with X (ft) measured against the direction the waves travel (a crest at X > 0 reaches X = 0
// later), so that a boat at X = u t heading into the waves sees head seas.
// Binning: N equal frequency bins of width d_omega = (omega_hi - omega_lo) / N over
// [omega_lo, omega_hi] = [0.5, 4] omega_p (defaults). Each component carries the exact energy
// of its bin, a_i^2 / 2 = m0 [F(upper edge) - F(lower edge)], where the first bin also takes
// the energy below omega_lo and the last the energy above omega_hi (0.49 % of m0 for 4 omega_p,
// 2e-9 below 0.5 omega_p), so that sum a_i^2 / 2 = Hs^2 / 16 exactly. Its frequency is drawn
// uniformly in the central `jitter_fraction` (default 80 %) of the bin, so that the record does
// not repeat with period 2 pi / d_omega and no two frequencies come closer than
// (1 - jitter_fraction) d_omega; its phase phi_i is uniform in [0, 2 pi).
// Random numbers: std::mt19937_64 seeded with `seed`; each 64-bit draw x maps to
// (x >> 11) 2^-53 in [0, 1) (portable, unlike std::uniform_real_distribution). For component
// i = 0 .. N-1 in order of frequency, the first draw is the frequency jitter, the second the
// phase.
#include <cmath>
#include <cstdint>
#include <span>
#include <numbers>
#include <string>
#include <vector>

#include "pipeline/common/schema.h"
#include "pipeline/common/units.h"

namespace smc::waves {

using units::kFeetPerMetre;
inline constexpr double kPi = std::numbers::pi;

struct SeaState {
  int number = 0;               // sea state number, 0 for a custom sea
  double hs_m = 0.0;            // significant wave height Hs (m)
  double modal_period_s = 0.0;  // modal (peak) period T0 (s)

  double PeakFrequencyRadS() const { return 2.0 * kPi / modal_period_s; }  // omega_p
  // "" when valid, otherwise a sentence naming the field, its value and the rule.
  std::string Validate() const;

  // The one field list (pipeline/common/schema.h): rules, cache key, JSON.
  static constexpr const char* kSchemaName = "SeaState";
  template <class Archive>
  void Serialize(Archive* a) {
    using schema::Check;
    a->Visit("number", &number);
    a->Visit("hs_m", &hs_m,
             Check([&] { return hs_m > 0.0 && std::isfinite(hs_m); }, "a finite significant height > 0 in m"));
    a->Visit("modal_period_s", &modal_period_s,
             Check([&] { return modal_period_s > 0.0 && std::isfinite(modal_period_s); },
                   "a finite modal period > 0 in s"));
  }
};

// Bales (1983) most probable North Atlantic sea states 3 and 4. Any other number throws
// std::invalid_argument naming the number and the tabulated ones.
SeaState SeaStateByNumber(int number);

// S(omega) in m^2 s (omega in rad/s, > 0).
double SpectralDensityM2S(const SeaState& sea, double omega_rad_s);
// Fraction of m0 below omega: exp(-B omega^-4) (0 at omega = 0).
double SpectrumCumulativeFraction(const SeaState& sea, double omega_rad_s);
// m0 = Hs^2 / 16 in m^2.
double SpectrumVarianceM2(const SeaState& sea);

struct WaveComponent {
  double omega_rad_s = 0.0;        // omega_i, absolute (earth-frame) frequency
  double wavenumber_per_ft = 0.0;  // k_i = omega_i^2 / g
  double amplitude_ft = 0.0;       // a_i
  double phase_rad = 0.0;          // phi_i
};

struct RealisationOptions {
  int components = 64;  // N
  std::uint64_t seed = 1;
  double band_low_over_peak = 0.5;   // omega_lo / omega_p
  double band_high_over_peak = 4.0;  // omega_hi / omega_p
  double jitter_fraction = 0.8;      // frequency uniform in this central part of its bin
  // "" when valid, otherwise a sentence naming the field, its value and the rule.
  std::string Validate() const;

  // The one field list (pipeline/common/schema.h): rules, YAML keys, cache key, JSON.
  static constexpr const char* kSchemaName = "RealisationOptions";
  template <class Archive>
  void Serialize(Archive* a) {
    using schema::Check;
    a->Visit("components", &components,
             Check([&] { return components >= 1; }, "a number of wave components >= 1"));
    a->Visit("seed", &seed);
    a->Visit("band_low_over_peak", &band_low_over_peak,
             Check([&] { return band_low_over_peak > 0.0; }, "a positive lower band edge omega_lo / omega_p"));
    a->Visit("band_high_over_peak", &band_high_over_peak,
             Check([&] { return band_high_over_peak > band_low_over_peak && std::isfinite(band_high_over_peak); },
                   "a finite upper band edge omega_hi / omega_p above band_low_over_peak"));
    a->Visit("jitter_fraction", &jitter_fraction,
             Check([&] { return jitter_fraction >= 0.0 && jitter_fraction <= 1.0; }, "a fraction in [0, 1]"));
  }
};

// The N components (ordered by frequency). g in ft/s^2. Throws std::invalid_argument on an
// invalid sea or options.
std::vector<WaveComponent> RealiseSea(const SeaState& sea, const RealisationOptions& options,
                                      double gravity_ft_s2);

// eta(X, t) = sum_i a_i cos(k_i X + omega_i t + phi_i) in ft (X in ft, see above).
double SurfaceElevationFt(std::span<const WaveComponent> components, double x_ft, double t_s);

// sum_i a_i^2 / 2 in ft^2: the variance of the realised elevation.
double RealisedVarianceFt2(std::span<const WaveComponent> components);

}  // namespace smc::waves
