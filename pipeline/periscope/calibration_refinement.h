#pragma once
// The coarse grid of the wave-scale search (calibration.h, step 1) and COBYLA's settings for one
// local refinement (step 2): shared by the per-case, shared and joint calibrations.
#include <cmath>

#include "pipeline/optimise/optimiser.h"
#include "pipeline/periscope/calibration.h"

namespace smc::periscope {

// Visits the coarse grid of the calibration search: a_points first-order scales, log-spaced
// over [a_min, a_max] (the last exactly a_max), times b_points suction scales b_max * f^2.
template <class Visit>
void ForCoarseGrid(const CalibrationOptions& o, Visit&& visit) {
  const double log_a_min = std::log(o.a_min), log_a_max = std::log(o.a_max);
  const double log_a_step = (log_a_max - log_a_min) / (o.a_points - 1);
  for (int i = 0; i < o.a_points; ++i) {
    const double a = i == o.a_points - 1 ? o.a_max : std::exp(log_a_min + i * log_a_step);
    for (int j = 0; j < o.b_points; ++j) {
      const double f = static_cast<double>(j) / (o.b_points - 1);
      visit(a, o.b_max * f * f);
    }
  }
}

// At most o.max_iterations evaluations, a unit first step in the scaled variables.
opt::Options CalibrationRefinementOptions(const CalibrationOptions& o);

}  // namespace smc::periscope
