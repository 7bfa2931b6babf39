// The AVX2 and AVX-512 clones of the wave kernels (simd.h) give the SSE2 numbers bit for bit:
// the array exp and sincos, and whole wave fields (the table, the libm and the vectorised
// loads, the slowly varying second order, fields sharing a table through WithPhases). A
// fused multiply-add (contraction) or a reordered sum on one level would fail these.
#include "pipeline/waves/simd.h"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "models/model_loader.h"
#include "pipeline/waves/fast_math.h"
#include "pipeline/waves/wave_field.h"

namespace smc::waves {
namespace {

// Restores the level active before the test.
class SimdLevels : public ::testing::Test {
 protected:
  void SetUp() override { before_ = ActiveSimdLevel(); }
  void TearDown() override { SetSimdLevel(before_); }
  // Every level up to the CPU's (SSE2 first: the reference).
  static std::vector<SimdLevel> Levels() {
    std::vector<SimdLevel> out;
    for (const SimdLevel l : {SimdLevel::kSse2, SimdLevel::kAvx2, SimdLevel::kAvx512})
      if (l <= SupportedSimdLevel()) out.push_back(l);
    return out;
  }

 private:
  SimdLevel before_ = SimdLevel::kSse2;
};

std::vector<std::uint64_t> Bits(const std::vector<double>& v) {
  std::vector<std::uint64_t> out;
  for (double x : v) out.push_back(std::bit_cast<std::uint64_t>(x));
  return out;
}

// Arguments over the kernels' ranges, their edges and beyond (libm fallback), in arrays of
// every length 1 to 40 (vector bodies and remainders of each width).
std::vector<double> Arguments(double lo, double hi) {
  std::mt19937_64 g(2026);
  std::vector<double> x;
  for (int i = 0; i < 20000; ++i) x.push_back(lo + (hi - lo) * ((g() >> 11) * 0x1.0p-53));
  const double inf = std::numeric_limits<double>::infinity();
  for (double e : {0.0, -0.0, 700.0, -700.0, 700.5, -745.5, 1.6e6, -1.6e6, 1.7e6, inf, -inf,
                   std::numeric_limits<double>::quiet_NaN(), 1e-300, -1e-310})
    x.push_back(e);
  return x;
}

TEST_F(SimdLevels, LevelIsCappedAtTheCpu) {
  EXPECT_EQ(SetSimdLevel(SimdLevel::kSse2), SimdLevel::kSse2);
  EXPECT_EQ(ActiveSimdLevel(), SimdLevel::kSse2);
  EXPECT_EQ(SetSimdLevel(SimdLevel::kAvx512), SupportedSimdLevel());
  EXPECT_EQ(ActiveSimdLevel(), SupportedSimdLevel());
  EXPECT_STREQ(ToString(SimdLevel::kAvx2), "avx2");
  RecordProperty("supported", ToString(SupportedSimdLevel()));
}

TEST_F(SimdLevels, ArrayKernelsAreBitIdenticalOnEveryLevel) {
  for (const auto& [lo, hi] : {std::pair{-750.0, 750.0}, std::pair{-1.0, 1.0}, std::pair{-2e6, 2e6}}) {
    const std::vector<double> x = Arguments(lo, hi);
    std::vector<std::vector<std::uint64_t>> exp_bits, sin_bits, cos_bits;
    for (const SimdLevel level : Levels()) {
      SetSimdLevel(level);
      std::vector<double> e(x.size()), s(x.size()), c(x.size());
      for (std::size_t at = 0, len = 1; at < x.size(); at += len, len = len % 40 + 1) {
        const std::size_t m = std::min(len, x.size() - at);
        ExpArray(&x[at], &e[at], m);
        SinCosArray(&x[at], &s[at], &c[at], m);
      }
      exp_bits.push_back(Bits(e));
      sin_bits.push_back(Bits(s));
      cos_bits.push_back(Bits(c));
    }
    for (std::size_t l = 1; l < exp_bits.size(); ++l) {
      EXPECT_EQ(exp_bits[l], exp_bits[0]) << ToString(Levels()[l]) << " exp on [" << lo << ", " << hi << "]";
      EXPECT_EQ(sin_bits[l], sin_bits[0]) << ToString(Levels()[l]) << " sin";
      EXPECT_EQ(cos_bits[l], cos_bits[0]) << ToString(Levels()[l]) << " cos";
    }
  }
}

// All six loads of fields built and evaluated on one level, at points over depths, times and
// pitches across the whole table (and beyond it: the quadrature).
std::vector<std::uint64_t> FieldLoadBits(const SuboffModel& model, int sea_state, double heading_deg,
                                         int components, bool vectorised, bool slowly_varying) {
  WaveFieldOptions o;
  o.heading_deg = heading_deg;
  o.realisation.components = components;
  o.realisation.seed = 11;
  o.vectorised_loads = vectorised;
  o.slowly_varying_suction = slowly_varying;
  const WaveField field(model, SeaStateByNumber(sea_state), o);
  std::vector<double> phases;
  for (std::size_t i = 0; i < field.components().size(); ++i) phases.push_back(0.61 * i);
  const auto shared = field.WithPhases(phases);
  std::vector<double> v;
  std::mt19937_64 g(5);
  auto uniform = [&g](double lo, double hi) { return lo + (hi - lo) * ((g() >> 11) * 0x1.0p-53); };
  for (int i = 0; i < 300; ++i) {
    const double t = uniform(0.0, 1000.0), z = uniform(0.0, 120.0), theta = uniform(-0.65, 0.65);
    for (const WaveField* f : {&field, shared.get()}) {
      const WaveLoads l = f->Loads(t, z, theta);
      for (double x : {l.force_down_lb, l.moment_bow_up_lb_ft, l.suction_up_lb,
                       l.suction_moment_bow_up_lb_ft, l.suction_fluctuation_up_lb,
                       l.suction_fluctuation_moment_bow_up_lb_ft})
        v.push_back(x);
    }
  }
  return Bits(v);
}

TEST_F(SimdLevels, WaveFieldsAreBitIdenticalOnEveryLevel) {
  const SuboffModel model = LoadModel(std::string(SMC_SOURCE_ROOT) + "/models/suboff_6kt.yaml");
  for (bool vectorised : {false, true})
    for (bool slowly_varying : {false, true})
      for (const auto& [ss, heading, n] : {std::tuple{3, kHeadSeasDeg, 32}, std::tuple{4, 135.0, 45},
                                           std::tuple{4, kBeamSeasDeg, 7}}) {
        std::vector<std::vector<std::uint64_t>> bits;
        for (const SimdLevel level : Levels()) {
          SetSimdLevel(level);
          bits.push_back(FieldLoadBits(model, ss, heading, n, vectorised, slowly_varying));
        }
        for (std::size_t l = 1; l < bits.size(); ++l)
          EXPECT_EQ(bits[l], bits[0]) << ToString(Levels()[l]) << (vectorised ? " vectorised" : " libm")
                                      << " SS" << ss << " mu " << heading << " N " << n
                                      << (slowly_varying ? " slowly varying" : "");
      }
}

}  // namespace
}  // namespace smc::waves
