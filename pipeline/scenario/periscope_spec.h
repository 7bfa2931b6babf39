#pragma once
// Scenario sections of the periscope-depth kinds (format: scenarios/README_periscope.md),
// parsed strictly from Scenario::extra: an unknown, missing or out-of-range key is an
// InputError naming the file, the key, the line and what was expected.
//   waves:        the sea case (case name, components, seed, band)
//   calibration:  the printed initial design to calibrate against, its protocol, tolerances
//   approach:     the depth step of Figures 35-36
//   controller:   a basic MIMO sliding mode law (S_lower, eta, phi)
//   figure:       35 (path) or 36 (state parameters)
#include <string>

#include "pipeline/periscope/approach.h"
#include "pipeline/periscope/calibration.h"
#include "pipeline/periscope/evaluate.h"
#include "pipeline/scenario/scenario.h"

namespace smc::scenario {

// waves: {case: ss3_head, components: 32, seed: 3, band_low_over_peak: 0.5 (opt),
//         band_high_over_peak: 4.0 (opt), jitter_fraction: 0.8 (opt)}
periscope::Case ParsePeriscopeCase(YamlMap& map);

// {z_cmd_ft, start: trimmed|rest, settle_s, t_end_s, sample_dt_s, rtol, atol (opt),
//  max_step_s, max_steps (opt), envelope_pitch_deg (opt)}
periscope::Protocol ParsePeriscopeProtocol(YamlMap& map);

// The printed design of a table stage for one case, from the reference file, e.g.
// ("table15", "initial", "ss3_head"): S_lower, eta, H/F (w_co for table16). Throws InputError
// naming the reference file and the dotted key when a cell is missing or unreadable.
periscope::Design PrintedSmcDesign(const std::string& reference_file, const std::string& table,
                                   const std::string& stage, const std::string& case_name);
// Its printed mean depth and RMS error, the calibration targets.
periscope::CalibrationTarget PrintedTargets(const std::string& reference_file,
                                            const std::string& table, const std::string& stage,
                                            const std::string& case_name);

struct CalibrationSpec {
  std::string design_source;  // "table15.initial"
  periscope::Design design;
  periscope::CalibrationTarget target;
  periscope::Protocol protocol;
  periscope::CalibrationOptions options;
};
// calibration: {design: table15.initial, protocol: {...}, mean_tolerance_ft, rms_tolerance_ft,
//               max_iterations}
CalibrationSpec ParseCalibration(YamlMap& map, const std::string& reference_file,
                                 const std::string& case_name);

// approach: {start_depth_ft, target_depth_ft, step_time_s, t_end_s, mean_from_s, heavy_klb,
//            shift_aft_klb, sample_dt_s, rtol, atol (opt), max_step_s}
periscope::ApproachSpec ParseApproach(YamlMap& map);

// controller: {scheme: smc_basic, S_lower: [[..], [..]], eta: [e1, e2], phi: [p1, p2]}
periscope::Design ParseSmcController(YamlMap& map);

struct ApproachScenario {
  int figure = 35;
  periscope::Case sea_case;
  CalibrationSpec calibration;
  periscope::ApproachSpec approach;
  periscope::Design design;
};
ApproachScenario ParseApproachScenario(const Scenario& s);

}  // namespace smc::scenario
