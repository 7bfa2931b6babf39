#pragma once
// The integrator block shared by kind simulation (`simulation:`) and kind ensemble
// (`ensemble.simulation:`), scenarios/README.md: the fields of sim::IntegratorOptions (its
// schema; t_end_s is `duration_s`): duration_s, sample_dt_s, rtol, atol, and the optional
// initial_step_s, max_step_s (step bound, 0 none), max_steps (accepted steps before a run is a
// failure) and min_step_relative, each written back when absent; and the resource bounds of one run (pipeline/common/resource_bounds.h; the
// optional limit_samples / limit_steps). The caller reads its own keys and calls Finish.
#include "pipeline/common/resource_bounds.h"
#include "pipeline/common/strict_yaml.h"
#include "pipeline/simulate/integrator.h"

namespace smc::scenario {

// Throws InputError naming the key on a bad value or a run past its bounds; `limits`, when
// given, receives the section's limits (an ensemble checks its total against them).
sim::IntegratorOptions ParseIntegrator(YamlMap& sim, RunLimits* limits = nullptr);

}  // namespace smc::scenario
