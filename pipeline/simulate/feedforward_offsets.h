#pragma once
// Feedforward offsets of the stern-plane sliding mode law (SIMO, one control) that cancel
// a constant disturbance in the steady state (Eq. 189-193), and the depth the settled loop
// then holds. The law is u = K e + Ks eta sat(sigma / phi) with sigma = S^T e + S_f.
//
// In a settled steady state sigma sits inside the boundary layer, so
//   delta = K_w w + K_theta theta + K_z z + Ks eta (S_w w + S_theta theta + S_z z + S_f) / phi.
//  - Nonlinear form (Eq. 190): S_f from the consistent settled w, theta, delta at z = 0,
//      S_f = phi (delta - K_w w - K_theta theta) / (Ks eta) - S_w w - S_theta theta,
//    so the loop settles at z = 0.
//  - Linear form (Eq. 191-193): S_f = G_F F_d + G_M M_d, each gain the Eq. 190 offset of the
//    linear closed-form steady state per unit disturbance (Eq. 158-160); the loop then
//    settles at a residual z_ss (Eq. 178 solved for z with the offset).
#include <Eigen/Dense>
#include <optional>

#include "pipeline/control/control_law.h"
#include "pipeline/simulate/simulate.h"
#include "pipeline/simulate/steady_values.h"

namespace smc::sim {

struct FeedforwardOffset {
  FeedforwardKind kind = FeedforwardKind::kNone;  // kConstantOffset | kDisturbanceGain
  double S_f = 0.0;                              // sigma offset at the run's disturbance
  Eigen::Vector2d G = Eigen::Vector2d::Zero();   // [G_F, G_M] per unit disturbance (linear)
  // Depth of the settled loop with this offset: 0 for the nonlinear form; Eq. 178 with S_f
  // for the linear form (empty when the settled branch was not solved).
  std::optional<double> z_settled_ft;
  // The simulator's description of this feedforward (one control).
  Feedforward ToFeedforward() const;
};

// S_f of Eq. 190 for the law at switching gain eta_switch from the settled w, theta, delta.
double OffsetFromSettled(const ControlLaw& law, double eta_switch, const SteadyStateValues& settled);

// z at which the settled loop sits with a sigma offset S_f (Eq. 178 with the offset).
double SettledDepthWithOffset_ft(const ControlLaw& law, double eta_switch,
                                 const SteadyStateValues& settled, double S_f);

// Eq. 190: constant offset from the consistent settled branch (z = 0).
FeedforwardOffset NonlinearFeedforward(const ControlLaw& law, double eta_switch,
                                       const SteadyStateValues& settled);

// Eq. 191-193: G from the linear steady states per unit F_d (unit_F) and per unit M_d
// (unit_M); S_f = G [F_d; M_d]; z_settled_ft from the settled branch when it is known.
FeedforwardOffset LinearFeedforward(const ControlLaw& law, double eta_switch,
                                    const SteadyStateValues& unit_F,
                                    const SteadyStateValues& unit_M, double F_d_ft_s2,
                                    double M_d_rad_s2,
                                    const std::optional<SteadyStateValues>& settled);

}  // namespace smc::sim
