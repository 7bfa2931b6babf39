#pragma once
// Tolerances of the report diff (`smc_repro diff`), one class per kind of quantity.
//
// A regenerated report is compared with a committed one cell by cell. Text (and booleans)
// must be equal; a number may move by what its class allows, because a different CPU, libm
// or BLAS rounds the last bits differently and some computations amplify that more than
// others. Each class says what it means (docs/report_diff.md lists them with the reasons):
//
//   closed_form       arithmetic on printed numbers and the model: Utkin's method, the
//                     Riccati solution (SLICOT), eigenvalues, the audit of printed surfaces.
//   converged_solver  roots found by Ceres to a tight tolerance (steady states, eta_crit).
//   integration       results of the Dormand-Prince runs at rtol 1e-6 (Figures 28-33, ensembles):
//                     a flipped step acceptance moves them at the level of the error control.
//   step_counts       accepted steps and right-hand-side evaluations of an adaptive run.
//   optimiser_path    numbers at the end of an optimiser's path (calibrated wave scales,
//                     COBYLA optima and everything evaluated at them): a rounding difference
//                     early in a search can take it along another path.
//
// A number is within its class when |old - new| <= absolute + relative * max(|old|, |new|)
// (+ one unit of the last printed digit when it was read from text, see Within).
#include <string>
#include <vector>

namespace smc::diff {

struct Tolerance {
  std::string name;  // "closed_form", ...
  double relative = 0.0;
  double absolute = 0.0;
  std::string meaning;
};

// Every class, strictest first.
const std::vector<Tolerance>& ToleranceClasses();
const Tolerance& ToleranceNamed(const std::string& name);  // aborts on an unknown name (a bug)

// The class of one quantity of a report of scenario kind `kind` (result.json
// `scenario.kind`; "index" for the reports' index.md). `key` is the last name of the
// quantity's path (a JSON key or a CSV column). A kind the table does not know is held to
// the strictest class, and so are numbers copied from the reference (keys and columns that
// start with "published"); the report diff also holds the resolved scenario of result.json
// (inputs, not results) to it.
const Tolerance& ToleranceFor(const std::string& kind, const std::string& key);

// |a - b| <= absolute + relative * max(|a|, |b|) + printed_unit. Equal infinities and two
// NaNs are within; a finite number and a non-finite one are not. printed_unit is 10^-d for
// numbers read from text printed with d decimals (two roundings of values within tolerance
// can differ by one unit of the last digit), 0 for numbers stored in full (result.json).
bool Within(double a, double b, const Tolerance& tolerance, double printed_unit = 0.0);

}  // namespace smc::diff
