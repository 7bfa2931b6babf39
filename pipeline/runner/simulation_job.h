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
// Cross-check (issue 3, item 4), with tolerance max(relative |v*|, absolute) per quantity:
//  - eta >= eta_crit (settled): the samples from some time to the end stay within tolerance
//    of the consistent steady state w, q = 0, theta, delta, z (Eq. 174-178); z* is the
//    basic law's z_ss, 0 with the nonlinear feedforward (Eq. 190) and with integral control
//    (Eq. 194), and the residual z_ss of the linear feedforward (Eq. 191-193);
//  - eta < eta_crit, basic or feedforward (drifting, Eq. 180-184): w, q, theta, delta settle
//    before the last drift_window_fraction of the run, over which the least-squares slope
//    of z matches z'_ss within the relative tolerance;
//  - eta < eta_crit, integral (windup, Eq. 198-199): w, q, theta, delta and z settle (z at
//    Eq. 199) and zI winds up at zI' = z_ss.
//  A run that has not settled by its end is "too_short" when its deviation is still
//  shrinking (its largest value over the last drift window is under half of that over the
//  window before), otherwise "fail" (it settles elsewhere or keeps oscillating).
#include <Eigen/Dense>
#include <optional>
#include <string>
#include <vector>

#include "pipeline/design/law_builder.h"
#include "pipeline/render/figure.h"
#include "pipeline/runner/job.h"
#include "pipeline/scenario/simulation_spec.h"
#include "pipeline/simulate/metrics.h"
#include "pipeline/simulate/simulate.h"
#include "pipeline/steady_state/steady_state.h"

namespace smc::runner {

enum class CrossCheckStatus { kPass, kFail, kTooShort, kNotChecked };
const char* ToString(CrossCheckStatus status);  // pass | fail | too_short | not_checked

// What a run must end on.
struct RunTarget {
  enum class Kind { kSettled, kDrifting, kWindup };
  Kind kind = Kind::kSettled;
  bool ok = false;           // false: the steady-state stage failed (status says why)
  std::string status;
  steady::Row row;           // consistent steady state of the law at this eta
  sim::SteadyTarget state;   // w, q, theta, delta_stern (and z unless drifting)
  double zdot_ft_s = 0.0;    // kDrifting: z'_ss
  double zIdot_ft_s = 0.0;   // kWindup: zI' = z_ss - z_cmd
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

struct CrossCheck {
  CrossCheckStatus status = CrossCheckStatus::kNotChecked;
  // Largest |v - v*| / max(|v*|, absolute / relative) at the end of the run (over the state
  // quantities and the drift or windup rate): <= relative when it passes.
  double max_relative_deviation = 0.0;
  std::string worst_quantity;
  double settled_from_s = 0.0;     // NaN when not settled
  double measured_rate = 0.0;      // dz/dt (drifting) or dzI/dt (windup) over the window
  std::string detail;              // one sentence
};

struct RunOutcome {
  sim::SimulationResult result;
  CrossCheck check;
};

// Stage failures are reported in ok / message. The first form takes the scenario's own spec.
PreparedFigure PrepareFigure(const scenario::Scenario& s);
PreparedFigure PrepareFigure(const scenario::Scenario& s, const scenario::SimulationSpec& spec);

// Every run, in order, with its cross-check (a failed run does not stop the others).
std::vector<RunOutcome> SimulateFigure(const PreparedFigure& figure);

// One run's cross-check against its target (delta_max_rad: to say when a run that does
// not settle has its planes at the limit).
CrossCheck CrossCheckRun(const sim::SimulationResult& result, const RunTarget& target,
                         const scenario::CrossCheckSpec& tolerance, double delta_max_rad);

// The figure (1600 x 1000, path in the x_e-depth plane) as drawn in the report.
render::FigureSpec PathFigure(const PreparedFigure& figure, const std::vector<RunOutcome>& runs);

// table.md body, result.json "simulations", figureNN.csv and figureNN.png. A render
// failure (missing font, OSMesa) is reported in the markdown and summary, never thrown.
JobOutput AssembleFigureReport(const scenario::Scenario& s, const PreparedFigure& figure,
                               const std::vector<RunOutcome>& runs,
                               const render::RenderOptions& render_options = {});

}  // namespace smc::runner
