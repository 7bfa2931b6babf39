#pragma once
// Wave loads on the submerged hull (docs/rebuilt.md; the thesis's Chapter III is not in
// the seed: this is the documented reconstruction). Units ft, s, rad, lb, slug.
//
// Geometry. Body station x (ft, forward positive, origin at the hull's centre of buoyancy),
// depth z (ft, positive down) of that origin, pitch theta (rad, bow up positive). The axis at
// station x lies at depth d(x) = z - x sin(theta). The boat advances at u along its heading;
// the waves travel at heading mu relative to the bow (180 deg head seas, 90 deg beam seas,
// 0 following; any value is accepted). Component i then has, at station x and time t, the phase
//   psi_i(x, t) = kx_i (u t + x) + omega_i t + phi_i,    kx_i = -k_i cos(mu)
// so head seas give k_i (u t + x) + omega_i t + phi_i (encounter frequency omega_i + k_i u) and
// beam seas omega_i t + phi_i at every station (docs/rebuilt.md). Stations are placed
// along x, not x cos(theta) (small-pitch approximation in the horizontal).
//
// First-order force: G. I. Taylor's long-wave slender-body force (Taylor 1928; Newman, Marine
// Hydrodynamics, 1977, section 4.17): per unit length the upward force is
//   f_up(x, t) = (rho A(x) + m33(x)) a_up(x, t),   m33 = rho A for a circular section,
// Froude-Krylov (pressure gradient) plus added-mass (diffraction) part, with the incident
// vertical fluid acceleration at the axis
//   a_up(x, t) = -sum_i omega_i^2 a_i exp(-k_i d(x)) cos(psi_i(x, t)).
// omega_i is the absolute (earth-frame) frequency: the incident fluid acceleration at a fixed
// point; the encounter frequency enters only through psi. Loads, small pitch (normal to the
// axis taken as vertical):
//   heave force, downward positive (z is down):   F_z = -integral f_up dx
//   pitch moment, bow up positive:                M   = +integral x f_up dx = -integral x f_z dx
// (an upward force at the bow, x > 0, pitches the bow up). With s = sin(theta),
// exp(-k d(x)) = exp(-k z) exp(k s x), and the station integrals
//   I_n,i(s) = integral x^n A(x) exp(k_i s x) exp(i kx_i x) dx     (complex, n = 0, 1, 2)
//   J_n,i(s) = integral x^n A(x) exp(2 k_i s x) dx                 (real)
// give, with C_i = 2 rho omega_i^2 a_i and chi_i(t) = (omega_i + kx_i u) t + phi_i:
//   F_z = +sum_i C_i exp(-k_i z) Re[exp(i chi_i) I_0,i(s)]
//   M   = -sum_i C_i exp(-k_i z) Re[exp(i chi_i) I_1,i(s)].
//
// Second-order mean (suction) force, upward, leading order for slender circular sections
// (docs/rebuilt.md): the time mean of the quadratic pressure,
//   S_up = sum_i 2 rho g k_i^2 a_i^2 integral A(x) exp(-2 k_i d(x)) dx
//        = sum_i D_i exp(-2 k_i z) J_0,i(s),       D_i = 2 rho g k_i^2 a_i^2,
// and its moment about the origin, bow up positive, sum_i D_i exp(-2 k_i z) J_1,i(s), which is
// zero at zero pitch because the origin is the centroid of the volume.
// Both grow as the boat rises (z smaller), the suction force twice as fast in k.
//
// Slowly varying second-order force (WaveFieldOptions::slowly_varying_suction). The mean
// suction above is the time mean of the quadratic pressure p2 = -rho |v|^2 / 2 of the incident
// orbital velocity. In deep water that velocity at the axis of station x is, as a complex
// number, V(x, t) = sum_i omega_i a_i exp(-k_i d(x)) exp(i psi_i(x, t)), so
//   |v|^2 = |V|^2 = sum_i sum_j omega_i omega_j a_i a_j exp(-(k_i + k_j) d) cos(psi_i - psi_j):
// no sum-frequency terms, and the i != j terms vary at the difference frequencies. Its upward
// gradient, with the same factor 2 (body interaction) as the mean, gives per unit length
//   f2_up(x, t) = 2 rho A(x) Re(conj(V) W),   W = sum_i k_i omega_i a_i exp(-k_i d) exp(i psi_i),
// whose i = j terms are exactly the mean suction density 2 rho g k_i^2 a_i^2 A exp(-2 k_i d).
// The fluctuation reported is f2_up minus those diagonal terms, integrated by Simpson's rule
// on second_order_stations uniform stations (so its time mean is zero to rounding), with its
// moment +integral x f2 dx. The suction scale multiplies it as it does the mean.
//
// Evaluation. I_n and J_n depend on the pitch only through s; they are tabulated per
// component on a uniform grid of s over |theta| <= table_max_pitch_deg and interpolated by
// cubic Hermite polynomials whose end slopes are exact,
//   dI_0/ds = k I_1,  dI_1/ds = k I_2,  dJ_0/ds = 2k J_1,  dJ_1/ds = 2k J_2,
// so the loads are continuously differentiable in theta with O(h^4) error. The table is built
// in blocks of 16 rows (one s each, every component; exp(k s x) by recurrence within a block),
// each the first time a call needs it (thread-safe, once): a run that keeps its pitch within a
// few degrees builds a few of the 26 blocks, so a field per ensemble member is cheap. A block
// is the same whichever call builds it first: the loads do not depend on the order of calls.
// LoadsReferenceSum sums the components one by one with std::exp, std::cos and std::sin;
// with WaveFieldOptions::vectorised_loads the call (Loads) instead evaluates all components
// at once (the Hermite sums, exp(-k_i z) and the sin/cos of chi_i over arrays by fast_math.h,
// within 2 ulp of libm) and sums them in the same order. Beyond the table range the loads
// come from direct quadrature over the hull (exact, some 500 times slower). The model assumes
// the whole axis stays submerged (d(x) > 0): it does not clip a broaching bow.
//
// Scale factors: docs/rebuilt.md allows one calibration per case, a factor on the
// first-order loads and one on the suction loads (default 1).
#include <Eigen/Dense>
#include <cstddef>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "models/suboff_model.h"
#include "pipeline/waves/hull_profile.h"
#include "pipeline/waves/sea_spectrum.h"
#include "pipeline/waves/table_kernels.h"

namespace smc::waves {

inline constexpr double kHeadSeasDeg = 180.0;
inline constexpr double kBeamSeasDeg = 90.0;

struct WaveLoads {
  double force_down_lb = 0.0;                // first-order heave force F_z, downward positive
  double moment_bow_up_lb_ft = 0.0;          // first-order pitch moment M, bow up positive
  double suction_up_lb = 0.0;                // second-order mean force S_up, upward positive
  double suction_moment_bow_up_lb_ft = 0.0;  // its moment about the centre of buoyancy
  // The slowly varying (difference-frequency) part of the second-order force about that mean,
  // upward positive, and its moment; zero unless WaveFieldOptions::slowly_varying_suction.
  double suction_fluctuation_up_lb = 0.0;
  double suction_fluctuation_moment_bow_up_lb_ft = 0.0;

  double SecondOrderUpLb() const { return suction_up_lb + suction_fluctuation_up_lb; }
  double SecondOrderMomentBowUpLbFt() const {
    return suction_moment_bow_up_lb_ft + suction_fluctuation_moment_bow_up_lb_ft;
  }
  // What enters the equations of motion: the net downward force and the net moment.
  double TotalForceDownLb() const { return force_down_lb - SecondOrderUpLb(); }
  double TotalMomentBowUpLbFt() const { return moment_bow_up_lb_ft + SecondOrderMomentBowUpLbFt(); }
};

// The incident orbital motion the hull sees (issue 20, hypothesis H1 of docs/sea_study.md):
// the vertical fluid velocity at the axis, v_up(x, t) = -sum_i omega_i a_i exp(-k_i d(x))
// sin(psi_i(x, t)) (whose time derivative at a fixed point is a_up above), fitted along the hull
// as v_up(x) = heave_up + pitch_bow_up x in the volume-weighted least-squares sense:
//   heave_up = integral A v_up dx / V,   pitch_bow_up = integral x A v_up dx / integral x^2 A dx
// (the origin is the centroid of the volume). From the same station integrals as the loads:
//   integral x^n A v_up dx = -sum_i omega_i a_i exp(-k_i z) Im[exp(i chi_i) I_n,i(s)].
struct OrbitalMotion {
  double heave_up_ft_s = 0.0;       // upward positive
  double pitch_bow_up_rad_s = 0.0;  // bow up positive
};

struct WaveFieldOptions {
  double heading_deg = kHeadSeasDeg;  // mu: 180 head seas, 90 beam seas
  std::optional<double> speed_ft_s;   // u; from the model when not set
  RealisationOptions realisation;     // N, seed, band, jitter (sea_spectrum.h)
  double first_order_scale = 1.0;     // factor on F_z and M
  double suction_scale = 1.0;         // factor on the suction force and moment
  // Second order: false, the mean suction alone (the i = j terms below); true, the whole
  // quadratic pressure force, whose i != j terms vary slowly at the difference frequencies
  // (wave groups) about that mean (see "Slowly varying second-order force" above).
  bool slowly_varying_suction = false;
  int second_order_stations = 49;     // odd: Simpson's rule on a uniform grid over the hull
  double table_max_pitch_deg = 35.0;  // tabulated range |theta| <= this
  int table_points = 401;             // grid points in s = sin(theta) over that range
  // Loads: false, every component's exp, cos and sin by libm (LoadsReferenceSum; the committed
  // reports' numbers); true, by the vectorised array kernels of fast_math.h (2 ulp), some
  // 2-3 times cheaper per call and per table row (ensemble members). The two agree to 1e-13 of
  // each load's scale, but a periscope-depth run is chaotic enough that such a difference
  // moves its samples, and an optimisation's path, far beyond rounding (docs/rebuilt.md).
  bool vectorised_loads = false;

  // "" when valid, otherwise a sentence naming the field, its value and the rule (the
  // realisation's sentence when it is that which is out of range).
  std::string Validate() const;

  // The one field list (pipeline/common/schema.h): rules, cache key, JSON.
  static constexpr const char* kSchemaName = "WaveFieldOptions";
  template <class Archive>
  void Serialize(Archive* a) {
    using schema::Check;
    auto finite_non_negative = [](double v) { return v >= 0.0 && std::isfinite(v); };
    a->Visit("heading_deg", &heading_deg,
             Check([&] { return std::isfinite(heading_deg); }, "a finite heading in deg"));
    a->Visit("speed_ft_s", &speed_ft_s,
             Check([&] { return !speed_ft_s || std::isfinite(*speed_ft_s); }, "a finite speed in ft/s or none"));
    a->Visit("realisation", &realisation);
    a->Visit("first_order_scale", &first_order_scale,
             Check([&] { return finite_non_negative(first_order_scale); }, "a finite scale >= 0"));
    a->Visit("suction_scale", &suction_scale,
             Check([&] { return finite_non_negative(suction_scale); }, "a finite scale >= 0"));
    a->Visit("slowly_varying_suction", &slowly_varying_suction);
    a->Visit("second_order_stations", &second_order_stations,
             Check([&] { return second_order_stations >= 3 && second_order_stations % 2 == 1; },
                   "an odd number of stations >= 3"));
    a->Visit("table_max_pitch_deg", &table_max_pitch_deg,
             Check([&] { return table_max_pitch_deg > 0.0 && table_max_pitch_deg < 90.0; },
                   "a pitch range in deg with 0 < value < 90"));
    a->Visit("table_points", &table_points, Check([&] { return table_points >= 2; }, "at least 2 points"));
    a->Visit("vectorised_loads", &vectorised_loads);
  }
};

// Progress of a wave field's construction: components_done of components_total set up
// (called on the building thread after each component; the cost is proportional). The table
// itself is built later, block by block, by the calls that need it (see "Evaluation").
using BuildProgress = std::function<void(std::size_t components_done, std::size_t components_total)>;

class WaveField {
 public:
  // The case of the pipeline: the SUBOFF hull sized to model.disturbance_inertia(0, 0),
  // rho and g from model.hull, the sea realised from (sea, options.realisation).
  // Throws std::invalid_argument on invalid options or sea. `progress`, when set, follows the
  // table build (the long part of a construction with many components).
  WaveField(const SuboffModel& model, const SeaState& sea, const WaveFieldOptions& options,
            const BuildProgress& progress = {});
  // Any hull and any set of components (e.g. one regular wave); options.speed_ft_s must be set
  // and options.realisation is ignored.
  WaveField(HullProfile hull, std::vector<WaveComponent> components,
            const WaveFieldOptions& options, double water_density_slug_ft3, double gravity_ft_s2,
            const BuildProgress& progress = {});

  // The same hull, options and components with the phases phi_i replaced by `phases_rad` (one
  // per component, in order; docs/robustness.md, ensemble members that redraw only the phases).
  // The station integrals I_n, J_n depend on the wavenumbers, not the phases, so the new field
  // shares this field's table (its blocks built once, by whichever field needs them first;
  // the values are the same either way): it costs the per-component constants only, and its
  // loads equal, bit for bit, those of a field built from those components.
  // Throws std::invalid_argument when the count differs from components().size().
  std::shared_ptr<const WaveField> WithPhases(const std::vector<double>& phases_rad) const;

  // All four loads at time t_s for the origin at depth_ft and pitch theta_rad. Thread-safe.
  WaveLoads Loads(double t_s, double depth_ft, double theta_rad) const;
  // The same table and interpolation, summed component by component with libm: what Loads
  // returns unless options().vectorised_loads, and the reference of the vectorised call.
  WaveLoads LoadsReferenceSum(double t_s, double depth_ft, double theta_rad) const;
  // The same by direct quadrature over the hull (reference; also used beyond the table).
  WaveLoads LoadsByQuadrature(double t_s, double depth_ft, double theta_rad) const;
  // The orbital motion above at time t_s for the origin at depth_ft and pitch theta_rad, summed
  // component by component with libm; zero beyond the tabulated pitch range. Thread-safe.
  OrbitalMotion Orbital(double t_s, double depth_ft, double theta_rad) const;
  // [F_d (ft/s^2), M_d (rad/s^2)] of the net loads through model.DisturbanceFromLoads.
  static Eigen::Vector2d Disturbance(const SuboffModel& model, const WaveLoads& loads);

  // Surface elevation (ft, up) above body station x at time t: sum_i a_i cos(psi_i(x, t)).
  double SurfaceElevationFt(double t_s, double x_station_ft) const;

  const HullProfile& hull() const { return hull_; }
  const std::vector<WaveComponent>& components() const { return components_; }
  const WaveFieldOptions& options() const { return options_; }
  double speed_ft_s() const { return speed_ft_s_; }

 private:
  struct Component {         // per-component constants of the evaluation
    double k;                // k_i
    double kx;               // kx_i = -k_i cos(mu)
    double encounter_rad_s;  // omega_i + kx_i u
    double phase_rad;        // phi_i
    double first_order;      // C_i = 2 rho omega_i^2 a_i, times first_order_scale
    double suction;          // D_i = 2 rho g k_i^2 a_i^2, times suction_scale
  };
  struct Station {  // uniform second-order station: x, Simpson weight times A(x)
    double x_ft, weight_ft3;
  };
  // Table rows are stored [row][field][component] (table_kernels.h table::Field).
  using Interpolation = table::Hermite;  // where s falls: rows m, m + 1 and the weights

  void Build(const BuildProgress& progress);
  void BuildComponents();                            // constants_ and their flat arrays
  void BuildStations();                              // the slowly varying part's stations
  void BuildNodePhases(const BuildProgress& progress);  // exp(i kx_i x_j) at the hull nodes
  // false when s lies beyond the table (the caller uses the quadrature).
  bool Interpolate(double s, Interpolation* at) const;
  static constexpr std::size_t kRowsPerBlock = 16;  // rows built together (one exact exp)
  const double* Row(int m) const;  // its block built on first use
  void BuildBlock(std::size_t b) const;
  const double* Ratios() const;  // table_->ratio, made on first use
  void Exp(const double* arg, double* out, std::size_t n) const;
  WaveLoads LoadsVectorised(double t_s, double depth_ft, double theta_rad) const;

  HullProfile hull_;
  std::vector<WaveComponent> components_;
  WaveFieldOptions options_;
  double rho_ = 0.0;
  double gravity_ft_s2_ = 0.0;
  double speed_ft_s_ = 0.0;
  std::vector<Component> constants_;
  // The same constants as arrays over components (the vectorised call).
  std::vector<double> k_, encounter_, phase_, first_order_, suction_;
  double s_min_ = 0.0;
  double s_step_ = 0.0;
  int s_points_ = 0;
  struct Table {                          // shared by the fields of WithPhases
    std::unique_ptr<double[]> values;      // [row][field][component], rows filled lazily
    std::unique_ptr<std::once_flag[]> built;  // one per block of kRowsPerBlock rows
    // exp(k_i h_s x_j), [node][component]: the recurrence ratio of every block, made once.
    std::unique_ptr<double[]> ratio;
    std::once_flag ratio_built;
  };
  std::shared_ptr<Table> table_;
  // exp(i kx_i x_j) at the hull's quadrature nodes, [node][component].
  std::vector<double> node_cos_, node_sin_;
  // Slowly varying second order: stations, and exp(i kx_i x_m) as [component][station].
  std::vector<Station> stations_;
  std::vector<double> station_cos_, station_sin_;
  std::vector<double> orbital_;  // omega_i a_i (ft/s)
  void AddFluctuation(double t_s, double depth_ft, double s, WaveLoads* loads) const;
};

}  // namespace smc::waves
