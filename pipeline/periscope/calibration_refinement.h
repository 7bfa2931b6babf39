#pragma once
// COBYLA's settings for one local refinement of the wave scales (calibration.h, step 2): shared
// by the per-case, shared and joint calibrations.
#include "pipeline/optimise/optimiser.h"
#include "pipeline/periscope/calibration.h"

namespace smc::periscope {

// At most o.max_iterations evaluations, a unit first step in the scaled variables.
opt::Options CalibrationRefinementOptions(const CalibrationOptions& o);

}  // namespace smc::periscope
