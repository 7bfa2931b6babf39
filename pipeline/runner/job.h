#pragma once
// A job turns one resolved scenario into one report: it calls the stages, then
// assembles table.md, table.csv, result.json (and figures) in memory. Nothing is
// written here; the runner commits the ReportDir atomically.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "pipeline/periscope/session.h"
#include "pipeline/report/provenance.h"
#include "pipeline/report/report_dir.h"
#include "pipeline/scenario/scenario.h"

namespace smc::runner {

struct JobOutput {
  report::ReportDir files;
  nlohmann::json result;               // the kind's numbers (merged into result.json)
  std::string title;                   // first heading of table.md
  std::string markdown;                // body of table.md (RunJob adds the header)
  std::string summary;                 // one line for reports/index.md
  std::vector<std::string> figures;    // PNG file names inside the report folder
  int cells_compared = 0;
  int cells_exceeding = 0;
  bool solver_failures = false;
  // Documented outcomes that are not failures (a calibration that did not converge: case,
  // solver, why); cli_outcome.h prints them and --strict makes them exit status 1.
  std::vector<std::string> not_converged;
  // Timings of the kind (an ensemble's members per second per core), merged into result.json's
  // provenance, which smc_repro diff never compares.
  nlohmann::json provenance = nlohmann::json::object();
};

// One job per kind, each given its typed spec (scenario.h KindSpec); RunJob dispatches by
// type (std::visit in job.cc), so a kind without a job does not compile.
JobOutput RunSteadyState(const scenario::Scenario& s, const scenario::SteadyStateSpec& spec);  // steady_state_job.cc
JobOutput RunControlLaws(const scenario::Scenario& s, const scenario::ControlLawsSpec& spec);  // control_laws_job.cc
JobOutput RunGainAudit(const scenario::Scenario& s, const scenario::AuditSpec& spec);  // gain_audit_job.cc
JobOutput RunSimulation(const scenario::Scenario& s, const scenario::SimulationSpec& spec);  // simulation_job.cc (Figures 28-33)
JobOutput RunApproach(const scenario::Scenario& s, const scenario::ApproachScenario& spec,
                      periscope::Session& session);  // approach_job.cc (Figures 35-36)
JobOutput RunOptimisation(const scenario::Scenario& s, const scenario::OptimisationScenario& spec,
                          periscope::Session& session);  // optimisation_job.cc (Tables 15-17, Figures 37-39)
JobOutput RunComparisonSummary(const scenario::Scenario& s, const scenario::SummaryScenario& spec,
                               periscope::Session& session);  // summary_job.cc (Table 18)
JobOutput RunEnsemble(const scenario::Scenario& s, const scenario::EnsembleSpec& spec,
                      periscope::Session& session);  // ensemble_job.cc (docs/robustness.md)
JobOutput RunBlockDiagram(const scenario::Scenario& s, const scenario::DiagramSpec& spec,
                          periscope::Session& session);  // diagram_job.cc (Figures 27, 34)
JobOutput RunSeaStudy(const scenario::Scenario& s, const scenario::SeaStudySpec& spec,
                      periscope::Session& session);  // sea_study_job.cc (docs/sea_study.md)

// The kind's job; adds result.json with the resolved scenario and provenance.
// `session` (owned by the command: one per `smc_repro reproduce` or `run`) holds what jobs
// share: wave fields, calibrations, optimisations, spreads, replicate studies (session.h).
JobOutput RunJob(const scenario::Scenario& s, periscope::Session& session);
// RunJob with a session of its own (nothing shared with other calls).
JobOutput RunJob(const scenario::Scenario& s);

// The held-out score of the sea a periscope job runs in (docs/sea_study.md; scored once per
// session): its JSON goes into out.result["sea_score"] and its markdown is returned, with the
// per-cell table when `cells`; "" when the sea declares no `calibration.score`.
std::string SeaScoreSection(const scenario::Scenario& s, const scenario::SeaSpec& sea, int threads, bool cells,
                            periscope::Session& session, JobOutput& out);

// Markdown header common to every table.md: title, description, provenance, inputs.
std::string ReportHeader(const scenario::Scenario& s, const std::string& title,
                         const report::Provenance& p);

}  // namespace smc::runner
