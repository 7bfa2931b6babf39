// Cross-check of a run against its steady state (crosscheck.h).
#include "pipeline/simulate/crosscheck.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

#include "pipeline/common/not_a_number.h"

namespace smc::sim {
namespace {

// Tolerance-normalised deviation of every checked quantity at sample i; the worst is
// returned (ratio = |v - v*| / max(relative |v*|, absolute)), its name in *name.
double WorstRatioAt(const Samples& s, const SteadyTarget& t, const CrossCheckTolerance& tol,
                    std::size_t i, std::string* name) {
  double worst = 0.0;
  auto check = [&](const char* n, const std::vector<double>& v, const std::optional<double>& x) {
    if (!x) return;
    const double r = std::abs(v[i] - *x) / std::max(tol.relative * std::abs(*x), tol.absolute);
    if (!(r <= worst)) {
      worst = r;
      if (name) *name = n;
    }
  };
  check("w", s.w_ft_s, t.w_ft_s);
  check("q", s.q_rad_s, t.q_rad_s);
  check("theta", s.theta_rad, t.theta_rad);
  check("delta", s.delta_stern_rad, t.delta_stern_rad);
  check("z", s.z_ft, t.z_ft);
  return worst;
}

// Least-squares slope of v over samples with t >= t_from.
double Slope(const std::vector<double>& t, const std::vector<double>& v, double t_from) {
  double st = 0, sv = 0, n = 0;
  for (std::size_t i = 0; i < t.size(); ++i)
    if (t[i] >= t_from) st += t[i], sv += v[i], n += 1;
  if (n < 2) return kNaN;
  const double tm = st / n, vm = sv / n;
  double stt = 0, stv = 0;
  for (std::size_t i = 0; i < t.size(); ++i)
    if (t[i] >= t_from) stt += (t[i] - tm) * (t[i] - tm), stv += (t[i] - tm) * (v[i] - vm);
  return stv / stt;
}

// The rate a drifting or winding-up run is checked on (none when settled): measured over
// the last drift window, and its deviation raises the worst one when larger.
void CheckRate(const Samples& s, const CrossCheckTarget& target, const CrossCheckTolerance& tol,
               double t_window, CrossCheck& c) {
  if (target.kind == CrossCheckTarget::Kind::kDrifting) {
    c.measured_rate = EstimateDepthDrift(s, tol.drift_window_fraction).dz_dt_ft_s;
    c.expected_rate = target.zdot_ft_s;
    c.rate_name = "dz/dt";
  } else if (target.kind == CrossCheckTarget::Kind::kWindup) {
    c.measured_rate = Slope(s.t_s, s.z_integral_ft_s, t_window);
    c.expected_rate = target.zIdot_ft_s;
    c.rate_name = "dzI/dt";
  }
  if (c.rate_name.empty()) return;
  const double dev = std::abs(c.measured_rate - c.expected_rate) /
                     std::max(std::abs(c.expected_rate), tol.absolute / tol.relative);
  if (!(dev <= c.max_relative_deviation)) {
    c.max_relative_deviation = dev;
    c.worst_quantity = c.rate_name;
  }
}

// Not settled by the end: still converging (too short) or not settling (fail). Compares
// the largest deviation over the last window with that over the window before it.
void JudgeUnsettled(const Samples& s, const CrossCheckTarget& target,
                    const CrossCheckTolerance& tol, double t_window, double delta_max_rad,
                    CrossCheck& c) {
  const double t_end = s.t_s.back();
  const double t_prev = t_window - tol.drift_window_fraction * t_end;
  double last_max = 0.0, prev_max = 0.0;
  int at_limit = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s.t_s[i] < t_prev) continue;
    const double r = WorstRatioAt(s, target.state, tol, i, nullptr);
    double& window_max = s.t_s[i] >= t_window ? last_max : prev_max;
    window_max = std::max(window_max, r);
    if (s.t_s[i] >= t_window && std::abs(s.delta_stern_rad[i]) >= delta_max_rad - 1e-9) ++at_limit;
  }
  c.finding = CrossCheckFinding::kNotSettled;
  c.window_from_s = t_window;
  c.window_length_s = t_window - t_prev;
  c.last_window_worst_ratio = last_max;
  c.previous_window_worst_ratio = prev_max;
  c.samples_at_limit = at_limit;
  c.status = last_max < 0.5 * prev_max ? CrossCheckStatus::kTooShort : CrossCheckStatus::kFail;
}

}  // namespace

const char* ToString(CrossCheckStatus status) {
  switch (status) {
    case CrossCheckStatus::kPass: return "pass";
    case CrossCheckStatus::kFail: return "fail";
    case CrossCheckStatus::kTooShort: return "too_short";
    case CrossCheckStatus::kNotChecked: return "not_checked";
  }
  return "?";
}

CrossCheckTarget ClassifyTarget(const SteadyStateValues& steady, double eta, double eta_crit,
                                bool integral, std::optional<double> z_settled_ft) {
  CrossCheckTarget t;
  t.ok = true;
  t.state.w_ft_s = steady.w_ft_s;
  t.state.q_rad_s = 0.0;
  t.state.theta_rad = steady.theta_rad;
  t.state.delta_stern_rad = steady.delta_stern_rad;
  const bool settled = eta >= eta_crit && eta > 0.0;
  if (integral) {
    t.kind = settled ? CrossCheckTarget::Kind::kSettled : CrossCheckTarget::Kind::kWindup;
    t.state.z_ft = steady.z_ft;  // 0 (= z_cmd) when settled; Eq. 199 otherwise
    if (!settled) t.zIdot_ft_s = steady.z_ft;
  } else if (settled) {
    t.kind = CrossCheckTarget::Kind::kSettled;
    t.state.z_ft = z_settled_ft ? *z_settled_ft : steady.z_ft;
  } else {
    t.kind = CrossCheckTarget::Kind::kDrifting;
    t.zdot_ft_s = steady.zdot_ft_s;
  }
  return t;
}

std::string CrossCheckTolerance::Validate() const { return schema::Validate(*this); }

CrossCheck CrossCheckRun(const SimulationResult& result, const CrossCheckTarget& target,
                         const CrossCheckTolerance& tol, double delta_max_rad) {
  if (const std::string why = tol.Validate(); !why.empty()) throw std::invalid_argument(why);
  CrossCheck c;
  c.settled_from_s = kNaN;
  c.measured_rate = kNaN;
  const Samples& s = result.samples;
  if (!result.ok()) return c;  // kRunStopped
  if (!target.ok) {
    c.finding = CrossCheckFinding::kTargetNotSolved;
    return c;
  }
  if (s.size() < 3) {
    c.finding = CrossCheckFinding::kTooFewSamples;
    return c;
  }
  const double t_end = s.t_s.back();
  const double t_window = t_end - tol.drift_window_fraction * t_end;
  std::size_t i_window = 0;
  while (i_window + 1 < s.size() && s.t_s[i_window] < t_window) ++i_window;
  const SettleResult settle = FindSettling(s, target.state, {tol.relative, tol.absolute});
  c.max_relative_deviation =
      WorstRatioAt(s, target.state, tol, s.size() - 1, &c.worst_quantity) * tol.relative;
  c.settled_from_s = settle.settled_from_s;
  CheckRate(s, target, tol, t_window, c);
  const bool settled_in_time = settle.settled && settle.settled_from_s <= s.t_s[i_window];
  if (settle.settled && (c.rate_name.empty() || settled_in_time)) {
    c.finding = CrossCheckFinding::kSettled;
    c.status = c.max_relative_deviation <= tol.relative ? CrossCheckStatus::kPass
                                                        : CrossCheckStatus::kFail;
  } else {
    JudgeUnsettled(s, target, tol, t_window, delta_max_rad, c);
  }
  return c;
}

}  // namespace smc::sim
