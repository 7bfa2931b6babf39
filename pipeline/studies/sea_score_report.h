#pragma once
// The held-out score of a sea (periscope/sea_score.h; issue 20) in a report: as JSON for
// result.json, and as a markdown section (the groups in words and the cells) for the Table 15-18
// reports and the sea study. Formatting only: every number comes from the SeaScore.
#include <nlohmann/json.hpp>
#include <string>

#include "pipeline/periscope/sea_score.h"
#include "pipeline/periscope/sea_study.h"

namespace smc::studies {

nlohmann::json SeaCellJson(const periscope::SeaCell& c);
nlohmann::json SeaGroupJson(const periscope::SeaScore& s, const periscope::SeaGroup& g);
// mode, structure, every group, every cell, the calibrations (scales and message) and folds.
nlohmann::json SeaScoreJson(const periscope::SeaScore& s);

// One line: "geometric-mean factor 1.42 over 8 cells (0 failed; worst: Table 17 ss4_beam RMS
// 4.10 ft (printed 13.3)), 2 outside one realisation's spread".
std::string SeaGroupText(const periscope::SeaScore& s, const periscope::SeaGroup& g);

// The section "The sea of this table and its held-out score": the calibration, the groups and
// (with `cells`) the table of cells. `what` names the report's calibration in words.
std::string SeaScoreMarkdown(const periscope::SeaScore& s, bool cells);

// The integrator of a sea whose structure holds the plane command over fixed steps (H4,
// control_hold_s > 0; sea_structure.h): "classical Runge-Kutta 4 over fixed steps of 0.1 s with
// the plane command held over each (waves.structure control_hold_s)".
std::string HeldControlIntegratorWords(double control_hold_s);

// The study: the ranking table of every candidate, with the count tried.
std::string SeaStudyMarkdown(const periscope::SeaStudy& study);
nlohmann::json SeaStudyJson(const periscope::SeaStudy& study);
std::string SeaStudyCsv(const periscope::SeaStudy& study);

}  // namespace smc::studies
