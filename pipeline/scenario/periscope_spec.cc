#include "pipeline/scenario/periscope_spec.h"

#include "pipeline/scenario/common_spec.h"
#include "pipeline/scenario/optimisation_spec.h"
#include "pipeline/scenario/scenario.h"

#include <cmath>

#include "pipeline/common/resource_bounds.h"
#include "pipeline/common/schema_yaml.h"
#include "pipeline/common/strict_yaml.h"
#include "pipeline/scenario/yaml_defaults.h"

namespace smc::scenario {
void CheckComponents(YamlMap& m, int components) {
  if (components > kMaxWaveComponents)
    m.Fail("components", "an integer number of wave components in [1, " +
                             std::to_string(kMaxWaveComponents) + "]");
}

periscope::SpreadOptions ParseSpread(YamlMap& root) {
  if (!root.Has("realisation_spread")) return periscope::SpreadOptions{0, 1000};
  YamlMap rs = root.Map("realisation_spread");
  periscope::SpreadOptions s;
  schema::Read(rs, &s, {.required = {"realisations", "seed_stride"}});
  rs.Finish();
  return s;
}

periscope::Case ParsePeriscopeCase(YamlMap& m) {
  periscope::Case c;
  schema::Read(m, &c, {.required = {"case", "components", "seed"}, .keys = {{"name", "case"}}});
  CheckComponents(m, c.realisation.components);
  const periscope::Case named = periscope::CaseByName(c.name);  // its sea state and heading
  c.sea_state = named.sea_state;
  c.heading_deg = named.heading_deg;
  m.Finish();
  return c;
}

periscope::Protocol ParsePeriscopeProtocol(YamlMap& m) {
  periscope::Protocol p;
  schema::Read(m, &p, {.required = {"z_cmd_ft", "start", "settle_s", "t_end_s", "sample_dt_s", "rtol",
                                    "max_step_s"}});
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
  schema::Read(t, &c.target, {.required = {"mean_depth_ft", "rms_error_ft"},
                              .keys = {{"rms_about_mean_ft", "rms_error_ft"}}});
  t.Finish();
  return c;
}

periscope::CalibrationOptions ParseCalibrationOptions(YamlMap& m) {
  periscope::CalibrationOptions o;
  schema::Read(m, &o, {.required = {"mean_tolerance_ft", "rms_tolerance_ft"}});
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
  schema::Read(m, &a, {.required = {"start_depth_ft", "target_depth_ft", "step_time_s", "t_end_s",
                                    "mean_from_s", "heavy_klb", "shift_aft_klb", "sample_dt_s", "rtol",
                                    "max_step_s"}});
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

periscope::ApproachScoreSetup LoadApproachScoreSetup(const std::string& path, YamlMap& from,
                                                     const std::string& key) {
  YAML::Node doc;
  try {
    doc = LoadYamlFile(path);
  } catch (const InputError& e) {
    from.Fail(key, "a readable Figure 35 scenario; " + std::string(e.what()));
  }
  YamlMap root(doc, path, "");
  periscope::ApproachScoreSetup a;
  if (root.Has("case")) {
    a.case_name = root.Choice("case", {"ss3_head", "ss3_beam", "ss4_head", "ss4_beam"});
  } else {
    YamlMap w = root.Map("waves");
    a.case_name = w.Choice("case", {"ss3_head", "ss3_beam", "ss4_head", "ss4_beam"});
  }
  YamlMap ap = root.Map("approach");
  a.spec = ParseApproach(ap);
  YamlMap ct = root.Map("controller");
  a.design = ParseSmcController(ct);
  return a;
}

template <>
ApproachScenario ParseSpec<ApproachScenario>(const Scenario& header, YamlMap& root) {
  ApproachScenario a;
  a.figure = root.Integer("figure");
  if (a.figure != 35 && a.figure != 36) root.Fail("figure", "35 (path) or 36 (state parameters)");
  if (root.Has("sea_from")) {  // issue 20: the sea (cases, structure, calibration) of a table
    const std::string src = RelativeToScenario(header.file, root.String("sea_from"));
    const OptimisationScenario t =
        LoadNamedScenario(src, Kind::kOptimisation, root, "sea_from").Spec<OptimisationScenario>();
    if (t.table == 0) root.Fail("sea_from", "a table scenario (with 'table:'), not a figure");
    const std::string name = root.Choice("case", {"ss3_head", "ss3_beam", "ss4_head", "ss4_beam"});
    bool found = false;
    for (const periscope::Case& k : t.sea.cases)
      if (k.name == name) {
        a.sea_case = k;
        found = true;
      }
    if (!found) root.Fail("case", "a case of the sea of " + src);
    const periscope::CaseCalibration cc = CaseCalibrationOf(t.sea, name);
    a.calibration = {cc.design, cc.target, cc.protocol, cc.options};
    a.sea_calibration = cc;
    a.sea_from = src;
    a.sea = std::make_shared<const SeaSpec>(t.sea);
  } else {
    YamlMap w = root.Map("waves");
    a.sea_case = ParsePeriscopeCase(w);
    YamlMap c = root.Map("calibration");
    a.calibration = ParseCalibration(c);
  }
  YamlMap ap = root.Map("approach");
  a.approach = ParseApproach(ap);
  YamlMap ct = root.Map("controller");
  a.design = ParseSmcController(ct);
  a.spread = ParseSpread(root);
  YamlMap cl = root.Map("chapter_claims");
  schema::Read(cl, &a.claims, {.required = {"max_trim_deg", "max_trim_tolerance_deg", "mean_depth_ft",
                                            "mean_depth_tolerance_ft"}});
  cl.Finish();
  return a;
}

}  // namespace smc::scenario
