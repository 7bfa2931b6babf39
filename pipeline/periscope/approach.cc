#include "pipeline/periscope/approach.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "pipeline/common/units.h"

namespace smc::periscope {

std::string ApproachSpec::Validate() const { return schema::Validate(*this); }

BuiltScheme BuildApproach(const SuboffModel& model, const SeaCase& sea, const Design& design,
                          const ApproachSpec& spec) {
  Design d = design;
  d.trim = spec.trim;
  Protocol pr;
  pr.z_cmd_ft = spec.start_depth_ft;
  pr.start = StartCondition::kTrimmed;
  pr.settle_s = 0.0;
  pr.t_end_s = spec.t_end_s;
  pr.sample_dt_s = spec.sample_dt_s;
  pr.rtol = spec.rtol;
  pr.atol = spec.atol;
  pr.max_step_s = spec.max_step_s;
  pr.max_steps = 1'000'000;
  BuiltScheme b = BuildScheme(model, sea, d, pr, spec.target_depth_ft);
  if (b.ok())
    b.problem.depth_commands = {{0.0, spec.start_depth_ft}, {spec.step_time_s, spec.target_depth_ft}};
  return b;
}

sim::IntegratorOptions ApproachIntegrator(const ApproachSpec& spec) {
  sim::IntegratorOptions o;
  o.t_end_s = spec.t_end_s;
  o.sample_dt_s = spec.sample_dt_s;
  o.rtol = spec.rtol;
  o.atol = spec.atol;
  o.max_step_s = spec.max_step_s;
  o.initial_step_s = 0.05;
  return o;
}

ApproachScore ScoreApproach(const sim::Samples& s, const ApproachSpec& spec) {
  ApproachScore res;
  const sim::DepthMetrics m = sim::ComputeDepthMetrics(s, spec.mean_from_s, spec.t_end_s);
  res.mean_depth_ft = m.mean_depth_ft;
  res.rms_about_mean_ft = m.rms_about_mean_ft;
  res.wave_band_ft = m.max_abs_about_mean_ft;
  constexpr double kDeg = units::kRadToDeg;
  res.min_depth_before_window_ft = INFINITY;
  res.time_to_band_s = NAN;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const double t = s.t_s[i];
    res.max_abs_plane_deg = std::max({res.max_abs_plane_deg, std::abs(s.delta_bow_rad[i]) * kDeg,
                                      std::abs(s.delta_stern_rad[i]) * kDeg});
    if (t < spec.step_time_s) continue;
    res.max_theta_whole_run_deg = std::max(res.max_theta_whole_run_deg, s.theta_rad[i] * kDeg);
    if (t < spec.mean_from_s)
      res.min_depth_before_window_ft = std::min(res.min_depth_before_window_ft, s.z_ft[i]);
    if (std::isnan(res.time_to_band_s) && std::abs(s.z_ft[i] - m.mean_depth_ft) <= res.wave_band_ft)
      res.time_to_band_s = t - spec.step_time_s;
  }
  // The chapter's "during the depth change": from the step until depth first enters the
  // periscope-depth band (the whole run when it never does).
  const double t_arrive =
      std::isnan(res.time_to_band_s) ? spec.t_end_s : spec.step_time_s + res.time_to_band_s;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const double t = s.t_s[i];
    if (t < spec.step_time_s || t > t_arrive) continue;
    if (s.theta_rad[i] * kDeg > res.max_theta_deg) {
      res.max_theta_deg = s.theta_rad[i] * kDeg;
      res.t_max_theta_s = t;
    }
  }
  res.overshoot_ft = std::max(0.0, res.mean_depth_ft - res.min_depth_before_window_ft);
  res.no_overshoot = res.overshoot_ft <= res.wave_band_ft;
  return res;
}

ApproachResult RunApproach(const SuboffModel& model, const SeaCase& sea, const Design& design,
                           const ApproachSpec& spec) {
  ApproachResult res;
  if (std::string why = spec.Validate(); !why.empty()) {
    res.message = std::move(why);
    return res;
  }
  const BuiltScheme b = BuildApproach(model, sea, design, spec);
  if (!b.ok()) {
    res.message = std::string(ToString(b.status)) + ": " + b.message;
    return res;
  }
  res.eigenvalues = b.eigenvalues;
  res.run = sim::Simulate(b.problem, ApproachIntegrator(spec));
  if (!res.run.ok()) {
    res.message = res.run.message;
    return res;
  }
  const ApproachScore a = ScoreApproach(res.run.samples, spec);
  res.mean_depth_ft = a.mean_depth_ft;
  res.rms_about_mean_ft = a.rms_about_mean_ft;
  res.wave_band_ft = a.wave_band_ft;
  res.min_depth_before_window_ft = a.min_depth_before_window_ft;
  res.overshoot_ft = a.overshoot_ft;
  res.no_overshoot = a.no_overshoot;
  res.max_theta_deg = a.max_theta_deg;
  res.max_theta_whole_run_deg = a.max_theta_whole_run_deg;
  res.t_max_theta_s = a.t_max_theta_s;
  res.max_abs_plane_deg = a.max_abs_plane_deg;
  res.time_to_band_s = a.time_to_band_s;
  res.ok = true;
  res.message = res.run.message;
  return res;
}

ApproachSpread RunApproachSpread(const SuboffModel& model, const std::vector<SeaCase>& members,
                                 const Design& design, const ApproachSpec& spec, const ApproachResult& run) {
  ApproachSpread sp;
  for (std::size_t j = 0; j < members.size(); ++j) {
    const ApproachResult x = j == 0 ? run : RunApproach(model, members[j], design, spec);
    sp.members.push_back({members[j].spec.realisation.seed, x.ok, x.mean_depth_ft, x.max_theta_deg,
                          x.ok && x.no_overshoot});
    if (!x.ok) continue;
    ++sp.ran;
    sp.no_overshoot += x.no_overshoot;
    sp.mean_depth_ft.push_back(x.mean_depth_ft);
    sp.max_theta_deg.push_back(x.max_theta_deg);
  }
  sp.mean_depth = Summarise(sp.mean_depth_ft);
  sp.max_theta = Summarise(sp.max_theta_deg);
  return sp;
}

}  // namespace smc::periscope
