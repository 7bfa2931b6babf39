#include "pipeline/common/resource_bounds.h"

#include <cstdio>

namespace smc {

std::string Num6(double value) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", value);
  return buf;
}

RunEstimate EstimateRun(double duration_s, double sample_dt_s, double max_step_s, int runs) {
  RunEstimate e;
  e.samples_per_run = duration_s / sample_dt_s + 1.0;
  e.min_steps_per_run = max_step_s > 0 ? duration_s / max_step_s : 0.0;
  e.bytes = e.samples_per_run * (runs > 0 ? runs : 1) * kBytesPerSample;
  return e;
}

void CheckRunSize(YamlMap& section, const std::string& dt_key, const std::string& step_key,
                  double duration_s, double sample_dt_s, double max_step_s, int runs) {
  const double limit_samples = section.OptionalNumber("limit_samples").value_or(kDefaultLimitSamples);
  const double limit_steps = section.OptionalNumber("limit_steps").value_or(kDefaultLimitSteps);
  if (!(limit_samples > 0)) section.Fail("limit_samples", "a positive number of samples");
  if (!(limit_steps > 0)) section.Fail("limit_steps", "a positive number of steps");
  const RunEstimate e = EstimateRun(duration_s, sample_dt_s, max_step_s, runs);
  const double limit_bytes = kLimitBytes * (limit_samples / kDefaultLimitSamples);
  if (e.samples_per_run > limit_samples || e.bytes > limit_bytes)
    section.Fail(dt_key, "a run of at most " + Num6(limit_samples) +
                             " output samples (limit_samples); this one needs " +
                             Num6(e.samples_per_run) + " samples per run (duration " +
                             Num6(duration_s) + " s / spacing " + Num6(sample_dt_s) + " s), about " +
                             Num6(e.bytes / (1024.0 * 1024 * 1024)) + " GiB");
  if (e.min_steps_per_run > limit_steps)
    section.Fail(step_key, "a run of at most " + Num6(limit_steps) +
                               " integrator steps (limit_steps); this one needs at least " +
                               Num6(e.min_steps_per_run) + " (duration " + Num6(duration_s) +
                               " s / max step " + Num6(max_step_s) + " s)");
}

}  // namespace smc
