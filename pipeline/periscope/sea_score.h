#pragma once
// Held-out scoring of a sea (issue 20, item 1; the rule is docs/sea_study.md, "Scoring" and "The
// selection rule"). A sea is its cases (realisation, structure) and how their wave scales are
// calibrated. Its score comes from runs, never from a copy: the printed initial designs of
// Tables 15, 16 and 17 in every case (mean depth and RMS of each: 24 printed numbers) and the
// approach of Figure 35 (mean depth 50.75 ft at periscope depth, a largest trim angle of about
// 10 deg, no overshoot), against the printed values of the reference file.
//
// Per cell: for an RMS the factor off the printed value, max(r / p, p / r) >= 1; for a mean
// depth or an angle the difference reproduced - printed. A cell is `fitted` when the
// calibration that predicted it was fitted to it (Table 15 under per_case and shared, every
// table under joint), held out otherwise (everything under none, Tables 16-17 under per_case and
// shared, Figure 35 always). With `cross_validate` (mode joint), every initial cell is predicted
// a second time by the leave-one-table-out fold that did not see its table (held out).
// Each design also runs in the M realisations of its case's sea (realisation_spread.h, the same
// scales): a cell whose printed value lies inside the 10th-90th percentile band of those runs is
// inside one realisation's spread, not a miss.
//
// Groups (SeaGroup): cells, failed runs, the geometric-mean factor (RMS) or the mean absolute
// difference (depths), the worst cell, the misses. `selection` is the score that ranks seas:
// the held-out RMS cells of Tables 16 and 17 (rule 1 of docs/sea_study.md).
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "models/suboff_model.h"
#include "pipeline/periscope/approach.h"
#include "pipeline/periscope/optimise_design.h"
#include "pipeline/periscope/realisation_spread.h"

namespace smc::compare {
class Reference;
}

namespace smc::periscope {

class Session;

// The printed values a sea is scored against, from the reference file only.
struct PrintedInitial {
  double mean_depth_ft = NAN;
  double rms_ft = NAN;  // about the mean (Table 15) or about the command (Tables 16-17)
};
struct PrintedScoreValues {
  std::map<int, std::map<std::string, PrintedInitial>> initial;  // [table][case]
  double approach_mean_depth_ft = NAN;  // Figure 35: "The average depth at periscope depth"
  double approach_max_trim_deg = NAN;   // "about ten degrees"
  double approach_overshoot_ft = NAN;   // "no overshoot": 0
};
// table15-17.initial.{mean_depth_ft, rms_error_ft}.<case> and figure35.{mean_depth_ft,
// max_trim_deg, overshoot_ft}; throws (the reference's InputError) when one is missing.
PrintedScoreValues PrintedScoreValuesFrom(const compare::Reference& reference,
                                          const std::vector<std::string>& cases);

// The printed initial designs of one table, per case.
struct ScoredTable {
  int table = 15;
  ObjectiveKind objective = ObjectiveKind::kRmsAboutMean;
  std::map<std::string, Design> designs;
};

struct ApproachScoreSetup {
  std::string case_name = "ss3_head";  // the approach's case of the sea
  Design design;                       // the controller of Figures 35-36
  ApproachSpec spec;
};

struct SeaScoreSetup {
  std::vector<Case> cases;  // the sea (scales ignored: they come from the calibrations)
  std::map<std::string, CaseCalibration> calibrations;  // by case
  std::vector<ScoredTable> tables;                      // Tables 15, 16, 17
  Protocol protocol;                                    // the runs of the cells
  SpreadOptions spread{16, 1000};                       // M >= 2
  bool cross_validate = false;  // mode joint: the leave-one-table-out folds as well
  std::optional<ApproachScoreSetup> approach;
  int threads = 2;  // cases in parallel; the numbers do not depend on it
  // "" when valid, otherwise a sentence naming what is missing.
  std::string Validate() const;
};

struct SeaCell {
  std::string item;       // "table15", "table16", "table17", "figure35"
  std::string case_name;  // the sea case
  std::string quantity;   // "mean_depth_ft", "rms_ft", "max_trim_deg", "overshoot_ft"
  double printed = NAN, reproduced = NAN;
  double factor = NAN;      // RMS cells: max(r / p, p / r)
  double difference = NAN;  // the others: reproduced - printed
  bool fitted = false;
  std::string predicted_by;  // e.g. "per_case", "joint fit on Tables 15, 17"
  WaveScales scales;         // of that prediction
  bool failed = false;
  std::string status;  // "ok" or why the run failed
  Spread spread;       // the quantity over the M realisations (same scales)
  bool inside_spread = false;  // printed in [p10, p90] of `spread`
  bool rms() const { return quantity == "rms_ft"; }
};

struct SeaGroup {
  int cells = 0, failed = 0;
  int misses = 0;         // ran, printed outside the realisation band
  int inside_spread = 0;  // ran, printed inside it
  double geomean_factor = NAN;          // RMS groups, over the cells that ran
  double mean_abs_difference = NAN;     // the other groups
  int worst = -1;                       // index into SeaScore::cells (-1: none ran)
};

struct SeaScore {
  CalibrationMode mode = CalibrationMode::kPerCase;
  std::string structure;  // SeaStructure::Describe of the cases
  std::vector<SeaCell> cells;
  std::map<std::string, CalibrationResult> calibrations;  // the sea's own, by case
  // Cross-validation folds (mode joint, cross_validate): "<case> without table NN".
  std::map<std::string, CalibrationResult> folds;
  SeaGroup selection;                  // held-out RMS of Tables 16-17 (docs/sea_study.md rule 1)
  SeaGroup rms_fitted, rms_held_out;   // every initial RMS cell by whether it was fitted
  SeaGroup mean_fitted, mean_held_out; // every initial mean-depth cell (difference, ft)
  SeaGroup table15_rms;                // Table 15 initial RMS (the sea's own prediction)
  SeaGroup table15_rms_held_out;       // ... predicted without it (none; the joint fold)
  SeaGroup table16_rms_held_out, table17_rms_held_out;
  // Figure 35's observations are cells of their own (item "figure35"), not grouped: their units
  // differ.
  double cpu_s = 0.0;                  // provenance, not a result
};

// Scores the sea; calibrations and spreads go through the session (shared with the reports).
// Throws std::invalid_argument when setup.Validate() fails.
SeaScore ScoreSea(const SuboffModel& model, Session& session, const SeaScoreSetup& setup,
                  const PrintedScoreValues& printed);

// Every input of ScoreSea as text (the model's numbers, each case with its structure, each
// calibration's inputs, the designs, protocol, spread, approach and printed values): the key of
// Session::Score.
std::string SeaScoreKey(const SuboffModel& model, const SeaScoreSetup& setup,
                        const PrintedScoreValues& printed);

// The group of the cells selected by `keep` (see SeaGroup).
template <class Keep>
SeaGroup GroupOf(const std::vector<SeaCell>& cells, Keep&& keep);

// "Table 16 ss3_head RMS 5.90 ft (printed 0.467)": one cell in words.
std::string DescribeCell(const SeaCell& cell);

}  // namespace smc::periscope

#include "pipeline/periscope/sea_score_group.h"
