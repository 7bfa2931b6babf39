#pragma once
// The report forms of Figures 28-33 (response.h's results as text): the critical-gain table,
// the runs table with each run's final state, steady state and cross-check, the feedforward
// notes, the set-up prose and the one-line summary, and their result.json forms. The verdicts
// they print are fields of the results (EtaCritCheck::within, sim::CrossCheck::status,
// sim::SimulationResult::status); nothing here judges. The job (runner/simulation_job.cc)
// renders the PNG, writes the CSV and stores the report.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "pipeline/response/response.h"

namespace smc::response {

// The figure's report, in the order table.md prints it after the figure's image.
struct FigureReport {
  std::string markdown;            // set-up, law, critical gain, runs, feedforward offsets
  nlohmann::json simulations;      // result.json "simulations": one object per run
  nlohmann::json setup;            // result.json "simulation_setup"
  std::string summary;             // the line of reports/index.md
  int cells_compared = 0;          // the checked critical gain and every cross-checked run
  int cells_exceeding = 0;
  int runs_failed = 0;             // a run that failed or has no steady state to end on
};

// "figureNN" of the spec's figure number: the stem of its PNG and CSV.
std::string FigureStem(const scenario::SimulationSpec& spec);

// The report of a prepared figure (f.ok) and its runs, in f.runs' order. `stem` names the
// data file the prose points to.
FigureReport FormatFigure(const scenario::Scenario& s, const PreparedFigure& f,
                          const std::vector<RunOutcome>& runs, const std::string& stem);

}  // namespace smc::response
