#pragma once
// Numbers of one member's run of one design (simulate.h Samples), over the samples of
// the evaluation window [window_from_s, end of run]; e = z - z_cmd(t) (ft, depth down).
//
//   rms_about_command_ft   sqrt(mean e^2)
//   rms_about_mean_ft      sqrt(mean (z - mean z)^2)
//   mean_error_ft          mean e;   max_abs_error_ft  max |e|
//   within_fraction        fraction of samples with |e| <= within_band_ft (the chapter's +-1 ft)
//   saturation_fraction    fraction of samples with some active plane at its limit
//   rms_plane_rate_rad_s   sqrt(mean over planes and sample steps of (d delta / dt)^2), the
//                          commanded plane rate by first differences on the grid (chatter)
//   max_abs_pitch_rad      max |theta| (the approach's "maximum trim")
//   Steps (the last command change at t_step > 0, from z0 = z_cmd before it to z1 after):
//     time_to_reach_s      first t - t_step with |z - z1| <= reach_band_ft (NaN: never)
//     overshoot_ft         max over t >= t_step of (z - z1) sign(z1 - z0), floored at 0
//   broached               min z over the whole run < broach_depth_ft (shallower); a diverged
//                          run counts as broached when a broach depth is set (the boat left
//                          the model's range, so no claim that it stayed below is made)
//   settled                |z - z_final| <= settle_band_ft over the last settle_window_s
//   steady_error_ft        mean e over the last settle_window_s (when settled, else NaN)
//   diverged               the run stopped (non-finite state, pitch past 90 deg, step
//                          collapse) or |e| > divergence_ft somewhere: its other numbers are
//                          NaN, so aggregates count divergence and never average it.
#include <cstdint>
#include <string>

#include "pipeline/simulate/simulate.h"

namespace smc::ensemble {

struct MetricOptions {
  double window_from_s = 0.0;
  double within_band_ft = 1.0;
  double reach_band_ft = 1.0;
  double broach_depth_ft = -1e300;  // off unless set
  double settle_window_s = 100.0;
  double settle_band_ft = 0.1;
  double divergence_ft = 1000.0;
};

// How a member's run went (the status shape of docs/conventions.md: a code, a message, ok()).
enum class MemberStatus {
  kOk,
  kDesignFailed,   // the design could not be built on the nominal model (message: why)
  kRunFailed,      // the simulation stopped (message: its sim::RunStatus, e.g. "step size collapse")
  kTooFewSamples,  // the run kept fewer than two samples
  kDiverged,       // depth left the divergence band
  kEmptyWindow,    // no sample inside the scoring window
  kLeftEnvelope,   // |theta| beyond the protocol's envelope (periscope members)
};
const char* ToString(MemberStatus status);  // ok | design_failed | run_failed | too_few_samples | ...

struct MemberMetrics {
  MemberStatus status = MemberStatus::kOk;
  std::string message;  // kDesignFailed: why; kRunFailed: the run's status; otherwise empty
  bool ok() const { return status == MemberStatus::kOk; }
  // The status as a member line spells it: "ok", "diverged", ..., the run's status itself
  // ("step size collapse") for kRunFailed and "design_failed: <why>" for kDesignFailed.
  std::string StatusText() const;
  // The inverse of StatusText; std::invalid_argument naming an unknown text.
  void SetStatusText(const std::string& text);
  bool diverged = false;
  bool broached = false;
  bool settled = false;
  double rms_about_command_ft = 0, rms_about_mean_ft = 0, mean_error_ft = 0, max_abs_error_ft = 0;
  double within_fraction = 0, saturation_fraction = 0, rms_plane_rate_rad_s = 0;
  double max_abs_pitch_rad = 0;
  double time_to_reach_s = 0, overshoot_ft = 0;  // NaN without a step
  double steady_error_ft = 0;
  double min_depth_ft = 0;
};

// planes: the law's active planes (kBow/kStern); delta_max_rad: their limit.
MemberMetrics ComputeMemberMetrics(const sim::SimulationResult& run, const sim::Problem& problem,
                                   const MetricOptions& options);

}  // namespace smc::ensemble
