#pragma once
// The sections of a `kind: simulation` scenario (Figures 28-33; format in
// scenarios/README.md), parsed strictly at load time:
//
//   controller:   the stern-plane law (scenario.h ParseController), one plane
//   disturbance:  {F_d ft/s^2, M_d rad/s^2}, constant, on from t = 0
//   simulation:   duration, output grid, tolerances, initial state, why this duration
//   runs:         where eta_crit comes from, the published eta_crit, one entry per run
//   crosscheck:   tolerances of the steady-state cross-check
//   figure:       figure number, title, the window of the path plot
//
// Each run sets eta = eta_over_eta_crit * eta_crit (the consistent, or as-printed, critical
// gain of the steady-state stage for this law and disturbance). A run may override the
// controller's variant among those with the same state size (basic, feedforward_nonlinear,
// feedforward_linear, linear for the 4-state law; integral only for the 5-state one).
#include <optional>
#include <string>
#include <vector>

#include "pipeline/scenario/common_spec.h"
#include "pipeline/scenario/kind.h"
#include "pipeline/simulate/crosscheck.h"
#include "pipeline/simulate/integrator.h"
#include "pipeline/steady_state/steady_state.h"

namespace smc::scenario {

struct InitialState {   // t = 0; depth positive down
  double w_ft_s = 0.0, q_rad_s = 0.0, theta_rad = 0.0, z_ft = 0.0, x_e_ft = 0.0;
  double zI_ft_s = 0.0;  // integral law only
};

struct SimulationRun {
  double eta_over_eta_crit = 0.0;
  Variant variant = Variant::kBasic;  // the controller's unless overridden
  std::string label;    // ASCII, for CSV and JSON (generated when absent)
};

struct FigureSpecYaml {
  int number = 0;
  std::string title;
  double x_max_ft = 3000.0;                  // path plot: x_e in [0, x_max_ft]
  std::optional<double> depth_min_ft, depth_max_ft;  // y window; auto when absent
};

struct SimulationSpec {
  static constexpr Kind kKind = Kind::kSimulation;
  ControllerSpec controller;
  Disturbance disturbance;
  sim::IntegratorOptions integrator;  // t_end_s, sample_dt_s, rtol, atol, max_step_s
  std::string duration_reason;
  InitialState initial;
  steady::Mode eta_crit_mode = steady::Mode::kConsistent;  // consistent | as_printed: x ratios
  std::string published_eta_crit;     // dotted key in the reference file ("" when none)
  // Which reproduced eta_crit is held to the published one (consistent | as_printed).
  steady::Mode checked_eta_crit_mode = steady::Mode::kAsPrinted;
  double eta_crit_tolerance_percent = 3.0;
  std::vector<SimulationRun> runs;
  sim::CrossCheckTolerance crosscheck;  // Eq. 174-184 steady states vs the end of each run
  FigureSpecYaml figure;
};

// Throws InputError (file, key, line, expectation) on any defect of the sections above.
template <>
SimulationSpec ParseSpec<SimulationSpec>(const Scenario& header, YamlMap& root);

}  // namespace smc::scenario
