#pragma once
// Evaluation of one depth-keeping design at periscope depth in one sea case (Tables 15-18):
// build the closed loop, simulate the nonlinear model (Eq. 204-208) in the case's waves and
// trim, and score the depth over an evaluation window. This is the function the optimisation
// stage calls hundreds of times: it is deterministic, thread-safe (all inputs immutable; the
// wave field is shared), and a failing design is a status, never an exception.
//
// Schemes (two planes, [bow, stern], |delta| <= delta_max):
//   kSmcBasic (Eq. 209-219): S = [I2; S_lower], S_lower rows theta, z (2 x 2, the design
//     variables of Eq. 220); K = -(S^T B)^-1 S^T A, Ks = -(S^T B)^-1 (GainsFromSurface);
//     u = K e + Ks diag(eta) satsign(sigma / phi), sigma = S^T e, e = x - [0, 0, 0, z_cmd].
//   kSmcFeedforward (Eq. 222-227): sigma = S^T e + G d_f, d_f = [F_d, M_d] low-pass filtered,
//     d_f' = w_co (d - d_f) (filter states in the simulated state, simulate.h). G (2 x 2) from
//     the linear steady state of the basic law inside its boundary layer:
//       e' = A_cl e + E d,  A_cl = A + B (K + Ks L S^T),  L = diag(eta / phi),  E = [I2; 0]
//       z_ss - z_cmd = [G_F, G_M] d,  [G_F, G_M] = z row of (-A_cl^-1 E)          (Eq. 223)
//     The offset must supply inside the surfaces what the steady depth error carries there
//     (Eq. 224): sigma_offset = S_z (z_ss - z_cmd), S_z = the z row of S (one entry per
//     surface), so G = S_z^T [G_F, G_M]. Why this zeroes the linear steady error: let e* be
//     the steady state without offset and e' = e* with its z entry set to 0. The z column of A
//     and of K is zero, and S^T e' + G d = S^T e* - S_z^T e*_z + S_z^T e*_z = S^T e*, so the
//     control and every derivative at e' equal those at e*: e' is the (unique) steady state
//     of the loop with offset, with z = z_cmd exactly.
//   kSmcIntegral (Eq. 230-232): states [w, q, theta, z, zI], zI' = z - z_cmd; S = [I2; S_lower]
//     with S_lower rows theta, z, zI (3 x 2).
//   kFullState (Chapter IV rebuilt, docs/rebuilt.md): LQR u = K e, K = -R^-1 B^T P
//     (BuildLaw source "lqr") with Q = diag(10^log10_Q), R = diag(R_diag).
//   kFullStateFeedforward: u = K e - B1^-1 d_f, B1 = top 2 x 2 of B: the planes cancel the
//     filtered disturbance accelerations in the w', q' rows (linear steady error zero).
//     The simulator adds G d_f (G = -B1^-1) to the state-feedback control.
//   kFullStateIntegral: the same LQR on the 5 states with zI.
//
// Start (Protocol::start): kTrimmed starts the plant at the linear closed-loop steady state
// under the steady part of the disturbance at z_cmd, theta = 0 (trim and suction; with zI and
// the filter at their steady values), kRest at w = q = theta = 0, z = z_cmd, zI = 0.
//
// Metrics (metrics.h) over the samples with settle_s <= t <= t_end_s: mean depth, RMS about
// that mean (objective of Table 15, Eq. 220), RMS about z_cmd (Tables 16-17, Eq. 228, 233),
// the largest excursion about each.
#include <Eigen/Dense>
#include <complex>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "models/suboff_model.h"
#include "pipeline/periscope/periscope_case.h"
#include "pipeline/periscope/trim_wave_disturbance.h"
#include "pipeline/simulate/metrics.h"
#include "pipeline/simulate/simulate.h"

namespace smc::periscope {

using Complex = std::complex<double>;

enum class Scheme {
  kSmcBasic,
  kSmcFeedforward,
  kSmcIntegral,
  kFullState,
  kFullStateFeedforward,
  kFullStateIntegral,
};
const char* ToString(Scheme scheme);  // smc_basic, smc_feedforward, ..., full_state_integral
// The scheme of a name from ToString; nullopt otherwise.
std::optional<Scheme> SchemeFromString(const std::string& name);
bool IsSlidingMode(Scheme scheme);
bool HasIntegral(Scheme scheme);
bool HasFeedforward(Scheme scheme);

struct Design {
  Scheme scheme = Scheme::kSmcBasic;
  // Sliding mode: rows theta, z (and zI for kSmcIntegral) of S, one column per surface.
  Eigen::MatrixXd S_lower;
  Eigen::Vector2d eta{0.0, 0.0};    // switching gains (Eq. 218)
  Eigen::Vector2d phi{1.0, 1.0};    // boundary layers (Eq. 219)
  // Full state: log10 of the Q diagonal, [w, q, theta, z] (and zI), and the R diagonal.
  std::vector<double> log10_Q;
  Eigen::Vector2d R_diag{1.0, 1.0};
  TrimLoads trim{0.0, 0.0};   // H, F (klb), design variables of Eq. 220
  double w_co_rad_s = 0.0;    // feedforward cut-off (Eq. 228)
};

// A design of the right shape for the scheme with every value zero (S_lower, log10_Q; eta,
// trim and w_co as the struct's defaults): the scenario parsers fill in what the scenario
// declares. The chapter's designs live in the scenario files, not here.
Design EmptyDesign(Scheme scheme);

// The optimiser's view: names and values of the design variables, in this order
//   sliding mode:  S_theta_1, S_theta_2, S_z_1, S_z_2, [S_zI_1, S_zI_2], eta_1, eta_2, H, F, [w_co]
//   full state:    log10_Q_w, log10_Q_q, log10_Q_theta, log10_Q_z, [log10_Q_zI], H, F, [w_co]
// (phi and R are fixed at the values of `base`).
std::vector<std::string> VariableNames(Scheme scheme);
std::vector<double> ToVector(const Design& design);
// Throws std::invalid_argument when values.size() != VariableNames(base.scheme).size().
Design FromVector(const Design& base, const std::vector<double>& values);

enum class StartCondition { kTrimmed, kRest };

struct Protocol {
  double z_cmd_ft = 55.0;      // commanded depth (docs/periscope_depth.md)
  StartCondition start = StartCondition::kTrimmed;
  double settle_s = 100.0;     // not counted
  double t_end_s = 400.0;      // evaluation window [settle_s, t_end_s]
  double sample_dt_s = 0.5;
  double rtol = 1e-5;
  double atol = 1e-7;
  double max_step_s = 1.0;
  long max_steps = 20000;      // a design that needs more is reported, not waited for
  double envelope_pitch_deg = 30.0;  // |theta| beyond: left the model's range
  double envelope_min_depth_ft = 0.0;  // z at or above: broached

  // "" when valid, otherwise a sentence naming the field, its value and the rule it breaks.
  std::string Validate() const;

  // The one field list (pipeline/common/schema.h): rules, YAML keys, cache key, JSON.
  static constexpr const char* kSchemaName = "Protocol";
  template <class Archive>
  void Serialize(Archive* a) {
    using schema::Check;
    a->Visit("z_cmd_ft", &z_cmd_ft, Check([&] { return std::isfinite(z_cmd_ft); }, "a finite commanded depth in ft"));
    a->Choice("start", &start, {{StartCondition::kTrimmed, "trimmed"}, {StartCondition::kRest, "rest"}});
    a->Visit("settle_s", &settle_s,
             Check([&] { return settle_s >= 0.0; }, "a non-negative settling time in s"));
    a->Visit("t_end_s", &t_end_s,
             Check([&] { return t_end_s > settle_s && std::isfinite(t_end_s); },
                   "a finite run end in s after settle_s"));
    a->Visit("sample_dt_s", &sample_dt_s,
             Check([&] { return sample_dt_s > 0.0 && sample_dt_s < t_end_s - settle_s; },
                   "a positive spacing in s, shorter than the window t_end_s - settle_s"));
    a->Visit("rtol", &rtol, Check([&] { return rtol > 0.0 && rtol < 1.0; }, "a relative tolerance with 0 < rtol < 1"));
    a->Visit("atol", &atol, Check([&] { return atol > 0.0 && std::isfinite(atol); }, "a positive absolute tolerance"));
    a->Visit("max_step_s", &max_step_s,
             Check([&] { return max_step_s >= 0.0 && std::isfinite(max_step_s); },
                   "a non-negative step bound in s (0: none)"));
    a->Visit("max_steps", &max_steps, Check([&] { return max_steps >= 1; }, "a positive step count"));
    a->Visit("envelope_pitch_deg", &envelope_pitch_deg,
             Check([&] { return envelope_pitch_deg > 0.0 && envelope_pitch_deg < 35.0; },
                   "a pitch limit in deg with 0 < value < 35 (the wave table's range)"));
    a->Visit("envelope_min_depth_ft", &envelope_min_depth_ft,
             Check([&] { return std::isfinite(envelope_min_depth_ft); },
                   "a finite depth in ft (at or above it the boat has broached)"));
  }
};

// One case ready to evaluate: its definition (with scales) and the shared wave field.
struct SeaCase {
  Case spec;
  std::shared_ptr<const waves::WaveField> field;  // null: no waves (trim only)
};
SeaCase MakeSeaCase(const SuboffModel& model, const Case& spec);

enum class EvalStatus {
  kOk,
  kInvalidInput,      // a design or protocol field out of range (the message names it)
  kDesignFailed,      // S^T B singular, LQR without a solution, singular linear loop
  kSimulationFailed,  // non-finite state, pitch past 90 deg, step collapse, too many steps
  kLeftEnvelope,      // |theta| or depth beyond Protocol's envelope
};
const char* ToString(EvalStatus status);

// The closed loop as built (and its linearisation inside the boundary layer).
struct BuiltScheme {
  EvalStatus status = EvalStatus::kDesignFailed;  // kOk, kInvalidInput or kDesignFailed
  std::string message;
  bool ok() const { return status == EvalStatus::kOk; }
  sim::Problem problem;
  // Sliding-surface eigenvalues (sliding mode, GainsFromSurface) or closed-loop eigenvalues of
  // A + B K (full state), sorted by real part.
  std::vector<Complex> eigenvalues;
  double max_real_eigenvalue = 0.0;  // constraint of Eq. 221, 229, 234
  Eigen::MatrixXd S, K, Ks;          // S empty for full state
  Eigen::MatrixXd feedforward_gain;  // G (2 x 2) of the feedforward schemes
  // e' = A_cl e + E_cl d_f (+ E d): the linear loop, e = x - x_cmd (n = 4 or 5).
  Eigen::MatrixXd A_cl, E_cl;
};

// The integrator settings of a protocol's run (horizon, sampling, tolerances, step bounds).
sim::IntegratorOptions ProtocolIntegrator(const Protocol& protocol);

// Builds the problem (plant start included) for the design in the case, with the case's
// structure (sea_structure.h: what the law measures, the suction, the feedforward's input, the
// hold and the rate limit). periscope_depth_ft is the depth at which a suction fixed by
// SuctionDepth::kAtCommand is evaluated (protocol.z_cmd_ft when not given; the approach gives
// its target depth).
BuiltScheme BuildScheme(const SuboffModel& model, const SeaCase& sea, const Design& design,
                        const Protocol& protocol,
                        std::optional<double> periscope_depth_ft = std::nullopt);

// Linear steady error e_ss = -A_cl^-1 (E_cl + [I2; 0]) d under a constant disturbance d
// (filtered and raw equal); nullopt when A_cl is singular.
std::optional<Eigen::VectorXd> LinearSteadyError(const BuiltScheme& built, const Eigen::Vector2d& d);

struct Evaluation {
  EvalStatus status = EvalStatus::kOk;
  std::string message;
  bool ok() const { return status == EvalStatus::kOk; }
  sim::DepthMetrics metrics;  // over [settle_s, t_end_s]; NaN unless ok
  std::vector<Complex> eigenvalues;
  double max_real_eigenvalue = 0.0;
  Eigen::MatrixXd S, K, Ks, feedforward_gain;
  double max_abs_theta_deg = 0.0;  // over the whole run
  double max_abs_plane_rad = 0.0;  // over the whole run, either plane
  // Share of the samples of the evaluation window with at least one plane at its limit
  // (|delta| >= delta_max (1 - 1e-9)): near 1, the law is bang-bang; NaN unless ok.
  double plane_saturation_fraction = 0.0;
  // Time the run stayed valid: t_end_s when ok, the time it left the envelope, the last time
  // reached when the integration failed, 0 when nothing was simulated.
  double survived_s = 0.0;
  long steps = 0;
  long rhs_evaluations = 0;
  std::optional<sim::Samples> samples;  // when keep_samples (also for a failed run)
};

Evaluation Evaluate(const SuboffModel& model, const SeaCase& sea, const Design& design,
                    const Protocol& protocol, bool keep_samples = false);

}  // namespace smc::periscope
