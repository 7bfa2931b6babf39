#pragma once
// Run-time choice of the instruction set of the wave kernels (docs/robustness.md): fast_math.h
// and table_kernels.h are compiled for SSE2 (every x86-64), AVX2 and AVX-512F, and each call
// runs the widest one this CPU supports. The three give BIT-IDENTICAL results: the kernels are
// element-wise (component by component) with every sum in the same order, and the library is
// built with -ffp-contract=off, so no multiply-add is fused on any level (AVX2 and AVX-512
// only widen the vectors; tests/waves/simd_test.cc compares them bit for bit). A run's numbers
// therefore do not depend on the machine's vector width.
//
// The environment variable SMC_SIMD (sse2, avx2 or avx512) caps the level for a process (a
// level the CPU lacks is never used); SetSimdLevel caps it within one (tests, benchmarks).
namespace smc::waves {

enum class SimdLevel { kSse2 = 0, kAvx2 = 1, kAvx512 = 2 };

// The widest level of this CPU (AVX-512 needs avx512f, AVX2 needs avx2).
SimdLevel SupportedSimdLevel();
// The level the kernels use now: min(SupportedSimdLevel(), SMC_SIMD, the last SetSimdLevel).
SimdLevel ActiveSimdLevel();
// Caps the level at `wanted` (never above SupportedSimdLevel()); returns the level now active.
SimdLevel SetSimdLevel(SimdLevel wanted);
// "sse2", "avx2", "avx512".
const char* ToString(SimdLevel level);

}  // namespace smc::waves
