// The report forms of Figures 28-33 (figure_report.h).
#include "pipeline/response/figure_report.h"

#include <cmath>
#include <cstdio>

#include "pipeline/common/units.h"
#include "pipeline/compare/cells.h"
#include "pipeline/report/json_number.h"
#include "pipeline/report/markdown.h"

namespace smc::response {
namespace {

using compare::FormatNumber;
using scenario::Variant;
using sim::CrossCheck;
using sim::CrossCheckStatus;
using units::kRadToDeg;

std::string Sci(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.0e", v);
  return buf;
}

std::string VariantText(Variant v) {
  switch (v) {
    case Variant::kBasic: return "basic";
    case Variant::kLinear: return "linear law alone (eta = 0)";
    case Variant::kFeedforwardNonlinear: return "feedforward, nonlinear S_f";
    case Variant::kFeedforwardLinear: return "feedforward, linear S_f";
    case Variant::kIntegral: return "integral";
  }
  return "?";
}

// The critical gain table (Eq. 179): each mode beside the published value.
report::Table EtaCritTable(const PreparedFigure& f, FigureReport& out) {
  const scenario::SimulationSpec& spec = f.spec;
  report::Table crit({"eta_crit", "value", "published", "deviation %", "note"});
  auto crit_row = [&](const std::string& mode, const steady::EtaCrit& c) {
    std::string dev, note;
    if (c.ok() && f.published_eta_crit) {
      dev = compare::FormatPercent(response::EtaCritDeviationPercent(c, f.published_eta_crit));
      if (mode == steady::ToString(spec.checked_eta_crit_mode) && f.eta_crit_check.compared) {
        const bool within = f.eta_crit_check.within;
        ++out.cells_compared;
        out.cells_exceeding += !within;
        note = std::string(within ? "within " : "OUTSIDE ") +
               FormatNumber(spec.eta_crit_tolerance_percent, 1) + " % of the published value";
      }
    }
    if (!c.ok()) note = "not solved: " + c.message;
    if (mode == steady::ToString(spec.eta_crit_mode)) note += std::string(note.empty() ? "" : "; ") + "the runs use this one";
    crit.Row({mode, c.ok() ? FormatNumber(c.value, 5) : "-",
              f.published_eta_crit ? f.published_eta_crit_text : "", dev, note});
  };
  crit_row("consistent", f.eta_crit_consistent);
  crit_row("as_printed", f.eta_crit_as_printed);
  crit_row("linear", f.eta_crit_linear);
  return crit;
}

// The final state of a run: its result.json "final" and its seven table cells.
nlohmann::json FinalState(const sim::Samples& smp, std::vector<std::string>& cells) {
  if (smp.size() == 0) {
    for (int j = 0; j < 7; ++j) cells.push_back("-");
    return nullptr;
  }
  const std::size_t k = smp.size() - 1;
  nlohmann::json j = {{"t", smp.t_s[k]},           {"x_e", smp.x_e_ft[k]},
                      {"w", smp.w_ft_s[k]},        {"q", smp.q_rad_s[k]},
                      {"theta_deg", smp.theta_rad[k] * kRadToDeg},
                      {"z", smp.z_ft[k]},          {"delta", smp.delta_stern_rad[k]}};
  if (!smp.z_integral_ft_s.empty()) j["zI"] = smp.z_integral_ft_s[k];
  for (const std::string& c :
       {FormatNumber(smp.t_s[k], 1), FormatNumber(smp.x_e_ft[k], 1), FormatNumber(smp.w_ft_s[k], 4),
        FormatNumber(smp.q_rad_s[k], 5), FormatNumber(smp.theta_rad[k] * kRadToDeg, 4),
        FormatNumber(smp.z_ft[k], 4), FormatNumber(smp.delta_stern_rad[k], 4)})
    cells.push_back(c);
  return j;
}

// The steady state a run must end on: result.json "steady_state" and its table cell.
nlohmann::json TargetJson(const RunTarget& t, std::string& text) {
  text = "-";
  nlohmann::json tj = {{"ok", t.ok}, {"status", t.status}};
  if (!t.ok) return tj;
  tj["w"] = t.row.w_ft_s;
  tj["theta_deg"] = t.row.theta_rad * kRadToDeg;
  tj["delta"] = t.row.delta_rad;
  if (t.kind == RunTarget::Kind::kDrifting) {
    tj["kind"] = "drifting";
    tj["zdot"] = t.zdot_ft_s;
    text = "z' = " + FormatNumber(t.zdot_ft_s, 4) + " ft/s";
  } else if (t.kind == RunTarget::Kind::kWindup) {
    tj["kind"] = "windup";
    tj["z"] = *t.state.z_ft;
    tj["zIdot"] = t.zIdot_ft_s;
    text = "z = " + FormatNumber(*t.state.z_ft, 4) + " ft, zI winds up";
  } else {
    tj["kind"] = "settled";
    tj["z"] = *t.state.z_ft;
    text = "z = " + FormatNumber(*t.state.z_ft, 4) + " ft";
  }
  return tj;
}

// The feedforward offset of a run (Eq. 190 or 191-193): result.json and one note line.
std::string FeedforwardNote(const PreparedRun& pr, nlohmann::json& rj) {
  const RunTarget& t = pr.target;
  if (pr.feedforward_S_f) {
    rj["feedforward"] = {{"form", "nonlinear"}, {"S_f", *pr.feedforward_S_f}};
    return "- " + pr.spec.label + ": S_f = " + FormatNumber(*pr.feedforward_S_f, 5) +
           " (Eq. 190 from the consistent steady state).\n";
  }
  if (!pr.feedforward_G) return "";
  const double Sf = *pr.feedforward_linear_S_f;
  rj["feedforward"] = {{"form", "linear"}, {"G_F", (*pr.feedforward_G)(0)},
                       {"G_M", (*pr.feedforward_G)(1)}, {"S_f", Sf}};
  return "- " + pr.spec.label + ": G_F = " + FormatNumber((*pr.feedforward_G)(0), 4) +
         ", G_M = " + FormatNumber((*pr.feedforward_G)(1), 4) + " (Eq. 191-193), S_f = " +
         FormatNumber(Sf, 5) +
         (t.ok && t.state.z_ft ? "; residual depth error z_ss = " + FormatNumber(*t.state.z_ft, 4) + " ft"
                               : std::string()) +
         ".\n";
}

// The runs table, its result.json, the CSV and the feedforward notes, with the counts.
struct RunsReport {
  report::Table table{{"run", "variant", "eta/eta_crit", "eta", "status", "t (s)", "x_e (ft)",
                       "w (ft/s)", "q (rad/s)", "theta (deg)", "z (ft)", "delta (rad)",
                       "steady state", "cross-check", "max rel. dev.", "RHS evals", "steps"}};
  nlohmann::json json;
  std::string ff_notes;
  int passed = 0, checked = 0;
};

void AddRun(const PreparedRun& pr, const RunOutcome& ro, RunsReport& rr, FigureReport& out) {
  const sim::Samples& smp = ro.result.samples;
  nlohmann::json rj = {{"label", pr.spec.label},
                       {"variant", ToString(pr.spec.variant)},
                       {"eta", pr.eta},
                       {"eta_over_eta_crit", pr.spec.eta_over_eta_crit},
                       {"status", sim::ToString(ro.result.status)},
                       {"message", ro.result.message},
                       {"rhs_evaluations", ro.result.rhs_evaluations},
                       {"steps", ro.result.steps}};
  std::vector<std::string> cells = {pr.spec.label, VariantText(pr.spec.variant),
                                    FormatNumber(pr.spec.eta_over_eta_crit, 2),
                                    FormatNumber(pr.eta, 5), sim::ToString(ro.result.status)};
  rj["final"] = FinalState(smp, cells);
  std::string target_text;
  rj["steady_state"] = TargetJson(pr.target, target_text);
  const CrossCheck& cc = ro.check;
  rj["crosscheck"] = {{"status", ToString(cc.status)},
                      {"max_relative_deviation", report::JsonNumber(cc.max_relative_deviation)},
                      {"worst_quantity", cc.worst_quantity},
                      {"settled_from_s", report::JsonNumber(cc.settled_from_s)},
                      {"measured_rate", report::JsonNumber(cc.measured_rate)},
                      {"detail", ro.check_detail}};
  rr.ff_notes += FeedforwardNote(pr, rj);
  cells.push_back(target_text);
  cells.push_back(ToString(cc.status) + std::string(ro.check_detail.empty() ? "" : ": " + ro.check_detail));
  char dev[32];
  std::snprintf(dev, sizeof dev, "%.2e", cc.max_relative_deviation);
  cells.push_back(cc.status == CrossCheckStatus::kNotChecked ? "-" : dev);
  cells.push_back(std::to_string(ro.result.rhs_evaluations));
  cells.push_back(std::to_string(ro.result.steps));
  rr.table.Row(cells);
  rr.json.push_back(rj);
  if (!ro.result.ok() || !pr.target.ok) {
    ++out.runs_failed;
  }
  if (cc.status != CrossCheckStatus::kNotChecked) {
    ++rr.checked;
    ++out.cells_compared;
    if (cc.status == CrossCheckStatus::kPass) ++rr.passed;
    else ++out.cells_exceeding;
  }
}

nlohmann::json EtaCritJson(const steady::EtaCrit& c) {
  return c.ok() ? nlohmann::json(c.value) : nlohmann::json(c.message);
}

// result.json "simulation_setup": law, disturbance, critical gains, integrator, tolerances.
nlohmann::json SetupJson(const PreparedFigure& f) {
  const scenario::SimulationSpec& spec = f.spec;
  const ControlLaw& law = f.law.law;
  const sim::CrossCheckTolerance& tol = spec.crosscheck;
  return {
      {"law", {{"S", law.S.col(0).transpose().eval()}, {"K", law.K.row(0).eval()},
               {"Ks", law.Ks(0, 0)}, {"phi", law.phi(0)}, {"delta_max_rad", law.delta_max_rad}}},
      {"disturbance", {{"F_d", spec.disturbance.F_d_ft_s2}, {"M_d", spec.disturbance.M_d_rad_s2}}},
      {"eta_crit", {{"used", f.eta_crit}, {"mode", steady::ToString(spec.eta_crit_mode)},
                    {"consistent", EtaCritJson(f.eta_crit_consistent)},
                    {"as_printed", EtaCritJson(f.eta_crit_as_printed)},
                    {"linear", f.eta_crit_linear.value},
                    {"published", f.published_eta_crit ? nlohmann::json(*f.published_eta_crit) : nlohmann::json(nullptr)}}},
      {"integrator", {{"method", "Dormand-Prince 4(5), dense output (Boost.Odeint)"},
                      {"duration_s", spec.integrator.t_end_s}, {"sample_dt_s", spec.integrator.sample_dt_s},
                      {"rtol", spec.integrator.rtol}, {"atol", spec.integrator.atol},
                      {"max_step_s", spec.integrator.max_step_s}}},
      {"crosscheck", {{"relative", tol.relative}, {"absolute", tol.absolute},
                      {"drift_window_fraction", tol.drift_window_fraction}}},
      {"figure", {{"number", spec.figure.number}, {"x_max_ft", spec.figure.x_max_ft}}}};
}

// What is plotted, how the runs start and how they are integrated.
std::string SetupProse(const scenario::Scenario& s, const PreparedFigure& f, const std::string& stem) {
  const scenario::SimulationSpec& spec = f.spec;
  const double x_max = spec.figure.x_max_ft;
  const auto& d = spec.disturbance;
  std::string md =
      "*" + spec.figure.title + ".* Path in the x_e-depth plane (depth positive down, plotted "
      "downward; 0 is the start depth) for x_e up to " + FormatNumber(x_max, 0) +
      " ft, about the first " + FormatNumber(x_max / s.model.speed_ft_s, 0) +
      " s of each run, as the thesis plots it. The cross-check below uses the end of the "
      "full " + FormatNumber(spec.integrator.t_end_s, 0) + "-s run. Data: " + stem + ".csv.\n\n";
  md += "Each run starts at rest at depth 0 (w = q = theta = 0";
  if (f.law.law.states() == 5) md += ", zI = 0";
  md += ") with the constant disturbance F_d = " + FormatNumber(d.F_d_ft_s2, 3) +
        " ft/s^2, M_d = " + FormatNumber(d.M_d_rad_s2, 4) +
        " rad/s^2 on from t = 0, entering as F_d cos(theta), M_d cos(theta) (Eq. 169-170). "
        "The full nonlinear model (Eq. 169-173) is integrated with Dormand-Prince 4(5), rtol " +
        Sci(spec.integrator.rtol) + ", atol " + Sci(spec.integrator.atol) +
        ", sampled every " + FormatNumber(spec.integrator.sample_dt_s, 2) + " s for " +
        FormatNumber(spec.integrator.t_end_s, 0) + " s. Why this duration: " +
        spec.duration_reason + "\n\n";
  return md;
}

std::string LawProse(const ControlLaw& law, const scenario::SimulationSpec& spec) {
  std::string md = "Law: S = [";
  for (int i = 0; i < law.S.rows(); ++i) md += (i ? ", " : "") + FormatNumber(law.S(i, 0), 4);
  md += "], K = [";
  for (int i = 0; i < law.K.cols(); ++i) md += (i ? ", " : "") + FormatNumber(law.K(0, i), 4);
  md += "], Ks = -(S^T B)^-1 = " + FormatNumber(law.Ks(0, 0), 4) + ", phi = " +
        FormatNumber(law.phi(0), 2) + ", |delta| <= " + FormatNumber(law.delta_max_rad, 2) +
        " rad; eta = (eta/eta_crit) x eta_crit (" + steady::ToString(spec.eta_crit_mode) + ").\n\n";
  return md;
}

std::string RunsProse(const sim::CrossCheckTolerance& tol) {
  return "## Runs and their steady-state cross-check\n\n"
         "Final state at the end of each run. A run with eta >= eta_crit must settle on the "
         "consistent steady state (w, q = 0, theta, delta, z) within " + Sci(tol.relative) +
         " relative (" + Sci(tol.absolute) +
         " absolute near zero); below eta_crit w, q, theta, delta settle and depth must drift at "
         "z'_ss within " + Sci(tol.relative) + " (integral law: z settles at Eq. 199 and zI "
         "winds up at zI' = z_ss), fitted over the last " +
         FormatNumber(100 * tol.drift_window_fraction, 0) + " % of the run. `too_short`: the run "
         "ended while still converging.\n\n";
}

std::string FigureSummary(const PreparedFigure& f, const RunsReport& rr, int failed_runs,
                          std::size_t runs) {
  return std::to_string(runs) + " runs, " + std::to_string(rr.passed) + "/" +
         std::to_string(rr.checked) + " cross-checks pass" +
         (failed_runs ? ", " + std::to_string(failed_runs) + " runs failed" : "") +
         "; eta_crit consistent " + FormatNumber(f.eta_crit_consistent.value, 4) + ", as printed " +
         FormatNumber(f.eta_crit_as_printed.value, 4) +
         (f.published_eta_crit ? " (published " + f.published_eta_crit_text + ")" : "");
}

}  // namespace

std::string FigureStem(const scenario::SimulationSpec& spec) {
  char stem[32];
  std::snprintf(stem, sizeof stem, "figure%02d", spec.figure.number);
  return stem;
}

FigureReport FormatFigure(const scenario::Scenario& s, const PreparedFigure& f,
                          const std::vector<RunOutcome>& runs, const std::string& stem) {
  FigureReport out;
  const scenario::SimulationSpec& spec = f.spec;
  const report::Table crit = EtaCritTable(f, out);
  RunsReport rr;
  for (std::size_t i = 0; i < runs.size(); ++i) AddRun(f.runs[i], runs[i], rr, out);
  out.simulations = rr.json;
  out.setup = SetupJson(f);
  std::string md = SetupProse(s, f, stem) + LawProse(f.law.law, spec);
  md += "## Critical switching gain (Eq. 179)\n\n" + crit.Markdown() + "\n";
  md += RunsProse(spec.crosscheck);
  md += rr.table.Markdown() + "\n";
  if (!rr.ff_notes.empty()) md += "## Feedforward offsets\n\n" + rr.ff_notes + "\n";
  out.markdown = md;
  out.summary = FigureSummary(f, rr, out.runs_failed, runs.size());
  return out;
}

}  // namespace smc::response
