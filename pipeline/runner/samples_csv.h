#pragma once
// The plotted data of the figures as CSV: one spelling of a number (CsvNumber) for every
// figureNN.csv, one CSV writer of a two-plane periscope run (Figures 35-39, approach_job.cc,
// optimisation_job.cc) and one unit scaling for the jobs that plot them.
#include <cmath>
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "pipeline/common/number_text.h"
#include "pipeline/common/units.h"
#include "pipeline/compare/cells.h"
#include "pipeline/simulate/simulate.h"

namespace smc::runner {

// A number of a figure's data: `digits` significant digits ("%.*g", Num); a non-finite one
// spelled as every table cell spells it (compare::FormatNumber, docs/conventions.md): inf,
// -inf, and NaN as `nan_text` ("failed": a sample of a run that failed).
inline std::string CsvNumber(double v, int digits, std::string_view nan_text = "failed") {
  return std::isfinite(v) ? Num(v, digits) : compare::FormatNumber(v, 0, nan_text);
}

// t, x_e, w, q, theta_deg, z, delta_bow, delta_stern (and F_d, M_d when `with_wave_loads`):
// theta in deg, q in rad/s, planes in rad, F_d in ft/s^2, M_d in rad/s^2; 10 significant digits.
inline std::string PeriscopeSamplesCsv(const sim::Samples& s, bool with_wave_loads) {
  std::string o = std::string("t,x_e,w,q,theta_deg,z,delta_bow,delta_stern") +
                  (with_wave_loads ? ",F_d,M_d" : "") + "\n";
  for (std::size_t i = 0; i < s.size(); ++i) {
    for (double v : {s.t_s[i], s.x_e_ft[i], s.w_ft_s[i], s.q_rad_s[i], s.theta_rad[i] * units::kRadToDeg,
                     s.z_ft[i], s.delta_bow_rad[i]})
      o += CsvNumber(v, 10) + ",";
    o += CsvNumber(s.delta_stern_rad[i], 10);
    if (with_wave_loads) o += "," + CsvNumber(s.F_d_ft_s2[i], 10) + "," + CsvNumber(s.M_d_rad_s2[i], 10);
    o += "\n";
  }
  return o;
}

// v * k, element by element (radians to degrees for a plot).
inline std::vector<double> Scaled(const std::vector<double>& v, double k) {
  std::vector<double> out(v);
  for (double& x : out) x *= k;
  return out;
}

}  // namespace smc::runner
