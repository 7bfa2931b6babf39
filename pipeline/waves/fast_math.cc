#include "pipeline/waves/fast_math.h"

#include "pipeline/waves/fast_math_kernels.h"
#include "pipeline/waves/simd.h"

namespace smc::waves {
namespace {

// The clones (simd.h): the same bodies, vectorised for each instruction set.
void ExpSse2(const double* x, double* out, std::size_t n) { kernels::ExpArrayBody(x, out, n); }
__attribute__((target("avx2"))) void ExpAvx2(const double* x, double* out, std::size_t n) {
  kernels::ExpArrayBody(x, out, n);
}
__attribute__((target("avx512f"))) void ExpAvx512(const double* x, double* out, std::size_t n) {
  kernels::ExpArrayBody(x, out, n);
}

void SinCosSse2(const double* x, double* s, double* c, std::size_t n) {
  kernels::SinCosArrayBody(x, s, c, n);
}
__attribute__((target("avx2"))) void SinCosAvx2(const double* x, double* s, double* c, std::size_t n) {
  kernels::SinCosArrayBody(x, s, c, n);
}
__attribute__((target("avx512f"))) void SinCosAvx512(const double* x, double* s, double* c,
                                                     std::size_t n) {
  kernels::SinCosArrayBody(x, s, c, n);
}

}  // namespace

void ExpArray(const double* x, double* out, std::size_t n) {
  switch (ActiveSimdLevel()) {
    case SimdLevel::kAvx512: return ExpAvx512(x, out, n);
    case SimdLevel::kAvx2: return ExpAvx2(x, out, n);
    case SimdLevel::kSse2: break;
  }
  ExpSse2(x, out, n);
}

void SinCosArray(const double* x, double* s, double* c, std::size_t n) {
  switch (ActiveSimdLevel()) {
    case SimdLevel::kAvx512: return SinCosAvx512(x, s, c, n);
    case SimdLevel::kAvx2: return SinCosAvx2(x, s, c, n);
    case SimdLevel::kSse2: break;
  }
  SinCosSse2(x, s, c, n);
}

}  // namespace smc::waves
