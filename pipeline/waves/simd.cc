#include "pipeline/waves/simd.h"

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace smc::waves {
namespace {

SimdLevel Detect() {
#if defined(__x86_64__) && defined(__GNUC__)
  __builtin_cpu_init();
  if (__builtin_cpu_supports("avx512f")) return SimdLevel::kAvx512;
  if (__builtin_cpu_supports("avx2")) return SimdLevel::kAvx2;
#endif
  return SimdLevel::kSse2;
}

// SMC_SIMD when set and valid (a note on stderr, once, when it is not), else the CPU's level.
SimdLevel FromEnvironment(SimdLevel supported) {
  const char* env = std::getenv("SMC_SIMD");
  if (env == nullptr || *env == '\0') return supported;
  for (const SimdLevel l : {SimdLevel::kSse2, SimdLevel::kAvx2, SimdLevel::kAvx512})
    if (std::strcmp(env, ToString(l)) == 0) return std::min(l, supported);
  std::fprintf(stderr, "SMC_SIMD=%s ignored: expected sse2, avx2 or avx512\n", env);
  return supported;
}

std::atomic<int>& Active() {
  static std::atomic<int> level{static_cast<int>(FromEnvironment(SupportedSimdLevel()))};
  return level;
}

}  // namespace

SimdLevel SupportedSimdLevel() {
  static const SimdLevel level = Detect();
  return level;
}

SimdLevel ActiveSimdLevel() { return static_cast<SimdLevel>(Active().load(std::memory_order_relaxed)); }

SimdLevel SetSimdLevel(SimdLevel wanted) {
  const SimdLevel level = std::min(wanted, SupportedSimdLevel());
  Active().store(static_cast<int>(level), std::memory_order_relaxed);
  return level;
}

const char* ToString(SimdLevel level) {
  switch (level) {
    case SimdLevel::kAvx512: return "avx512";
    case SimdLevel::kAvx2: return "avx2";
    case SimdLevel::kSse2: break;
  }
  return "sse2";
}

}  // namespace smc::waves
