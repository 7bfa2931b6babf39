#include "pipeline/scenario/integrator_spec.h"

namespace smc::scenario {

sim::IntegratorOptions ParseIntegrator(YamlMap& sim, RunLimits* limits) {
  sim::IntegratorOptions o;
  o.t_end_s = sim.Number("duration_s");
  if (!(o.t_end_s > 0)) sim.Fail("duration_s", "a positive run length in s");
  o.sample_dt_s = sim.Number("sample_dt_s");
  if (!(o.sample_dt_s > 0) || o.sample_dt_s > o.t_end_s)
    sim.Fail("sample_dt_s", "a positive output spacing in s, at most duration_s");
  o.rtol = sim.Number("rtol");
  if (!(o.rtol > 0 && o.rtol < 1)) sim.Fail("rtol", "a relative tolerance with 0 < rtol < 1");
  o.atol = sim.Number("atol");
  if (!(o.atol > 0)) sim.Fail("atol", "a positive absolute tolerance");
  o.max_step_s = sim.NumberOr("max_step_s", 0.0);  // written back: resolved shows it
  if (o.max_step_s < 0) sim.Fail("max_step_s", "a non-negative step bound in s (0: none)");
  if (sim.Has("max_steps")) {  // bounds the cost of a pathological run (then a failure)
    o.max_steps = sim.Integer("max_steps");
    if (o.max_steps < 1) sim.Fail("max_steps", "a positive step count");
  }
  if (const std::string why = o.Validate(); !why.empty()) sim.Fail("duration_s", why);
  const RunLimits read =
      CheckRunSize(sim, "sample_dt_s", "max_step_s", o.t_end_s, o.sample_dt_s, o.max_step_s);
  if (limits) *limits = read;
  return o;
}

}  // namespace smc::scenario
