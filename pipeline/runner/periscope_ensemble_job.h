#pragma once
// Completes the plan of a periscope ensemble (scenario `ensemble.periscope`, docs/robustness.md):
// the ensemble's sea case with the wave scales calibrated as for Tables 15-18 (the calibration of
// the Table 15 initial design of the case, shared through the Session with the table jobs) and
// every design's two-plane values from the table scenarios it names: the printed initial and
// optimised designs (scenario inputs), the pipeline's own optima of Tables 15-17 and of the
// full-state rows of Table 18 (computed once per session and shared with those tables' jobs), or a
// declared design. Which design a reference names is the scenario's (scenario/study_spec.h
// PeriscopeEnsembleDesigns); computing it is the periscope stage's (periscope/ensemble_designs.h).
// Designs are on the nominal model. Only the calibration is computed for the sea (no optimisation
// unless a design is `optimised`). Does nothing for a stern-plane ensemble.
#include "pipeline/periscope/session.h"
#include "pipeline/scenario/ensemble_spec.h"

namespace smc::runner {

// Throws InputError naming the scenario when a named design does not exist (e.g. a table
// without printed optimised designs). `session`: the command's (runner/job.h), so that
// `reproduce` calibrates and optimises once for the tables and the ensembles.
void ResolvePeriscopeEnsemble(const scenario::Scenario& s, scenario::EnsembleSpec& spec,
                              periscope::Session& session);

}  // namespace smc::runner
