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
// An ensemble runs members x (cases x designs) runs of that size, one member after another
// on each thread, and keeps every run's numbers (not its samples):
//   samples, all runs = members * runs per member * samples per run
//                                                           limit 1e10 (follows limit_samples)
//   memory           = kEnsembleThreads runs' samples at once
//                      + members * runs per member * 4 KiB  limit 2 GiB (follows limit_samples)
//                      (each run's metrics, its members.jsonl text and its JSON tree)
//
// A scenario section may raise a limit with its own key (limit_samples, limit_steps); the
// defaults fit a laptop (about 0.4 GB per run of 1e6 samples).
#include <cstdint>
#include <string>

#include "pipeline/common/strict_yaml.h"

namespace smc {

inline constexpr double kDefaultLimitSamples = 1e6;
inline constexpr double kDefaultLimitSteps = 1e7;
inline constexpr double kBytesPerSample = 400.0;
inline constexpr double kLimitBytes = 2.0 * 1024 * 1024 * 1024;
inline constexpr double kEnsembleSamplesPerLimit = 1e4;  // total samples = 1e4 * limit_samples
inline constexpr double kEnsembleThreads = 16;           // runs held at once (an upper bound)
inline constexpr double kBytesPerEnsembleRun = 4096.0;

// The limits of one scenario section (its optional limit_samples / limit_steps keys).
struct RunLimits {
  double samples = kDefaultLimitSamples;
  double steps = kDefaultLimitSteps;
  double bytes() const { return kLimitBytes * (samples / kDefaultLimitSamples); }
  double ensemble_samples() const { return kEnsembleSamplesPerLimit * samples; }
};

// Reads limit_samples and limit_steps of `section` (InputError unless positive).
RunLimits ReadRunLimits(YamlMap& section);

struct RunEstimate {
  double samples_per_run = 0.0;
  double min_steps_per_run = 0.0;  // 0 when there is no step bound
  double bytes = 0.0;              // all runs
};

RunEstimate EstimateRun(double duration_s, double sample_dt_s, double max_step_s, int runs);

// Reads the optional limit keys of `section` and throws InputError at `dt_key` (samples,
// memory) or `step_key` (steps) when the estimate is past a limit. Returns the limits read.
RunLimits CheckRunSize(YamlMap& section, const std::string& dt_key, const std::string& step_key,
                       double duration_s, double sample_dt_s, double max_step_s, int runs = 1);

struct EnsembleEstimate {
  double samples_per_run = 0.0;
  double runs = 0.0;           // members * runs per member
  double total_samples = 0.0;  // runs * samples per run
  double bytes = 0.0;
};

EnsembleEstimate EstimateEnsemble(double duration_s, double sample_dt_s, std::uint64_t members,
                                  std::uint64_t runs_per_member);

// Empty when an ensemble of `members` members, each `runs_per_member` runs of
// [0, duration_s] sampled every sample_dt_s, is within `limits`; otherwise what was expected
// and the estimate (for an InputError at the member count).
std::string EnsembleSizeProblem(const RunLimits& limits, double duration_s, double sample_dt_s,
                                std::uint64_t members, std::uint64_t runs_per_member);

}  // namespace smc
