#include "pipeline/scenario/periscope_spec.h"

#include <cmath>

#include "pipeline/common/resource_bounds.h"
#include "pipeline/common/strict_yaml.h"
#include "pipeline/scenario/yaml_defaults.h"

namespace smc::scenario {
namespace {

void Positive(YamlMap& m, const std::string& key, double v) {
  if (!(v > 0.0)) m.Fail(key, "a positive number");
}

}  // namespace

bool ParseSecondOrder(YamlMap& m) {
  return ChoiceOr(m, "second_order", {"mean", "slowly_varying"}, "mean") == "slowly_varying";
}

periscope::SpreadOptions ParseSpread(YamlMap& root) {
  if (!root.Has("realisation_spread")) return periscope::SpreadOptions{0, 1000};
  YamlMap rs = root.Map("realisation_spread");
  const int m = rs.Integer("realisations");
  if (m < 2 || m > 256)
    rs.Fail("realisations", "an integer in [2, 256] (member 0 is the case's own realisation)");
  const int stride = rs.Integer("seed_stride");
  if (stride < 1) rs.Fail("seed_stride", "a positive integer");
  rs.Finish();
  return periscope::SpreadOptions{m, static_cast<std::uint64_t>(stride)};
}

std::string RealisationKey(const waves::RealisationOptions& o) {
  if (o.components < 1) return "components";
  if (!(o.band_low_over_peak > 0.0)) return "band_low_over_peak";
  if (!(o.band_high_over_peak > o.band_low_over_peak && std::isfinite(o.band_high_over_peak)))
    return "band_high_over_peak";
  return "jitter_fraction";
}

periscope::Case ParsePeriscopeCase(YamlMap& m) {
  const std::string name =
      m.Choice("case", {"ss3_head", "ss3_beam", "ss4_head", "ss4_beam"});
  periscope::Case c = periscope::CaseByName(name);
  const int n = m.Integer("components");
  if (n < 1 || n > 4096) m.Fail("components", "an integer number of wave components in [1, 4096]");
  c.realisation.components = n;
  c.realisation.seed = m.Unsigned("seed");
  c.realisation.band_low_over_peak = m.NumberOr("band_low_over_peak", 0.5);
  c.realisation.band_high_over_peak = m.NumberOr("band_high_over_peak", 4.0);
  c.realisation.jitter_fraction = m.NumberOr("jitter_fraction", 0.8);
  if (const std::string why = c.realisation.Validate(); !why.empty())
    m.Fail(RealisationKey(c.realisation), why);
  c.slowly_varying_suction = ParseSecondOrder(m);
  m.Finish();
  return c;
}

periscope::Protocol ParsePeriscopeProtocol(YamlMap& m) {
  periscope::Protocol p;
  p.z_cmd_ft = m.Number("z_cmd_ft");
  p.start = m.Choice("start", {"trimmed", "rest"}) == "trimmed" ? periscope::StartCondition::kTrimmed
                                                               : periscope::StartCondition::kRest;
  p.settle_s = m.Number("settle_s");
  p.t_end_s = m.Number("t_end_s");
  p.sample_dt_s = m.Number("sample_dt_s");
  p.rtol = m.Number("rtol");
  p.atol = m.NumberOr("atol", p.atol);
  p.max_step_s = m.Number("max_step_s");
  p.max_steps = IntegerOr(m, "max_steps", static_cast<int>(p.max_steps));
  p.envelope_pitch_deg = m.NumberOr("envelope_pitch_deg", p.envelope_pitch_deg);
  if (const std::string why = p.Validate(); !why.empty()) m.Fail("t_end_s", why);
  CheckRunSize(m, "sample_dt_s", "max_step_s", p.t_end_s, p.sample_dt_s, p.max_step_s);
  m.Finish();
  return p;
}

CaseCalibrationSpec ParseCaseCalibration(YamlMap& m) {
  CaseCalibrationSpec c;
  YamlMap d = m.Map("design");
  c.design = periscope::EmptyDesign(periscope::Scheme::kSmcBasic);
  c.design.S_lower = d.Matrix("S_lower", 2, 2);
  const auto eta = d.Vector("eta", 2);
  for (double e : eta)
    if (!(e >= 0)) d.Fail("eta", "non-negative switching gains [eta_1, eta_2]");
  c.design.eta = {eta[0], eta[1]};
  const auto phi = VectorOr(d, "phi", {c.design.phi(0), c.design.phi(1)});
  for (double p : phi)
    if (!(p > 0)) d.Fail("phi", "positive boundary-layer thicknesses [phi_1, phi_2]");
  c.design.phi = {phi[0], phi[1]};
  c.design.trim.heavy_klb = d.Number("H_klb");
  c.design.trim.shift_aft_klb = d.Number("F_klb");
  d.Finish();
  YamlMap t = m.Map("target");
  c.target.mean_depth_ft = t.Number("mean_depth_ft");
  Positive(t, "mean_depth_ft", c.target.mean_depth_ft);
  c.target.rms_about_mean_ft = t.Number("rms_error_ft");
  Positive(t, "rms_error_ft", c.target.rms_about_mean_ft);
  t.Finish();
  return c;
}

periscope::CalibrationOptions ParseCalibrationOptions(YamlMap& m) {
  periscope::CalibrationOptions o;
  o.mean_tolerance_ft = m.Number("mean_tolerance_ft");
  Positive(m, "mean_tolerance_ft", o.mean_tolerance_ft);
  o.rms_tolerance_ft = m.Number("rms_tolerance_ft");
  Positive(m, "rms_tolerance_ft", o.rms_tolerance_ft);
  {
    YamlMap s = MapOr(m, "search");
    o.a_min = s.NumberOr("a_min", o.a_min);
    Positive(s, "a_min", o.a_min);
    o.a_max = s.NumberOr("a_max", o.a_max);
    if (!(o.a_max > o.a_min)) s.Fail("a_max", "a number > a_min (" + std::to_string(o.a_min) + ")");
    o.a_points = IntegerOr(s, "a_points", o.a_points);
    if (o.a_points < 2) s.Fail("a_points", "an integer >= 2");
    o.b_max = s.NumberOr("b_max", o.b_max);
    Positive(s, "b_max", o.b_max);
    o.b_points = IntegerOr(s, "b_points", o.b_points);
    if (o.b_points < 2) s.Fail("b_points", "an integer >= 2");
    o.refine_starts = IntegerOr(s, "refine_starts", o.refine_starts);
    if (o.refine_starts < 0) s.Fail("refine_starts", "an integer >= 0");
    o.max_iterations = IntegerOr(s, "max_iterations", o.max_iterations);
    if (o.max_iterations < 1) s.Fail("max_iterations", "an integer >= 1");
    s.Finish();
  }
  // The start point must lie in the search box; put it at the box's geometric centre, b = 0.
  o.start = {std::sqrt(o.a_min * o.a_max), 0.0};
  return o;
}

CalibrationSpec ParseCalibration(YamlMap& m) {
  CalibrationSpec c;
  const CaseCalibrationSpec cc = ParseCaseCalibration(m);
  c.design = cc.design;
  c.target = cc.target;
  YamlMap p = m.Map("protocol");
  c.protocol = ParsePeriscopeProtocol(p);
  c.options = ParseCalibrationOptions(m);
  m.Finish();
  return c;
}

periscope::ApproachSpec ParseApproach(YamlMap& m) {
  periscope::ApproachSpec a;
  a.start_depth_ft = m.Number("start_depth_ft");
  a.target_depth_ft = m.Number("target_depth_ft");
  a.step_time_s = m.Number("step_time_s");
  a.t_end_s = m.Number("t_end_s");
  a.mean_from_s = m.Number("mean_from_s");
  a.trim.heavy_klb = m.Number("heavy_klb");
  a.trim.shift_aft_klb = m.Number("shift_aft_klb");
  a.sample_dt_s = m.Number("sample_dt_s");
  a.rtol = m.Number("rtol");
  a.atol = m.NumberOr("atol", a.atol);
  a.max_step_s = m.Number("max_step_s");
  if (const std::string why = a.Validate(); !why.empty()) m.Fail("mean_from_s", why);
  CheckRunSize(m, "sample_dt_s", "max_step_s", a.t_end_s, a.sample_dt_s, a.max_step_s);
  m.Finish();
  return a;
}

periscope::Design ParseSmcController(YamlMap& m) {
  m.Choice("scheme", {"smc_basic"});
  periscope::Design d = periscope::EmptyDesign(periscope::Scheme::kSmcBasic);
  d.S_lower = m.Matrix("S_lower", 2, 2);
  const auto eta = m.Vector("eta", 2);
  for (double e : eta)
    if (e < 0) m.Fail("eta", "non-negative switching gains");
  d.eta = {eta[0], eta[1]};
  const auto phi = m.Vector("phi", 2);
  for (double p : phi)
    if (p <= 0) m.Fail("phi", "positive boundary-layer thicknesses");
  d.phi = {phi[0], phi[1]};
  m.Finish();
  return d;
}

template <>
ApproachScenario ParseSpec<ApproachScenario>(const Scenario&, YamlMap& root) {
  ApproachScenario a;
  a.figure = root.Integer("figure");
  if (a.figure != 35 && a.figure != 36) root.Fail("figure", "35 (path) or 36 (state parameters)");
  YamlMap w = root.Map("waves");
  a.sea_case = ParsePeriscopeCase(w);
  YamlMap c = root.Map("calibration");
  a.calibration = ParseCalibration(c);
  YamlMap ap = root.Map("approach");
  a.approach = ParseApproach(ap);
  YamlMap ct = root.Map("controller");
  a.design = ParseSmcController(ct);
  a.spread = ParseSpread(root);
  YamlMap cl = root.Map("chapter_claims");
  a.claims.max_trim_deg = cl.Number("max_trim_deg");
  a.claims.max_trim_tolerance_deg = cl.Number("max_trim_tolerance_deg");
  a.claims.mean_depth_ft = cl.Number("mean_depth_ft");
  a.claims.mean_depth_tolerance_ft = cl.Number("mean_depth_tolerance_ft");
  if (!(a.claims.max_trim_tolerance_deg >= 0))
    cl.Fail("max_trim_tolerance_deg", "a non-negative tolerance in deg");
  if (!(a.claims.mean_depth_tolerance_ft >= 0))
    cl.Fail("mean_depth_tolerance_ft", "a non-negative tolerance in ft");
  cl.Finish();
  return a;
}

}  // namespace smc::scenario
