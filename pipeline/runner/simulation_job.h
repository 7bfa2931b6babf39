#pragma once
// Figures 28-33: nonlinear simulations of the stern-plane sliding mode law (basic,
// feedforward, integral; Eq. 149-152, 186-203) under a constant disturbance, each run
// cross-checked against the steady state of the steady-state stage.
//
// Three steps, exposed separately for the benchmark and the tests:
//   PrepareFigure   builds the law, the critical gain (smc::steady::CriticalGain), and for
//                   each run the sim::Problem and the steady state it must end on;
//   SimulateFigure  integrates every run (no rendering) and cross-checks it;
//   AssembleFigureReport  the markdown, result.json numbers, CSV and the PNG.
// RunSimulation (job.h) is the three in a row.
//
// The cross-check of each run against its steady state is the simulate stage's
// (pipeline/simulate/crosscheck.h), and so are the feedforward offsets
// (pipeline/simulate/feedforward_offsets.h, Eq. 189-193).
#include <Eigen/Dense>
#include <optional>
#include <string>
#include <vector>

#include "pipeline/design/law_builder.h"
#include "pipeline/render/figure.h"
#include "pipeline/runner/job.h"
#include "pipeline/scenario/simulation_spec.h"
#include "pipeline/simulate/crosscheck.h"
#include "pipeline/simulate/metrics.h"
#include "pipeline/simulate/simulate.h"
#include "pipeline/steady_state/steady_state.h"

namespace smc::runner {

using sim::CrossCheck;
using sim::CrossCheckStatus;

// What a run must end on, with the consistent steady state it was taken from.
struct RunTarget : sim::CrossCheckTarget {
  steady::Row row;  // consistent steady state of the law at this eta
};

struct PreparedRun {
  scenario::SimulationRun spec;
  double eta = 0.0;
  sim::Problem problem;
  RunTarget target;
  std::optional<double> feedforward_S_f;          // nonlinear feedforward (Eq. 190)
  std::optional<Eigen::Vector2d> feedforward_G;   // linear feedforward [G_F, G_M] (Eq. 191-193)
};

struct PreparedFigure {
  scenario::SimulationSpec spec;
  bool ok = false;           // false: law or critical gain failed; message says which
  std::string message;
  design::BuiltLaw law;
  steady::EtaCrit eta_crit_consistent, eta_crit_as_printed, eta_crit_linear;
  double eta_crit = 0.0;     // the one the ratios multiply (spec.eta_crit_mode)
  std::optional<double> published_eta_crit;
  std::string published_eta_crit_text;
  std::vector<PreparedRun> runs;
};

struct RunOutcome {
  sim::SimulationResult result;
  CrossCheck check;
  std::string check_detail;  // one sentence: the cross-check's finding (CrossCheckDetail)
};

// Stage failures are reported in ok / message. The first form takes the scenario's own spec.
PreparedFigure PrepareFigure(const scenario::Scenario& s);
PreparedFigure PrepareFigure(const scenario::Scenario& s, const scenario::SimulationSpec& spec);

// Every run, in order, with its cross-check (a failed run does not stop the others).
std::vector<RunOutcome> SimulateFigure(const PreparedFigure& figure);

// The cross-check's finding in one sentence, as the report prints it.
std::string CrossCheckDetail(const CrossCheck& check, const sim::SimulationResult& result,
                             const RunTarget& target);

// The simulate stage's tolerances from the scenario's crosscheck section.
sim::CrossCheckTolerance Tolerance(const scenario::CrossCheckSpec& spec);

// The figure (1600 x 1000, path in the x_e-depth plane) as drawn in the report.
render::FigureSpec PathFigure(const PreparedFigure& figure, const std::vector<RunOutcome>& runs);

// table.md body, result.json "simulations", figureNN.csv and figureNN.png. A render
// failure (missing font, OSMesa) is reported in the markdown and summary, never thrown.
JobOutput AssembleFigureReport(const scenario::Scenario& s, const PreparedFigure& figure,
                               const std::vector<RunOutcome>& runs,
                               const render::RenderOptions& render_options = {});

// Starts the renderer warm-up (render::PrepareRenderer) as soon as a scenario is loaded,
// when it is a simulation whose runs are small enough to share the memory with OSMesa and
// LLVM (RunSimulation computes larger runs before it loads them); `smc_repro run` calls it
// before collecting the provenance, so that OSMesa loads while the rest of the job starts.
// The handle waits for the warm-up thread when the caller's scope ends.
[[nodiscard]] render::RendererWarmUp PrepareRendererFor(const scenario::Scenario& s);

}  // namespace smc::runner
