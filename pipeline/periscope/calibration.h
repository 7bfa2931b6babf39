#pragma once
// The one calibration DECODED.md section 9 allows: per case, the wave-force scales
// (a = first_order_scale, b = suction_scale) are chosen so that the INITIAL basic sliding mode
// controller of Table 15 (its printed S, eta, H/F for the case) meets the printed mean depth and
// RMS depth error about that mean (table15.initial.mean_depth_ft, rms_error_ft). Every other
// number of Tables 15-18 is then a prediction.
//
// Method: Newton's method on the two equations
//   mean(a, b) - mean*  = 0,   rms(a, b) - rms* = 0,
// each evaluation a full simulation (Evaluate with the given protocol), with the Jacobian from
// forward differences (steps 1 % of max(a, 0.1) and of max(b, 1)) at every iterate, the step
// halved until the residual norm (in ft) decreases, and a, b kept >= 0. Converged when both
// residuals are within their tolerances. When the Newton iteration stalls with b at its bound
// 0 (the mean target needs a negative suction), a alone is fitted to the RMS by a secant and
// the result is reported as not converged, with the reason in message.
#include <string>
#include <vector>

#include "models/suboff_model.h"
#include "pipeline/periscope/evaluate.h"

namespace smc::periscope {

struct CalibrationTarget {
  double mean_depth_ft = 0.0;      // printed mean depth of the initial design
  double rms_about_mean_ft = 0.0;  // printed RMS error (about the mean, Table 15)
};

struct CalibrationOptions {
  WaveScales start{1.0, 1.0};
  double mean_tolerance_ft = 0.005;
  double rms_tolerance_ft = 0.005;
  int max_iterations = 12;
};

struct CalibrationIterate {
  WaveScales scales;
  double mean_depth_ft = 0.0, rms_about_mean_ft = 0.0;
  std::string status;  // ok, or the evaluation status
};

struct CalibrationResult {
  bool converged = false;
  std::string message;
  std::string case_name;
  Design design;  // the initial design calibrated against
  CalibrationTarget target;
  CalibrationOptions options;
  WaveScales scales;  // the calibrated scales (the last accepted iterate when not converged)
  double achieved_mean_depth_ft = 0.0, achieved_rms_about_mean_ft = 0.0;
  int iterations = 0;   // Newton iterations
  int evaluations = 0;  // simulations, finite differences included
  std::vector<CalibrationIterate> path;  // accepted iterates, the start first
};

// sea.spec.scales is ignored (the scales are the unknowns); sea.field must be set.
CalibrationResult Calibrate(const SuboffModel& model, const SeaCase& sea, const Design& initial,
                            const Protocol& protocol, const CalibrationTarget& target,
                            const CalibrationOptions& options = {});

}  // namespace smc::periscope
