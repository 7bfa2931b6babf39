#pragma once
// Numbers computed from the sampled output of a run (simulate.h). Every statistic
// is over the grid samples with t_from_s <= t <= t_to_s (uniform spacing, so a plain
// sample mean is the time average to the accuracy of the grid).
#include <cstddef>
#include <optional>
#include <string>

#include "pipeline/simulate/simulate.h"

namespace smc::sim {

struct DepthMetrics {
  std::size_t samples = 0;                // 0: empty window, every number below is NaN
  double mean_depth_ft = 0.0;             // mean of z
  double rms_about_mean_ft = 0.0;         // sqrt(mean (z - mean z)^2)   (objective of Table 15)
  double rms_about_command_ft = 0.0;      // sqrt(mean (z - z_cmd)^2)    (objective of Tables 16-17)
  double max_abs_about_mean_ft = 0.0;     // max |z - mean z|
  double max_abs_about_command_ft = 0.0;  // max |z - z_cmd|
};
DepthMetrics ComputeDepthMetrics(const Samples& samples, double t_from_s, double t_to_s);

// A steady state to compare against; a field left empty is not checked.
struct SteadyTarget {
  std::optional<double> w_ft_s, q_rad_s, theta_rad, delta_bow_rad, delta_stern_rad, z_ft;
};
// A value v is within tolerance of its target v* when |v - v*| <= max(relative |v*|, absolute):
// relative for ordinary values, absolute for targets near zero.
struct SettleTolerance {
  double relative = 1e-3;
  double absolute = 1e-4;
};
struct SettleResult {
  bool settled = false;         // the last sample, and every one from settled_from_s on, is within
  double settled_from_s = 0.0;  // first sample of that final run (NaN when not settled)
  // At the last sample: the checked quantity furthest outside (or closest to) its
  // tolerance, and |v - v*| / tolerance for it (<= 1 when settled).
  std::string worst_quantity;
  double worst_ratio = 0.0;
};
SettleResult FindSettling(const Samples& samples, const SteadyTarget& target,
                          const SettleTolerance& tolerance = {});

// Least-squares slope dz/dt over the samples with t >= t_end - last_fraction * t_end
// (t_end the last sample time): the constant drift of a run below the critical gain
// (eta < eta_crit, Eq. 180-184).
struct DriftEstimate {
  double dz_dt_ft_s = 0.0;       // NaN with fewer than two samples
  double residual_rms_ft = 0.0;  // RMS of z about the fitted line: small for a steady drift
  double t_from_s = 0.0, t_to_s = 0.0;
  std::size_t samples = 0;
};
DriftEstimate EstimateDepthDrift(const Samples& samples, double last_fraction = 0.2);

}  // namespace smc::sim
