// Figures 28-33 as an experiment: the stern-plane law's responses to a constant disturbance
// (response.h).
#include "pipeline/response/response.h"

#include <cmath>
#include <limits>
#include <memory>

#include "pipeline/compare/cells.h"
#include "pipeline/compare/reference.h"
#include "pipeline/simulate/feedforward_offsets.h"

namespace smc::response {
namespace {

using compare::FormatNumber;
using scenario::SimulationRun;
using scenario::Variant;
using sim::CrossCheck;
using sim::CrossCheckStatus;

steady::Request SteadyRequest(const scenario::Scenario& s, const ControlLaw& law, double F_d,
                              double M_d) {
  return steady::Request{s.model, law, F_d, M_d, {}, -1};
}

std::string LegendLabel(const PreparedRun& r, Variant controller_variant) {
  std::string l = "η/η_crit = " + compare::FormatNumber(r.spec.eta_over_eta_crit, 1);
  if (r.eta == 0.0) l = "η = 0 (linear part of the law alone)";
  if (r.spec.variant != controller_variant && r.spec.variant != Variant::kLinear)
    l += r.spec.variant == Variant::kFeedforwardLinear      ? " (linear S_f)"
         : r.spec.variant == Variant::kFeedforwardNonlinear ? " (nonlinear S_f)"
                                                            : " (" + ToString(r.spec.variant) + ")";
  return l;
}

// "settled from t = ..." or "settled, but ... off its steady value", with the rate checked.
std::string SettledDetail(const CrossCheck& c) {
  const bool pass = c.status == CrossCheckStatus::kPass;
  const bool rate = !c.rate_name.empty();
  const char* rate_unit = c.rate_name == "dzI/dt" ? " ft" : " ft/s";  // zI' = z - z_cmd is in ft
  return std::string(pass ? "settled" : "settled, but ") +
         (pass ? " from t = " + FormatNumber(c.settled_from_s, 1) + " s"
               : (rate ? c.rate_name : std::string("state")) + " off its steady value") +
         (rate ? ", " + c.rate_name + " = " + FormatNumber(c.measured_rate, 5) + rate_unit + " (steady " +
                     FormatNumber(c.expected_rate, 5) + ")"
               : std::string());
}

// Still converging (too_short) or not settling (fail), with the two windows compared.
std::string NotSettledDetail(const CrossCheck& c) {
  const std::string windows = " (largest " + FormatNumber(c.last_window_worst_ratio, 1) +
                              "x its tolerance over t >= " + FormatNumber(c.window_from_s, 0) + " s, " +
                              FormatNumber(c.previous_window_worst_ratio, 1) + "x over the " +
                              FormatNumber(c.window_length_s, 0) + " s before)";
  if (c.status == CrossCheckStatus::kTooShort)
    return "run too short to settle: " + c.worst_quantity + " still converging" + windows;
  return "does not settle on the steady state: " + c.worst_quantity + " off" + windows +
         (c.samples_at_limit ? "; sustained oscillation, the planes at their limit in " +
                                   std::to_string(c.samples_at_limit) +
                                   " samples of the last window"
                             : std::string());
}

sim::SteadyStateValues Values(const steady::Row& row) {
  return {row.w_ft_s, row.theta_rad, row.delta_rad, row.z_ft, row.zdot_ft_s};
}

RunTarget MakeTarget(const steady::Request& rq, double eta, Variant variant,
                     double eta_crit, std::optional<double> z_settled_override) {
  RunTarget t;
  t.row = steady::SolveSteadyState(rq, steady::Mode::kConsistent, eta);
  if (t.row.ok())
    static_cast<sim::CrossCheckTarget&>(t) = sim::ClassifyTarget(
        Values(t.row), eta, eta_crit, variant == Variant::kIntegral, z_settled_override);
  t.ok = t.row.ok();
  t.status = t.row.message;
  return t;
}

// Steady states the feedforward offsets start from: the law-independent settled branch
// (Eq. 174-177, consistent) and the linear closed form per unit disturbance (Eq. 158-160).
struct OffsetInputs {
  steady::Row settled, unit_F, unit_M;
};

OffsetInputs SolveOffsetInputs(const scenario::Scenario& s, const ControlLaw& law,
                               const steady::Request& rq, double eta_crit_consistent) {
  const double big = std::numeric_limits<double>::max();
  return {steady::SolveSteadyState(rq, steady::Mode::kConsistent, 2.0 * eta_crit_consistent),
          steady::SolveSteadyState(SteadyRequest(s, law, 1.0, 0.0), steady::Mode::kLinear, big),
          steady::SolveSteadyState(SteadyRequest(s, law, 0.0, 1.0), steady::Mode::kLinear, big)};
}

sim::Problem RunProblem(const scenario::Scenario& s, const scenario::SimulationSpec& spec,
                        const ControlLaw& law, double eta,
                        std::shared_ptr<const sim::DisturbanceSource> source) {
  sim::Problem p;
  p.model = s.model;
  p.law = law;
  p.law.eta = Eigen::VectorXd::Constant(1, eta);
  p.initial_plant = {spec.initial.w_ft_s, spec.initial.q_rad_s, spec.initial.theta_rad,
                     spec.initial.z_ft, spec.initial.x_e_ft};
  p.initial_integral_ft_s = spec.initial.zI_ft_s;
  p.disturbance = std::move(source);
  return p;
}

// The run's sim::Problem, feedforward offset (Eq. 190 or 191-193) and target.
PreparedRun PrepareRun(const scenario::Scenario& s, const PreparedFigure& f,
                       const steady::Request& rq, const OffsetInputs& in,
                       const SimulationRun& run,
                       std::shared_ptr<const sim::DisturbanceSource> source) {
  const scenario::SimulationSpec& spec = f.spec;
  const ControlLaw& law = f.law.law;
  PreparedRun r;
  r.spec = run;
  r.eta = run.variant == Variant::kLinear ? 0.0 : run.eta_over_eta_crit * f.eta_crit;
  r.problem = RunProblem(s, spec, law, r.eta, std::move(source));
  std::optional<sim::FeedforwardOffset> ff;
  if (run.variant == Variant::kFeedforwardNonlinear) {
    if (!in.settled.ok()) {
      r.target.status = "settled branch for S_f not solved: " + in.settled.message;
      return r;
    }
    ff = sim::NonlinearFeedforward(law, r.eta, Values(in.settled));
    r.feedforward_S_f = ff->S_f;
  } else if (run.variant == Variant::kFeedforwardLinear) {
    std::optional<sim::SteadyStateValues> settled;
    if (in.settled.ok()) settled = Values(in.settled);
    ff = sim::LinearFeedforward(law, r.eta, Values(in.unit_F), Values(in.unit_M),
                                spec.disturbance.F_d_ft_s2, spec.disturbance.M_d_rad_s2, settled);
    r.feedforward_G = ff->G;
    r.feedforward_linear_S_f = ff->S_f;  // Eq. 191: G_F F_d + G_M M_d
  }
  if (ff) r.problem.feedforward = ff->ToFeedforward();
  r.target = MakeTarget(rq, r.eta, run.variant, f.eta_crit_consistent.value,
                        ff ? ff->z_settled_ft : std::nullopt);
  return r;
}

// The published critical gain the table compares with, when the scenario names one.
void ReadPublishedEtaCrit(const scenario::Scenario& s, PreparedFigure& f) {
  if (f.spec.published_eta_crit.empty()) return;
  const compare::Printed p = s.reference().Number(f.spec.published_eta_crit);
  if (p.present) {
    f.published_eta_crit = p.value;
    f.published_eta_crit_text = p.text;
  }
}

// The checked critical gain against the published one (scenario `eta_crit_tolerance_percent`).
void CheckEtaCrit(PreparedFigure& f) {
  const steady::EtaCrit& c = f.EtaCritOf(f.spec.checked_eta_crit_mode);
  if (!c.ok() || !f.published_eta_crit) return;
  f.eta_crit_check.compared = true;
  f.eta_crit_check.deviation_percent = EtaCritDeviationPercent(c, f.published_eta_crit);
  f.eta_crit_check.within = std::abs(f.eta_crit_check.deviation_percent) <= f.spec.eta_crit_tolerance_percent;
}

}  // namespace

const steady::EtaCrit& PreparedFigure::EtaCritOf(steady::Mode mode) const {
  return mode == steady::Mode::kConsistent ? eta_crit_consistent
         : mode == steady::Mode::kLinear   ? eta_crit_linear
                                           : eta_crit_as_printed;
}

double EtaCritDeviationPercent(const steady::EtaCrit& c, std::optional<double> published) {
  if (!c.ok() || !published) return std::numeric_limits<double>::quiet_NaN();
  return 100.0 * (c.value - *published) / *published;
}

std::string CrossCheckDetail(const CrossCheck& c, const sim::SimulationResult& result,
                             const RunTarget& target) {
  using sim::CrossCheckFinding;
  switch (c.finding) {
    case CrossCheckFinding::kRunStopped:
      return "run stopped (" + std::string(sim::ToString(result.status)) + " at t = " +
             FormatNumber(result.t_stopped_s, 2) + " s): not checked";
    case CrossCheckFinding::kTargetNotSolved:
      return "steady state not solved (" + target.status + "): not checked";
    case CrossCheckFinding::kTooFewSamples: return "fewer than three samples: not checked";
    case CrossCheckFinding::kSettled: return SettledDetail(c);
    case CrossCheckFinding::kNotSettled: return NotSettledDetail(c);
  }
  return "?";
}

PreparedFigure PrepareFigure(const scenario::Scenario& s) {
  return PrepareFigure(s, s.Spec<scenario::SimulationSpec>());
}

PreparedFigure PrepareFigure(const scenario::Scenario& s, const scenario::SimulationSpec& simulation) {
  PreparedFigure f;
  f.spec = simulation;
  const scenario::SimulationSpec& spec = f.spec;
  const double F_d = spec.disturbance.F_d_ft_s2, M_d = spec.disturbance.M_d_rad_s2;
  ReadPublishedEtaCrit(s, f);
  design::LawRequest lr = spec.controller.law;
  lr.eta.assign(lr.planes.size(), 1.0);
  f.law = design::BuildLaw(s.model, lr);
  if (!f.law.ok) {
    f.message = "control law not built: " + f.law.message;
    return f;
  }
  const ControlLaw& law = f.law.law;
  const steady::Request rq = SteadyRequest(s, law, F_d, M_d);
  f.eta_crit_consistent = steady::CriticalGain(rq, steady::Mode::kConsistent);
  f.eta_crit_as_printed = steady::CriticalGain(rq, steady::Mode::kAsPrinted);
  f.eta_crit_linear = steady::CriticalGain(rq, steady::Mode::kLinear);
  CheckEtaCrit(f);
  const steady::EtaCrit& used =
      spec.eta_crit_mode == steady::Mode::kConsistent ? f.eta_crit_consistent : f.eta_crit_as_printed;
  if (!used.ok()) {
    f.message = "critical gain (" + steady::ToString(spec.eta_crit_mode) + ") not solved: " + used.message;
    return f;
  }
  f.eta_crit = used.value;
  const OffsetInputs in = SolveOffsetInputs(s, law, rq, f.eta_crit_consistent.value);
  const auto source = std::make_shared<sim::ConstantDisturbance>(F_d, M_d);
  for (const SimulationRun& run : spec.runs) f.runs.push_back(PrepareRun(s, f, rq, in, run, source));
  f.ok = true;
  return f;
}

std::vector<RunOutcome> SimulateFigure(const PreparedFigure& figure) {
  std::vector<RunOutcome> out;
  if (!figure.ok) return out;
  out.reserve(figure.runs.size());
  for (const PreparedRun& r : figure.runs) {
    RunOutcome o;
    o.result = sim::Simulate(r.problem, figure.spec.integrator);
    o.check = sim::CrossCheckRun(o.result, r.target, figure.spec.crosscheck,
                                 r.problem.law.delta_max_rad);
    o.check_detail = CrossCheckDetail(o.check, o.result, r.target);
    out.push_back(std::move(o));
  }
  return out;
}

render::FigureSpec PathFigure(const PreparedFigure& f, const std::vector<RunOutcome>& runs) {
  const scenario::SimulationSpec& spec = f.spec;
  render::FigureSpec fig;
  fig.title = spec.figure.title;
  render::Panel panel;
  const auto& d = spec.disturbance;
  const std::string dist = d.M_d_rad_s2 != 0.0 && d.F_d_ft_s2 == 0.0
                               ? "M_d = " + FormatNumber(d.M_d_rad_s2, 4) + " rad/s²"
                           : d.F_d_ft_s2 != 0.0 && d.M_d_rad_s2 == 0.0
                               ? "F_d = " + FormatNumber(d.F_d_ft_s2, 3) + " ft/s²"
                               : "F_d = " + FormatNumber(d.F_d_ft_s2, 3) + " ft/s², M_d = " +
                                     FormatNumber(d.M_d_rad_s2, 4) + " rad/s²";
  panel.title = (spec.controller.variant == Variant::kIntegral ? "Integral sliding mode law (Eq. 201-202)"
                 : scenario::IsFeedforward(spec.controller.variant)
                     ? "Sliding mode law with feedforward (Eq. 186-190)"
                     : "Sliding mode law (Eq. 186-188)") +
                std::string(", ") + dist + ", η_crit = " + FormatNumber(f.eta_crit, 4) +
                ", start at rest at depth 0";
  panel.x.title = "Horizontal distance x_e (ft)";
  panel.x.min = 0.0;
  panel.x.max = spec.figure.x_max_ft;
  panel.y.title = "Depth z (ft, positive down; 0 = start)";
  panel.y.reversed = true;
  panel.y.min = spec.figure.depth_min_ft;
  panel.y.max = spec.figure.depth_max_ft;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const sim::Samples& s = runs[i].result.samples;
    render::Series series;
    series.label = LegendLabel(f.runs[i], spec.controller.variant);
    if (!runs[i].result.ok()) series.label += " [" + std::string(sim::ToString(runs[i].result.status)) + "]";
    series.dashed = f.runs[i].spec.variant == Variant::kFeedforwardLinear;
    for (std::size_t k = 0; k < s.size(); ++k) {
      series.x.push_back(s.x_e_ft[k]);
      series.y.push_back(s.z_ft[k]);
      if (s.x_e_ft[k] > spec.figure.x_max_ft) break;
    }
    panel.series.push_back(std::move(series));
  }
  fig.panels.push_back(std::move(panel));
  return fig;
}

}  // namespace smc::response
