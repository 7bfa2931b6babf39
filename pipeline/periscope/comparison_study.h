#pragma once
// Table 18 as one experiment (docs/periscope_depth.md): every row (a scheme: the sliding mode
// laws of Tables 15-17 and their rebuilt full-state partners) optimised in every sea case,
// through the Session (session.h), so that the sliding mode cells ARE the optima of Tables 15-17.
// With a realisation spread (realisation_spread.h) the optimised designs, and the initial
// designs of the sliding mode rows, are evaluated over M realisations of each case's sea; with a
// row's replicate options the published ratio optimised / initial RMS of its table is placed
// among that table's replicate searches (replicates.h BestPlacing).
// Every field is a pure function of the inputs: the same on any thread count.
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "models/suboff_model.h"
#include "pipeline/periscope/session.h"
#include "pipeline/periscope/table_study.h"

namespace smc::periscope {

struct ComparisonRowSpec {
  Scheme scheme = Scheme::kSmcBasic;
  OptimisationSetup setup;
  std::vector<Design> initial;  // per case, in ComparisonSpec::cases order
  // The replicate searches of the row's table (replicates = 0: none), and the published ratio
  // optimised / initial RMS per case that is placed among them (NaN: not printed).
  ReplicateOptions replicates{0, {}, 2};
  std::vector<double> published_ratio;
};

struct ComparisonSpec {
  std::string label = "table18";  // progress label of the searches (not in any key)
  std::vector<Case> cases;
  std::vector<CaseCalibration> calibrations;  // per case
  std::vector<ComparisonRowSpec> rows;        // in printed order
  SpreadOptions spread{0, 1000};              // realisations = 0: no realisation spread
  int threads = 2;                            // cells in parallel
};

struct ComparisonCell {
  CaseOptimum optimum;
  // Over the realisation spread (nullptr without one; initial_spread only for sliding mode rows,
  // whose tables print an initial RMS). Both live as long as the Session.
  const DesignSpread* initial_spread = nullptr;
  const DesignSpread* optimised_spread = nullptr;
  // Mean over the members of RMS(optimised) / RMS(initial), paired (with both spreads and a
  // member where both ran).
  std::optional<double> paired_ratio_mean;
  const ReplicateStudy* replicates = nullptr;  // with the row's replicate options
  std::optional<Verdict> replicate_verdict;    // the published ratio placed among them
  // The optimised design's RMS at the reporting protocol, NaN when its run failed.
  double optimised_rms_ft() const;
};

struct ComparisonStudy {
  std::size_t case_count = 0;
  std::vector<ComparisonCell> cells;  // rows x cases, row-major
  CalibrationCount calibration;       // over the cases (every row of a case shares its sea)
  const ComparisonCell& at(std::size_t row, std::size_t c) const { return cells[row * case_count + c]; }
};

// Whether the table of a scheme claims its mean depth error removed, |mean - z_cmd| <= tolerance:
// the feedforward (Eq. 222-227) and integral (Eq. 230-232) laws are built to cancel the steady
// offset that the basic law leaves (Tables 16-17, docs/periscope_depth.md).
bool ClaimsMeanDepthRemoved(Scheme scheme);

// Throws std::invalid_argument when a row's initial designs or the calibrations do not match
// the cases.
ComparisonStudy RunComparisonStudy(const SuboffModel& model, const ComparisonSpec& spec, Session& session);

}  // namespace smc::periscope
