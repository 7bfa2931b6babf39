#pragma once
// Calibration `joint` (issue 20, item 2; docs/sea_study.md): per case, ONE pair of wave scales
// (a first order, b >= 0 suction) fitted to several printed initial designs of the case at once
// (Tables 15, 16 and 17: mean depth and RMS of each, 6 targets for 2 scales, so the fit is
// over-determined and its residual is a finding), or to a subset of them (the folds of the
// leave-one-table-out cross-validation). A sea stays one sea for every law of the case.
//
// Mismatch over the targets t, each with its own objective (RMS about the mean for Table 15,
// about the command for Tables 16-17, as printed):
//   J(a, b) = sum_t ((mean_t - mean_t*) / mean_scale_ft)^2 + (ln(rms_t / rms_t*) / rms_log_scale)^2
// (the RMS in logarithms: the printed RMS span 0.4-13 ft, and a factor counts the same at both
// ends). Method as CalibrateWith (calibration.h): the same coarse grid over (a, b) and the start
// point, then COBYLA on (log a, b) from the refine_starts best points, at most max_iterations
// evaluations each; the result is the evaluated point of lowest J. A failed simulation of any
// target is a penalised point, never chosen. Deterministic.
//
// The result is a CalibrationResult (so that every report and Session entry takes it as any
// other calibration): design and target are those of the first target (Table 15), `joint` holds
// every target's achieved values at the chosen scales, and `status` is kTargetsMet only when every
// target is met within the options' tolerances (not expected of an over-determined fit).
#include <functional>
#include <string>
#include <vector>

#include "pipeline/periscope/calibration.h"
#include "pipeline/periscope/optimise_design.h"

namespace smc::periscope {

// JointOptions and JointTarget are declared in optimise_design.h (CaseCalibration holds them).

// What one simulation of every target gives at one point (a, b).
struct JointPoint {
  WaveScales scales;
  std::vector<ErrorMetrics> achieved;  // per target, NaN when its run failed
  std::vector<std::string> status;     // per target: "ok" or why not
  double mismatch = 0.0;               // J (+inf when a run failed)
};
using JointEvaluator = std::function<JointPoint(const WaveScales& scales)>;

// The algorithm on any evaluator (tests inject a closed form). Throws std::invalid_argument
// when the options are invalid or there are no targets.
CalibrationResult CalibrateJointWith(const JointEvaluator& evaluate,
                                     const std::vector<JointTarget>& targets,
                                     const CalibrationOptions& options, const JointOptions& joint);

// On the simulations of the case (sea.spec.scales ignored; sea.field must be set).
CalibrationResult CalibrateJoint(const SuboffModel& model, const SeaCase& sea,
                                 const std::vector<JointTarget>& targets, const Protocol& protocol,
                                 const CalibrationOptions& options, const JointOptions& joint);

// Every input of CalibrateJoint as text (CalibrationKey of the first target, then every target
// and the joint options): the key of Session::JointCalibration.
std::string JointCalibrationKey(const SuboffModel& model, const SeaCase& sea,
                                const std::vector<JointTarget>& targets, const Protocol& protocol,
                                const CalibrationOptions& options, const JointOptions& joint);

}  // namespace smc::periscope
