#pragma once
// Options, status and output grid of the adaptive Dormand-Prince 4(5) integration
// (advance_dense.h steps it). This header is free of Boost so that every stage that
// only configures or reports a run stays light to compile; the Boost.Odeint stepper
// is included by the one file that steps (simulate.cc).
//
// Numerical failure is a status, never an exception: the run stops, keeps what it
// has, and says when and why.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <string>

#include "pipeline/common/schema.h"

namespace smc::sim {

struct IntegratorOptions {
  double t_end_s = 1000.0;       // the run covers [0, t_end_s]
  double sample_dt_s = 0.5;      // spacing of the output grid
  double rtol = 1e-6;            // relative tolerance, 0 < rtol < 1
  double atol = 1e-8;            // absolute tolerance (state units), > 0
  double initial_step_s = 1e-2;  // first trial step of the run and of every command segment
  double max_step_s = 0.0;       // upper bound on the step; 0 = none
  long max_steps = 1'000'000;    // accepted steps before kMaxStepsExceeded
  // A step shorter than min_step_relative * t_end_s is a step-size collapse.
  double min_step_relative = 1e-9;

  // Empty when valid; otherwise one sentence naming the field, its value and the
  // constraint it breaks (schema::Validate).
  std::string Validate() const;
  double min_step_s() const { return min_step_relative * t_end_s; }

  // The one field list (pipeline/common/schema.h): rules, YAML keys, cache key, JSON.
  static constexpr const char* kSchemaName = "IntegratorOptions";
  template <class Archive>
  void Serialize(Archive* a) {
    using schema::Check;
    a->Visit("t_end_s", &t_end_s,
             Check([&] { return t_end_s > 0.0 && std::isfinite(t_end_s); }, "a positive run length in s"));
    a->Visit("sample_dt_s", &sample_dt_s,
             Check([&] { return sample_dt_s > 0.0 && sample_dt_s <= t_end_s; },
                   "a positive output spacing in s, at most the run length"));
    a->Visit("rtol", &rtol, Check([&] { return rtol > 0.0 && rtol < 1.0; }, "a relative tolerance with 0 < rtol < 1"));
    a->Visit("atol", &atol,
             Check([&] { return atol > 0.0 && std::isfinite(atol); }, "a positive absolute tolerance"));
    a->Visit("initial_step_s", &initial_step_s,
             Check([&] { return initial_step_s > 0.0 && initial_step_s <= t_end_s; },
                   "a positive first trial step in s, at most the run length"));
    a->Visit("max_step_s", &max_step_s,
             Check([&] { return max_step_s >= 0.0 && std::isfinite(max_step_s); },
                   "a non-negative step bound in s (0: none)"));
    a->Visit("max_steps", &max_steps, Check([&] { return max_steps > 0; }, "a positive step count"));
    a->Visit("min_step_relative", &min_step_relative,
             Check([&] { return min_step_relative > 0.0 && min_step_relative < 1.0; },
                   "a fraction of the run length with 0 < min_step_relative < 1"));
  }
};

enum class RunStatus {
  kOk,                // reached t_end_s
  kNonFiniteState,    // a state component became NaN or infinite (or started so)
  kPitchPast90Deg,    // |theta| >= 90 deg: the vertical-plane model no longer applies
  kStepSizeCollapse,  // the accepted step fell below IntegratorOptions::min_step_s()
  kMaxStepsExceeded,  // IntegratorOptions::max_steps accepted steps before t_end_s
};
const char* ToString(RunStatus status);

// Output times: k * dt for k = 0, 1, ... up to t_end (within 1e-9 dt), and t_end
// itself when it falls between two grid points.
class SampleGrid {
 public:
  SampleGrid(double dt_s, double t_end_s) : dt_s_(dt_s), t_end_s_(t_end_s) {
    const double k_last = std::floor(t_end_s / dt_s + 1e-9);
    on_grid_ = static_cast<std::size_t>(k_last) + 1;
    extra_end_ = (t_end_s - k_last * dt_s) > 1e-9 * dt_s;
  }
  std::size_t size() const { return on_grid_ + (extra_end_ ? 1 : 0); }
  double time(std::size_t k) const {
    return k < on_grid_ ? std::min(static_cast<double>(k) * dt_s_, t_end_s_) : t_end_s_;
  }

 private:
  double dt_s_, t_end_s_;
  std::size_t on_grid_ = 0;
  bool extra_end_ = false;
};

struct IntegrationCounters {
  long steps = 0;            // accepted steps
  long rhs_evaluations = 0;  // calls of the right-hand side (accepted and rejected trials)
};

struct SegmentOutcome {
  RunStatus status = RunStatus::kOk;
  double t_stopped_s = 0.0;  // t_to when kOk; otherwise the time of the state left in *x
};

template <std::size_t N>
bool AllFinite(const std::array<double, N>& x) {
  for (double v : x)
    if (!std::isfinite(v)) return false;
  return true;
}

}  // namespace smc::sim
