#pragma once
// The report forms of Figures 35-36 (approach.h): the chapter's four observations of the approach
// to periscope depth, thesis beside reproduced, with the verdicts of compare/approach_claims.h,
// the set-up prose and result.json's fields, each built from a field of the run's result in one
// place. The runner's approach job (pipeline/runner/approach_job.cc) only assembles them.
#include <nlohmann/json.hpp>
#include <string>

#include "pipeline/compare/approach_claims.h"
#include "pipeline/periscope/approach.h"
#include "pipeline/periscope/calibration.h"
#include "pipeline/report/markdown.h"

namespace smc::periscope {

// The calibration of the approach's sea with its iteration path.
nlohmann::json ApproachCalibrationJson(const CalibrationResult& c);

// The four observations, thesis beside reproduced, with their verdicts.
report::Table ApproachChecksTable(const ApproachResult& r, const ApproachSpec& a,
                                  const compare::ApproachPrinted& claim, const compare::ApproachVerdicts& v);

// result.json's `approach` of a run that ran to the end.
nlohmann::json ApproachJson(double trim_shift_lever_ft, const SeaCase& sea, const ApproachSpec& a,
                            const ApproachResult& r, const compare::ApproachVerdicts& v);

// The members of the realisation spread (seed, ok, mean depth, max trim, no overshoot).
nlohmann::json ApproachMembersJson(const ApproachSpread& sp);

// What the "## Set-up" section states; `sea_from` is "" (and `sea_calibration` null) for a sea
// calibrated on the Table 15 initial design, `integrator` the integrator's words.
struct ApproachSetup {
  const Design* design = nullptr;
  const ApproachSpec* approach = nullptr;
  double trim_shift_lever_ft = 0;
  const SeaCase* sea = nullptr;
  const CaseCalibration* sea_calibration = nullptr;
  std::string sea_from;
  const CalibrationResult* calibration = nullptr;
  const ApproachResult* run = nullptr;
  std::string integrator;
  std::string fig;  // e.g. figure35
};
std::string ApproachSetupProse(const ApproachSetup& s);

// "Figure 35, path of the approach ..." or "Figure 36, state parameters ...".
std::string ApproachTitle(int figure);

// The report's one-line summary: the run's numbers beside the printed ones, the verdicts.
std::string ApproachSummary(const std::string& fig, const ApproachResult& r, const compare::ApproachPrinted& claim,
                            const compare::ApproachVerdicts& checks);

}  // namespace smc::periscope
