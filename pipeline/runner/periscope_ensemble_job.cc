#include "pipeline/runner/periscope_ensemble_job.h"

#include <memory>

#include "pipeline/common/input_error.h"
#include "pipeline/periscope/optimise_design.h"
#include "pipeline/periscope/session.h"
#include "pipeline/scenario/scenario.h"

namespace smc::runner {
namespace {

using periscope::Design;

std::size_t CaseIndex(const scenario::SeaSpec& sea, const std::string& name, const std::string& file) {
  for (std::size_t j = 0; j < sea.cases.size(); ++j)
    if (sea.cases[j].name == name) return j;
  throw InputError(file, "ensemble.periscope.case", 0, "a case optimised in " + sea.file);
}

// The pipeline's optimum (and the calibrated sea) of `initial` in the case of `sea`.
periscope::CaseOptimum Optimum(const scenario::Scenario& s, const scenario::SeaSpec& sea,
                               const std::string& case_name, const Design& initial,
                               periscope::OptimisationSetup setup, periscope::Session& session) {
  const std::size_t j = CaseIndex(sea, case_name, s.file);
  setup.label = s.name + " " + case_name + " " + periscope::ToString(initial.scheme);
  return session.CalibrateAndOptimise(s.model, sea.cases[j],
                                      scenario::CaseCalibrationOf(sea, case_name), initial, setup);
}

struct Resolved {
  Design design;
  std::string source;
};

Resolved FromTable(const scenario::Scenario& s, const scenario::PeriscopeEnsembleSpec& p,
                   const scenario::MimoDesignRef& r, periscope::Session& session) {
  const scenario::OptimisationScenario& t = p.summary.sources[r.table - 15];
  const std::size_t j = CaseIndex(t.sea, p.case_name, s.file);
  const std::string where = "Table " + std::to_string(r.table) + ", ";
  if (r.design == "initial") return {t.initial[j], where + "printed initial"};
  if (r.design == "printed_optimised") {
    if (t.printed_optimised.empty())
      throw InputError(s.file, "ensemble.designs", 0,
                       "a table scenario with printed_optimised_designs (table " + std::to_string(r.table) + ")");
    return {t.printed_optimised[j], where + "printed optimised"};
  }
  return {Optimum(s, t.sea, p.case_name, t.initial[j], t.setup, session).optimum->optimised,
          where + "the pipeline's optimum"};
}

Resolved FromFullState(const scenario::Scenario& s, const scenario::PeriscopeEnsembleSpec& p,
                       const scenario::MimoDesignRef& r, periscope::Session& session) {
  for (const scenario::FullStateRow& row : p.summary.full_state) {
    if (row.scheme != r.scheme) continue;
    const std::string where = std::string("Table 18 ") + periscope::ToString(r.scheme) + ", ";
    if (r.design == "initial") return {row.initial, where + "initial LQR weights"};
    periscope::OptimisationSetup setup = p.summary.setup;
    setup.objective = row.objective;
    return {Optimum(s, p.summary.sea, p.case_name, row.initial, setup, session).optimum->optimised,
            where + "the pipeline's optimum"};
  }
  throw InputError(s.file, "ensemble.designs", 0, "a full-state row of table 18");
}

}  // namespace

void ResolvePeriscopeEnsemble(const scenario::Scenario& s, scenario::EnsembleSpec& spec,
                              periscope::Session& session) {
  scenario::PeriscopeEnsembleSpec& p = spec.periscope;
  if (!p.enabled) return;
  // The calibrated sea: that of the Table 15 initial design of the case (as every table).
  const scenario::OptimisationScenario& t15 = p.summary.sources[0];
  const std::size_t j = CaseIndex(t15.sea, p.case_name, s.file);
  // The calibration alone (no optimisation: the scales are those of CalibrateAndOptimise).
  const periscope::SeaCase sea = session.Sea(s.model, t15.sea.cases[j]);
  p.setup.sea.scales =
      session.CalibrationOf(s.model, sea, scenario::CaseCalibrationOf(t15.sea, p.case_name)).scales;
  auto setup = std::make_shared<ensemble::PeriscopeSetup>(p.setup);
  spec.plan.periscope = setup;
  for (std::size_t d = 0; d < spec.plan.designs.size(); ++d) {
    const scenario::MimoDesignRef& r = p.designs[d];
    Resolved x = r.table == 0    ? Resolved{r.declared, "declared in the scenario"}
                 : r.table == 18 ? FromFullState(s, p, r, session)
                                 : FromTable(s, p, r, session);
    spec.plan.designs[d].mimo = x.design;
    spec.plan.designs[d].source = x.source + ", " + p.case_name + " (" +
                                  periscope::ToString(x.design.scheme) + ")";
  }
}

}  // namespace smc::runner
