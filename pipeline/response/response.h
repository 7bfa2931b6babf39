#pragma once
// Figures 28-33 as an experiment: nonlinear simulations of the stern-plane sliding mode law
// (basic, feedforward, integral; Eq. 149-152, 186-203) under a constant disturbance, each run
// cross-checked against the steady state of the steady-state stage.
//
// Two steps, exposed separately for the benchmark and the tests:
//   PrepareFigure   builds the law, the critical gains in the three modes (steady::CriticalGain)
//                   and their check against the published value, and for each run the
//                   sim::Problem, its feedforward offset (Eq. 190 or 191-193) and the steady state
//                   it must end on;
//   SimulateFigure  integrates every run and cross-checks it (pipeline/simulate/crosscheck.h).
// PathFigure draws the runs as the report shows them (no rendering). The report's forms are
// figure_report.h; the job (runner/simulation_job.h) renders the figure and stores the report.
#include <Eigen/Dense>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "pipeline/design/law_builder.h"
#include "pipeline/render/figure.h"
#include "pipeline/scenario/scenario.h"
#include "pipeline/scenario/simulation_spec.h"
#include "pipeline/simulate/crosscheck.h"
#include "pipeline/simulate/simulate.h"
#include "pipeline/steady_state/steady_state.h"

namespace smc::response {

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
  std::optional<double> feedforward_linear_S_f;   // G_F F_d + G_M M_d at the run's disturbance
};

// The critical gain of `spec.checked_eta_crit_mode` against the published one, within
// `spec.eta_crit_tolerance_percent` (compared only when both exist).
struct EtaCritCheck {
  bool compared = false;
  double deviation_percent = std::numeric_limits<double>::quiet_NaN();
  bool within = false;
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
  EtaCritCheck eta_crit_check;
  std::vector<PreparedRun> runs;
  const steady::EtaCrit& EtaCritOf(steady::Mode mode) const;
};

struct RunOutcome {
  sim::SimulationResult result;
  sim::CrossCheck check;
  std::string check_detail;  // one sentence: the cross-check's finding (CrossCheckDetail)
};

// 100 (c - published) / published; NaN unless c solved and a published value exists.
double EtaCritDeviationPercent(const steady::EtaCrit& c, std::optional<double> published);

// Stage failures are reported in ok / message. The first form takes the scenario's own spec.
PreparedFigure PrepareFigure(const scenario::Scenario& s);
PreparedFigure PrepareFigure(const scenario::Scenario& s, const scenario::SimulationSpec& spec);

// Every run, in order, with its cross-check (a failed run does not stop the others).
std::vector<RunOutcome> SimulateFigure(const PreparedFigure& figure);

// The cross-check's finding in one sentence, as the report prints it.
std::string CrossCheckDetail(const sim::CrossCheck& check, const sim::SimulationResult& result,
                             const RunTarget& target);


// The figure (1600 x 1000, path in the x_e-depth plane) as drawn in the report.
render::FigureSpec PathFigure(const PreparedFigure& figure, const std::vector<RunOutcome>& runs);

}  // namespace smc::response
