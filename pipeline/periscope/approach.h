#pragma once
// Approach to periscope depth (Figures 35-36, docs/periscope_depth.md): commanded depth steps from
// start_depth_ft to target_depth_ft at step_time_s; the boat starts trimmed at the start depth
// (the linear closed-loop steady state under the steady disturbance there). The chapter's
// observations are checked on the run:
//   - no overshoot: before the mean window, the boat never rises above the periscope-depth
//     mean by more than the largest wave-induced excursion about that mean inside the window
//     (overshoot_ft <= wave_band_ft);
//   - the largest trim angle during the approach (printed: about 10 deg);
//   - the mean depth at periscope depth over [mean_from_s, t_end_s] (printed: 50.75 ft).
#include <cmath>
#include <string>

#include <cstdint>
#include <vector>

#include "pipeline/periscope/evaluate.h"
#include "pipeline/periscope/realisation_spread.h"

namespace smc::periscope {

struct ApproachSpec {
  double start_depth_ft = 140.0;
  double target_depth_ft = 50.0;
  double step_time_s = 20.0;
  double t_end_s = 700.0;
  double mean_from_s = 400.0;  // mean window [mean_from_s, t_end_s]
  TrimLoads trim{25.0, 0.0};   // 25 klb heavy, no moment correction
  double sample_dt_s = 0.25;
  double rtol = 1e-6, atol = 1e-8, max_step_s = 0.5;

  // "" when valid, otherwise a sentence naming the field, its value and the rule it breaks.
  std::string Validate() const;

  // The one field list (pipeline/common/schema.h): rules, YAML keys, cache key, JSON.
  static constexpr const char* kSchemaName = "ApproachSpec";
  template <class Archive>
  void Serialize(Archive* a) {
    using schema::Check;
    auto finite = [](double v) { return std::isfinite(v); };
    a->Visit("start_depth_ft", &start_depth_ft,
             Check([&] { return finite(start_depth_ft); }, "a finite depth in ft"));
    a->Visit("target_depth_ft", &target_depth_ft,
             Check([&] { return finite(target_depth_ft); }, "a finite depth in ft"));
    a->Visit("step_time_s", &step_time_s,
             Check([&] { return step_time_s >= 0.0; }, "a non-negative step time in s"));
    a->Visit("t_end_s", &t_end_s,
             Check([&] { return t_end_s > mean_from_s && finite(t_end_s); }, "a finite run end in s after mean_from_s"));
    a->Visit("mean_from_s", &mean_from_s,
             Check([&] { return mean_from_s > step_time_s; }, "a window start in s after step_time_s"));
    a->Visit("trim", &trim, schema::kInline);
    a->Visit("sample_dt_s", &sample_dt_s,
             Check([&] { return sample_dt_s > 0.0 && sample_dt_s < t_end_s; }, "a positive spacing in s, shorter than the run"));
    a->Visit("rtol", &rtol, Check([&] { return rtol > 0.0 && rtol < 1.0; }, "a relative tolerance with 0 < rtol < 1"));
    a->Visit("atol", &atol, Check([&] { return atol > 0.0 && finite(atol); }, "a positive absolute tolerance"));
    a->Visit("max_step_s", &max_step_s,
             Check([&] { return max_step_s >= 0.0 && finite(max_step_s); }, "a non-negative step bound in s (0: none)"));
  }
};

struct ApproachResult {
  bool ok = false;
  std::string message;
  sim::SimulationResult run;  // samples on the grid
  std::vector<Complex> eigenvalues;
  double mean_depth_ft = 0.0;         // over the mean window
  double rms_about_mean_ft = 0.0;     // over the mean window
  double wave_band_ft = 0.0;          // max |z - mean| over the mean window
  double min_depth_before_window_ft = 0.0;  // shallowest point after the step, before the window
  double overshoot_ft = 0.0;          // max(0, mean - min_depth_before_window)
  bool no_overshoot = false;          // overshoot_ft <= wave_band_ft
  double max_theta_deg = 0.0;         // largest bow-up trim angle during the depth change
                                      // (from the step until depth enters the band)
  double max_theta_whole_run_deg = 0.0;  // the same over the whole run after the step
  double t_max_theta_s = 0.0;
  double max_abs_plane_deg = 0.0;
  double time_to_band_s = 0.0;  // first time after the step that |z - mean| <= wave_band_ft
};

// The chapter's numbers of one approach run (the fields of ApproachResult after `run`), from
// its samples: what RunApproach reports, and what an ensemble member of the approach scores
// (pipeline/ensemble/periscope_members.h).
struct ApproachScore {
  double mean_depth_ft = 0.0, rms_about_mean_ft = 0.0, wave_band_ft = 0.0;
  double min_depth_before_window_ft = 0.0, overshoot_ft = 0.0;
  bool no_overshoot = false;
  double max_theta_deg = 0.0, max_theta_whole_run_deg = 0.0, t_max_theta_s = 0.0;
  double max_abs_plane_deg = 0.0, time_to_band_s = 0.0;
};
ApproachScore ScoreApproach(const sim::Samples& samples, const ApproachSpec& spec);

// The integrator options RunApproach uses for `spec`.
sim::IntegratorOptions ApproachIntegrator(const ApproachSpec& spec);

// The closed loop of the approach as RunApproach integrates it: the design with spec.trim,
// started trimmed at the start depth, and the commanded-depth step (no simulation).
BuiltScheme BuildApproach(const SuboffModel& model, const SeaCase& sea, const Design& design,
                          const ApproachSpec& spec);

ApproachResult RunApproach(const SuboffModel& model, const SeaCase& sea, const Design& design,
                           const ApproachSpec& spec);

// One member of the approach over a realisation spread (realisation_spread.h).
struct ApproachMember {
  std::uint64_t seed = 0;
  bool ok = false;
  double mean_depth_ft = 0.0, max_theta_deg = 0.0;  // as ApproachResult; meaningless unless ok
  bool no_overshoot = false;
};
// The approach in every member of the spread of its calibrated sea: member 0 IS the sea of
// `run` (same seed, scales and field) and reuses it; the others are run in order.
struct ApproachSpread {
  std::vector<ApproachMember> members;
  int ran = 0;           // members that ran to the end
  int no_overshoot = 0;  // of those
  std::vector<double> mean_depth_ft, max_theta_deg;  // of those, in member order
  Spread mean_depth, max_theta;                      // Summarise of the two
};
ApproachSpread RunApproachSpread(const SuboffModel& model, const std::vector<SeaCase>& members,
                                 const Design& design, const ApproachSpec& spec, const ApproachResult& run);

}  // namespace smc::periscope
