// The periscope stage's studies of the optimisation scenarios (study_spec.h).
#include "pipeline/scenario/study_spec.h"

#include <utility>

#include "pipeline/common/input_error.h"

namespace smc::scenario {

periscope::PublishedCase PublishedCaseOf(const compare::Reference& ref, const std::string& table,
                                         const std::string& case_name) {
  periscope::PublishedCase p;
  p.initial_mean_depth_ft = ref.Value(table + ".initial.mean_depth_ft." + case_name);
  p.initial_rms_ft = ref.Value(table + ".initial.rms_error_ft." + case_name);
  p.optimised_rms_ft = ref.Value(table + ".optimized.rms_error_ft." + case_name);
  p.rms_ratio = compare::PrintedRmsRatio(ref, table, case_name);
  return p;
}

periscope::TableStudySpec TableStudyOf(const OptimisationScenario& o, const compare::Reference* ref) {
  periscope::TableStudySpec spec;
  spec.label = "table" + std::to_string(o.table ? o.table : o.figure - 22);  // a figure: of its table
  spec.scheme = o.scheme;
  spec.setup = o.setup;
  spec.threads = o.threads;
  if (ref) {
    spec.spread = o.spread;
    spec.replicates = o.replicates;
  }
  for (std::size_t i = 0; i < o.sea.cases.size(); ++i) {
    periscope::TableCaseSpec c;
    c.sea = o.sea.cases[i];
    c.calibration = CaseCalibrationOf(o.sea, c.sea.name);
    c.initial = o.initial[i];
    if (ref && !o.printed_optimised.empty()) c.printed_optimised = o.printed_optimised[i];
    if (ref) c.published = PublishedCaseOf(*ref, spec.label, c.sea.name);
    spec.cases.push_back(std::move(c));
  }
  return spec;
}

std::vector<Table18Row> Table18Rows(const Scenario& s, const SummaryScenario& sc) {
  const std::vector<periscope::Case>& cases = sc.sea.cases;
  const char* smc_keys[] = {"basic_sliding_mode", "sliding_mode_disturbance_feedforward", "sliding_mode_integral"};
  const char* fs_keys[] = {"full_state", "full_state_feedforward", "full_state_integral"};
  std::vector<Table18Row> rows;
  for (int k = 0; k < kTable18Variants; ++k) {
    Table18Row f{fs_keys[k], fs_keys[k], sc.full_state[k].scheme, sc.setup, {}};
    f.setup.objective = sc.full_state[k].objective;
    f.initial.assign(cases.size(), sc.full_state[k].initial);
    const OptimisationScenario& t = sc.sources[k];
    Table18Row m{smc_keys[k], smc_keys[k], t.scheme, t.setup, {}};
    for (const auto& c : cases)
      for (std::size_t j = 0; j < t.sea.cases.size(); ++j)
        if (t.sea.cases[j].name == c.name) m.initial.push_back(t.initial[j]);
    if (m.initial.size() != cases.size())
      throw InputError(s.file, "sources", 0, "table scenarios that optimise every case of " + sc.sea.file);
    rows.push_back(f);  // FullStateRow(k)
    rows.push_back(m);  // SlidingModeRow(k)
  }
  return rows;
}

periscope::ComparisonSpec ComparisonStudyOf(const SummaryScenario& sc, const compare::Reference& ref,
                                            const std::vector<Table18Row>& rows) {
  periscope::ComparisonSpec spec;
  spec.cases = sc.sea.cases;
  for (const periscope::Case& c : sc.sea.cases) spec.calibrations.push_back(CaseCalibrationOf(sc.sea, c.name));
  for (const Table18Row& row : rows) spec.rows.push_back({row.scheme, row.setup, row.initial, {0, {}, 2}, {}});
  spec.spread = sc.spread;
  spec.threads = sc.threads;
  for (int k = 0; k < kTable18Variants && sc.protocol_verdict; ++k) {
    const OptimisationScenario& t = sc.sources[k];
    if (t.replicates.replicates == 0) continue;
    periscope::ComparisonRowSpec& row = spec.rows[SlidingModeRow(k)];
    row.replicates = t.replicates;
    for (const periscope::Case& c : sc.sea.cases)
      row.published_ratio.push_back(compare::PrintedRmsRatio(ref, "table" + std::to_string(t.table), c.name));
  }
  return spec;
}

}  // namespace smc::scenario
