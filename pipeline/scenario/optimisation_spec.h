#pragma once
// Scenario sections of the optimisation kinds (Tables 15-18, Figures 37-39; format in
// scenarios/README_periscope.md, section "Optimisation scenarios"), parsed strictly at load
// time: an unknown, missing or out-of-range key is an InputError naming the file,
// the key, the line and what was expected.
//
//   kind optimisation, `table: 15|16|17`: one scheme optimised in every case of `waves.cases`
//     from the printed initial designs DECLARED in `initial_designs` (copied from the thesis
//     table, not read from the reference file). The sea (`waves`) and its calibration
//     (`calibration`) are given here or taken from another scenario with `sea_from: FILE`, so
//     that every table meets the same calibrated sea.
//   kind optimisation, `figure: 37|38|39`: `sources: [tableNN.yaml]` and `case: ss3_head`:
//     the response of that table's optimised design in that case.
//   kind comparison_summary (Table 18): `sources: [table15.yaml, table16.yaml, table17.yaml]`
//     for the sliding mode rows (and the sea), and `full_state` for the three rebuilt
//     full-state rows (Chapter IV).
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "pipeline/periscope/calibration.h"
#include "pipeline/periscope/evaluate.h"
#include "pipeline/periscope/optimise_design.h"
#include "pipeline/periscope/realisation_spread.h"
#include "pipeline/periscope/replicates.h"
#include "pipeline/periscope/sea_score.h"
#include "pipeline/scenario/kind.h"

namespace smc::scenario {

struct CalibrationCase {
  periscope::Design design;  // Table 15 initial design of the case (as declared)
  periscope::CalibrationTarget target;
};

// waves + calibration: the four (or fewer) cases and how their scales are calibrated.
struct SeaSpec {
  std::string file;  // scenario file that declares them
  std::vector<periscope::Case> cases;
  periscope::Protocol calibration_protocol;
  periscope::CalibrationOptions calibration_options;
  std::map<std::string, CalibrationCase> calibration;  // by case name
  // Optional `calibration.mode: per_case | shared | none` (calibration.h; docs/periscope_depth.md).
  periscope::CalibrationMode calibration_mode = periscope::CalibrationMode::kPerCase;
  // Issue 20: per case the printed initial designs the joint calibration fits, Table 15's first
  // (from `designs`), then `designs_table16` and `designs_table17` when declared (empty when
  // not), and the weights of the fit (`joint`).
  std::map<std::string, std::vector<periscope::JointTarget>> joint_targets;
  periscope::JointOptions joint_options;
  // `calibration.score` (optional), how the sea is scored (sea_score.h, docs/sea_study.md).
  struct ScoreOptions {
    periscope::SpreadOptions spread{16, 1000};
    bool cross_validate = false;
    std::string approach_from;  // a Figure 35 scenario (its approach and controller); "" none

    // The one field list (pipeline/common/schema.h); approach_from as the scenario states it
    // (the parser resolves it against the scenario's folder). approach_from is optional with no
    // default value (a strict text key cannot be empty), so the parser reads it (skip).
    static constexpr const char* kSchemaName = "ScoreOptions";
    template <class Archive>
    void Serialize(Archive* a) {
      a->Visit("spread", &spread, schema::kInline);
      a->Visit("cross_validate", &cross_validate);
      a->Visit("approach_from", &approach_from);
    }
  };
  struct Score {
    bool present = false;  // whether the scenario declares it
    ScoreOptions options;  // approach_from resolved
    std::optional<periscope::ApproachScoreSetup> approach;  // read from it (LoadApproachScoreSetup)
  } score;
};

// The calibration inputs of one case of `sea` (its peers too when the mode is shared).
periscope::CaseCalibration CaseCalibrationOf(const SeaSpec& sea, const std::string& case_name);

struct OptimisationScenario {
  static constexpr Kind kKind = Kind::kOptimisation;
  int table = 0;   // 15, 16 or 17 (0 for a figure)
  int figure = 0;  // 37, 38 or 39 (0 for a table)
  periscope::Scheme scheme = periscope::Scheme::kSmcBasic;
  SeaSpec sea;
  periscope::OptimisationSetup setup;
  int threads = 2;                        // cases in parallel (results do not depend on it)
  std::vector<periscope::Design> initial;  // per case, in sea.cases order
  // The thesis's printed optimised designs (optional `printed_optimised_designs`, declared in
  // the scenario), evaluated in the rebuilt sea; empty when the section is absent.
  std::vector<periscope::Design> printed_optimised;
  // Optional `realisation_spread: {realisations, seed_stride}` (a table): the initial, the
  // optimised and the printed optimised designs evaluated over that ensemble of each case's sea
  // (realisation_spread.h); realisations = 0 when the section is absent.
  periscope::SpreadOptions spread{0, 1000};
  // Optional `replicates: {count, protocols: [fixed, redraw]}` (a table; docs/periscope_depth.md):
  // R replicate searches per case and protocol (replicates.h); count = 0 when absent.
  periscope::ReplicateOptions replicates{0, {}, 2};
  // Optional `replicates.full_study: <folder>` (docs/periscope_depth.md): the committed full-size study
  // (studies/full_study_report.h) whose numbers this table's report cites beside its reduced R; the path
  // resolved against the scenario file, "" when absent. Not an input of any computation; a folder
  // without study.json is named in the report as absent.
  std::string full_study;
  // Optional `replicates.full_study_sqp: <folder>` (docs/periscope_depth.md): the same study under
  // `optimiser: sqp` (reports/studies/replicates_sqp_r64/), cited beside full_study with the verdict
  // per optimiser (studies/full_study_report.h); resolved and treated as full_study.
  std::string full_study_sqp;
  std::string source_file;                 // a figure: the table scenario it shows
  std::shared_ptr<const SeaSpec> full_sea;  // a figure: its table's whole sea (the score, issue 20)
  std::string figure_case;                 // a figure: the case shown
};
template <>
OptimisationScenario ParseSpec<OptimisationScenario>(const Scenario& header, YamlMap& root);

struct FullStateRow {
  periscope::Scheme scheme = periscope::Scheme::kFullState;
  periscope::ObjectiveKind objective = periscope::ObjectiveKind::kRmsAboutMean;
  periscope::Design initial;  // same in every case
};

struct SummaryScenario {
  static constexpr Kind kKind = Kind::kComparisonSummary;
  std::vector<OptimisationScenario> sources;  // Tables 15, 16, 17 in that order
  SeaSpec sea;                                // that of sources[0]
  periscope::OptimisationSetup setup;         // for the full-state rows (objective per row)
  int threads = 2;
  std::vector<FullStateRow> full_state;       // full_state, _feedforward, _integral
  double mean_depth_tolerance_ft = 0.0;       // "mean depth error removed": |mean - command| <= this
  // Optional `realisation_spread`: every optimised (and initial) design of the table also over
  // that ensemble of each case's sea, and the claims checked on its means; 0 when absent.
  periscope::SpreadOptions spread{0, 1000};
  // Optional `protocol_verdict: true` (docs/periscope_depth.md): the printed ratios of the sources placed
  // in their replicate studies (the sources' `replicates`).
  bool protocol_verdict = false;
  // Optional `calibration_studies: [<folder>, ...]` (docs/periscope_depth.md): committed studies of
  // Tables 15-18 under other calibration modes (reports/studies/calibration_shared/, _none/) whose
  // verdicts on the claims that compare cases the report cites (studies/calibration_study_report.h).
  // Resolved against the scenario's folder; not checked here (a copy elsewhere may lack them).
  std::vector<std::string> calibration_studies;
};
template <>
SummaryScenario ParseSpec<SummaryScenario>(const Scenario& header, YamlMap& root);

}  // namespace smc::scenario
