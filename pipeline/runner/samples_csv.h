#pragma once
// The samples of a two-plane periscope run as report files (Figures 35-39): one CSV writer
// and one unit scaling for the jobs that plot them (approach_job.cc, optimisation_job.cc).
#include <cstddef>
#include <sstream>
#include <string>
#include <vector>

#include "pipeline/common/units.h"
#include "pipeline/simulate/simulate.h"

namespace smc::runner {

// t, x_e, w, q, theta_deg, z, delta_bow, delta_stern (and F_d, M_d when `with_wave_loads`):
// theta in deg, q in rad/s, planes in rad, F_d in ft/s^2, M_d in rad/s^2; 10 significant digits.
inline std::string PeriscopeSamplesCsv(const sim::Samples& s, bool with_wave_loads) {
  std::ostringstream o;
  o.precision(10);
  o << "t,x_e,w,q,theta_deg,z,delta_bow,delta_stern" << (with_wave_loads ? ",F_d,M_d" : "") << "\n";
  for (std::size_t i = 0; i < s.size(); ++i) {
    o << s.t_s[i] << ',' << s.x_e_ft[i] << ',' << s.w_ft_s[i] << ',' << s.q_rad_s[i] << ','
      << s.theta_rad[i] * units::kRadToDeg << ',' << s.z_ft[i] << ',' << s.delta_bow_rad[i] << ','
      << s.delta_stern_rad[i];
    if (with_wave_loads) o << ',' << s.F_d_ft_s2[i] << ',' << s.M_d_rad_s2[i];
    o << '\n';
  }
  return o.str();
}

// v * k, element by element (radians to degrees for a plot).
inline std::vector<double> Scaled(const std::vector<double>& v, double k) {
  std::vector<double> out(v);
  for (double& x : out) x *= k;
  return out;
}

}  // namespace smc::runner
