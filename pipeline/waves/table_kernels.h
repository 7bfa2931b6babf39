#pragma once
// The arithmetic of the wave field's table and load sums (wave_field.h "Evaluation"), as
// array kernels over components, each compiled for SSE2, AVX2 and AVX-512F and chosen at run
// time (simd.h): the same numbers, bit for bit, on every level. Internal to pipeline/waves.
#include <cstddef>

namespace smc::waves::table {

// Fields of one table row, stored [field][component] (n components per field).
enum Field { kI0Re, kI0Im, kI1Re, kI1Im, kI2Re, kI2Im, kJ0, kJ1, kJ2, kFields };

// Rows [0, rows) of a table block (row r at block + r kFields n; every value written), each
// the hull quadrature summed over the nodes j in node order: for row r and component i,
//   g = exp(k_i s_0 x_j) ratio_ji^r   (grow holds exp(k_i s_0 x_j) on entry, overwritten;
//                                      g *= ratio once per row, the recurrence in s),
//   w0 = weight_j g, w1 = w0 x_j, w2 = w1 x_j,
//   I_0,1,2 = sum_j w0,1,2 (cos, sin)(kx_i x_j),   J_0,1,2 = sum_j w0,1,2 g.
// The sums of a chunk of components stay in vector registers over the nodes.
struct BlockTerms {
  const double* cos_kx;      // cos(kx_i x_j), [node][component]
  const double* sin_kx;      // sin(kx_i x_j)
  const double* ratio;       // exp(k_i h_s x_j)
  const double* x_ft;        // the nodes x_j
  const double* weight_ft3;  // Gauss weight times A(x_j)
  std::size_t nodes;
};
void AccumulateBlock(const BlockTerms& t, double* grow, double* block, int rows, std::size_t n);

// Where the pitch falls in the table: rows a (s_m) and b (s_m+1), each [field][component] with
// n components per field, and the cubic Hermite weights (slope weights times the step).
struct Hermite {
  const double* a;
  const double* b;
  std::size_t n;
  double h00, h01, h10, h11;
};

// The interpolated I_0, I_1 (re, im) and J_0, J_1 of components [base, base + len), with the
// exact slopes dI_n/ds = k I_n+1, dJ_n/ds = 2k J_n+1 (k = k_i): out[f][i - base] for the six
// fields i0_re, i0_im, i1_re, i1_im, j0, j1 (each len values).
struct Integrals {
  double* i0_re;
  double* i0_im;
  double* i1_re;
  double* i1_im;
  double* j0;
  double* j1;
};
void Interpolate(const Hermite& at, const double* k, std::size_t base, std::size_t len,
                 const Integrals& out);

// The four first-order and mean-suction sums of wave_field.h, every component's exp(-k z) and
// sin/cos(chi) by the array kernels of fast_math.h, summed in component order.
struct Components {
  const double* k;
  const double* encounter_rad_s;
  const double* phase_rad;
  const double* first_order;
  const double* suction;
};
struct LoadSums {
  double force_down_lb = 0.0, moment_bow_up_lb_ft = 0.0;
  double suction_up_lb = 0.0, suction_moment_bow_up_lb_ft = 0.0;
};
LoadSums VectorisedLoadSums(const Hermite& at, const Components& c, double t_s, double depth_ft);

}  // namespace smc::waves::table
