#pragma once
// A smooth closed-form landscape standing in for a case's simulation in the calibration tests
// (tests/periscope/calibration_test.cc, calibration_modes_test.cc): the mean depth falls with
// a (the rectified first-order force) and with b (suction), the RMS grows with a.
#include "pipeline/periscope/calibration.h"

namespace smc::test_support {

inline periscope::CalibrationIterate SmoothLandscape(const periscope::WaveScales& s) {
  periscope::CalibrationIterate p;
  p.status = "ok";
  p.mean_depth_ft =
      56.0 - 0.4 * s.first_order - 0.05 * s.suction - 0.01 * s.first_order * s.suction;
  p.rms_about_mean_ft = 0.3 * s.first_order + 0.004 * s.suction;
  return p;
}

}  // namespace smc::test_support
