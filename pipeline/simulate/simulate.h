#pragma once
// SIMULATE stage: the closed loop of the nonlinear vertical-plane model
// (Eq. 169-173, 204-208) under a sliding mode or state-feedback law (Eq. 129, 149,
// 151, 196, 211-212), integrated by advance_dense.h (options in integrator.h).
//
// Simulated state (fixed capacity kSimStates; the controller's memory lives here
// and nowhere else):
//   [0..4] plant [w, q, theta, z, x_e]                    (suboff_model.h)
//   [5]    zI,  zI' = z - z_cmd(t)              (Eq. 194, 230; only when the law has 5 states)
//   [6..7] d_f = [F_d_f, M_d_f],  d_f' = w_co (d_in - d_f)   (Eq. 222-227; only with
//          kFilteredDisturbanceGain; d_in = d, or Feedforward::input when set)
//   [8..9] the plane angles [bow, stern] when they follow their commands through a rate limit
//          (plane_rate_limit_rad_s > 0): delta' = clip((delta_cmd - delta) / tau, +-rate)
// Unused entries have zero derivative and stay at zero.
//
// Options of the sea study (issue 20, docs/sea_study.md), each off by default:
//   water_motion (H1)           the law sees e_w = w - w_water, e_q = q - q_water;
//   Feedforward::input (H3)     what the feedforward sees, instead of the plant's disturbance;
//   control_hold_s (H4)         > 0: fixed-step classical Runge-Kutta 4, the plane command
//                               computed at t = k h (and at each command change) and held
//                               until the next; steps also end at the sample times;
//   plane_rate_limit_rad_s (H5) > 0: the planes are states, as above.
//
// Control evaluation at time t (the same function at every RHS call and sample):
//   d      = disturbance.Accelerations(t, plant)                     [F_d, M_d]
//   e      = [w - 0, q - 0, theta - 0, z - z_cmd(t), (zI)]           (x_cmd: level, at z_cmd)
//   offset = none | S_f | G d | G d_f                                (Eq. 189-193, 222-227)
//   sigma  = S^T e + offset;  delta = clip(K e + Ks diag(eta) satsign(sigma / phi))
//   plant' = VerticalPlaneDerivatives(model, plant, delta, d)
// z_cmd(t) is piecewise constant; the run is integrated segment by segment between
// command changes so that no step straddles a jump.
#include <Eigen/Dense>
#include <array>
#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include "models/suboff_model.h"
#include "pipeline/control/control_law.h"
#include "pipeline/simulate/disturbance.h"
#include "pipeline/simulate/integrator.h"

namespace smc::sim {

constexpr int kZIntegral = 5;
constexpr int kFdFiltered = 6;
constexpr int kMdFiltered = 7;
constexpr int kBowPlaneState = 8;
constexpr int kSternPlaneState = 9;
constexpr std::size_t kSimStates = 10;
using SimState = std::array<double, kSimStates>;

// z_cmd(t) = z_cmd_ft of the last entry with t_start_s <= t (of the first entry before it).
struct DepthCommand {
  double t_start_s = 0.0;
  double z_cmd_ft = 0.0;
};

enum class FeedforwardKind {
  kNone,
  kConstantOffset,           // sigma offset S_f (SIMO nonlinear feedforward, Eq. 189-190)
  kDisturbanceGain,          // offset = G [F_d; M_d] (SIMO linear, Eq. 191-193)
  kFilteredDisturbanceGain,  // offset = G [F_d_f; M_d_f], low-pass at w_co (MIMO, Eq. 222-227)
};

struct Feedforward {
  FeedforwardKind kind = FeedforwardKind::kNone;
  Eigen::VectorXd sigma_offset;  // S_f, one entry per control (kConstantOffset)
  Eigen::MatrixXd gain;          // G, controls x 2, columns [F_d, M_d] (gain kinds)
  double cutoff_rad_s = 0.0;     // w_co > 0 (kFilteredDisturbanceGain)
  // d_f(0) = d_in(0, plant(0)) (the filter has been running) when true, else 0.
  bool filter_starts_at_disturbance = true;
  // What the gain kinds see (H3 of docs/sea_study.md); null: the plant's disturbance.
  std::shared_ptr<const DisturbanceSource> input;
};

// Immutable description of one run.
struct Problem {
  SuboffModel model;
  ControlLaw law;  // 4 states [w, q, theta, z] or 5 with zI; 1 or 2 controls
  std::vector<DepthCommand> depth_commands = {DepthCommand{}};  // sorted by t_start_s
  std::array<double, kPlantStates> initial_plant{};             // [w, q, theta, z, x_e] at t = 0
  double initial_integral_ft_s = 0.0;  // zI(0), used when the law has 5 states
  Feedforward feedforward;
  // Shared because it is immutable and typically common to a batch of runs.
  std::shared_ptr<const DisturbanceSource> disturbance;
  // The sea study's options (see the header comment; all off by default).
  std::shared_ptr<const WaterMotionSource> water_motion;  // H1; null: earth-relative
  double control_hold_s = 0.0;               // H4; 0: adaptive Dormand-Prince, continuous law
  double plane_rate_limit_rad_s = 0.0;       // H5; 0: the planes are where they are commanded
  double plane_servo_time_constant_s = 0.1;  // H5: tau inside the rate limit, > 0

  bool has_integral() const { return law.states() == 5; }
  bool has_filter() const { return feedforward.kind == FeedforwardKind::kFilteredDisturbanceGain; }
  bool has_plane_states() const { return plane_rate_limit_rad_s > 0.0; }
  double DepthCommandAt(double t_s) const;
};

// Empty when the problem is consistent; otherwise a sentence naming the field
// (sizes of S, K, Ks, eta, phi, planes, feedforward; schedule order; missing source).
// A non-finite initial state is not an error here: it is reported as kNonFiniteState.
std::string ValidateProblem(const Problem& problem);

// Columns on the fixed output grid. delta_* are the commanded, clipped plane angles
// recomputed from the sampled state; sigma[j] is surface j (empty for state feedback
// and for j >= controls); F_d, M_d are the raw source values.
struct Samples {
  std::vector<double> t_s, w_ft_s, q_rad_s, theta_rad, z_ft, x_e_ft, z_cmd_ft;
  std::vector<double> z_integral_ft_s;  // only with zI
  std::vector<double> delta_bow_rad, delta_stern_rad;
  std::array<std::vector<double>, 2> sigma;
  std::vector<double> F_d_ft_s2, M_d_rad_s2;
  std::vector<double> F_d_filtered_ft_s2, M_d_filtered_rad_s2;  // only with the filter
  std::size_t size() const { return t_s.size(); }
};

struct SimulationResult {
  RunStatus status = RunStatus::kOk;
  std::string message;     // one sentence; says what failed and when
  double t_stopped_s = 0;  // t_end_s when kOk
  long steps = 0;
  long rhs_evaluations = 0;
  Samples samples;         // grid times up to t_stopped_s
  SimState final_state{};  // state at t_stopped_s
  bool ok() const { return status == RunStatus::kOk; }
  std::string BriefReport() const;
};

// Throws std::invalid_argument with the sentence of ValidateProblem or
// IntegratorOptions::Validate for bad input; numerical failures are statuses.
SimulationResult Simulate(const Problem& problem, const IntegratorOptions& options);

}  // namespace smc::sim
