#pragma once
// Internal to pipeline/waves: the bodies of the array kernels of fast_math.h, always inlined
// into each instruction-set clone (fast_math.cc, table_kernels.cc; simd.h), so that one
// source gives the SSE2, AVX2 and AVX-512 versions. Include only from .cc files of the
// library (built with -ffp-contract=off: see simd.h).
#include <bit>
#include <cmath>
#include <cstddef>
#include <cstdint>

#include "pipeline/waves/fast_math.h"

#define SMC_WAVES_INLINE inline __attribute__((always_inline))

namespace smc::waves::kernels {

// Adding and subtracting 1.5 2^52 rounds a double of magnitude < 2^51 to the nearest
// integer; the low bits of the sum then hold that integer (two's complement).
constexpr double kRoundingShift = 6755399441055744.0;  // 0x1.8p52

constexpr double kExpRange = 700.0;
constexpr double kLog2E = 1.44269504088896338700e+00;
constexpr double kLn2Hi = 6.93147180369123816490e-01;  // ln 2, 32 leading bits: n ln2_hi exact
constexpr double kLn2Lo = 1.90821492927058770002e-10;

constexpr double kTwoOverPi = 6.36619772367581382433e-01;
constexpr double kPio2Part1 = 1.57079632673412561417e+00;  // pi/2 in three parts of 33 bits
constexpr double kPio2Part2 = 6.07710050630396597660e-11;
constexpr double kPio2Part3 = 2.02226624871116645580e-21;

// fdlibm __kernel_sin on |r| <= pi/4 (tail y = 0).
SMC_WAVES_INLINE double KernelSin(double r) {
  constexpr double S1 = -1.66666666666666324348e-01, S2 = 8.33333333332248946124e-03,
                   S3 = -1.98412698298579493134e-04, S4 = 2.75573137070700676789e-06,
                   S5 = -2.50507602534068634195e-08, S6 = 1.58969099521155010221e-10;
  const double z = r * r;
  const double p = S2 + z * (S3 + z * (S4 + z * (S5 + z * S6)));
  return r + z * r * (S1 + z * p);
}

// fdlibm __kernel_cos on |r| <= pi/4 (tail y = 0): 1 - z/2 + z^2 C(z), the leading subtraction
// compensated.
SMC_WAVES_INLINE double KernelCos(double r) {
  constexpr double C1 = 4.16666666666666019037e-02, C2 = -1.38888888888741095749e-03,
                   C3 = 2.48015872894767294178e-05, C4 = -2.75573143513906633035e-07,
                   C5 = 2.08757232129817482790e-09, C6 = -1.13596475577881948265e-11;
  const double z = r * r;
  const double p = z * (C1 + z * (C2 + z * (C3 + z * (C4 + z * (C5 + z * C6)))));
  const double hz = 0.5 * z;
  const double w = 1.0 - hz;
  return w + (((1.0 - w) - hz) + z * p);
}

// exp(r) on |r| <= ln 2 / 2: Taylor polynomial to degree 13 (Horner).
SMC_WAVES_INLINE double ExpReduced(double r) {
  double p = 1.0 / 6227020800.0;  // 1/13!
  p = 1.0 / 479001600.0 + r * p;
  p = 1.0 / 39916800.0 + r * p;
  p = 1.0 / 3628800.0 + r * p;
  p = 1.0 / 362880.0 + r * p;
  p = 1.0 / 40320.0 + r * p;
  p = 1.0 / 5040.0 + r * p;
  p = 1.0 / 720.0 + r * p;
  p = 1.0 / 120.0 + r * p;
  p = 1.0 / 24.0 + r * p;
  p = 1.0 / 6.0 + r * p;
  p = 0.5 + r * p;
  p = 1.0 + r * p;
  return 1.0 + r * p;
}


// Whether |x[i]| <= limit for every i (false for a NaN): one vectorised pass, so the
// element-wise libm fallbacks below are looked for only when some element needs one.
SMC_WAVES_INLINE bool AllWithin(const double* x, std::size_t n, double limit) {
  std::uint64_t outside = 0;
  for (std::size_t i = 0; i < n; ++i) outside |= !(std::fabs(x[i]) <= limit);
  return outside == 0;
}

SMC_WAVES_INLINE void ExpArrayBody(const double* x, double* out, std::size_t n) {
  for (std::size_t i = 0; i < n; ++i) {  // vectorised: no branches, no calls
    const double xc = x[i];  // |x| > kExpRange and NaN: replaced below
    const double shifted = xc * kLog2E + kRoundingShift;
    const double k = shifted - kRoundingShift;
    const double r = (xc - k * kLn2Hi) - k * kLn2Lo;
    const std::uint64_t bits = std::bit_cast<std::uint64_t>(shifted);
    const double scale = std::bit_cast<double>((bits + 1023u) << 52);  // 2^k, |k| <= 1010
    out[i] = ExpReduced(r) * scale;
  }
  if (!AllWithin(x, n, kExpRange)) {
    for (std::size_t i = 0; i < n; ++i) {
      if (!(std::fabs(x[i]) <= kExpRange)) out[i] = std::exp(x[i]);
    }
  }
}

SMC_WAVES_INLINE void SinCosArrayBody(const double* x, double* s, double* c, std::size_t n) {
  for (std::size_t i = 0; i < n; ++i) {  // vectorised: no branches, no calls
    const double shifted = x[i] * kTwoOverPi + kRoundingShift;
    const double k = shifted - kRoundingShift;
    const double r = ((x[i] - k * kPio2Part1) - k * kPio2Part2) - k * kPio2Part3;
    const std::uint64_t q = std::bit_cast<std::uint64_t>(shifted);  // quadrant in the low bits
    const std::uint64_t sb = std::bit_cast<std::uint64_t>(KernelSin(r));
    const std::uint64_t cb = std::bit_cast<std::uint64_t>(KernelCos(r));
    const std::uint64_t swap = 0u - (q & 1u);  // odd quadrant: sin and cos exchange
    const std::uint64_t sin_sign = (q & 2u) << 62;         // quadrants 2, 3: -sin
    const std::uint64_t cos_sign = ((q + 1u) & 2u) << 62;  // quadrants 1, 2: -cos
    s[i] = std::bit_cast<double>(((sb & ~swap) | (cb & swap)) ^ sin_sign);
    c[i] = std::bit_cast<double>(((cb & ~swap) | (sb & swap)) ^ cos_sign);
  }
  if (!AllWithin(x, n, kSinCosMaxArgument)) {
    for (std::size_t i = 0; i < n; ++i) {
      if (!(std::fabs(x[i]) <= kSinCosMaxArgument)) {
        s[i] = std::sin(x[i]);
        c[i] = std::cos(x[i]);
      }
    }
  }
}

}  // namespace smc::waves::kernels
