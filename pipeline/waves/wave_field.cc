#include "pipeline/waves/wave_field.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "pipeline/common/units.h"
#include "pipeline/waves/fast_math.h"

namespace smc::waves {
namespace {

using units::kDegToRad;

void ThrowIfInvalid(const WaveFieldOptions& options) {
  if (const std::string why = options.Validate(); !why.empty()) throw std::invalid_argument(why);
}

// cos(mu), with the exact zero and unit values at multiples of 90 deg, so beam seas have the
// same phase at every station bit for bit.
double CosHeading(double heading_deg) {
  const double r = std::remainder(heading_deg, 360.0);
  if (r == 90.0 || r == -90.0) return 0.0;
  if (r == 0.0) return 1.0;
  if (r == 180.0 || r == -180.0) return -1.0;
  return std::cos(heading_deg * kDegToRad);
}

}  // namespace

std::string WaveFieldOptions::Validate() const { return schema::Validate(*this); }

WaveField::WaveField(const SuboffModel& model, const SeaState& sea, const WaveFieldOptions& options,
                     const BuildProgress& progress)
    : hull_(HullProfile::SuboffForHeaveInertia(model.hull, model.disturbance_inertia(0, 0))),
      options_(options),
      rho_(model.hull.water_density_slug_ft3),
      gravity_ft_s2_(model.hull.gravity_ft_s2),
      speed_ft_s_(options.speed_ft_s.value_or(model.speed_ft_s)) {
  ThrowIfInvalid(options_);
  components_ = RealiseSea(sea, options_.realisation, gravity_ft_s2_);
  Build(progress);
}

WaveField::WaveField(HullProfile hull, std::vector<WaveComponent> components,
                     const WaveFieldOptions& options, double water_density_slug_ft3,
                     double gravity_ft_s2, const BuildProgress& progress)
    : hull_(std::move(hull)),
      components_(std::move(components)),
      options_(options),
      rho_(water_density_slug_ft3),
      gravity_ft_s2_(gravity_ft_s2) {
  ThrowIfInvalid(options_);
  if (!options_.speed_ft_s) {
    throw std::invalid_argument("wave speed_ft_s must be set when no model is given");
  }
  if (!(rho_ > 0.0 && gravity_ft_s2_ > 0.0)) {
    throw std::invalid_argument("water density and gravity must both be > 0");
  }
  speed_ft_s_ = *options_.speed_ft_s;
  Build(progress);
}

void WaveField::Build(const BuildProgress& progress) {
  BuildComponents();
  BuildStations();
  const double s_max = std::sin(options_.table_max_pitch_deg * kDegToRad);
  s_points_ = options_.table_points;
  s_min_ = -s_max;
  s_step_ = 2.0 * s_max / (s_points_ - 1);
  BuildNodePhases(progress);
  const std::size_t n = constants_.size();
  const std::size_t blocks = (static_cast<std::size_t>(s_points_) + kRowsPerBlock - 1) / kRowsPerBlock;
  table_ = std::make_shared<Table>();
  table_->values.reset(new double[static_cast<std::size_t>(s_points_) * table::kFields * n]);
  table_->built.reset(new std::once_flag[blocks]);
}

void WaveField::BuildComponents() {
  const double cos_mu = CosHeading(options_.heading_deg);
  constants_.clear();
  for (const WaveComponent& c : components_) {
    Component k;
    k.k = c.wavenumber_per_ft;
    k.kx = -c.wavenumber_per_ft * cos_mu;
    k.encounter_rad_s = c.omega_rad_s + k.kx * speed_ft_s_;
    k.phase_rad = c.phase_rad;
    k.first_order =
        options_.first_order_scale * 2.0 * rho_ * c.omega_rad_s * c.omega_rad_s * c.amplitude_ft;
    k.suction = options_.suction_scale * 2.0 * rho_ * gravity_ft_s2_ * c.wavenumber_per_ft *
                c.wavenumber_per_ft * c.amplitude_ft * c.amplitude_ft;
    constants_.push_back(k);
  }
  k_.clear();
  encounter_.clear();
  phase_.clear();
  first_order_.clear();
  suction_.clear();
  for (const Component& c : constants_) {
    k_.push_back(c.k);
    encounter_.push_back(c.encounter_rad_s);
    phase_.push_back(c.phase_rad);
    first_order_.push_back(c.first_order);
    suction_.push_back(c.suction);
  }
}

void WaveField::BuildStations() {
  stations_.clear();
  station_cos_.clear();
  station_sin_.clear();
  orbital_.clear();
  if (!options_.slowly_varying_suction) return;
  const int m = options_.second_order_stations;
  const double h = hull_.length_ft() / (m - 1);
  for (int j = 0; j < m; ++j) {
    const double x = hull_.x_aft_ft() + j * h;
    const double simpson = (j == 0 || j == m - 1) ? 1.0 : (j % 2 ? 4.0 : 2.0);
    stations_.push_back({x, simpson * h / 3.0 * hull_.SectionAreaFt2(x)});
  }
  for (std::size_t i = 0; i < constants_.size(); ++i) {
    orbital_.push_back(components_[i].omega_rad_s * components_[i].amplitude_ft);
    for (const Station& st : stations_) {
      station_cos_.push_back(std::cos(constants_[i].kx * st.x_ft));
      station_sin_.push_back(std::sin(constants_[i].kx * st.x_ft));
    }
  }
}

// exp(i kx_i x_j) at the nodes, [node][component]; the table rows are built on first use.
void WaveField::BuildNodePhases(const BuildProgress& progress) {
  const std::vector<double>& x = hull_.nodes_ft();
  const std::size_t n = constants_.size();
  std::vector<double> phase(x.size()), sn(x.size()), cs(x.size());
  node_cos_.assign(x.size() * n, 0.0);
  node_sin_.assign(x.size() * n, 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = 0; j < x.size(); ++j) phase[j] = constants_[i].kx * x[j];
    if (options_.vectorised_loads) {
      SinCosArray(phase.data(), sn.data(), cs.data(), x.size());
    } else {
      for (std::size_t j = 0; j < x.size(); ++j) {
        cs[j] = std::cos(phase[j]);
        sn[j] = std::sin(phase[j]);
      }
    }
    for (std::size_t j = 0; j < x.size(); ++j) {
      node_cos_[j * n + i] = cs[j];
      node_sin_[j * n + i] = sn[j];
    }
    if (progress) progress(i + 1, n);
  }
}

// exp of each element of arg into out: libm, or the array kernel (fast_math.h).
void WaveField::Exp(const double* arg, double* out, std::size_t n) const {
  if (options_.vectorised_loads) {
    ExpArray(arg, out, n);
  } else {
    for (std::size_t i = 0; i < n; ++i) out[i] = std::exp(arg[i]);
  }
}

// Rows [16 b, 16 b + 16): I_0, I_1, I_2 and J_0, J_1, J_2 of every component by the hull
// quadrature, each sum in node order (table::AccumulateBlock: a chunk of components at a
// time, its sums in registers over the nodes). exp(k s_m x_j) by recurrence in m (one
// multiply by the ratio exp(k h_s x_j), the same for every block: Ratios), exact at the
// block's first row.
void WaveField::BuildBlock(std::size_t b) const {
  const std::vector<double>& x = hull_.nodes_ft();
  const std::vector<double>& wa = hull_.area_weights_ft3();
  const std::size_t n = constants_.size();
  const int first = static_cast<int>(b * kRowsPerBlock);
  const int end = std::min(s_points_, first + static_cast<int>(kRowsPerBlock));
  double* block = &table_->values[static_cast<std::size_t>(first) * table::kFields * n];
  const double* ratio = Ratios();
  const double s_first = s_min_ + first * s_step_;
  std::vector<double> arg(x.size() * n), grow(x.size() * n);  // [node][component]
  for (std::size_t j = 0; j < x.size(); ++j)
    for (std::size_t i = 0; i < n; ++i) arg[j * n + i] = k_[i] * s_first * x[j];
  Exp(arg.data(), grow.data(), arg.size());
  table::AccumulateBlock({node_cos_.data(), node_sin_.data(), ratio, x.data(), wa.data(), x.size()},
                         grow.data(), block, end - first, n);
}

const double* WaveField::Ratios() const {
  std::call_once(table_->ratio_built, [this] {
    const std::vector<double>& x = hull_.nodes_ft();
    const std::size_t n = constants_.size();
    std::vector<double> arg(n);
    table_->ratio.reset(new double[x.size() * n]);
    for (std::size_t j = 0; j < x.size(); ++j) {
      for (std::size_t i = 0; i < n; ++i) arg[i] = k_[i] * s_step_ * x[j];
      Exp(arg.data(), &table_->ratio[j * n], n);
    }
  });
  return table_->ratio.get();
}

const double* WaveField::Row(int m) const {
  const std::size_t b = static_cast<std::size_t>(m) / kRowsPerBlock;
  std::call_once(table_->built[b], [this, b] { BuildBlock(b); });
  return &table_->values[static_cast<std::size_t>(m) * table::kFields * constants_.size()];
}

std::shared_ptr<const WaveField> WaveField::WithPhases(const std::vector<double>& phases_rad) const {
  if (phases_rad.size() != components_.size())
    throw std::invalid_argument("WaveField::WithPhases: " + std::to_string(phases_rad.size()) +
                                " phases for " + std::to_string(components_.size()) + " components");
  auto out = std::make_shared<WaveField>(*this);  // shares table_
  for (std::size_t i = 0; i < phases_rad.size(); ++i) {
    out->components_[i].phase_rad = phases_rad[i];
    out->constants_[i].phase_rad = phases_rad[i];
    out->phase_[i] = phases_rad[i];
  }
  return out;
}

bool WaveField::Interpolate(double s, Interpolation* at) const {
  const double u = (s - s_min_) / s_step_;
  if (!(u >= 0.0 && u <= s_points_ - 1)) return false;
  int m = static_cast<int>(u);
  if (m >= s_points_ - 1) m = s_points_ - 2;
  const double r = u - m;
  // Cubic Hermite basis on [s_m, s_m+1]; slopes enter multiplied by the step h.
  const double r2 = r * r, r3 = r2 * r;
  at->h00 = 2.0 * r3 - 3.0 * r2 + 1.0;
  at->h01 = -2.0 * r3 + 3.0 * r2;
  at->h10 = (r3 - 2.0 * r2 + r) * s_step_;
  at->h11 = (r3 - r2) * s_step_;
  at->a = Row(m);
  at->b = Row(m + 1);
  at->n = constants_.size();
  return true;
}

WaveLoads WaveField::Loads(double t_s, double depth_ft, double theta_rad) const {
  return options_.vectorised_loads ? LoadsVectorised(t_s, depth_ft, theta_rad)
                                   : LoadsReferenceSum(t_s, depth_ft, theta_rad);
}

WaveLoads WaveField::LoadsVectorised(double t_s, double depth_ft, double theta_rad) const {
  const double s = std::sin(theta_rad);
  Interpolation at;
  if (!Interpolate(s, &at)) return LoadsByQuadrature(t_s, depth_ft, theta_rad);
  const table::LoadSums sum = table::VectorisedLoadSums(
      at, {k_.data(), encounter_.data(), phase_.data(), first_order_.data(), suction_.data()}, t_s,
      depth_ft);
  WaveLoads out{sum.force_down_lb, sum.moment_bow_up_lb_ft, sum.suction_up_lb,
                sum.suction_moment_bow_up_lb_ft};
  if (options_.slowly_varying_suction) AddFluctuation(t_s, depth_ft, s, &out);
  return out;
}

WaveLoads WaveField::LoadsReferenceSum(double t_s, double depth_ft, double theta_rad) const {
  const double s = std::sin(theta_rad);
  Interpolation at;
  if (!Interpolate(s, &at)) return LoadsByQuadrature(t_s, depth_ft, theta_rad);
  const std::size_t n = constants_.size();
  // The interpolated integrals of a chunk of components as arrays (vectorised: the same
  // arithmetic as one component at a time), then each component's libm exp, cos and sin and
  // its terms, summed in component order.
  constexpr std::size_t kChunk = 32;
  double i0_re[kChunk], i0_im[kChunk], i1_re[kChunk], i1_im[kChunk], j0[kChunk], j1[kChunk];
  double force = 0.0, moment = 0.0, suction = 0.0, suction_moment = 0.0;
  for (std::size_t base = 0; base < n; base += kChunk) {
    const std::size_t len = std::min(kChunk, n - base);
    table::Interpolate(at, k_.data(), base, len, {i0_re, i0_im, i1_re, i1_im, j0, j1});
    for (std::size_t l = 0; l < len; ++l) {
      const Component& c = constants_[base + l];
      const double decay = std::exp(-c.k * depth_ft);
      const double chi = c.encounter_rad_s * t_s + c.phase_rad;
      const double cs = std::cos(chi), sn = std::sin(chi);
      const double amp = c.first_order * decay;
      force += amp * (cs * i0_re[l] - sn * i0_im[l]);
      moment -= amp * (cs * i1_re[l] - sn * i1_im[l]);
      const double amp2 = c.suction * decay * decay;
      suction += amp2 * j0[l];
      suction_moment += amp2 * j1[l];
    }
  }
  WaveLoads out{force, moment, suction, suction_moment};
  if (options_.slowly_varying_suction) AddFluctuation(t_s, depth_ft, s, &out);
  return out;
}

OrbitalMotion WaveField::Orbital(double t_s, double depth_ft, double theta_rad) const {
  const double s = std::sin(theta_rad);
  Interpolation at;
  OrbitalMotion out;
  if (!Interpolate(s, &at)) return out;
  const std::size_t n = constants_.size();
  constexpr std::size_t kChunk = 32;
  double i0_re[kChunk], i0_im[kChunk], i1_re[kChunk], i1_im[kChunk], j0[kChunk], j1[kChunk];
  double up = 0.0, rot = 0.0;
  for (std::size_t base = 0; base < n; base += kChunk) {
    const std::size_t len = std::min(kChunk, n - base);
    table::Interpolate(at, k_.data(), base, len, {i0_re, i0_im, i1_re, i1_im, j0, j1});
    for (std::size_t l = 0; l < len; ++l) {
      const Component& c = constants_[base + l];
      const WaveComponent& w = components_[base + l];
      const double amp = w.omega_rad_s * w.amplitude_ft * std::exp(-c.k * depth_ft);
      const double chi = c.encounter_rad_s * t_s + c.phase_rad;
      const double cs = std::cos(chi), sn = std::sin(chi);
      up -= amp * (cs * i0_im[l] + sn * i0_re[l]);
      rot -= amp * (cs * i1_im[l] + sn * i1_re[l]);
    }
  }
  double second_moment = 0.0;
  const std::vector<double>& x = hull_.nodes_ft();
  const std::vector<double>& wa = hull_.area_weights_ft3();
  for (std::size_t j = 0; j < x.size(); ++j) second_moment += wa[j] * x[j] * x[j];
  out.heave_up_ft_s = up / hull_.volume_ft3();
  out.pitch_bow_up_rad_s = rot / second_moment;
  return out;
}

void WaveField::AddFluctuation(double t_s, double depth_ft, double s, WaveLoads* loads) const {
  const std::size_t m = stations_.size();
  // V, W and the diagonal sum per station (see the header), accumulated component by component;
  // exp(k_i s x_j) by recurrence along the uniform stations.
  thread_local std::vector<double> v_re, v_im, w_re, w_im, diag;
  v_re.assign(m, 0.0);
  v_im.assign(m, 0.0);
  w_re.assign(m, 0.0);
  w_im.assign(m, 0.0);
  diag.assign(m, 0.0);
  const double x0 = stations_.front().x_ft;
  const double h = m > 1 ? stations_[1].x_ft - x0 : 0.0;
  for (std::size_t i = 0; i < constants_.size(); ++i) {
    const Component& c = constants_[i];
    const double amp = orbital_[i] * std::exp(-c.k * depth_ft);
    const double chi = c.encounter_rad_s * t_s + c.phase_rad;
    const double ac = amp * std::cos(chi), as = amp * std::sin(chi);
    double g = std::exp(c.k * s * x0);
    const double ratio = std::exp(c.k * s * h);
    const double* pc = &station_cos_[i * m];
    const double* ps = &station_sin_[i * m];
    for (std::size_t j = 0; j < m; ++j, g *= ratio) {
      // term = amp exp(i chi) g exp(i kx x_j)
      const double tr = g * (ac * pc[j] - as * ps[j]);
      const double ti = g * (ac * ps[j] + as * pc[j]);
      v_re[j] += tr;
      v_im[j] += ti;
      w_re[j] += c.k * tr;
      w_im[j] += c.k * ti;
      diag[j] += c.k * (tr * tr + ti * ti);
    }
  }
  const double factor = 2.0 * rho_ * options_.suction_scale;
  double f = 0.0, mo = 0.0;
  for (std::size_t j = 0; j < m; ++j) {
    const double density = v_re[j] * w_re[j] + v_im[j] * w_im[j] - diag[j];  // Re(conj V W) - diag
    f += stations_[j].weight_ft3 * density;
    mo += stations_[j].weight_ft3 * stations_[j].x_ft * density;
  }
  loads->suction_fluctuation_up_lb = factor * f;
  loads->suction_fluctuation_moment_bow_up_lb_ft = factor * mo;
}

WaveLoads WaveField::LoadsByQuadrature(double t_s, double depth_ft, double theta_rad) const {
  const double s = std::sin(theta_rad);
  const std::vector<double>& x = hull_.nodes_ft();
  const std::vector<double>& wa = hull_.area_weights_ft3();
  WaveLoads out;
  for (const Component& c : constants_) {
    const double chi = c.encounter_rad_s * t_s + c.phase_rad;
    double f = 0.0, m = 0.0, sf = 0.0, sm = 0.0;
    for (std::size_t j = 0; j < x.size(); ++j) {
      const double decay = std::exp(-c.k * (depth_ft - x[j] * s));
      const double w = wa[j] * decay * std::cos(c.kx * x[j] + chi);
      f += w;
      m += w * x[j];
      const double w2 = wa[j] * decay * decay;
      sf += w2;
      sm += w2 * x[j];
    }
    out.force_down_lb += c.first_order * f;
    out.moment_bow_up_lb_ft -= c.first_order * m;
    out.suction_up_lb += c.suction * sf;
    out.suction_moment_bow_up_lb_ft += c.suction * sm;
  }
  if (options_.slowly_varying_suction) AddFluctuation(t_s, depth_ft, s, &out);
  return out;
}

Eigen::Vector2d WaveField::Disturbance(const SuboffModel& model, const WaveLoads& loads) {
  return model.DisturbanceFromLoads(loads.TotalForceDownLb(), loads.TotalMomentBowUpLbFt());
}

double WaveField::SurfaceElevationFt(double t_s, double x_station_ft) const {
  double eta = 0.0;
  for (std::size_t i = 0; i < constants_.size(); ++i) {
    const Component& c = constants_[i];
    eta += components_[i].amplitude_ft *
           std::cos(c.kx * x_station_ft + c.encounter_rad_s * t_s + c.phase_rad);
  }
  return eta;
}

}  // namespace smc::waves
