#include "pipeline/scenario/integrator_spec.h"

#include "pipeline/common/schema_yaml.h"

namespace smc::scenario {

sim::IntegratorOptions ParseIntegrator(YamlMap& sim, RunLimits* limits) {
  sim::IntegratorOptions o;
  // The run length is `duration_s` in a scenario; every other field under its own name.
  schema::Read(sim, &o, {.required = {"duration_s", "sample_dt_s", "rtol", "atol"},
                         .keys = {{"t_end_s", "duration_s"}}});
  const RunLimits read =
      CheckRunSize(sim, "sample_dt_s", "max_step_s", o.t_end_s, o.sample_dt_s, o.max_step_s);
  if (limits) *limits = read;
  return o;
}

}  // namespace smc::scenario
