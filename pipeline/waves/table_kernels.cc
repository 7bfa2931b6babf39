#include "pipeline/waves/table_kernels.h"

#include <algorithm>

#include "pipeline/waves/fast_math_kernels.h"
#include "pipeline/waves/simd.h"

namespace smc::waves::table {
namespace {

// The bodies, inlined into one clone per instruction set (bottom of the file).

// Vectors of W doubles (GCC vector extensions: element-wise IEEE arithmetic, one register of
// the clone's width), loaded and stored unaligned.
typedef double Lanes2 __attribute__((vector_size(16)));  // SSE2
typedef double Lanes4 __attribute__((vector_size(32)));  // AVX2
typedef double Lanes8 __attribute__((vector_size(64)));  // AVX-512
template <class V>  // by reference: no vector crosses a call boundary (-Wpsabi)
SMC_WAVES_INLINE void Load(V& v, const double* p) {
  __builtin_memcpy(&v, p, sizeof v);
}
template <class V>
SMC_WAVES_INLINE void Store(double* p, const V& v) {
  __builtin_memcpy(p, &v, sizeof v);
}

// The rows of components [base, base + lanes of V): nine sums per row in registers.
template <class V>
SMC_WAVES_INLINE void ChunkRows(const BlockTerms& t, double* grow, double* block, int rows,
                                std::size_t n, std::size_t base) {
  for (int r = 0; r < rows; ++r) {
    V i0_re{}, i0_im{}, i1_re{}, i1_im{}, i2_re{}, i2_im{}, j0{}, j1{}, j2{};
    for (std::size_t j = 0; j < t.nodes; ++j) {
      const std::size_t at = j * n + base;
      V g, cs, sn;
      Load(g, grow + at);
      if (r > 0) {
        V ratio;
        Load(ratio, t.ratio + at);
        g = g * ratio;
        Store(grow + at, g);
      }
      Load(cs, t.cos_kx + at);
      Load(sn, t.sin_kx + at);
      const double xj = t.x_ft[j], wj = t.weight_ft3[j];
      const V w0 = wj * g, w1 = w0 * xj, w2 = w1 * xj;
      i0_re += w0 * cs;
      i0_im += w0 * sn;
      i1_re += w1 * cs;
      i1_im += w1 * sn;
      i2_re += w2 * cs;
      i2_im += w2 * sn;
      j0 += w0 * g;
      j1 += w1 * g;
      j2 += w2 * g;
    }
    double* row = block + static_cast<std::size_t>(r) * kFields * n + base;
    Store(row + kI0Re * n, i0_re);
    Store(row + kI0Im * n, i0_im);
    Store(row + kI1Re * n, i1_re);
    Store(row + kI1Im * n, i1_im);
    Store(row + kI2Re * n, i2_re);
    Store(row + kI2Im * n, i2_im);
    Store(row + kJ0 * n, j0);
    Store(row + kJ1 * n, j1);
    Store(row + kJ2 * n, j2);
  }
}

// A vector V of components at a time (the clone's width), the rest one by one.
template <class V>
SMC_WAVES_INLINE void AccumulateBlockBody(const BlockTerms& t, double* grow, double* block, int rows,
                                          std::size_t n) {
  constexpr std::size_t kLanes = sizeof(V) / sizeof(double);
  static_assert(kLanes > 1, "a vector type");
  std::size_t base = 0;
  for (; base + kLanes <= n; base += kLanes) ChunkRows<V>(t, grow, block, rows, n, base);
  for (; base < n; ++base) ChunkRows<double>(t, grow, block, rows, n, base);
}

SMC_WAVES_INLINE void InterpolateBody(const Hermite& at, const double* __restrict k, std::size_t base,
                                      std::size_t len, double* __restrict i0_re,
                                      double* __restrict i0_im, double* __restrict i1_re,
                                      double* __restrict i1_im, double* __restrict j0,
                                      double* __restrict j1) {
  const std::size_t n = at.n;
  const double* __restrict a = at.a + base;
  const double* __restrict b = at.b + base;
  const double h00 = at.h00, h01 = at.h01, h10 = at.h10, h11 = at.h11;
  for (std::size_t i = 0; i < len; ++i) {
    const double d0 = k[base + i] * h10, d1 = k[base + i] * h11;  // slope weights for I (2k for J)
    i0_re[i] = h00 * a[kI0Re * n + i] + h01 * b[kI0Re * n + i] + d0 * a[kI1Re * n + i] +
               d1 * b[kI1Re * n + i];
    i0_im[i] = h00 * a[kI0Im * n + i] + h01 * b[kI0Im * n + i] + d0 * a[kI1Im * n + i] +
               d1 * b[kI1Im * n + i];
    i1_re[i] = h00 * a[kI1Re * n + i] + h01 * b[kI1Re * n + i] + d0 * a[kI2Re * n + i] +
               d1 * b[kI2Re * n + i];
    i1_im[i] = h00 * a[kI1Im * n + i] + h01 * b[kI1Im * n + i] + d0 * a[kI2Im * n + i] +
               d1 * b[kI2Im * n + i];
    j0[i] = h00 * a[kJ0 * n + i] + h01 * b[kJ0 * n + i] +
            2.0 * (d0 * a[kJ1 * n + i] + d1 * b[kJ1 * n + i]);
    j1[i] = h00 * a[kJ1 * n + i] + h01 * b[kJ1 * n + i] +
            2.0 * (d0 * a[kJ2 * n + i] + d1 * b[kJ2 * n + i]);
  }
}

SMC_WAVES_INLINE LoadSums LoadSumsBody(const Hermite& at, const Components& c, double t_s,
                                       double depth_ft) {
  // Components in chunks of kChunk: per-component terms as arrays (vectorised), then summed in
  // component order.
  constexpr std::size_t kChunk = 32;
  double arg[kChunk], decay[kChunk], chi[kChunk], sn[kChunk], cs[kChunk];
  double i0_re[kChunk], i0_im[kChunk], i1_re[kChunk], i1_im[kChunk], j0[kChunk], j1[kChunk];
  double f_term[kChunk], m_term[kChunk], s_term[kChunk], sm_term[kChunk];
  LoadSums sum;
  for (std::size_t base = 0; base < at.n; base += kChunk) {
    const std::size_t len = std::min(kChunk, at.n - base);
    for (std::size_t i = 0; i < len; ++i) {
      arg[i] = -c.k[base + i] * depth_ft;
      chi[i] = c.encounter_rad_s[base + i] * t_s + c.phase_rad[base + i];
    }
    kernels::ExpArrayBody(arg, decay, len);
    kernels::SinCosArrayBody(chi, sn, cs, len);
    InterpolateBody(at, c.k, base, len, i0_re, i0_im, i1_re, i1_im, j0, j1);
    for (std::size_t i = 0; i < len; ++i) {
      const double amp = c.first_order[base + i] * decay[i];
      f_term[i] = amp * (cs[i] * i0_re[i] - sn[i] * i0_im[i]);
      m_term[i] = amp * (cs[i] * i1_re[i] - sn[i] * i1_im[i]);
      const double amp2 = c.suction[base + i] * decay[i] * decay[i];
      s_term[i] = amp2 * j0[i];
      sm_term[i] = amp2 * j1[i];
    }
    for (std::size_t i = 0; i < len; ++i) {
      sum.force_down_lb += f_term[i];
      sum.moment_bow_up_lb_ft -= m_term[i];
      sum.suction_up_lb += s_term[i];
      sum.suction_moment_bow_up_lb_ft += sm_term[i];
    }
  }
  return sum;
}

// The clones: SSE2 (the x86-64 baseline), AVX2, AVX-512F (simd.h).
#define SMC_WAVES_CLONES(Name, Ret, Params, Args)                                \
  Ret Name##Sse2 Params { return Name##Body Args; }                             \
  __attribute__((target("avx2"))) Ret Name##Avx2 Params { return Name##Body Args; } \
  __attribute__((target("avx512f"))) Ret Name##Avx512 Params { return Name##Body Args; }

void AccumulateBlockSse2(const BlockTerms& t, double* grow, double* block, int rows, std::size_t n) {
  AccumulateBlockBody<Lanes2>(t, grow, block, rows, n);
}
__attribute__((target("avx2"))) void AccumulateBlockAvx2(const BlockTerms& t, double* grow,
                                                         double* block, int rows, std::size_t n) {
  AccumulateBlockBody<Lanes4>(t, grow, block, rows, n);
}
__attribute__((target("avx512f"))) void AccumulateBlockAvx512(const BlockTerms& t, double* grow,
                                                              double* block, int rows, std::size_t n) {
  AccumulateBlockBody<Lanes8>(t, grow, block, rows, n);
}
SMC_WAVES_CLONES(Interpolate, void,
                 (const Hermite& at, const double* k, std::size_t base, std::size_t len,
                  const Integrals& o),
                 (at, k, base, len, o.i0_re, o.i0_im, o.i1_re, o.i1_im, o.j0, o.j1))
SMC_WAVES_CLONES(LoadSums, LoadSums,
                 (const Hermite& at, const Components& c, double t_s, double depth_ft),
                 (at, c, t_s, depth_ft))
#undef SMC_WAVES_CLONES

}  // namespace

void AccumulateBlock(const BlockTerms& t, double* grow, double* block, int rows, std::size_t n) {
  switch (ActiveSimdLevel()) {
    case SimdLevel::kAvx512: return AccumulateBlockAvx512(t, grow, block, rows, n);
    case SimdLevel::kAvx2: return AccumulateBlockAvx2(t, grow, block, rows, n);
    case SimdLevel::kSse2: break;
  }
  AccumulateBlockSse2(t, grow, block, rows, n);
}

void Interpolate(const Hermite& at, const double* k, std::size_t base, std::size_t len,
                 const Integrals& out) {
  switch (ActiveSimdLevel()) {
    case SimdLevel::kAvx512: return InterpolateAvx512(at, k, base, len, out);
    case SimdLevel::kAvx2: return InterpolateAvx2(at, k, base, len, out);
    case SimdLevel::kSse2: break;
  }
  InterpolateSse2(at, k, base, len, out);
}

LoadSums VectorisedLoadSums(const Hermite& at, const Components& c, double t_s, double depth_ft) {
  switch (ActiveSimdLevel()) {
    case SimdLevel::kAvx512: return LoadSumsAvx512(at, c, t_s, depth_ft);
    case SimdLevel::kAvx2: return LoadSumsAvx2(at, c, t_s, depth_ft);
    case SimdLevel::kSse2: break;
  }
  return LoadSumsSse2(at, c, t_s, depth_ft);
}

}  // namespace smc::waves::table
