#pragma once
// The two-plane designs of a periscope ensemble (scenario `ensemble.periscope`;
// docs/robustness.md), resolved through the Session so that the ensembles meet the very
// calibrations and optima of Tables 15-18: a design taken as it is (declared in the scenario, or a
// printed design of a table), or the pipeline's optimum of an initial design in a case's calibrated
// sea; and the wave-force scales of the ensemble's case (the calibration alone, no optimisation).
#include <string>
#include <vector>

#include "models/suboff_model.h"
#include "pipeline/periscope/session.h"

namespace smc::periscope {

struct DesignRequest {
  Design design;           // the design itself, or (optimised) the initial design of the search
  bool optimised = false;  // the optimum of `design` in `sea` calibrated as `calibration`
  Case sea;                // with optimised: the case,
  CaseCalibration calibration;  // its calibration,
  OptimisationSetup setup;      // and the search (setup.label: the progress line only)
};

// The design of the request (CalibrateAndOptimise for an optimised one).
Design ResolveDesign(const SuboffModel& model, const DesignRequest& request, Session& session);

// The calibrated wave-force scales of `sea` (Session::CalibrationOf).
WaveScales CalibratedScales(const SuboffModel& model, const Case& sea, const CaseCalibration& calibration,
                            Session& session);

// A periscope ensemble's sea and designs: the calibrated scales of `sea` and the design of every
// request, in request order (the ensemble's one entry point into the stage).
struct ResolvedEnsemble {
  WaveScales scales;
  std::vector<Design> designs;
};
ResolvedEnsemble ResolveEnsemble(const SuboffModel& model, const Case& sea, const CaseCalibration& calibration,
                                 const std::vector<DesignRequest>& requests, Session& session);

}  // namespace smc::periscope
