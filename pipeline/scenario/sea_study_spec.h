#pragma once
// Kind `sea_study` (issue 20; docs/sea_study.md): the candidate seas of Tables 15-18 (each
// declared structure under each declared calibration) scored on the printed initial designs of
// Tables 15-17 and Figure 35, and ranked (pipeline/periscope/sea_study.h). Parsed strictly.
//   sea_from: ../table15.yaml        the cases, the designs and targets, protocol and options
//   calibrations: [none, shared, per_case, joint]
//   hypotheses: {baseline: {}, H1: {law_measures: water_relative}, ...}   (periscope/sea_structure.h)
//   added_after_scores: [H9, ...]    (opt.) hypotheses added after held-out scores were seen
//   score: {realisations: 16, seed_stride: 1000, approach_from: ../figure35.yaml}
//   threads: 2                        cases in parallel (the numbers do not depend on it)
#include <string>
#include <vector>

#include "pipeline/periscope/sea_study.h"
#include "pipeline/scenario/kind.h"
#include "pipeline/scenario/optimisation_spec.h"

namespace smc::scenario {

struct SeaStudySpec {
  static constexpr Kind kKind = Kind::kSeaStudy;
  std::string sea_from;  // resolved
  SeaSpec sea;
  std::vector<periscope::SeaCandidate> candidates;  // hypotheses x calibrations, in order
  periscope::SpreadOptions spread{16, 1000};
  std::optional<periscope::ApproachScoreSetup> approach;
  int threads = 2;
};
template <>
SeaStudySpec ParseSpec<SeaStudySpec>(const Scenario& header, YamlMap& root);

// The score setup of a table scenario's sea, as its reports score it (`calibration.score`):
// cases, calibrations per case, Tables 15-17 designs, protocol, spread, approach.
// Requires designs_table16 and designs_table17 in the sea's calibration block.
periscope::SeaScoreSetup SeaScoreSetupOf(const SeaSpec& sea, int threads);

}  // namespace smc::scenario
