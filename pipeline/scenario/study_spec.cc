// The periscope stage's studies of the optimisation scenarios (study_spec.h).
#include "pipeline/scenario/study_spec.h"

#include <utility>

#include "pipeline/common/input_error.h"

namespace smc::scenario {
namespace {

std::size_t CaseIndex(const SeaSpec& sea, const std::string& name, const std::string& file) {
  for (std::size_t j = 0; j < sea.cases.size(); ++j)
    if (sea.cases[j].name == name) return j;
  throw InputError(file, "ensemble.periscope.case", 0, "a case optimised in " + sea.file);
}

// A design taken as it is.
periscope::DesignRequest Given(const periscope::Design& design) {
  periscope::DesignRequest r;
  r.design = design;
  return r;
}

// The optimum of `initial` in the case of `sea`, as a request.
periscope::DesignRequest OptimumRequest(const Scenario& s, const SeaSpec& sea, const std::string& case_name,
                                        const periscope::Design& initial, periscope::OptimisationSetup setup) {
  setup.label = s.name + " " + case_name + " " + periscope::ToString(initial.scheme);
  return {initial, true, sea.cases[CaseIndex(sea, case_name, s.file)], CaseCalibrationOf(sea, case_name), setup};
}

EnsembleDesign FromTable(const Scenario& s, const PeriscopeEnsembleSpec& p, const MimoDesignRef& r) {
  const OptimisationScenario& t = p.summary.sources[r.table - 15];
  const std::size_t j = CaseIndex(t.sea, p.case_name, s.file);
  const std::string where = "Table " + std::to_string(r.table) + ", ";
  if (r.design == "initial") return {Given(t.initial[j]), where + "printed initial"};
  if (r.design == "printed_optimised") {
    if (t.printed_optimised.empty())
      throw InputError(s.file, "ensemble.designs", 0,
                       "a table scenario with printed_optimised_designs (table " + std::to_string(r.table) + ")");
    return {Given(t.printed_optimised[j]), where + "printed optimised"};
  }
  return {OptimumRequest(s, t.sea, p.case_name, t.initial[j], t.setup), where + "the pipeline's optimum"};
}

EnsembleDesign FromFullState(const Scenario& s, const PeriscopeEnsembleSpec& p, const MimoDesignRef& r) {
  for (const FullStateRow& row : p.summary.full_state) {
    if (row.scheme != r.scheme) continue;
    const std::string where = std::string("Table 18 ") + periscope::ToString(r.scheme) + ", ";
    if (r.design == "initial") return {Given(row.initial), where + "initial LQR weights"};
    periscope::OptimisationSetup setup = p.summary.setup;
    setup.objective = row.objective;
    return {OptimumRequest(s, p.summary.sea, p.case_name, row.initial, setup), where + "the pipeline's optimum"};
  }
  throw InputError(s.file, "ensemble.designs", 0, "a full-state row of table 18");
}

}  // namespace

EnsembleSea PeriscopeEnsembleSea(const Scenario& s, const PeriscopeEnsembleSpec& p) {
  const OptimisationScenario& t15 = p.summary.sources[0];
  const std::size_t j = CaseIndex(t15.sea, p.case_name, s.file);
  return {t15.sea.cases[j], CaseCalibrationOf(t15.sea, p.case_name)};
}

std::vector<EnsembleDesign> PeriscopeEnsembleDesigns(const Scenario& s, const PeriscopeEnsembleSpec& p) {
  std::vector<EnsembleDesign> out;
  for (const MimoDesignRef& r : p.designs)
    out.push_back(r.table == 0    ? EnsembleDesign{Given(r.declared), "declared in the scenario"}
                  : r.table == 18 ? FromFullState(s, p, r)
                                  : FromTable(s, p, r));
  return out;
}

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
    rows.push_back(f);  // Table18FullStateRow(k)
    rows.push_back(m);  // Table18SlidingModeRow(k)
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
    periscope::ComparisonRowSpec& row = spec.rows[Table18SlidingModeRow(k)];
    row.replicates = t.replicates;
    for (const periscope::Case& c : sc.sea.cases)
      row.published_ratio.push_back(compare::PrintedRmsRatio(ref, "table" + std::to_string(t.table), c.name));
  }
  return spec;
}

}  // namespace smc::scenario
