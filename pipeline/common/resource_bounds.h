#pragma once
// Resource bounds of a simulation, estimated from the scenario before anything runs, so
// that an absurd horizon or output spacing (duration_s: 1e7, sample_dt_s: 1e-9) is bad
// input (exit 2, with the estimate) instead of hours of work or an allocation failure.
//
//   samples per run  = duration / sample_dt + 1            limit 1e6  (key limit_samples)
//   memory           = samples * runs * 400 bytes           limit 2 GiB (follows limit_samples)
//                      (17 recorded channels, 8 bytes each, plus their CSV/JSON text)
//   steps per run   >= duration / max_step   (max_step > 0) limit 1e7  (key limit_steps)
//
// A scenario section may raise a limit with its own key (limit_samples, limit_steps); the
// defaults fit a laptop (about 0.4 GB per run of 1e6 samples).
#include <string>

#include "pipeline/common/strict_yaml.h"

namespace smc {

inline constexpr double kDefaultLimitSamples = 1e6;
inline constexpr double kDefaultLimitSteps = 1e7;
inline constexpr double kBytesPerSample = 400.0;
inline constexpr double kLimitBytes = 2.0 * 1024 * 1024 * 1024;

struct RunEstimate {
  double samples_per_run = 0.0;
  double min_steps_per_run = 0.0;  // 0 when there is no step bound
  double bytes = 0.0;              // all runs
};

RunEstimate EstimateRun(double duration_s, double sample_dt_s, double max_step_s, int runs);

// Reads the optional limit keys of `section` and throws InputError at `dt_key` (samples,
// memory) or `step_key` (steps) when the estimate is past a limit.
void CheckRunSize(YamlMap& section, const std::string& dt_key, const std::string& step_key,
                  double duration_s, double sample_dt_s, double max_step_s, int runs = 1);

// "%.6g"-style text of a number (for messages and table cells).
std::string Num6(double value);

}  // namespace smc
