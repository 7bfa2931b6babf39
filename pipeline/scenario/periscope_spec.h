#pragma once
// Scenario sections of the periscope-depth kinds (format: scenarios/README_periscope.md),
// parsed strictly at load time: an unknown, missing or out-of-range key is an
// InputError naming the file, the key, the line and what was expected.
//   waves:        the sea case (case name, components, seed, band)
//   calibration:  the initial design and targets to calibrate against (scenario inputs:
//                 the printed Table 15 initial values), its protocol, tolerances, search
//   approach:     the depth step of Figures 35-36
//   controller:   a basic MIMO sliding mode law (S_lower, eta, phi)
//   figure:       35 (path) or 36 (state parameters)
#include <memory>
#include <optional>
#include <string>

#include "pipeline/compare/approach_claims.h"
#include "pipeline/periscope/approach.h"
#include "pipeline/periscope/calibration.h"
#include "pipeline/periscope/evaluate.h"
#include "pipeline/periscope/optimise_design.h"
#include "pipeline/periscope/realisation_spread.h"
#include "pipeline/periscope/sea_score.h"
#include "pipeline/scenario/kind.h"
#include "pipeline/scenario/optimisation_spec.h"

namespace smc::scenario {

// Each section below is read from the struct's schema (pipeline/common/schema_yaml.h): the
// struct's fields under their names, the optional ones written back with their defaults.

// waves: periscope::Case {case: ss3_head, components: 32, seed: 3, band_low_over_peak: 0.5 (opt),
//         band_high_over_peak: 4.0 (opt), jitter_fraction: 0.8 (opt), second_order: mean (opt)}
// (second_order: mean | slowly_varying, the second-order wave force as its mean alone or with
// its slowly varying part, waves::WaveFieldOptions).
periscope::Case ParsePeriscopeCase(YamlMap& map);
// The resource bound on a sea's wave components (a scenario's, not the stage's).
inline constexpr int kMaxWaveComponents = 4096;
void CheckComponents(YamlMap& map, int components);

// periscope::Protocol {z_cmd_ft, start: trimmed|rest, settle_s, t_end_s, sample_dt_s, rtol,
//  atol (opt), max_step_s, max_steps (opt), envelope_pitch_deg (opt), envelope_min_depth_ft (opt)}
periscope::Protocol ParsePeriscopeProtocol(YamlMap& map);

// The per-case part of a calibration block (docs/rebuilt.md): the initial design the wave
// scales are calibrated on and the mean depth / RMS error it must meet. Both are scenario inputs
// (the printed Table 15 initial values, copied into the scenario), not read from the reference.
//   design: {S_lower: [[S_theta_1, S_theta_2], [S_z_1, S_z_2]], eta: [e1, e2],
//            phi: [p1, p2] (opt., default [1, 1]), H_klb: 20, F_klb: 0}
//   target: {mean_depth_ft: 53.46, rms_error_ft: 1.48}
struct CaseCalibrationSpec {
  periscope::Design design;  // scheme smc_basic
  periscope::CalibrationTarget target;
};
// Reads the keys `design` and `target` of `map` (each strictly, finished); the caller finishes
// `map` itself, so the block may hold other keys (a case name, the protocol). Works for one case
// block of a four-case scenario as for the single block of Figures 35-36.
CaseCalibrationSpec ParseCaseCalibration(YamlMap& map);

// Reads periscope::CalibrationOptions: mean_tolerance_ft, rms_tolerance_ft (> 0), the optional
// max_iterations and the optional `search` map
//   search: {a_min, a_max, a_points, b_max, b_points, refine_starts} (each opt., defaults of
//            CalibrationOptions)
// from `map`, and starts the search at the box's centre; the caller finishes `map`.
periscope::CalibrationOptions ParseCalibrationOptions(YamlMap& map);

struct CalibrationSpec {
  periscope::Design design;
  periscope::CalibrationTarget target;
  periscope::Protocol protocol;
  periscope::CalibrationOptions options;
};
// calibration: {design: {...}, target: {...}, protocol: {...}, mean_tolerance_ft,
//               rms_tolerance_ft, search: {...} (opt.)}  (finished)
CalibrationSpec ParseCalibration(YamlMap& map);

// approach: periscope::ApproachSpec {start_depth_ft, target_depth_ft, step_time_s, t_end_s,
//            mean_from_s, heavy_klb, shift_aft_klb, sample_dt_s, rtol, atol (opt), max_step_s}
periscope::ApproachSpec ParseApproach(YamlMap& map);

// Optional `realisation_spread: {realisations (2..256), seed_stride (>= 1)}` at the root of a
// scenario (realisation_spread.h); realisations = 0 when absent.
periscope::SpreadOptions ParseSpread(YamlMap& root);

// controller: {scheme: smc_basic, S_lower: [[..], [..]], eta: [e1, e2], phi: [p1, p2]}
periscope::Design ParseSmcController(YamlMap& map);

struct ApproachScenario {
  static constexpr Kind kKind = Kind::kApproach;
  // chapter_claims: what the chapter reports for the approach (Figures 35-36), the targets of
  // the report's checks: {max_trim_deg, max_trim_tolerance_deg, mean_depth_ft,
  // mean_depth_tolerance_ft} (compare/approach_claims.h).
  compare::ApproachPrinted claims;
  int figure = 35;
  periscope::Case sea_case;
  CalibrationSpec calibration;
  periscope::ApproachSpec approach;
  periscope::Design design;
  periscope::SpreadOptions spread{0, 1000};  // the approach also in those realisations
  // Issue 20, `sea_from: tableNN.yaml` with `case:` in place of `waves` and `calibration`: the
  // case of that table's sea, calibrated as that sea is (any mode); empty otherwise.
  std::optional<periscope::CaseCalibration> sea_calibration;
  std::string sea_from;  // the table scenario, resolved ("" without sea_from)
  std::shared_ptr<const SeaSpec> sea;  // that table's sea (its score: sea_score.h), with sea_from
};
// Issue 20: the `approach` and `controller` sections of a Figure 35 scenario and its case
// (`case:` with sea_from, else `waves.case`), read alone (the rest of that file is parsed when it
// runs itself): what the score of a sea runs (sea_score.h). A missing or unreadable file is an
// InputError on `key` of `from`.
periscope::ApproachScoreSetup LoadApproachScoreSetup(const std::string& path, YamlMap& from,
                                                     const std::string& key);

// figure, waves and calibration (or sea_from and case), approach, controller, realisation_spread
// (opt.), chapter_claims.
template <>
ApproachScenario ParseSpec<ApproachScenario>(const Scenario& header, YamlMap& root);

}  // namespace smc::scenario
