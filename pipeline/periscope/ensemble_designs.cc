// The two-plane designs of a periscope ensemble (ensemble_designs.h).
#include "pipeline/periscope/ensemble_designs.h"

namespace smc::periscope {

Design ResolveDesign(const SuboffModel& model, const DesignRequest& request, Session& session) {
  if (!request.optimised) return request.design;
  return session.CalibrateAndOptimise(model, request.sea, request.calibration, request.design, request.setup)
      .optimum->optimised;
}

WaveScales CalibratedScales(const SuboffModel& model, const Case& sea, const CaseCalibration& calibration,
                            Session& session) {
  return session.CalibrationOf(model, session.Sea(model, sea), calibration).scales;
}

ResolvedEnsemble ResolveEnsemble(const SuboffModel& model, const Case& sea, const CaseCalibration& calibration,
                                 const std::vector<DesignRequest>& requests, Session& session) {
  ResolvedEnsemble e;
  e.scales = CalibratedScales(model, sea, calibration, session);
  for (const DesignRequest& r : requests) e.designs.push_back(ResolveDesign(model, r, session));
  return e;
}

}  // namespace smc::periscope
