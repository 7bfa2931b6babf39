// The report forms of Figures 35-36 (approach_report.h).
#include "pipeline/periscope/approach_report.h"

#include <cmath>
#include <sstream>

#include "pipeline/compare/cells.h"
#include "pipeline/report/json_number.h"

namespace smc::periscope {

using compare::FormatNumber;
using report::JsonNumber;

nlohmann::json ApproachCalibrationJson(const CalibrationResult& c) {
  nlohmann::json path = nlohmann::json::array();
  for (const auto& it : c.path)
    path.push_back({{"first_order_scale", it.scales.first_order},
                    {"suction_scale", it.scales.suction},
                    {"mean_depth_ft", it.mean_depth_ft},
                    {"rms_about_mean_ft", it.rms_about_mean_ft},
                    {"status", it.status}});
  return {{"converged", c.ok()},
          {"status", ToString(c.status)},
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

report::Table ApproachChecksTable(const ApproachResult& r, const ApproachSpec& a,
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

nlohmann::json ApproachJson(double trim_shift_lever_ft, const SeaCase& sea, const ApproachSpec& a,
                            const ApproachResult& r, const compare::ApproachVerdicts& v) {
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
          {"trim_shift_lever_ft", trim_shift_lever_ft},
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

nlohmann::json ApproachMembersJson(const ApproachSpread& sp) {
  nlohmann::json members = nlohmann::json::array();
  for (const ApproachMember& x : sp.members)
    members.push_back({{"seed", x.seed}, {"ok", x.ok},
                       {"mean_depth_ft", x.ok ? JsonNumber(x.mean_depth_ft) : nullptr},
                       {"max_theta_deg", x.ok ? JsonNumber(x.max_theta_deg) : nullptr},
                       {"no_overshoot", x.no_overshoot}});
  return members;
}

std::string ApproachSetupProse(const ApproachSetup& s) {
  const ApproachSpec& a = *s.approach;
  const Design& design = *s.design;
  const SeaCase& sea = *s.sea;
  const ApproachResult& r = *s.run;
  const std::string& fig = s.fig;
  std::ostringstream md;
  md << "## Set-up\n\n"
     << "- Law: basic MIMO sliding mode (Eq. 209-219), S_lower = [[" << design.S_lower(0, 0)
     << ", " << design.S_lower(0, 1) << "], [" << design.S_lower(1, 0) << ", "
     << design.S_lower(1, 1) << "]] (rows theta, z), eta = " << design.eta(0) << "/"
     << design.eta(1) << ", phi = " << design.phi(0) << "/" << design.phi(1)
     << "; K and Ks follow from S (Eq. 129, 149).\n"
     << "- Command: " << a.start_depth_ft << " ft until t = " << a.step_time_s << " s, then "
     << a.target_depth_ft << " ft; start trimmed at " << a.start_depth_ft
     << " ft (linear closed-loop steady state under trim and suction there); run to t = "
     << a.t_end_s << " s; mean window t = " << a.mean_from_s << "-" << a.t_end_s << " s.\n"
     << "- Trim: " << a.trim.heavy_klb << " klb heavy at the centre of buoyancy, F = "
     << a.trim.shift_aft_klb << " klb (no moment correction); trim model rebuilt (Chapter IV "
     << "not in the seed); lever of F = " << s.trim_shift_lever_ft
     << " ft is an assumption of models/suboff_6kt.yaml (unused here since F = 0).\n"
     << "- Waves: rebuilt model (Chapter III not in the seed; docs/rebuilt.md), case "
     << sea.spec.name << ", N = " << sea.spec.realisation.components << " components, seed "
     << sea.spec.realisation.seed << (s.sea_calibration
                                           ? "; the sea of `" + s.sea_from + "` (calibration `" +
                                                 ToString(s.sea_calibration->mode) +
                                                 "`, structure `" + sea.spec.structure.Describe() + "`): "
                                           : std::string("; scales calibrated on the Table 15 initial design: "))
     << s.calibration->message << "\n"
     << "- Integration: " << s.integrator << "; "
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

std::string ApproachSummary(const std::string& fig, const ApproachResult& r, const compare::ApproachPrinted& claim,
                            const compare::ApproachVerdicts& checks) {
  return fig + ": mean depth at PD " + FormatNumber(r.mean_depth_ft, 2) + " ft (printed " +
         FormatNumber(claim.mean_depth_ft, 2) + "), max trim " + FormatNumber(r.max_theta_deg, 1) +
         " deg (about " + FormatNumber(claim.max_trim_deg, 0) + "), overshoot " +
         (r.no_overshoot ? "none" : "yes") + "; " + std::to_string(checks.agree) + "/4 observations agree";
}

}  // namespace smc::periscope
