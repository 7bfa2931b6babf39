#pragma once
// Cross-check of a finished run against the steady state it must end on (Figures 28-33;
// the steady states of Eq. 174-184 and, with integral control, Eq. 194-199).
//
// Tolerance max(relative |v*|, absolute) per quantity (SettleTolerance, metrics.h):
//  - settled (eta >= eta_crit, eta > 0): the samples from some time to the end stay within
//    tolerance of the consistent steady state w, q = 0, theta, delta, z (Eq. 174-178);
//  - drifting (eta < eta_crit, basic or feedforward law, Eq. 180-184): w, q, theta, delta
//    settle before the last drift_window_fraction of the run, over which the least-squares
//    slope of z matches z'_ss within the relative tolerance;
//  - windup (eta < eta_crit, integral law, Eq. 198-199): w, q, theta, delta and z settle
//    (z at Eq. 199) and zI winds up at zI' = z_ss - z_cmd.
// A run that has not settled by its end is "too_short" when its deviation is still
// shrinking (its largest value over the last drift window is under half of that over the
// window before), otherwise "fail" (it settles elsewhere or keeps oscillating).
#include <cmath>
#include <optional>
#include <string>

#include "pipeline/common/schema.h"
#include "pipeline/simulate/metrics.h"
#include "pipeline/simulate/simulate.h"
#include "pipeline/simulate/steady_values.h"

namespace smc::sim {

enum class CrossCheckStatus { kPass, kFail, kTooShort, kNotChecked };
const char* ToString(CrossCheckStatus status);  // pass | fail | too_short | not_checked

struct CrossCheckTolerance {
  double relative = 1e-3;
  double absolute = 1e-4;              // near-zero targets
  double drift_window_fraction = 0.2;  // last part of the run fitted for the drift rate

  // "" when valid, otherwise a sentence naming the field, its value and the rule.
  std::string Validate() const;

  // The one field list (pipeline/common/schema.h): rules, YAML keys (`crosscheck`), JSON.
  static constexpr const char* kSchemaName = "CrossCheckTolerance";
  template <class Archive>
  void Serialize(Archive* a) {
    using schema::Check;
    a->Visit("relative", &relative,
             Check([&] { return relative > 0.0 && relative < 1.0; }, "a relative tolerance with 0 < relative < 1"));
    a->Visit("absolute", &absolute,
             Check([&] { return absolute > 0.0 && std::isfinite(absolute); }, "a positive absolute tolerance"));
    a->Visit("drift_window_fraction", &drift_window_fraction,
             Check([&] { return drift_window_fraction > 0.0 && drift_window_fraction < 1.0; },
                   "a fraction of the run with 0 < fraction < 1"));
  }
};

// What a run must end on.
struct CrossCheckTarget {
  enum class Kind { kSettled, kDrifting, kWindup };
  Kind kind = Kind::kSettled;
  bool ok = false;           // false: the steady state was not solved (status says why)
  std::string status;
  SteadyTarget state;        // w, q, theta, delta_stern (and z unless drifting)
  double zdot_ft_s = 0.0;    // kDrifting: z'_ss (Eq. 184)
  double zIdot_ft_s = 0.0;   // kWindup: zI' = z_ss - z_cmd (Eq. 199)
};

// The target a run at switching gain eta must reach: settled when eta >= eta_crit and
// eta > 0, else drifting (or winding up with the integral law). z_settled_ft overrides the
// settled depth (0 with the nonlinear feedforward, Eq. 190; the residual z_ss of the
// linear feedforward, Eq. 191-193). The integral law's target z is z_ss as given (0 =
// z_cmd when settled, Eq. 194; Eq. 199 below eta_crit).
CrossCheckTarget ClassifyTarget(const SteadyStateValues& steady, double eta, double eta_crit,
                                bool integral, std::optional<double> z_settled_ft);

// Why a cross-check ended where it did.
enum class CrossCheckFinding {
  kRunStopped,        // the run did not reach its end (not checked)
  kTargetNotSolved,   // the steady state was not solved (not checked)
  kTooFewSamples,     // fewer than three samples (not checked)
  kSettled,           // settled in time: pass, or fail on the deviation at the end
  kNotSettled,        // not settled by the end: too_short or fail (see the windows)
};

struct CrossCheck {
  CrossCheckStatus status = CrossCheckStatus::kNotChecked;
  CrossCheckFinding finding = CrossCheckFinding::kRunStopped;
  // Largest |v - v*| / max(|v*|, absolute / relative) at the end of the run (over the state
  // quantities and the drift or windup rate): <= relative when it passes.
  double max_relative_deviation = 0.0;
  std::string worst_quantity;      // w | q | theta | delta | z | dz/dt | dzI/dt
  double settled_from_s = 0.0;     // NaN when not settled
  // Drifting or windup target: the rate checked (dz/dt in ft/s, or dzI/dt in ft), empty
  // when the target is settled; measured over the last drift window and its steady value.
  std::string rate_name;
  double measured_rate = 0.0;      // NaN when not measured
  double expected_rate = 0.0;
  // kNotSettled: the largest tolerance-normalised deviation over the last drift window
  // (t >= window_from_s) and over the window_length_s before it, and how many samples of
  // the last window have the planes at their limit.
  double window_from_s = 0.0, window_length_s = 0.0;
  double last_window_worst_ratio = 0.0, previous_window_worst_ratio = 0.0;
  int samples_at_limit = 0;
};

// One run's cross-check against its target. delta_max_rad: to count the samples of a run
// that does not settle with its planes at the limit. A stopped run, an unsolved target or
// fewer than three samples give kNotChecked with the finding saying which.
CrossCheck CrossCheckRun(const SimulationResult& result, const CrossCheckTarget& target,
                         const CrossCheckTolerance& tolerance, double delta_max_rad);

}  // namespace smc::sim
