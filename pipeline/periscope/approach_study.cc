// Figures 35-36 as one experiment (approach_study.h).
#include "pipeline/periscope/approach_study.h"

namespace smc::periscope {

ApproachStudy RunApproachStudy(const SuboffModel& model, const ApproachStudySpec& spec, Session& session) {
  ApproachStudy study;
  study.sea = MakeSeaCase(model, spec.sea_case);
  const CaseCalibration& c = spec.calibration;
  study.calibration = spec.sea_calibration
                          ? &session.CalibrationOf(model, study.sea, *spec.sea_calibration)
                          : &session.Calibration(model, study.sea, c.design, c.protocol, c.target, c.options);
  study.sea.spec.scales = study.calibration->scales;
  const ApproachSpec& a = spec.approach;
  study.run = RunApproach(model, study.sea, spec.design, a);
  if (!study.run.ok) return study;
  const ApproachResult& r = study.run;
  study.verdicts = compare::JudgeApproach(spec.claims, a.target_depth_ft, {r.no_overshoot, r.max_theta_deg, r.mean_depth_ft});
  if (spec.spread.realisations > 0) {
    const std::vector<SeaCase> members = session.SpreadMembers(model, study.sea, spec.spread);
    ApproachSpreadStudy s;
    for (const SeaCase& m : members) s.seeds.push_back(m.spec.realisation.seed);
    s.spread = RunApproachSpread(model, members, spec.design, a, r);
    s.on_printed_side = compare::CountOnPrintedSide(s.spread.mean_depth_ft, spec.claims.mean_depth_ft, a.target_depth_ft);
    study.spread = std::move(s);
  }
  study.loop = BuildApproach(model, study.sea, spec.design, a).problem;
  return study;
}

}  // namespace smc::periscope
