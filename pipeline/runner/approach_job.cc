// Figures 35-36: the basic MIMO sliding mode law (Eq. 216-219) steps the boat from 140 ft to
// periscope depth in sea state 3 head seas, 25 klb heavy, no moment correction; the wave
// forces are those of the calibrated ss3_head case (docs/rebuilt.md).
#include <cmath>
#include <numbers>
#include <sstream>

#include "pipeline/common/units.h"
#include "pipeline/compare/approach_claims.h"
#include "pipeline/compare/cells.h"
#include "pipeline/periscope/approach.h"
#include "pipeline/periscope/calibration.h"
#include "pipeline/periscope/realisation_spread.h"
#include "pipeline/render/figure.h"
#include "pipeline/report/markdown.h"
#include "pipeline/runner/cli_outcome.h"
#include "pipeline/runner/diagram_job.h"
#include "pipeline/runner/job.h"
#include "pipeline/runner/sea_score_report.h"
#include "pipeline/scenario/sea_study_spec.h"
#include "pipeline/runner/samples_csv.h"
#include "pipeline/runner/spread_report.h"
#include "pipeline/scenario/periscope_spec.h"

namespace smc::runner {
namespace {

using compare::FormatNumber;
constexpr double kDeg = units::kRadToDeg;

nlohmann::json CalibrationJson(const periscope::CalibrationResult& c) {
  nlohmann::json path = nlohmann::json::array();
  for (const auto& it : c.path)
    path.push_back({{"first_order_scale", it.scales.first_order},
                    {"suction_scale", it.scales.suction},
                    {"mean_depth_ft", it.mean_depth_ft},
                    {"rms_about_mean_ft", it.rms_about_mean_ft},
                    {"status", it.status}});
  return {{"converged", c.ok()},
          {"status", periscope::ToString(c.status)},
          {"message", c.message},
          {"case", c.case_name},
          {"design",
           {{"S_lower", {{c.design.S_lower(0, 0), c.design.S_lower(0, 1)},
                         {c.design.S_lower(1, 0), c.design.S_lower(1, 1)}}},
            {"eta", {c.design.eta(0), c.design.eta(1)}},
            {"H_F_klb", {c.design.trim.heavy_klb, c.design.trim.shift_aft_klb}}}},
          {"target", {{"mean_depth_ft", c.target.mean_depth_ft},
                      {"rms_about_mean_ft", c.target.rms_about_mean_ft}}},
          {"tolerance_ft", {{"mean", c.options.mean_tolerance_ft}, {"rms", c.options.rms_tolerance_ft}}},
          {"first_order_scale", c.scales.first_order},
          {"suction_scale", c.scales.suction},
          {"achieved", {{"mean_depth_ft", c.achieved_mean_depth_ft},
                        {"rms_about_mean_ft", c.achieved_rms_about_mean_ft}}},
          {"iterations", c.iterations},
          {"evaluations", c.evaluations},
          {"path", path}};
}

render::FigureSpec PathFigure(const sim::Samples& s, const periscope::ApproachSpec& a) {
  render::FigureSpec f;
  f.title = "Figure 35. Basic sliding mode performance, step change approach to periscope depth";
  render::Panel p;
  p.title = "Path in the vertical plane: sea state 3 head seas, 25 klb heavy, no moment correction";
  p.x.title = "Horizontal distance x_e (ft)";
  p.y.title = "Depth (ft)";
  p.y.reversed = true;
  p.series.push_back({"depth z", s.x_e_ft, s.z_ft, false});
  p.series.push_back({"commanded depth", s.x_e_ft, s.z_cmd_ft, true});
  (void)a;
  f.panels = {p};
  return f;
}

render::FigureSpec StateFigure(const sim::Samples& s) {
  render::FigureSpec f;
  f.title = "Figure 36. State parameters for basic sliding mode approach to periscope depth";
  f.rows = 3;
  f.cols = 2;
  f.height = 1400;
  auto panel = [&](const std::string& title, const std::string& y, std::vector<double> v,
                   bool reversed = false) {
    render::Panel p;
    p.title = title;
    p.x.title = "Time (s)";
    p.y.title = y;
    p.y.reversed = reversed;
    p.legend = false;
    p.series.push_back({"", s.t_s, std::move(v), false});
    return p;
  };
  render::Panel depth = panel("Depth z (commanded dashed)", "z (ft)", s.z_ft, true);
  depth.series.push_back({"", s.t_s, s.z_cmd_ft, true});
  f.panels = {panel("Heave velocity w", "w (ft/s)", s.w_ft_s),
              panel("Pitch rate q", "q (deg/s)", Scaled(s.q_rad_s, kDeg)),
              panel("Pitch angle theta (bow up +)", "theta (deg)", Scaled(s.theta_rad, kDeg)),
              depth,
              panel("Bow planes", "delta_bow (deg)", Scaled(s.delta_bow_rad, kDeg)),
              panel("Stern planes", "delta_stern (deg)", Scaled(s.delta_stern_rad, kDeg))};
  return f;
}

// The chapter's four observations of the approach, judged by compare/approach_claims.h.
compare::ApproachVerdicts JudgeApproachRun(const periscope::ApproachResult& r,
                                           const periscope::ApproachSpec& a,
                                           const compare::ApproachPrinted& claim) {
  return compare::JudgeApproach(claim, a.target_depth_ft,
                                {r.no_overshoot, r.max_theta_deg, r.mean_depth_ft});
}

// The four observations, thesis beside reproduced, with their verdicts.
report::Table ChecksTable(const periscope::ApproachResult& r, const periscope::ApproachSpec& a,
                          const compare::ApproachPrinted& claim, const compare::ApproachVerdicts& v) {
  report::Table t({"claim", "thesis", "reproduced", "verdict"});
  auto verdict = [](bool ok) { return std::string(ok ? "agrees" : "DIFFERS"); };
  t.Row({"no overshoot on reaching periscope depth", "no overshoot",
         "shallowest " + FormatNumber(r.min_depth_before_window_ft, 2) + " ft before the window, " +
             FormatNumber(r.overshoot_ft, 2) + " ft above the mean (wave band +-" +
             FormatNumber(r.wave_band_ft, 2) + " ft)",
         verdict(v.no_overshoot)});
  t.Row({"maximum trim angle during the depth change",
         "about " + FormatNumber(claim.max_trim_deg, 0) + " deg",
         FormatNumber(r.max_theta_deg, 1) + " deg at t = " + FormatNumber(r.t_max_theta_s, 0) +
             " s, between the step and the arrival in the periscope-depth band (" +
             FormatNumber(r.max_theta_whole_run_deg, 1) + " deg over the whole run)",
         verdict(v.max_trim_as_printed) + " (tolerance +-" +
             FormatNumber(claim.max_trim_tolerance_deg, 1) + " deg)"});
  t.Row({"mean depth at periscope depth (command " + FormatNumber(a.target_depth_ft, 0) + " ft)",
         FormatNumber(claim.mean_depth_ft, 2) + " ft",
         FormatNumber(r.mean_depth_ft, 2) + " ft over t = " + FormatNumber(a.mean_from_s, 0) + "-" +
             FormatNumber(a.t_end_s, 0) + " s (RMS " + FormatNumber(r.rms_about_mean_ft, 2) + " ft)",
         verdict(v.mean_depth_as_printed) + " (tolerance +-" +
             FormatNumber(claim.mean_depth_tolerance_ft, 2) + " ft); a prediction"});
  const double printed_offset = claim.mean_depth_ft - a.target_depth_ft;
  t.Row({"commanded depth not achieved (waves + trim)",
         "mean " + FormatNumber(std::abs(printed_offset), 2) + " ft " +
             (printed_offset > 0 ? "deeper" : "shallower") + " than the command",
         FormatNumber(r.mean_depth_ft - a.target_depth_ft, 2) + " ft",
         verdict(v.on_printed_side) + " (sign)"});
  return t;
}

nlohmann::json ApproachJson(const scenario::Scenario& s, const periscope::SeaCase& sea,
                            const periscope::ApproachSpec& a, const periscope::ApproachResult& r,
                            const compare::ApproachVerdicts& v) {
  nlohmann::json ev = nlohmann::json::array();
  for (const auto& e : r.eigenvalues) ev.push_back({e.real(), e.imag()});
  return {{"ok", true},
          {"case", sea.spec.name},
          {"start_depth_ft", a.start_depth_ft},
          {"target_depth_ft", a.target_depth_ft},
          {"step_time_s", a.step_time_s},
          {"t_end_s", a.t_end_s},
          {"mean_window_s", {a.mean_from_s, a.t_end_s}},
          {"H_F_klb", {a.trim.heavy_klb, a.trim.shift_aft_klb}},
          {"trim_shift_lever_ft", s.model.trim_shift_lever_ft},
          {"sliding_eigenvalues", ev},
          {"mean_depth_ft", r.mean_depth_ft},
          {"rms_about_mean_ft", r.rms_about_mean_ft},
          {"wave_band_ft", r.wave_band_ft},
          {"min_depth_before_window_ft", r.min_depth_before_window_ft},
          {"overshoot_ft", r.overshoot_ft},
          {"no_overshoot", r.no_overshoot},
          {"max_theta_deg", r.max_theta_deg},
          {"max_theta_whole_run_deg", r.max_theta_whole_run_deg},
          {"t_max_theta_s", r.t_max_theta_s},
          {"max_abs_plane_deg", r.max_abs_plane_deg},
          {"time_to_band_s", r.time_to_band_s},
          {"steps", r.run.steps},
          {"rhs_evaluations", r.run.rhs_evaluations},
          {"checks", {{"no_overshoot", v.no_overshoot}, {"max_trim_as_printed", v.max_trim_as_printed},
                      {"mean_depth_as_printed", v.mean_depth_as_printed}}}};
}

nlohmann::json ApproachMembersJson(const periscope::ApproachSpread& sp) {
  nlohmann::json members = nlohmann::json::array();
  for (const periscope::ApproachMember& x : sp.members)
    members.push_back({{"seed", x.seed}, {"ok", x.ok},
                       {"mean_depth_ft", x.ok ? JsonNumber(x.mean_depth_ft) : nullptr},
                       {"max_theta_deg", x.ok ? JsonNumber(x.max_theta_deg) : nullptr},
                       {"no_overshoot", x.no_overshoot}});
  return members;
}

// "## Over N realisations of the sea" and result.json's realisation_spread.
std::string SpreadSection(const scenario::Scenario& s, const scenario::ApproachScenario& spec,
                          const periscope::SeaCase& sea, const periscope::ApproachResult& r,
                          periscope::Session& session, JobOutput& out) {
  const std::vector<periscope::SeaCase> members = session.SpreadMembers(s.model, sea, spec.spread);
  const periscope::ApproachSpread sp = periscope::RunApproachSpread(s.model, members, spec.design, spec.approach, r);
  const compare::ApproachPrinted& claim = spec.claims;
  const double printed_offset = claim.mean_depth_ft - spec.approach.target_depth_ft;
  const int deeper = compare::CountOnPrintedSide(sp.mean_depth_ft, claim.mean_depth_ft, spec.approach.target_depth_ft);
  const periscope::Spread &ms = sp.mean_depth, &ts = sp.max_theta;
  auto text = [](const periscope::Spread& x, int d) { return SpreadText(x, d, "n/a (no run succeeded)"); };
  const std::string ran = std::to_string(sp.ran);
  report::Table st({"observation", "thesis", "over the realisations", "the thesis value lies"});
  st.Row({"no overshoot", "no overshoot", std::to_string(sp.no_overshoot) + " of " + ran + " runs", "-"});
  st.Row({"maximum trim angle during the depth change (deg)", "about " + FormatNumber(claim.max_trim_deg, 0),
          text(ts, 1), periscope::Locate(claim.max_trim_deg, ts)});
  st.Row({"mean depth at periscope depth (ft)", FormatNumber(claim.mean_depth_ft, 2), text(ms, 2),
          periscope::Locate(claim.mean_depth_ft, ms)});
  st.Row({"on the printed side of the command", printed_offset > 0 ? "deeper" : "shallower",
          std::to_string(deeper) + " of " + ran + " runs", "-"});
  std::ostringstream o;
  o << "## Over " << members.size() << " realisations of the sea\n\n"
    << "The same approach in " << members.size() << " realisations of the case's sea (seeds "
    << members.front().spec.realisation.seed << ", " << members[1].spec.realisation.seed << ", ..., "
    << members.back().spec.realisation.seed << "; the same calibrated scales; member 0 is the run above), "
    << sp.ran << " of which ran to the end: mean +- sd [min, max].\n\n"
    << st.Markdown() << "\n";
  out.result["approach"]["realisation_spread"] = {
      {"realisations", members.size()}, {"ran", sp.ran}, {"no_overshoot", sp.no_overshoot},
      {"on_printed_side", deeper}, {"members", ApproachMembersJson(sp)},
      {"mean_depth_ft", {{"mean", JsonNumber(ms.mean)}, {"min", JsonNumber(ms.min)}, {"max", JsonNumber(ms.max)}}},
      {"max_theta_deg", {{"mean", JsonNumber(ts.mean)}, {"min", JsonNumber(ts.min)}, {"max", JsonNumber(ts.max)}}}};
  return o.str();
}

// The integrator of the approach: the sea structure's control hold (H4, sea_structure.h)
// replaces the adaptive Dormand-Prince by fixed Runge-Kutta 4 steps with the command held.
std::string ApproachIntegratorWords(const periscope::ApproachSpec& a, double control_hold_s) {
  std::ostringstream o;
  if (control_hold_s > 0.0) {
    o << HeldControlIntegratorWords(control_hold_s);
  } else {
    o << "Dormand-Prince 4(5), rtol " << a.rtol << ", atol " << a.atol << ", max step " << a.max_step_s << " s";
  }
  return o.str();
}


std::string SetupProse(const scenario::Scenario& s, const scenario::ApproachScenario& spec,
                       const periscope::SeaCase& sea, const periscope::CalibrationResult& cal,
                       const periscope::ApproachResult& r, const std::string& fig) {
  const periscope::ApproachSpec& a = spec.approach;
  std::ostringstream md;
  md << "## Set-up\n\n"
     << "- Law: basic MIMO sliding mode (Eq. 209-219), S_lower = [[" << spec.design.S_lower(0, 0)
     << ", " << spec.design.S_lower(0, 1) << "], [" << spec.design.S_lower(1, 0) << ", "
     << spec.design.S_lower(1, 1) << "]] (rows theta, z), eta = " << spec.design.eta(0) << "/"
     << spec.design.eta(1) << ", phi = " << spec.design.phi(0) << "/" << spec.design.phi(1)
     << "; K and Ks follow from S (Eq. 129, 149).\n"
     << "- Command: " << a.start_depth_ft << " ft until t = " << a.step_time_s << " s, then "
     << a.target_depth_ft << " ft; start trimmed at " << a.start_depth_ft
     << " ft (linear closed-loop steady state under trim and suction there); run to t = "
     << a.t_end_s << " s; mean window t = " << a.mean_from_s << "-" << a.t_end_s << " s.\n"
     << "- Trim: " << a.trim.heavy_klb << " klb heavy at the centre of buoyancy, F = "
     << a.trim.shift_aft_klb << " klb (no moment correction); trim model rebuilt (Chapter IV "
     << "not in the seed); lever of F = " << s.model.trim_shift_lever_ft
     << " ft is an assumption of models/suboff_6kt.yaml (unused here since F = 0).\n"
     << "- Waves: rebuilt model (Chapter III not in the seed; docs/rebuilt.md), case "
     << sea.spec.name << ", N = " << sea.spec.realisation.components << " components, seed "
     << sea.spec.realisation.seed << (spec.sea_calibration
                                           ? "; the sea of `" + spec.sea_from + "` (calibration `" +
                                                 periscope::ToString(spec.sea_calibration->mode) +
                                                 "`, structure `" + sea.spec.structure.Describe() + "`): "
                                           : std::string("; scales calibrated on the Table 15 initial design: "))
     << cal.message << "\n"
     << "- Integration: " << ApproachIntegratorWords(a, sea.spec.structure.control_hold_s) << "; "
     << r.run.steps << " steps, "
     << r.run.rhs_evaluations << " right-hand-side evaluations; samples every " << a.sample_dt_s
     << " s in " << fig << ".csv (theta in deg, q in rad/s, planes in rad, F_d ft/s^2, "
     << "M_d rad/s^2).\n"
     << "- Overshoot is measured as the largest rise above the periscope-depth mean before the "
     << "mean window; it counts as none when it stays inside the wave band (the largest "
     << "excursion about the mean inside the window).\n"
     << "- Second-order hydrodynamic terms g1, c1, g2, c2 are 0 (Chapter I not in the seed).\n";
  return md.str();
}

std::string ApproachTitle(int figure) {
  return figure == 35 ? "Figure 35, path of the approach to periscope depth"
                      : "Figure 36, state parameters of the approach to periscope depth";
}

// The report's one-line summary: the run's numbers beside the printed ones, the verdicts.
std::string ApproachSummary(const std::string& fig, const periscope::ApproachResult& r,
                            const compare::ApproachPrinted& claim, const compare::ApproachVerdicts& checks) {
  return fig + ": mean depth at PD " + FormatNumber(r.mean_depth_ft, 2) + " ft (printed " +
         FormatNumber(claim.mean_depth_ft, 2) + "), max trim " + FormatNumber(r.max_theta_deg, 1) +
         " deg (about " + FormatNumber(claim.max_trim_deg, 0) + "), overshoot " +
         (r.no_overshoot ? "none" : "yes") + "; " + std::to_string(checks.agree) + "/4 observations agree";
}

}  // namespace

JobOutput RunApproach(const scenario::Scenario& s, const scenario::ApproachScenario& spec,
                      periscope::Session& session) {
  JobOutput out;
  const std::string fig = "figure" + std::to_string(spec.figure);
  periscope::SeaCase sea = periscope::MakeSeaCase(s.model, spec.sea_case);
  const periscope::CalibrationResult cal =
      spec.sea_calibration  // sea_from: that sea's calibration, in its mode (issue 20)
          ? session.CalibrationOf(s.model, sea, *spec.sea_calibration)
          : session.Calibration(s.model, sea, spec.calibration.design, spec.calibration.protocol,
                                spec.calibration.target, spec.calibration.options);
  out.result["calibration"] = CalibrationJson(cal);
  NoteCalibration(out, cal);
  sea.spec.scales = cal.scales;
  const periscope::ApproachSpec& a = spec.approach;
  const periscope::ApproachResult r = periscope::RunApproach(s.model, sea, spec.design, a);
  out.title = s.name + ": " + ApproachTitle(spec.figure);
  if (!r.ok) {
    out.solver_failures = true;
    out.result["approach"] = {{"ok", false}, {"message", r.message}};
    out.summary = "approach run failed: " + r.message;
    out.markdown = "The approach run failed: " + r.message + "\n";
    return out;
  }
  const sim::Samples& smp = r.run.samples;
  const compare::ApproachPrinted& claim = spec.claims;
  const compare::ApproachVerdicts checks = JudgeApproachRun(r, a, claim);
  out.cells_compared = compare::ApproachVerdicts::kObservations;
  out.cells_exceeding = compare::ApproachVerdicts::kObservations - checks.agree;
  out.result["approach"] = ApproachJson(s, sea, a, r, checks);
  const render::FigureSpec f = spec.figure == 35 ? PathFigure(smp, a) : StateFigure(smp);
  out.files.Add(fig + ".png", render::EncodePng(render::RenderFigure(f)));
  out.files.Add(fig + ".csv", PeriscopeSamplesCsv(smp, true));
  out.figures = {fig + ".png"};
  const std::string spread_md =
      spec.spread.realisations > 0 ? SpreadSection(s, spec, sea, r, session, out) : std::string();
  std::string score_md;  // issue 20: the held-out score of the sea, when it comes from a table's
  if (spec.sea && spec.sea->score.present && !spec.sea->joint_targets.empty()) {
    std::vector<std::string> names;
    for (const periscope::Case& c : spec.sea->cases) names.push_back(c.name);
    const periscope::SeaScore& score =
        session.Score(s.model, scenario::SeaScoreSetupOf(*spec.sea, 2),
                      periscope::PrintedScoreValuesFrom(s.reference(), names));
    out.result["sea_score"] = SeaScoreJson(score);
    score_md = SeaScoreMarkdown(score, false);
  }
  out.markdown = "![](" + fig + ".png)\n\n" + score_md + "## Checks against the chapter\n\n" +
                 ChecksTable(r, a, claim, checks).Markdown() + "\n" + spread_md + SetupProse(s, spec, sea, cal, r, fig);
  AddLoopDiagram(out, periscope::BuildApproach(s.model, sea, spec.design, a).problem, s.name);
  out.summary = ApproachSummary(fig, r, claim, checks);
  return out;
}

}  // namespace smc::runner
