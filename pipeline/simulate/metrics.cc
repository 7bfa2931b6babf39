#include "pipeline/simulate/metrics.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "pipeline/common/not_a_number.h"

namespace smc::sim {

DepthMetrics ComputeDepthMetrics(const Samples& s, double t_from_s, double t_to_s) {
  DepthMetrics out;
  double sum = 0.0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s.t_s[i] < t_from_s || s.t_s[i] > t_to_s) continue;
    sum += s.z_ft[i];
    ++out.samples;
  }
  if (out.samples == 0) {
    out.mean_depth_ft = out.rms_about_mean_ft = out.rms_about_command_ft = kNaN;
    out.max_abs_about_mean_ft = out.max_abs_about_command_ft = kNaN;
    return out;
  }
  out.mean_depth_ft = sum / static_cast<double>(out.samples);
  double ss_mean = 0.0, ss_cmd = 0.0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s.t_s[i] < t_from_s || s.t_s[i] > t_to_s) continue;
    const double dm = s.z_ft[i] - out.mean_depth_ft;
    const double dc = s.z_ft[i] - s.z_cmd_ft[i];
    ss_mean += dm * dm;
    ss_cmd += dc * dc;
    out.max_abs_about_mean_ft = std::max(out.max_abs_about_mean_ft, std::abs(dm));
    out.max_abs_about_command_ft = std::max(out.max_abs_about_command_ft, std::abs(dc));
  }
  out.rms_about_mean_ft = std::sqrt(ss_mean / static_cast<double>(out.samples));
  out.rms_about_command_ft = std::sqrt(ss_cmd / static_cast<double>(out.samples));
  return out;
}

SettleResult FindSettling(const Samples& s, const SteadyTarget& target,
                          const SettleTolerance& tol) {
  struct Check {
    const char* name;
    const std::vector<double>* values;
    double target;
    double tolerance;
  };
  std::vector<Check> checks;
  auto add = [&](const char* name, const std::vector<double>& v, const std::optional<double>& t) {
    if (t) checks.push_back({name, &v, *t, std::max(tol.relative * std::abs(*t), tol.absolute)});
  };
  add("w_ft_s", s.w_ft_s, target.w_ft_s);
  add("q_rad_s", s.q_rad_s, target.q_rad_s);
  add("theta_rad", s.theta_rad, target.theta_rad);
  add("delta_bow_rad", s.delta_bow_rad, target.delta_bow_rad);
  add("delta_stern_rad", s.delta_stern_rad, target.delta_stern_rad);
  add("z_ft", s.z_ft, target.z_ft);

  SettleResult out;
  out.settled_from_s = kNaN;
  if (s.size() == 0) return out;
  auto within = [&](std::size_t i) {
    for (const Check& c : checks)
      if (!(std::abs((*c.values)[i] - c.target) <= c.tolerance)) return false;
    return true;
  };
  const std::size_t last = s.size() - 1;
  out.worst_ratio = -1.0;
  for (const Check& c : checks) {
    const double ratio = std::abs((*c.values)[last] - c.target) / c.tolerance;
    if (!(ratio <= out.worst_ratio)) {
      out.worst_ratio = ratio;
      out.worst_quantity = c.name;
    }
  }
  if (checks.empty()) out.worst_ratio = 0.0;
  if (!within(last)) return out;
  std::size_t first = last;
  while (first > 0 && within(first - 1)) --first;
  out.settled = true;
  out.settled_from_s = s.t_s[first];
  return out;
}

DriftEstimate EstimateDepthDrift(const Samples& s, double last_fraction) {
  DriftEstimate out;
  out.dz_dt_ft_s = out.residual_rms_ft = kNaN;
  if (s.size() == 0) return out;
  const double t_end = s.t_s.back();
  out.t_to_s = t_end;
  out.t_from_s = t_end - last_fraction * t_end;
  double st = 0.0, sz = 0.0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s.t_s[i] < out.t_from_s) continue;
    st += s.t_s[i];
    sz += s.z_ft[i];
    ++out.samples;
  }
  if (out.samples < 2) return out;
  const double n = static_cast<double>(out.samples);
  const double t_mean = st / n, z_mean = sz / n;
  double stt = 0.0, stz = 0.0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s.t_s[i] < out.t_from_s) continue;
    stt += (s.t_s[i] - t_mean) * (s.t_s[i] - t_mean);
    stz += (s.t_s[i] - t_mean) * (s.z_ft[i] - z_mean);
  }
  out.dz_dt_ft_s = stz / stt;
  double ss = 0.0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s.t_s[i] < out.t_from_s) continue;
    const double r = s.z_ft[i] - (z_mean + out.dz_dt_ft_s * (s.t_s[i] - t_mean));
    ss += r * r;
  }
  out.residual_rms_ft = std::sqrt(ss / n);
  return out;
}

}  // namespace smc::sim
