#pragma once
// Report form of the committed calibration-mode studies (studies/calibration_study.h, which
// reads and judges them), cited by the shipped Table 18: each claim that compares cases under
// this report's calibration mode and under each study's.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "pipeline/compare/claims.h"
#include "pipeline/periscope/table_study.h"
#include "pipeline/studies/calibration_study.h"

namespace smc::studies {

// Table 18's section: each claim that compares cases under this report's calibration (`own`,
// its claims; `own_calibration`, its mode and how many cases met their targets) and under each
// study's, with the counts (and, issue 20, every claim check: own_all_agree of own_all_checked beside
// each study's); JSON of the same into *json. "" when no study is named.
std::string CalibrationStudiesSection(const std::vector<compare::Claim>& own,
                                      const periscope::CalibrationCount& own_calibration,
                                      const std::vector<CalibrationStudy>& studies, nlohmann::json* json,
                                      int own_all_agree = 0, int own_all_checked = 0);

}  // namespace smc::studies
