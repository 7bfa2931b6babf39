#pragma once
// Figures 35-36 as one experiment (docs/periscope_depth.md): the approach to periscope depth of
// approach.h in the calibrated sea of its case, judged against the chapter's four observations
// (compare/approach_claims.h), and with a realisation spread the same approach in M realisations
// of that sea, counted. The calibration goes through the Session (session.h), so a sea shared
// with Tables 15-18 is calibrated once per command. Every field is a pure function of the inputs.
#include <cstdint>
#include <optional>
#include <vector>

#include "models/suboff_model.h"
#include "pipeline/compare/approach_claims.h"
#include "pipeline/periscope/approach.h"
#include "pipeline/periscope/session.h"

namespace smc::periscope {

struct ApproachStudySpec {
  Case sea_case;
  // The sea's calibration: that of a table's sea in its mode (sea_from), or else one fit of
  // `calibration` (design, target, protocol, options; its mode is not read).
  std::optional<CaseCalibration> sea_calibration;
  CaseCalibration calibration;
  Design design;
  ApproachSpec approach;
  compare::ApproachPrinted claims;  // the chapter's observations the run is judged on
  SpreadOptions spread{0, 1000};    // realisations = 0: no realisation spread
};

// The approach over the realisations of its sea (member 0 is the run itself).
struct ApproachSpreadStudy {
  std::vector<std::uint64_t> seeds;  // of the members, in order
  ApproachSpread spread;
  // Members whose mean depth lies on the printed side of the command (observation 4).
  int on_printed_side = 0;
};

struct ApproachStudy {
  const CalibrationResult* calibration = nullptr;  // lives as long as the Session
  SeaCase sea;                                     // scales = calibration->scales
  ApproachResult run;
  // With run.ok: the four observations judged, the spread (when asked for) and the loop as run
  // (for the block diagram).
  compare::ApproachVerdicts verdicts;
  std::optional<ApproachSpreadStudy> spread;
  sim::Problem loop;
};

ApproachStudy RunApproachStudy(const SuboffModel& model, const ApproachStudySpec& spec, Session& session);

}  // namespace smc::periscope
