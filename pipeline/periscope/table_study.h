#pragma once
// Tables 15-17 and Figures 37-39 as one experiment (docs/periscope_depth.md), run per sea case
// through the Session (session.h), so that the tables, Table 18 and the figures share every
// calibration, optimisation, spread and replicate study:
//   1. the case's sea calibrated (calibration.h, in the scenario's mode) and the scheme optimised
//      from its printed initial design in that sea (optimise_design.h, Eq. 220-221, 228-229,
//      233-234);
//   2. the thesis's printed optimised design, when declared, evaluated in the rebuilt sea, and
//      judged against the printed initial design there (PrintedVerdict);
//   3. with a realisation spread (realisation_spread.h): the printed initial, the pipeline's
//      optimised and the printed optimised designs in M realisations of the case's sea, paired
//      member by member, and where the published numbers lie among them;
//   4. with replicates (replicates.h): the replicate searches of the case, where the published
//      ratio optimised / initial RMS lies among them (Verdict), and the best-seen design of the
//      first `redraw` search redrawn over the realisation spread (out of sample).
// The published numbers (PublishedCase) are only placed, never fitted or copied into a result.
// Every field is a pure function of the inputs: the same on any thread count.
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "models/suboff_model.h"
#include "pipeline/periscope/session.h"

namespace smc::periscope {

// The printed numbers of one case of Tables 15-17 that the study places (NaN: not printed or
// unreadable).
struct PublishedCase {
  double initial_mean_depth_ft = std::numeric_limits<double>::quiet_NaN();
  double initial_rms_ft = std::numeric_limits<double>::quiet_NaN();
  double optimised_rms_ft = std::numeric_limits<double>::quiet_NaN();
  double rms_ratio = std::numeric_limits<double>::quiet_NaN();  // optimised / initial RMS as printed
};

struct TableCaseSpec {
  Case sea;                                 // the case (sea state, heading, realisation)
  CaseCalibration calibration;              // how its wave-force scales are calibrated
  Design initial;                           // the printed initial design
  std::optional<Design> printed_optimised;  // the printed optimised design, when declared
  PublishedCase published;
};

struct TableStudySpec {
  std::string label;  // progress label of the searches, e.g. "table15" (not in any key)
  Scheme scheme = Scheme::kSmcBasic;
  OptimisationSetup setup;
  std::vector<TableCaseSpec> cases;
  SpreadOptions spread{0, 1000};          // realisations = 0: no realisation spread
  ReplicateOptions replicates{0, {}, 2};  // replicates = 0: no replicate searches
  int threads = 2;                        // cases in parallel (results do not depend on it)
};

// The printed optimised design against the printed initial one in the rebuilt sea.
enum class PrintedVerdict {
  kBeatsInitial,   // both ran and the printed optimum has the lower RMS
  kPrintedFails,   // the printed optimised design fails in the rebuilt sea
  kInitialFails,   // the printed initial design fails, so nothing is compared
  kDoesNotBeat,    // both ran and the printed optimum's RMS is not lower
};
struct PrintedOptimum {
  Design design;
  Evaluation evaluation;  // at the reporting protocol
  ErrorMetrics metrics;
  PrintedVerdict verdict = PrintedVerdict::kDoesNotBeat;
  bool beats_initial() const { return verdict == PrintedVerdict::kBeatsInitial; }
};

// The case's designs over its realisation spread, paired member by member (member 0 is the
// realisation calibrated on and optimised in; 1 .. M-1 are out of sample).
struct CaseSpreads {
  std::vector<std::uint64_t> seeds;  // of the members, in order
  DesignSpread initial, optimised;
  std::optional<DesignSpread> printed;  // the printed optimised design, when declared
  // RMS(printed optimised) / RMS(printed initial) per member where both ran (with `printed`).
  Spread printed_ratio;
  // RMS(pipeline optimum) / RMS(printed initial): member 0, and the members 1 .. where both ran.
  double pipeline_ratio_in_sample = std::numeric_limits<double>::quiet_NaN();
  Spread pipeline_ratio_out_of_sample;
  int pipeline_lower_out_of_sample = 0;  // members 1 .. with a ratio below 1 (NaN counts as not)
  // Where the published numbers lie: the initial mean depth and RMS among the printed initial
  // design's members, the optimised RMS among the printed optimum's, the ratio among the paired
  // ratios (kNotComparable without a printed optimum).
  Placement published_initial_mean_depth = Placement::kNotComparable;
  Placement published_initial_rms = Placement::kNotComparable;
  Placement published_optimised_rms = Placement::kNotComparable;
  Placement published_ratio = Placement::kNotComparable;
  // The published reduction is larger than the printed design change gives in every member:
  // published_ratio == kBelowMinimum.
  bool published_reduction_beyond_design() const { return published_ratio == Placement::kBelowMinimum; }
};

struct TableCaseResult {
  std::string case_name;
  CaseOptimum optimum;                     // calibration, calibrated sea and optimum
  std::optional<PrintedOptimum> printed;   // with a printed optimised design
  std::optional<CaseSpreads> spreads;      // with a realisation spread
  const ReplicateStudy* replicates = nullptr;  // with replicates (lives as long as the Session)
  std::optional<Verdict> replicate_verdict;    // the published ratio placed among the replicates
  std::optional<OutOfSample> out_of_sample;    // with replicates, a spread and a redraw search
  double published_ratio = std::numeric_limits<double>::quiet_NaN();  // PublishedCase::rms_ratio
  // The case's initial design is the design its sea is calibrated on (Table 15): its initial mean
  // depth and RMS are the calibration's targets, not predictions.
  bool calibrated_on_initial = false;
  bool calibrated() const { return optimum.calibration->ok(); }
};

// How many cases' calibrations meet both their targets (calibration.h), and in which mode.
struct CalibrationCount {
  CalibrationMode mode = CalibrationMode::kPerCase;
  int met = 0;
  int cases = 0;
};

// k of n in words: "no case of four", "two cases of four", "all four cases", ...
std::string CasesOfWords(int k, int n);
// "the calibration meets its targets in <CasesOfWords>" (per_case, shared); "the uncalibrated
// sea meets the calibration targets in <CasesOfWords>" (none).
std::string CalibrationCountWords(const CalibrationCount& count);
// The mode named per_case | shared | none (ToString's inverse); nullopt for another name.
std::optional<CalibrationMode> CalibrationModeNamed(const std::string& name);

struct TableStudy {
  std::vector<TableCaseResult> cases;  // in spec.cases order
  CalibrationCount calibration;
  // Every case with a printed optimised design has kBeatsInitial (true when none has one).
  bool printed_beats_initial_everywhere = true;
};

// The whole study (steps 1-4 above, each only when the spec asks for it).
TableStudy RunTableStudy(const SuboffModel& model, const TableStudySpec& spec, Session& session);

// Figures 37-39: the optimum of one case (step 1 only) run again at the reporting protocol
// with its samples kept, and the loop as run (for the block diagram).
struct OptimisedResponse {
  CaseOptimum optimum;
  Evaluation evaluation;  // samples set (also when the run failed)
  ErrorMetrics metrics;   // Score(evaluation, setup.objective)
  BuiltScheme scheme;     // the closed loop of the optimised design
};
// std::invalid_argument when no case of the spec is named `case_name`.
OptimisedResponse RunOptimisedResponse(const SuboffModel& model, const TableStudySpec& spec,
                                       const std::string& case_name, Session& session);

}  // namespace smc::periscope
