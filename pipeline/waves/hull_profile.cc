#include "pipeline/waves/hull_profile.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "pipeline/waves/sea_spectrum.h"

namespace smc::waves {
namespace {

constexpr int kGaussOrder = 12;
constexpr int kMinPanelsPerLength = 64;

// SUBOFF model-scale stations (ft from the nose).
constexpr double kSuboffBowEnd = 3.333333;
constexpr double kSuboffParallelEnd = 10.645833;
constexpr double kSuboffAfterbodyEnd = 13.979167;
constexpr double kSuboffLength = 14.291667;

struct GaussRule {
  std::array<double, kGaussOrder> x{};  // on [-1, 1]
  std::array<double, kGaussOrder> w{};
};

// Gauss-Legendre nodes by Newton iteration on P_n from the Chebyshev guesses.
GaussRule MakeGaussRule() {
  GaussRule rule;
  const int n = kGaussOrder;
  for (int i = 0; i < n; ++i) {
    double x = std::cos(kPi * (i + 0.75) / (n + 0.5));
    double dp = 0.0;
    for (int iter = 0; iter < 100; ++iter) {
      double p0 = 1.0, p1 = x;
      for (int k = 2; k <= n; ++k) {
        const double p2 = ((2.0 * k - 1.0) * x * p1 - (k - 1.0) * p0) / k;
        p0 = p1;
        p1 = p2;
      }
      dp = n * (x * p1 - p0) / (x * x - 1.0);
      const double dx = p1 / dp;
      x -= dx;
      if (std::abs(dx) < 1e-16) break;
    }
    rule.x[i] = x;
    rule.w[i] = 2.0 / ((1.0 - x * x) * dp * dp);
  }
  return rule;
}

const GaussRule& Gauss() {
  static const GaussRule rule = MakeGaussRule();
  return rule;
}

}  // namespace

double SuboffModelRadiusFraction(double x) {
  if (x <= 0.0 || x >= kSuboffLength) return 0.0;
  if (x < kSuboffBowEnd) {
    const double a = 0.3 * x - 1.0;
    const double a3 = a * a * a;
    const double a4 = a3 * a;
    const double r = 1.126395191 * x * a4 + 0.442874707 * x * x * a3 + 1.0 - a4 * (1.2 * x + 1.0);
    return std::pow(std::max(r, 0.0), 1.0 / 2.1);
  }
  if (x <= kSuboffParallelEnd) return 1.0;
  constexpr double rh = 0.1175, k0 = 10.0, k1 = 44.6244;
  if (x < kSuboffAfterbodyEnd) {
    const double xi = (kSuboffAfterbodyEnd - x) / 3.333333;
    const double xi2 = xi * xi, xi3 = xi2 * xi, xi4 = xi3 * xi, xi5 = xi4 * xi, xi6 = xi5 * xi;
    const double r2 = rh * rh + rh * k0 * xi2 +
                      (20.0 - 20.0 * rh * rh - 4.0 * rh * k0 - k1 / 3.0) * xi3 +
                      (-45.0 + 45.0 * rh * rh + 6.0 * rh * k0 + k1) * xi4 +
                      (36.0 - 36.0 * rh * rh - 4.0 * rh * k0 - k1) * xi5 +
                      (-10.0 + 10.0 * rh * rh + rh * k0 + k1 / 3.0) * xi6;
    return std::sqrt(std::max(r2, 0.0));
  }
  const double c = 3.2 * (x - kSuboffAfterbodyEnd);
  return rh * std::sqrt(std::max(1.0 - c * c, 0.0));
}

HullProfile HullProfile::FromRadius(std::function<double(double)> radius_ft, double x_aft_ft,
                                    double x_fwd_ft, std::vector<double> breakpoints_ft,
                                    std::string name) {
  if (!(std::isfinite(x_aft_ft) && std::isfinite(x_fwd_ft) && x_fwd_ft > x_aft_ft)) {
    std::ostringstream msg;
    msg << "hull '" << name << "': station interval [" << x_aft_ft << ", " << x_fwd_ft
        << "] ft must be finite with x_fwd > x_aft";
    throw std::invalid_argument(msg.str());
  }
  HullProfile h;
  h.name_ = std::move(name);
  h.radius_ft_ = std::move(radius_ft);
  h.x_aft_ft_ = x_aft_ft;
  h.x_fwd_ft_ = x_fwd_ft;

  std::vector<double> edges{x_aft_ft, x_fwd_ft};
  for (double b : breakpoints_ft) {
    if (b > x_aft_ft && b < x_fwd_ft) edges.push_back(b);
  }
  std::sort(edges.begin(), edges.end());
  const double max_panel = (x_fwd_ft - x_aft_ft) / kMinPanelsPerLength;
  const GaussRule& g = Gauss();
  double moment = 0.0;
  for (std::size_t e = 0; e + 1 < edges.size(); ++e) {
    const double a = edges[e], b = edges[e + 1];
    if (b - a <= 0.0) continue;
    const int panels = std::max(1, static_cast<int>(std::ceil((b - a) / max_panel - 1e-9)));
    const double hp = (b - a) / panels;
    for (int p = 0; p < panels; ++p) {
      const double mid = a + (p + 0.5) * hp;
      for (int i = 0; i < kGaussOrder; ++i) {
        const double x = mid + 0.5 * hp * g.x[i];
        const double r = h.radius_ft_(x);
        if (!(std::isfinite(r) && r >= 0.0)) {
          std::ostringstream msg;
          msg << "hull '" << h.name_ << "': radius " << r << " ft at station " << x
              << " ft must be finite and >= 0";
          throw std::invalid_argument(msg.str());
        }
        const double wa = 0.5 * hp * g.w[i] * kPi * r * r;
        h.nodes_ft_.push_back(x);
        h.area_weights_ft3_.push_back(wa);
        h.volume_ft3_ += wa;
        moment += wa * x;
        h.max_radius_ft_ = std::max(h.max_radius_ft_, r);
      }
    }
  }
  if (!(h.volume_ft3_ > 0.0)) {
    throw std::invalid_argument("hull '" + h.name_ + "': the volume must be > 0");
  }
  h.centroid_ft_ = moment / h.volume_ft3_;
  return h;
}

HullProfile HullProfile::Cylinder(double length_ft, double radius_ft) {
  if (!(length_ft > 0.0 && radius_ft > 0.0)) {
    std::ostringstream msg;
    msg << "cylinder hull: length " << length_ft << " ft and radius " << radius_ft
        << " ft must both be > 0";
    throw std::invalid_argument(msg.str());
  }
  return FromRadius([radius_ft](double) { return radius_ft; }, -0.5 * length_ft, 0.5 * length_ft,
                    {}, "cylinder");
}

HullProfile HullProfile::Suboff(const HullShape& shape, double length_ft) {
  const double fb = shape.bow_end_fraction, fp = shape.parallel_end_fraction;
  if (!(fb > 0.0 && fp > fb && fp < 1.0 && shape.length_over_diameter > 0.0 && length_ft > 0.0)) {
    std::ostringstream msg;
    msg << "SUBOFF hull: need 0 < bow_end_fraction (" << fb << ") < parallel_end_fraction (" << fp
        << ") < 1, length_over_diameter (" << shape.length_over_diameter << ") > 0 and length_ft ("
        << length_ft << ") > 0";
    throw std::invalid_argument(msg.str());
  }
  const double r_max = length_ft / (2.0 * shape.length_over_diameter);
  // Distance from the nose (ft) -> SUBOFF model feet, piecewise linear between the pieces.
  auto radius_from_nose = [=](double s) {
    const double f = s / length_ft;
    double xm;
    if (f <= fb) {
      xm = f / fb * kSuboffBowEnd;
    } else if (f <= fp) {
      xm = kSuboffBowEnd + (f - fb) / (fp - fb) * (kSuboffParallelEnd - kSuboffBowEnd);
    } else {
      xm = kSuboffParallelEnd + (f - fp) / (1.0 - fp) * (kSuboffLength - kSuboffParallelEnd);
    }
    return r_max * SuboffModelRadiusFraction(xm);
  };
  const double tail_scale = (1.0 - fp) * length_ft / (kSuboffLength - kSuboffParallelEnd);
  const double s_bow = fb * length_ft, s_par = fp * length_ft;
  const double s_cap = s_par + (kSuboffAfterbodyEnd - kSuboffParallelEnd) * tail_scale;
  // First pass with x = -(distance from the nose) finds the centre of buoyancy.
  auto in_nose_frame = [=](double x) { return radius_from_nose(-x); };
  const HullProfile nose_frame =
      FromRadius(in_nose_frame, -length_ft, 0.0, {-s_bow, -s_par, -s_cap}, "suboff");
  const double x_nose = -nose_frame.centroid_ft();  // nose station seen from the CB
  auto in_cb_frame = [=](double x) { return radius_from_nose(x_nose - x); };
  return FromRadius(in_cb_frame, x_nose - length_ft, x_nose,
                    {x_nose - s_bow, x_nose - s_par, x_nose - s_cap}, "suboff");
}

HullProfile HullProfile::SuboffForHeaveInertia(const HullShape& shape, double heave_inertia_slug) {
  if (!(heave_inertia_slug > 0.0 && shape.water_density_slug_ft3 > 0.0)) {
    std::ostringstream msg;
    msg << "SUBOFF hull: heave inertia " << heave_inertia_slug << " slug and water density "
        << shape.water_density_slug_ft3 << " slug/ft^3 must both be > 0";
    throw std::invalid_argument(msg.str());
  }
  const double unit_volume = Suboff(shape, 1.0).volume_ft3();
  const double target_volume = heave_inertia_slug / (2.0 * shape.water_density_slug_ft3);
  return Suboff(shape, std::cbrt(target_volume / unit_volume));
}

double HullProfile::RadiusFt(double x_ft) const {
  if (x_ft < x_aft_ft_ || x_ft > x_fwd_ft_) return 0.0;
  return radius_ft_(x_ft);
}

double HullProfile::SectionAreaFt2(double x_ft) const {
  const double r = RadiusFt(x_ft);
  return kPi * r * r;
}

}  // namespace smc::waves
