// Completes the plan of a periscope ensemble (periscope_ensemble_job.h): the requests are the
// scenario's (scenario/study_spec.h), their designs and the calibrated sea the periscope stage's
// (periscope/ensemble_designs.h), through the command's Session.
#include "pipeline/runner/periscope_ensemble_job.h"

#include <memory>

#include "pipeline/periscope/ensemble_designs.h"
#include "pipeline/scenario/study_spec.h"

namespace smc::runner {

void ResolvePeriscopeEnsemble(const scenario::Scenario& s, scenario::EnsembleSpec& spec,
                              periscope::Session& session) {
  scenario::PeriscopeEnsembleSpec& p = spec.periscope;
  if (!p.enabled) return;
  const scenario::EnsembleSea sea = scenario::PeriscopeEnsembleSea(s, p);
  const std::vector<scenario::EnsembleDesign> designs = scenario::PeriscopeEnsembleDesigns(s, p);
  std::vector<periscope::DesignRequest> requests;
  for (std::size_t d = 0; d < spec.plan.designs.size() && d < designs.size(); ++d)
    requests.push_back(designs[d].request);
  const periscope::ResolvedEnsemble resolved =
      periscope::ResolveEnsemble(s.model, sea.sea, sea.calibration, requests, session);
  p.setup.sea.scales = resolved.scales;
  spec.plan.periscope = std::make_shared<ensemble::PeriscopeSetup>(p.setup);
  for (std::size_t d = 0; d < requests.size(); ++d) {
    const periscope::Design& design = resolved.designs[d];
    spec.plan.designs[d].mimo = design;
    spec.plan.designs[d].source =
        designs[d].source + ", " + p.case_name + " (" + periscope::ToString(design.scheme) + ")";
  }
}

}  // namespace smc::runner
