#pragma once
// The vertical-plane model of the chapter: immutable coefficients (loaded from
// models/*.yaml) plus one pure templated dynamics function that the simulator
// calls with double and the Ceres steady-state residuals with ceres::Jet.
#include <Eigen/Dense>
#include <cmath>
#include <string>

namespace smc {

// Plane indices into SuboffModel::B and the control vector of the dynamics.
enum Plane : int { kBow = 0, kStern = 1 };
// State indices. The dynamics integrate [w, q, theta, z, x_e].
enum StateIndex : int { kW = 0, kQ = 1, kTheta = 2, kZ = 3, kXe = 4 };
constexpr int kPlantStates = 5;

struct SecondOrderTerms {  // Eq. 169-170: w' += g1 q|q| + c1 q w, q' += g2 q|q| + c2 q w
  double g1_ft_per_rad2 = 0.0;
  double c1_per_rad = 0.0;
  double g2_per_rad = 0.0;
  double c2_per_ft = 0.0;
  std::string source;
};

struct HullShape {  // docs/rebuilt.md (rebuilt wave model)
  double length_over_diameter = 8.6;
  double bow_end_fraction = 0.23;
  double parallel_end_fraction = 0.74;
  double water_density_slug_ft3 = 1.9905;
  double gravity_ft_s2 = 32.174;
};

struct SuboffModel {
  std::string name;
  std::string source_file;
  double speed_ft_s = 0.0;                 // u
  Eigen::Matrix4d A = Eigen::Matrix4d::Zero();  // Eq. 185, states [w, q, theta, z]
  Eigen::Matrix<double, 4, 2> B = Eigen::Matrix<double, 4, 2>::Zero();  // columns [bow, stern]
  double delta_max_rad = 0.0;
  SecondOrderTerms second_order;
  // [force lb; moment lb ft] = disturbance_inertia * [F_d ft/s^2; M_d rad/s^2] (docs/model.md)
  Eigen::Matrix2d disturbance_inertia = Eigen::Matrix2d::Identity();
  double trim_shift_lever_ft = 0.0;
  HullShape hull;

  // [F_d, M_d] caused by a force (lb, downward positive) and a moment (lb ft, bow up positive).
  Eigen::Vector2d DisturbanceFromLoads(double force_lb, double moment_lb_ft) const {
    return disturbance_inertia.lu().solve(Eigen::Vector2d(force_lb, moment_lb_ft));
  }
};

// Nonlinear vertical-plane equations of motion, Eq. 169-173 (and 204-208 with two planes):
//   w'   = A11 w + A12 q + A13 sin(theta) + B1 . delta + F_d cos(theta) + g1 q|q| + c1 q w
//   q'   = A21 w + A22 q + A23 sin(theta) + B2 . delta + M_d cos(theta) + g2 q|q| + c2 q w
//   theta' = q
//   z'   = w cos(theta) - u sin(theta)
//   x_e' = w sin(theta) + u cos(theta)
// x = [w, q, theta, z, x_e]; delta = [bow, stern] (rad, already limited);
// disturbance = [F_d, M_d]. Pure: no state other than its arguments.
template <typename T>
void VerticalPlaneDerivatives(const SuboffModel& m, const T* x, const T* delta,
                              const T* disturbance, T* dx) {
  using std::abs;
  using std::cos;
  using std::sin;
  const T& w = x[kW];
  const T& q = x[kQ];
  const T& theta = x[kTheta];
  const T s = sin(theta);
  const T c = cos(theta);
  const T qq = q * abs(q);
  const SecondOrderTerms& so = m.second_order;
  dx[kW] = T(m.A(0, 0)) * w + T(m.A(0, 1)) * q + T(m.A(0, 2)) * s +
           T(m.B(0, kBow)) * delta[kBow] + T(m.B(0, kStern)) * delta[kStern] +
           disturbance[0] * c + T(so.g1_ft_per_rad2) * qq + T(so.c1_per_rad) * q * w;
  dx[kQ] = T(m.A(1, 0)) * w + T(m.A(1, 1)) * q + T(m.A(1, 2)) * s +
           T(m.B(1, kBow)) * delta[kBow] + T(m.B(1, kStern)) * delta[kStern] +
           disturbance[1] * c + T(so.g2_per_rad) * qq + T(so.c2_per_ft) * q * w;
  dx[kTheta] = q;
  dx[kZ] = w * c - T(m.speed_ft_s) * s;
  dx[kXe] = w * s + T(m.speed_ft_s) * c;
}

}  // namespace smc
