#pragma once
// The hull of the rebuilt wave model (docs/rebuilt.md): a body of revolution, described
// by its section area A(x) = pi r(x)^2 along the body axis, with x (ft) the body station,
// forward positive. Immutable after construction; it carries the Gauss-Legendre quadrature
// (nodes x_j, weights w_j, areas A_j) that every station integral of the wave model uses:
//   integral f(x) A(x) dx  ~  sum_j w_j A_j f(x_j).
// Panels: every smooth piece between two breakpoints is split into equal panels no longer
// than L / 64, each with a 12-point Gauss-Legendre rule (exact for polynomials of degree 23).
//
// SUBOFF form: the DARPA SUBOFF offsets (Groves, Huang and Chang 1989, DTRC/SHD-1298-01),
// model scale, overall length 14.291667 ft, r_max = 0.833333 ft, x from the nose:
//   bow,        0 <= x <= 3.333333:  r/r_max = [1.126395191 x a^4 + 0.442874707 x^2 a^3
//                                                + 1 - a^4 (1.2 x + 1)]^(1/2.1),  a = 0.3 x - 1
//   parallel middle body, 3.333333 <= x <= 10.645833: r = r_max
//   afterbody,  10.645833 <= x <= 13.979167, xi = (13.979167 - x) / 3.333333,
//               rh = 0.1175, K0 = 10, K1 = 44.6244:
//     (r/r_max)^2 = rh^2 + rh K0 xi^2 + (20 - 20 rh^2 - 4 rh K0 - K1/3) xi^3
//                 + (-45 + 45 rh^2 + 6 rh K0 + K1) xi^4 + (36 - 36 rh^2 - 4 rh K0 - K1) xi^5
//                 + (-10 + 10 rh^2 + rh K0 + K1/3) xi^6
//   afterbody cap, 13.979167 <= x <= 14.291667: r/r_max = rh [1 - (3.2 (x - 13.979167))^2]^(1/2)
// The SUBOFF pieces end at 23.3 % and 74.5 % of the length; here they are stretched linearly
// onto the HullShape fractions (bow 0 .. bow_end_fraction, parallel body to
// parallel_end_fraction, afterbody plus cap to 100 %), and the radius is scaled to
// r_max = L / (2 length_over_diameter). The station origin x = 0 is the centre of buoyancy
// (the centroid of the volume), so that integral x A dx = 0: a uniform vertical load (the
// trim weight H of docs/rebuilt.md, the suction force at zero pitch) has no moment.
//
// Size: mass plus heave added mass of slender circular sections, rho V + rho V = 2 rho V,
// must equal the heave inertia disturbance_inertia(0, 0) of docs/model.md (8.6e5 slug).
// V scales with L^3, so L follows in closed form from the unit-length body.
#include <functional>
#include <string>
#include <vector>

#include "models/suboff_model.h"

namespace smc::waves {

class HullProfile {
 public:
  // A body with radius radius_ft(x) on [x_aft_ft, x_fwd_ft] (station x forward positive, origin
  // where the caller puts it). breakpoints_ft: interior stations where r or its derivatives
  // jump (quadrature panels end there). Throws std::invalid_argument on an empty interval or a
  // negative / non-finite radius at a quadrature node.
  static HullProfile FromRadius(std::function<double(double)> radius_ft, double x_aft_ft,
                                double x_fwd_ft, std::vector<double> breakpoints_ft,
                                std::string name);
  // Uniform cylinder on [-L/2, L/2].
  static HullProfile Cylinder(double length_ft, double radius_ft);
  // SUBOFF form of the given overall length, origin at the centre of buoyancy.
  static HullProfile Suboff(const HullShape& shape, double length_ft);
  // SUBOFF form sized so that 2 rho V = heave_inertia_slug (rho from shape).
  static HullProfile SuboffForHeaveInertia(const HullShape& shape, double heave_inertia_slug);

  const std::string& name() const { return name_; }
  double x_aft_ft() const { return x_aft_ft_; }
  double x_fwd_ft() const { return x_fwd_ft_; }
  double length_ft() const { return x_fwd_ft_ - x_aft_ft_; }
  double RadiusFt(double x_ft) const;        // 0 outside [x_aft, x_fwd]
  double SectionAreaFt2(double x_ft) const;  // pi r^2
  double volume_ft3() const { return volume_ft3_; }
  double centroid_ft() const { return centroid_ft_; }  // integral x A dx / V
  double max_radius_ft() const { return max_radius_ft_; }

  // Quadrature: integral f A dx ~ sum_j area_weights()[j] f(nodes()[j]) (weights include A).
  const std::vector<double>& nodes_ft() const { return nodes_ft_; }
  const std::vector<double>& area_weights_ft3() const { return area_weights_ft3_; }

 private:
  HullProfile() = default;

  std::string name_;
  std::function<double(double)> radius_ft_;
  double x_aft_ft_ = 0.0;
  double x_fwd_ft_ = 0.0;
  double volume_ft3_ = 0.0;
  double centroid_ft_ = 0.0;
  double max_radius_ft_ = 0.0;
  std::vector<double> nodes_ft_;
  std::vector<double> area_weights_ft3_;
};

// The SUBOFF radius r / r_max at a distance from the nose given in SUBOFF model feet
// (0 .. 14.291667), the formulas above.
double SuboffModelRadiusFraction(double x_from_nose_model_ft);

}  // namespace smc::waves
