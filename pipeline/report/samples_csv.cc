// The plotted data of the figures as CSV (samples_csv.h).
#include "pipeline/report/samples_csv.h"

#include <cmath>
#include <cstddef>

#include "pipeline/common/number_text.h"
#include "pipeline/common/units.h"
#include "pipeline/compare/cells.h"

namespace smc::report {

std::string CsvNumber(double v, int digits, std::string_view nan_text) {
  return std::isfinite(v) ? Num(v, digits) : compare::FormatNumber(v, 0, nan_text);
}

std::string PeriscopeSamplesCsv(const sim::Samples& s, bool with_wave_loads) {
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

std::vector<double> Scaled(const std::vector<double>& v, double k) {
  std::vector<double> out(v);
  for (double& x : out) x *= k;
  return out;
}

}  // namespace smc::report
