#pragma once
// The plotted data of the figures as CSV: one spelling of a number (CsvNumber) for every
// figureNN.csv, one CSV writer of a two-plane periscope run (Figures 35-39, approach_job.cc,
// optimisation_job.cc) and one unit scaling for the jobs that plot them.
#include <string>
#include <string_view>
#include <vector>

#include "pipeline/simulate/simulate.h"

namespace smc::report {

// A number of a figure's data: `digits` significant digits ("%.*g", Num); a non-finite one
// spelled as every table cell spells it (compare::FormatNumber, docs/conventions.md): inf,
// -inf, and NaN as `nan_text` ("failed": a sample of a run that failed).
std::string CsvNumber(double v, int digits, std::string_view nan_text = "failed");

// t, x_e, w, q, theta_deg, z, delta_bow, delta_stern (and F_d, M_d when `with_wave_loads`):
// theta in deg, q in rad/s, planes in rad, F_d in ft/s^2, M_d in rad/s^2; 10 significant digits.
std::string PeriscopeSamplesCsv(const sim::Samples& s, bool with_wave_loads);

// v * k, element by element (radians to degrees for a plot).
std::vector<double> Scaled(const std::vector<double>& v, double k);

}  // namespace smc::report
