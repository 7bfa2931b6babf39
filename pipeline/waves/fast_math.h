#pragma once
// Array exp and sincos for the wave loads (docs/robustness.md): branch-free loops over plain
// arrays that the compiler vectorises (SSE2 on x86-64, two doubles per instruction), in
// place of one libm call per wave component. Same algorithms as fdlibm (Sun, 1993):
//
// exp(x): n = round(x / ln 2), r = (x - n ln2_hi) - n ln2_lo with |r| <= ln 2 / 2, exp(r) by
//   its Taylor polynomial to degree 13 (truncation r^14 / 14! < 4e-18 relative), times 2^n
//   built in the exponent bits. For |x| > 700 and non-finite x the element is computed by
//   std::exp instead. Error within 2 ulp of the exact value (tests/waves/fast_math_test.cc).
// sin(x), cos(x): n = round(x 2 / pi), r = x - n pi/2 in three parts of 33 bits (each product
//   n p_j exact for |n| < 2^20), |r| <= pi / 4, fdlibm's kernel polynomials __kernel_sin and
//   __kernel_cos (degree 13 and 14), the quadrant n mod 4 chosen by bit operations. Valid for
//   |x| <= kSinCosMaxArgument (1.6e6 rad, e.g. omega t for t up to 5e5 s); beyond, and for
//   non-finite x, the element is computed by std::sin / std::cos instead. Error within
//   2 ulp of sin and cos, absolute within 2^-53 near their zeros.
#include <cstddef>

namespace smc::waves {

inline constexpr double kSinCosMaxArgument = 1.6e6;

// out[i] = exp(x[i]) for i < n (x and out must not overlap).
void ExpArray(const double* x, double* out, std::size_t n);
// s[i] = sin(x[i]), c[i] = cos(x[i]) for i < n (x must overlap neither s nor c).
void SinCosArray(const double* x, double* s, double* c, std::size_t n);

}  // namespace smc::waves
