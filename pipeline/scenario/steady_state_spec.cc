#include "pipeline/scenario/steady_state_spec.h"

#include <cmath>

#include "pipeline/common/strict_yaml.h"
#include "pipeline/scenario/scenario.h"

namespace smc::scenario {

template <>
SteadyStateSpec ParseSpec<SteadyStateSpec>(const Scenario& header, YamlMap& root) {
  SteadyStateSpec spec;
  YamlMap ctrl = root.Map("controller");
  spec.controller = ParseController(ctrl, header.model);
  if (spec.controller.law.planes.size() != 1)
    ctrl.Fail("planes", "one plane for the steady-state analysis (Eq. 150-184): [stern]");
  spec.disturbance = ParseDisturbance(root.Map("disturbance"));
  YamlMap ss = root.Map("steady_state");
  spec.eta_over_eta_crit = ss.Vector("eta_over_eta_crit");
  for (double r : spec.eta_over_eta_crit)
    if (r < 0) ss.Fail("eta_over_eta_crit", "non-negative ratios");
  spec.as_printed_sign_sigma = ss.Integer("as_printed_sign_sigma");
  if (std::abs(spec.as_printed_sign_sigma) != 1) ss.Fail("as_printed_sign_sigma", "+1 or -1");
  ss.Finish();
  return spec;
}

}  // namespace smc::scenario
