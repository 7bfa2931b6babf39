#include "pipeline/common/resource_bounds.h"

#include "pipeline/common/number_text.h"

namespace smc {
namespace {

// Numbers in these messages: six significant digits ("%.6g", common/number_text.h).

std::string GiB(double bytes) { return Num(bytes / (1024.0 * 1024 * 1024), 6) + " GiB"; }

}  // namespace

RunLimits ReadRunLimits(YamlMap& section) {
  RunLimits l;
  l.samples = section.OptionalNumber("limit_samples").value_or(kDefaultLimitSamples);
  l.steps = section.OptionalNumber("limit_steps").value_or(kDefaultLimitSteps);
  if (!(l.samples > 0)) section.Fail("limit_samples", "a positive number of samples");
  if (!(l.steps > 0)) section.Fail("limit_steps", "a positive number of steps");
  return l;
}

RunEstimate EstimateRun(double duration_s, double sample_dt_s, double max_step_s, int runs) {
  RunEstimate e;
  e.samples_per_run = duration_s / sample_dt_s + 1.0;
  e.min_steps_per_run = max_step_s > 0 ? duration_s / max_step_s : 0.0;
  e.bytes = e.samples_per_run * (runs > 0 ? runs : 1) * kBytesPerSample;
  return e;
}

RunLimits CheckRunSize(YamlMap& section, const std::string& dt_key, const std::string& step_key,
                       double duration_s, double sample_dt_s, double max_step_s, int runs) {
  const RunLimits limits = ReadRunLimits(section);
  const RunEstimate e = EstimateRun(duration_s, sample_dt_s, max_step_s, runs);
  if (e.samples_per_run > limits.samples || e.bytes > limits.bytes())
    section.Fail(dt_key, "a run of at most " + Num(limits.samples, 6) +
                             " output samples (limit_samples); this one needs " +
                             Num(e.samples_per_run, 6) + " samples per run (duration " +
                             Num(duration_s, 6) + " s / spacing " + Num(sample_dt_s, 6) + " s), about " +
                             GiB(e.bytes));
  if (e.min_steps_per_run > limits.steps)
    section.Fail(step_key, "a run of at most " + Num(limits.steps, 6) +
                               " integrator steps (limit_steps); this one needs at least " +
                               Num(e.min_steps_per_run, 6) + " (duration " + Num(duration_s, 6) +
                               " s / max step " + Num(max_step_s, 6) + " s)");
  return limits;
}

EnsembleEstimate EstimateEnsemble(double duration_s, double sample_dt_s, std::uint64_t members,
                                  std::uint64_t runs_per_member) {
  EnsembleEstimate e;
  e.samples_per_run = duration_s / sample_dt_s + 1.0;
  e.runs = static_cast<double>(members) * static_cast<double>(runs_per_member);
  e.total_samples = e.runs * e.samples_per_run;
  e.bytes = kEnsembleThreads * e.samples_per_run * kBytesPerSample + e.runs * kBytesPerEnsembleRun;
  return e;
}

std::string EnsembleSizeProblem(const RunLimits& limits, double duration_s, double sample_dt_s,
                                std::uint64_t members, std::uint64_t runs_per_member) {
  const EnsembleEstimate e = EstimateEnsemble(duration_s, sample_dt_s, members, runs_per_member);
  if (e.total_samples <= limits.ensemble_samples() && e.bytes <= limits.bytes()) return "";
  return "an ensemble of at most " + Num(limits.ensemble_samples(), 6) +
         " output samples in all and " + GiB(limits.bytes()) +
         " (both follow the simulation's limit_samples); this one needs " +
         Num(e.total_samples, 6) + " samples (" + std::to_string(members) + " members x " +
         std::to_string(runs_per_member) + " runs x " + Num(e.samples_per_run, 6) +
         " samples per run), about " + GiB(e.bytes);
}

}  // namespace smc
