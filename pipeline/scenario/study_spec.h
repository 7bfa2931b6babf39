#pragma once
// The periscope stage's studies of the optimisation scenarios (Tables 15-18, Figures 37-39):
// what periscope::RunTableStudy (table_study.h) and periscope::RunComparisonStudy
// (comparison_study.h) take, built from a loaded scenario and the reference file's printed
// numbers (those are only placed by the studies, never fitted). The jobs of the runner, the
// benchmark and the Python module build their studies here, so all run the same experiment.
#include <cstddef>
#include <string>
#include <vector>

#include "pipeline/compare/reference.h"
#include "pipeline/periscope/comparison_study.h"
#include "pipeline/periscope/ensemble_designs.h"
#include "pipeline/periscope/table_study.h"
#include "pipeline/scenario/ensemble_spec.h"
#include "pipeline/scenario/optimisation_spec.h"
#include "pipeline/scenario/scenario.h"

namespace smc::scenario {

// The printed numbers of case `case_name` of `table` ("table15") that a study places.
periscope::PublishedCase PublishedCaseOf(const compare::Reference& ref, const std::string& table,
                                         const std::string& case_name);

// The study of a table scenario: every case calibrated and optimised, with the printed optimum,
// the realisation spread and the replicates the scenario asks for. `ref` null (a figure scenario
// showing its table's optimum): the optimisation of each case only, nothing published placed.
periscope::TableStudySpec TableStudyOf(const OptimisationScenario& o, const compare::Reference* ref);

// One row of Table 18: a scheme with its optimisation and its initial design per case.
struct Table18Row {
  std::string key;    // table18.rows key, e.g. full_state, basic_sliding_mode
  std::string label;  // as the report names it
  periscope::Scheme scheme = periscope::Scheme::kSmcBasic;
  periscope::OptimisationSetup setup;
  std::vector<periscope::Design> initial;  // per case of the summary's sea
};

// The rows in printed order: for each law variant k (0 basic, 1 feedforward, 2 integral; its
// sliding mode row is that of sources[k]) the full-state row, then the sliding mode row. Rows are
// named through Table18FullStateRow / Table18SlidingModeRow, never by position. InputError naming
// the scenario when a source does not optimise every case of the summary's sea.
inline constexpr int kTable18Variants = 3;
inline std::size_t Table18FullStateRow(int k) { return 2 * static_cast<std::size_t>(k); }
inline std::size_t Table18SlidingModeRow(int k) { return 2 * static_cast<std::size_t>(k) + 1; }
std::vector<Table18Row> Table18Rows(const Scenario& s, const SummaryScenario& sc);

// The study of Table 18: every row in every case (the sliding mode cells are the tables' own
// optima, shared through the Session), and with `protocol_verdict` each sliding mode row's
// replicate searches with its table's printed ratios to place.
periscope::ComparisonSpec ComparisonStudyOf(const SummaryScenario& sc, const compare::Reference& ref,
                                            const std::vector<Table18Row>& rows);

// A periscope ensemble (`ensemble.periscope`): the case whose calibrated sea its members meet
// (that of the Table 15 initial design of the case, as every table's), and each design of the plan
// as a request with the words saying where it comes from. InputError naming the scenario when a
// named case or design does not exist (e.g. a table without printed optimised designs).
struct EnsembleSea {
  periscope::Case sea;
  periscope::CaseCalibration calibration;
};
EnsembleSea PeriscopeEnsembleSea(const Scenario& s, const PeriscopeEnsembleSpec& p);
struct EnsembleDesign {
  periscope::DesignRequest request;
  std::string source;  // e.g. "Table 16, the pipeline's optimum"
};
std::vector<EnsembleDesign> PeriscopeEnsembleDesigns(const Scenario& s, const PeriscopeEnsembleSpec& p);

}  // namespace smc::scenario
