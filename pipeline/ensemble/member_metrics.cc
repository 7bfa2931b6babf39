#include "pipeline/ensemble/member_metrics.h"

#include <stdexcept>

#include <algorithm>
#include <cmath>
#include <limits>

#include "pipeline/common/not_a_number.h"

namespace smc::ensemble {
namespace {

void SetAllNaN(MemberMetrics& m) {
  for (double* v : {&m.rms_about_command_ft, &m.rms_about_mean_ft, &m.mean_error_ft,
                    &m.max_abs_error_ft, &m.within_fraction, &m.saturation_fraction,
                    &m.rms_plane_rate_rad_s, &m.max_abs_pitch_rad, &m.time_to_reach_s,
                    &m.overshoot_ft, &m.steady_error_ft, &m.min_depth_ft})
    *v = kNaN;
}

const std::vector<double>& PlaneColumn(const sim::Samples& s, int plane) {
  return plane == kBow ? s.delta_bow_rad : s.delta_stern_rad;
}

// The last command change after t = 0, if any: (t_step, z0, z1).
bool LastStep(const sim::Problem& p, double* t_step, double* z0, double* z1) {
  const auto& c = p.depth_commands;
  for (std::size_t k = c.size(); k-- > 1;)
    if (c[k].t_start_s > 0 && c[k].z_cmd_ft != c[k - 1].z_cmd_ft) {
      *t_step = c[k].t_start_s;
      *z0 = c[k - 1].z_cmd_ft;
      *z1 = c[k].z_cmd_ft;
      return true;
    }
  return false;
}

void StepMetrics(const sim::Samples& s, const sim::Problem& p, const MetricOptions& o,
                 MemberMetrics& m) {
  double t_step = 0, z0 = 0, z1 = 0;
  m.time_to_reach_s = m.overshoot_ft = kNaN;
  if (!LastStep(p, &t_step, &z0, &z1)) return;
  const double dir = z1 > z0 ? 1.0 : -1.0;
  m.overshoot_ft = 0.0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s.t_s[i] < t_step) continue;
    if (std::isnan(m.time_to_reach_s) && std::abs(s.z_ft[i] - z1) <= o.reach_band_ft)
      m.time_to_reach_s = s.t_s[i] - t_step;
    m.overshoot_ft = std::max(m.overshoot_ft, (s.z_ft[i] - z1) * dir);
  }
}

void SettleMetrics(const sim::Samples& s, const MetricOptions& o, MemberMetrics& m) {
  const double t_end = s.t_s.back(), z_end = s.z_ft.back();
  double sum = 0;
  std::size_t n = 0;
  m.settled = true;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s.t_s[i] < t_end - o.settle_window_s) continue;
    if (std::abs(s.z_ft[i] - z_end) > o.settle_band_ft) m.settled = false;
    sum += s.z_ft[i] - s.z_cmd_ft[i];
    ++n;
  }
  m.steady_error_ft = m.settled && n ? sum / double(n) : kNaN;
}

// Broach is scored only when the scenario states a broach depth (MetricOptions default: off).
bool BroachIsScored(const MetricOptions& o) { return o.broach_depth_ft > -1e299; }

}  // namespace

const char* ToString(MemberStatus status) {
  switch (status) {
    case MemberStatus::kOk: return "ok";
    case MemberStatus::kDesignFailed: return "design_failed";
    case MemberStatus::kRunFailed: return "run_failed";
    case MemberStatus::kTooFewSamples: return "too_few_samples";
    case MemberStatus::kDiverged: return "diverged";
    case MemberStatus::kEmptyWindow: return "empty_window";
    case MemberStatus::kLeftEnvelope: return "left_envelope";
  }
  return "?";
}

std::string MemberMetrics::StatusText() const {
  if (status == MemberStatus::kRunFailed) return message;
  if (status == MemberStatus::kDesignFailed) return "design_failed: " + message;
  return ToString(status);
}

void MemberMetrics::SetStatusText(const std::string& text) {
  message.clear();
  const std::string design = "design_failed: ";
  if (text.rfind(design, 0) == 0) {
    status = MemberStatus::kDesignFailed;
    message = text.substr(design.size());
    return;
  }
  for (MemberStatus s : {MemberStatus::kOk, MemberStatus::kTooFewSamples, MemberStatus::kDiverged,
                         MemberStatus::kEmptyWindow, MemberStatus::kLeftEnvelope})
    if (text == ToString(s)) {
      status = s;
      return;
    }
  for (sim::RunStatus r : {sim::RunStatus::kNonFiniteState, sim::RunStatus::kPitchPast90Deg,
                           sim::RunStatus::kStepSizeCollapse, sim::RunStatus::kMaxStepsExceeded})
    if (text == sim::ToString(r)) {
      status = MemberStatus::kRunFailed;
      message = text;
      return;
    }
  throw std::invalid_argument("member status '" + text + "' is none of the statuses a member has");
}

MemberMetrics ComputeMemberMetrics(const sim::SimulationResult& run, const sim::Problem& problem,
                                   const MetricOptions& o) {
  MemberMetrics m;
  const sim::Samples& s = run.samples;
  if (!run.ok() || s.size() < 2) {
    m.status = run.ok() ? MemberStatus::kTooFewSamples : MemberStatus::kRunFailed;
    if (!run.ok()) m.message = sim::ToString(run.status);
    m.diverged = true;
    SetAllNaN(m);
    m.broached = BroachIsScored(o);  // left the model's range: no claim that it stayed below
    return m;
  }
  m.min_depth_ft = *std::min_element(s.z_ft.begin(), s.z_ft.end());
  m.broached = m.min_depth_ft < o.broach_depth_ft;
  double se = 0, se2 = 0, sz = 0, sz2 = 0, max_e = 0, max_th = 0, rate2 = 0;
  std::size_t n = 0, within = 0, saturated = 0, rate_terms = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const double e = s.z_ft[i] - s.z_cmd_ft[i];
    if (!(std::abs(e) <= o.divergence_ft)) m.diverged = true;
    if (s.t_s[i] < o.window_from_s) continue;
    se += e, se2 += e * e, sz += s.z_ft[i], sz2 += s.z_ft[i] * s.z_ft[i];
    max_e = std::max(max_e, std::abs(e));
    max_th = std::max(max_th, std::abs(s.theta_rad[i]));
    if (std::abs(e) <= o.within_band_ft) ++within;
    bool sat = false;
    for (int plane : problem.law.planes) {
      const std::vector<double>& d = PlaneColumn(s, plane);
      if (std::abs(d[i]) >= problem.law.delta_max_rad * (1 - 1e-12)) sat = true;
      if (i > 0 && s.t_s[i - 1] >= o.window_from_s) {
        const double r = (d[i] - d[i - 1]) / (s.t_s[i] - s.t_s[i - 1]);
        rate2 += r * r;
        ++rate_terms;
      }
    }
    saturated += sat;
    ++n;
  }
  if (m.diverged || n == 0) {
    m.status = m.diverged ? MemberStatus::kDiverged : MemberStatus::kEmptyWindow;
    m.diverged = true;
    SetAllNaN(m);
    m.broached = m.broached || BroachIsScored(o);
    return m;
  }
  const double nn = double(n), mz = sz / nn;
  m.rms_about_command_ft = std::sqrt(se2 / nn);
  m.rms_about_mean_ft = std::sqrt(std::max(0.0, sz2 / nn - mz * mz));
  m.mean_error_ft = se / nn;
  m.max_abs_error_ft = max_e;
  m.within_fraction = double(within) / nn;
  m.saturation_fraction = double(saturated) / nn;
  m.rms_plane_rate_rad_s = rate_terms ? std::sqrt(rate2 / double(rate_terms)) : 0.0;
  m.max_abs_pitch_rad = max_th;
  StepMetrics(s, problem, o, m);
  SettleMetrics(s, o, m);
  return m;
}

}  // namespace smc::ensemble
