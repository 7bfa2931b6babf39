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
#include "pipeline/periscope/approach_report.h"
#include "pipeline/periscope/approach_study.h"
#include "pipeline/periscope/calibration.h"
#include "pipeline/periscope/realisation_spread.h"
#include "pipeline/render/figure.h"
#include "pipeline/report/markdown.h"
#include "pipeline/runner/cli_outcome.h"
#include "pipeline/runner/diagram_job.h"
#include "pipeline/runner/job.h"
#include "pipeline/studies/sea_score_report.h"
#include "pipeline/scenario/sea_study_spec.h"
#include "pipeline/report/samples_csv.h"
#include "pipeline/studies/spread_report.h"
#include "pipeline/scenario/periscope_spec.h"

namespace smc::runner {
using report::JsonNumber;
using report::PeriscopeSamplesCsv;
using report::Scaled;
using studies::HeldControlIntegratorWords;
using studies::SpreadText;
namespace {

using compare::FormatNumber;
constexpr double kDeg = units::kRadToDeg;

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

// The experiment of the scenario (approach_study.h).
periscope::ApproachStudySpec ApproachStudyOf(const scenario::ApproachScenario& spec) {
  periscope::ApproachStudySpec a;
  a.sea_case = spec.sea_case;
  a.sea_calibration = spec.sea_calibration;  // sea_from: that sea's calibration, in its mode (docs/sea_study.md)
  a.calibration.design = spec.calibration.design;
  a.calibration.target = spec.calibration.target;
  a.calibration.protocol = spec.calibration.protocol;
  a.calibration.options = spec.calibration.options;
  a.design = spec.design;
  a.approach = spec.approach;
  a.claims = spec.claims;
  a.spread = spec.spread;
  return a;
}

// "## Over N realisations of the sea" and result.json's realisation_spread.
std::string SpreadSection(const scenario::ApproachScenario& spec, const periscope::ApproachSpreadStudy& study,
                          JobOutput& out) {
  const periscope::ApproachSpread& sp = study.spread;
  const std::vector<std::uint64_t>& seeds = study.seeds;
  const compare::ApproachPrinted& claim = spec.claims;
  const double printed_offset = claim.mean_depth_ft - spec.approach.target_depth_ft;
  const int deeper = study.on_printed_side;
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
  o << "## Over " << seeds.size() << " realisations of the sea\n\n"
    << "The same approach in " << seeds.size() << " realisations of the case's sea (seeds "
    << seeds.front() << ", " << seeds[1] << ", ..., "
    << seeds.back() << "; the same calibrated scales; member 0 is the run above), "
    << sp.ran << " of which ran to the end: mean +- sd [min, max].\n\n"
    << st.Markdown() << "\n";
  out.result["approach"]["realisation_spread"] = {
      {"realisations", seeds.size()}, {"ran", sp.ran}, {"no_overshoot", sp.no_overshoot},
      {"on_printed_side", deeper}, {"members", periscope::ApproachMembersJson(sp)},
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

}  // namespace

JobOutput RunApproach(const scenario::Scenario& s, const scenario::ApproachScenario& spec,
                      periscope::Session& session) {
  JobOutput out;
  const std::string fig = "figure" + std::to_string(spec.figure);
  const periscope::ApproachStudy study = periscope::RunApproachStudy(s.model, ApproachStudyOf(spec), session);
  const periscope::CalibrationResult& cal = *study.calibration;
  const periscope::SeaCase& sea = study.sea;
  out.result["calibration"] = periscope::ApproachCalibrationJson(cal);
  NoteCalibration(out, cal);
  const periscope::ApproachSpec& a = spec.approach;
  const periscope::ApproachResult& r = study.run;
  out.title = s.name + ": " + periscope::ApproachTitle(spec.figure);
  if (!r.ok) {
    out.solver_failures = true;
    out.result["approach"] = {{"ok", false}, {"message", r.message}};
    out.summary = "approach run failed: " + r.message;
    out.markdown = "The approach run failed: " + r.message + "\n";
    return out;
  }
  const sim::Samples& smp = r.run.samples;
  const compare::ApproachPrinted& claim = spec.claims;
  const compare::ApproachVerdicts& checks = study.verdicts;
  out.cells_compared = compare::ApproachVerdicts::kObservations;
  out.cells_exceeding = compare::ApproachVerdicts::kObservations - checks.agree;
  out.result["approach"] = periscope::ApproachJson(s.model.trim_shift_lever_ft, sea, a, r, checks);
  const render::FigureSpec f = spec.figure == 35 ? PathFigure(smp, a) : StateFigure(smp);
  out.files.Add(fig + ".png", render::EncodePng(render::RenderFigure(f)));
  out.files.Add(fig + ".csv", PeriscopeSamplesCsv(smp, true));
  out.figures = {fig + ".png"};
  const std::string spread_md = study.spread ? SpreadSection(spec, *study.spread, out) : std::string();
  // The held-out score of the sea (docs/sea_study.md), when it comes from a table's.
  const std::string score_md = spec.sea ? SeaScoreSection(s, *spec.sea, 2, false, session, out) : std::string();
  out.markdown = "![](" + fig + ".png)\n\n" + score_md + "## Checks against the chapter\n\n" +
                 periscope::ApproachChecksTable(r, a, claim, checks).Markdown() + "\n" + spread_md +
                 periscope::ApproachSetupProse({&spec.design, &a, s.model.trim_shift_lever_ft, &sea,
                                                spec.sea_calibration ? &*spec.sea_calibration : nullptr, spec.sea_from,
                                                &cal, &r, ApproachIntegratorWords(a, sea.spec.structure.control_hold_s),
                                                fig});
  AddLoopDiagram(out, study.loop, s.name);
  out.summary = periscope::ApproachSummary(fig, r, claim, checks);
  return out;
}

}  // namespace smc::runner
