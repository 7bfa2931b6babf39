#include "pipeline/scenario/optimisation_spec.h"

#include <filesystem>

#include "pipeline/common/strict_yaml.h"
#include "pipeline/scenario/periscope_spec.h"
#include "pipeline/scenario/scenario.h"
#include "pipeline/scenario/yaml_defaults.h"

namespace smc::scenario {
namespace {
namespace fs = std::filesystem;
using periscope::Scheme;

const std::vector<std::string> kCaseNames = {"ss3_head", "ss3_beam", "ss4_head", "ss4_beam"};

std::vector<periscope::Case> ParseCases(YamlMap& w) {
  waves::RealisationOptions ro;
  const int n = w.Integer("components");
  if (n < 1 || n > 4096) w.Fail("components", "an integer number of wave components in [1, 4096]");
  ro.components = n;
  const std::uint64_t seed_base = w.Unsigned("seed_base");
  ro.band_low_over_peak = w.NumberOr("band_low_over_peak", 0.5);
  ro.band_high_over_peak = w.NumberOr("band_high_over_peak", 4.0);
  ro.jitter_fraction = w.NumberOr("jitter_fraction", 0.8);
  if (const std::string why = ro.Validate(); !why.empty()) w.Fail(RealisationKey(ro), why);
  const bool slowly_varying = ParseSecondOrder(w);
  std::vector<periscope::Case> all = periscope::ChapterCases(ro, std::uint64_t(seed_base));
  for (auto& c : all) c.slowly_varying_suction = slowly_varying;
  std::vector<periscope::Case> cases;
  for (const std::string& name : w.Strings("cases")) {
    bool found = false;
    for (const auto& c : all)
      if (c.name == name) {
        for (const auto& d : cases)
          if (d.name == name) w.Fail("cases", "each case once ('" + name + "' twice)");
        cases.push_back(c);
        found = true;
      }
    if (!found) w.Fail("cases", "case names from ss3_head, ss3_beam, ss4_head, ss4_beam, got '" + name + "'");
  }
  if (cases.empty()) w.Fail("cases", "at least one case");
  w.Finish();
  return cases;
}

// {S_lower, eta, phi, H_F_klb, [w_co_rad_s]} for a sliding mode scheme.
periscope::Design ParseSmcDesign(YamlMap& m, Scheme scheme) {
  periscope::Design d = periscope::EmptyDesign(scheme);
  d.S_lower = m.Matrix("S_lower", periscope::HasIntegral(scheme) ? 3 : 2, 2);
  const auto eta = m.Vector("eta", 2);
  for (double e : eta)
    if (!(e > 0)) m.Fail("eta", "positive switching gains");
  d.eta = {eta[0], eta[1]};
  const auto phi = m.Vector("phi", 2);  // Eq. 219: phi1 = phi2 = 1 in the chapter
  for (double p : phi)
    if (!(p > 0)) m.Fail("phi", "positive boundary-layer thicknesses");
  d.phi = {phi[0], phi[1]};
  const auto hf = m.Vector("H_F_klb", 2);
  d.trim = {hf[0], hf[1]};
  if (periscope::HasFeedforward(scheme)) {
    d.w_co_rad_s = m.Number("w_co_rad_s");
    if (!(d.w_co_rad_s > 0)) m.Fail("w_co_rad_s", "a positive cut-off in rad/s");
  }
  return d;
}

SeaSpec ParseSea(YamlMap& root, const std::string& file) {
  SeaSpec sea;
  sea.file = file;
  YamlMap w = root.Map("waves");
  sea.cases = ParseCases(w);
  YamlMap c = root.Map("calibration");
  YamlMap p = c.Map("protocol");
  sea.calibration_protocol = ParsePeriscopeProtocol(p);
  sea.calibration_options.mean_tolerance_ft = c.Number("mean_tolerance_ft");
  sea.calibration_options.rms_tolerance_ft = c.Number("rms_tolerance_ft");
  if (!(sea.calibration_options.mean_tolerance_ft > 0))
    c.Fail("mean_tolerance_ft", "a positive tolerance in ft");
  if (!(sea.calibration_options.rms_tolerance_ft > 0))
    c.Fail("rms_tolerance_ft", "a positive tolerance in ft");
  sea.calibration_options.max_iterations = c.Integer("max_iterations");
  if (c.Has("mode")) {
    const std::string mode = c.Choice("mode", {"per_case", "shared", "none"});
    sea.calibration_mode = mode == "shared" ? periscope::CalibrationMode::kShared
                           : mode == "none" ? periscope::CalibrationMode::kNone
                                            : periscope::CalibrationMode::kPerCase;
  }
  if (sea.calibration_options.max_iterations < 1) c.Fail("max_iterations", "an integer >= 1");
  YamlMap designs = c.Map("designs");
  for (const auto& sc : sea.cases) {
    YamlMap d = designs.Map(sc.name);
    CalibrationCase cc;
    cc.design = ParseSmcDesign(d, Scheme::kSmcBasic);
    cc.target.mean_depth_ft = d.Number("mean_depth_ft");
    cc.target.rms_about_mean_ft = d.Number("rms_error_ft");
    if (!(cc.target.rms_about_mean_ft > 0)) d.Fail("rms_error_ft", "a positive RMS in ft");
    d.Finish();
    sea.calibration[sc.name] = cc;
  }
  designs.Finish();
  c.Finish();
  return sea;
}

periscope::ObjectiveKind ParseObjective(YamlMap& m, const std::string& key) {
  return m.Choice(key, {"rms_about_mean", "rms_about_command"}) == "rms_about_mean"
             ? periscope::ObjectiveKind::kRmsAboutMean
             : periscope::ObjectiveKind::kRmsAboutCommand;
}

// Issue 11: optional `optimiser: cobyla | sqp` (with `fd_step_scaled` for sqp) and
// `sea_per_evaluation: fixed | redraw` (optimise_design.h); defaults cobyla and fixed.
void ParseSearchChoices(YamlMap& o, periscope::OptimisationSetup* s) {
  if (o.Has("optimiser"))
    s->options.algorithm = o.Choice("optimiser", {"cobyla", "sqp"}) == "sqp" ? opt::Algorithm::kSlsqp
                                                                             : opt::Algorithm::kCobyla;
  s->options.fd_step_scaled = o.NumberOr("fd_step_scaled", s->options.fd_step_scaled);
  if (!(s->options.fd_step_scaled > 0)) o.Fail("fd_step_scaled", "a positive step in scaled variables");
  if (o.Has("sea_per_evaluation"))
    s->sea_per_evaluation = o.Choice("sea_per_evaluation", {"fixed", "redraw"}) == "redraw"
                                ? periscope::SeaPerEvaluation::kRedraw
                                : periscope::SeaPerEvaluation::kFixed;
}

// optimisation: {[objective], max_real_eigenvalue, search_protocol, reporting_protocol,
//                max_evaluations, xtol_rel_scaled, initial_step_scaled, threads,
//                [optimiser, fd_step_scaled, sea_per_evaluation]}
periscope::OptimisationSetup ParseSetup(YamlMap& o, bool with_objective, int* threads) {
  periscope::OptimisationSetup s;
  if (with_objective) s.objective = ParseObjective(o, "objective");
  s.max_real_eigenvalue = o.Number("max_real_eigenvalue");
  YamlMap sp = o.Map("search_protocol");
  s.search = ParsePeriscopeProtocol(sp);
  YamlMap rp = o.Map("reporting_protocol");
  s.reporting = ParsePeriscopeProtocol(rp);
  s.options.max_evaluations = o.Integer("max_evaluations");
  s.options.xtol_rel_scaled = o.Number("xtol_rel_scaled");
  s.options.initial_step_scaled = o.Number("initial_step_scaled");
  s.options.ftol_rel = o.NumberOr("ftol_rel", s.options.ftol_rel);
  ParseSearchChoices(o, &s);
  const std::string why = s.options.Validate();
  if (!why.empty()) o.Fail("max_evaluations", why);
  *threads = o.Integer("threads");
  if (*threads < 1 || *threads > 64) o.Fail("threads", "an integer in [1, 64]");
  o.Finish();
  return s;
}

Scheme TableScheme(int table) {
  return table == 15 ? Scheme::kSmcBasic : table == 16 ? Scheme::kSmcFeedforward : Scheme::kSmcIntegral;
}

}  // namespace

namespace {

periscope::ReplicateOptions ParseReplicates(YamlMap& root, int threads, std::string* full_study,
                                            std::string* full_study_sqp) {
  periscope::ReplicateOptions r{0, {}, threads};
  if (!root.Has("replicates")) return r;
  YamlMap m = root.Map("replicates");
  r.replicates = m.Integer("count");
  if (r.replicates < 1 || r.replicates > 4096) m.Fail("count", "an integer in [1, 4096]");
  for (const std::string& p : m.Strings("protocols")) {
    if (p != "fixed" && p != "redraw") m.Fail("protocols", "a list of fixed and/or redraw");
    r.protocols.push_back(p == "redraw" ? periscope::SeaPerEvaluation::kRedraw
                                        : periscope::SeaPerEvaluation::kFixed);
  }
  if (r.protocols.empty()) m.Fail("protocols", "a list of fixed and/or redraw");
  if (m.Has("full_study")) {
    // Not checked here: a copy of the scenarios elsewhere may lack the study (full_study.h).
    *full_study = RelativeToScenario(root.file(), m.String("full_study"));
  }
  if (m.Has("full_study_sqp"))
    *full_study_sqp = RelativeToScenario(root.file(), m.String("full_study_sqp"));
  m.Finish();
  return r;
}

}  // namespace

periscope::CaseCalibration CaseCalibrationOf(const SeaSpec& sea, const std::string& case_name) {
  const CalibrationCase& cc = sea.calibration.at(case_name);
  periscope::CaseCalibration c{cc.design, cc.target, sea.calibration_protocol,
                               sea.calibration_options, sea.calibration_mode, {}};
  if (sea.calibration_mode == periscope::CalibrationMode::kShared)
    for (const periscope::Case& k : sea.cases) {
      const CalibrationCase& kc = sea.calibration.at(k.name);
      c.peers.push_back({k, kc.design, kc.target});
    }
  return c;
}

template <>
OptimisationScenario ParseSpec<OptimisationScenario>(const Scenario& s, YamlMap& root) {
  OptimisationScenario o;
  if (root.Has("figure")) {
    o.figure = root.Integer("figure");
    if (o.figure < 37 || o.figure > 39) root.Fail("figure", "37, 38 or 39");
    const auto sources = root.Strings("sources");
    if (sources.size() != 1) root.Fail("sources", "one table scenario file, e.g. [table15.yaml]");
    const std::string src = RelativeToScenario(s.file, sources[0]);
    const OptimisationScenario t =
        LoadNamedScenario(src, Kind::kOptimisation, root, "sources").Spec<OptimisationScenario>();
    if (t.table == 0) root.Fail("sources", "a table scenario (with 'table:'), not a figure");
    o.figure_case = root.Choice("case", kCaseNames);
    bool found = false;
    for (std::size_t i = 0; i < t.sea.cases.size(); ++i)
      if (t.sea.cases[i].name == o.figure_case) {
        o.initial = {t.initial[i]};
        found = true;
      }
    if (!found) root.Fail("case", "a case that " + src + " optimises");
    o.scheme = t.scheme;
    o.sea = t.sea;
    std::erase_if(o.sea.cases, [&](const periscope::Case& c) { return c.name != o.figure_case; });
    o.setup = t.setup;
    o.threads = t.threads;
    o.source_file = src;
    return o;
  }
  o.table = root.Integer("table");
  if (o.table < 15 || o.table > 17) root.Fail("table", "15, 16 or 17 (or 'figure: 37..39')");
  o.scheme = TableScheme(o.table);
  const std::string scheme = root.Choice("scheme", {"smc_basic", "smc_feedforward", "smc_integral"});
  if (scheme != periscope::ToString(o.scheme))
    root.Fail("scheme", std::string(periscope::ToString(o.scheme)) + " for Table " +
                            std::to_string(o.table));
  if (root.Has("sea_from")) {
    const std::string src = RelativeToScenario(s.file, root.String("sea_from"));
    const OptimisationScenario other =
        LoadNamedScenario(src, Kind::kOptimisation, root, "sea_from").Spec<OptimisationScenario>();
    if (other.table == 0) root.Fail("sea_from", "a table scenario (with 'table:'), not a figure");
    o.sea = other.sea;
  } else {
    o.sea = ParseSea(root, s.file);
  }
  YamlMap opt = root.Map("optimisation");
  o.setup = ParseSetup(opt, true, &o.threads);
  YamlMap init = root.Map("initial_designs");
  for (const auto& c : o.sea.cases) {
    YamlMap d = init.Map(c.name);
    o.initial.push_back(ParseSmcDesign(d, o.scheme));
    d.Finish();
  }
  for (const auto& kv : init.node()) {
    bool listed = false;
    for (const auto& c : o.sea.cases) listed |= c.name == kv.first.Scalar();
    bool known = false;
    for (const auto& n : kCaseNames) known |= n == kv.first.Scalar();
    if (!known) init.Fail(kv.first.Scalar(), "a case name from ss3_head, ss3_beam, ss4_head, ss4_beam");
    if (!listed) init.Raw(kv.first.Scalar());  // a declared case not run (reduced scenarios)
  }
  init.Finish();
  if (root.Has("printed_optimised_designs")) {
    YamlMap po = root.Map("printed_optimised_designs");
    for (const auto& c : o.sea.cases) {
      YamlMap d = po.Map(c.name);
      o.printed_optimised.push_back(ParseSmcDesign(d, o.scheme));
      d.Finish();
    }
    for (const auto& kv : po.node()) {  // declared cases not run (reduced scenarios)
      bool known = false;
      for (const auto& n : kCaseNames) known |= n == kv.first.Scalar();
      if (!known) po.Fail(kv.first.Scalar(), "a case name from ss3_head, ss3_beam, ss4_head, ss4_beam");
      po.Raw(kv.first.Scalar());
    }
    po.Finish();
  }
  o.spread = ParseSpread(root);
  o.replicates = ParseReplicates(root, o.threads, &o.full_study, &o.full_study_sqp);
  return o;
}

template <>
SummaryScenario ParseSpec<SummaryScenario>(const Scenario& s, YamlMap& root) {
  SummaryScenario o;
  const auto sources = root.Strings("sources");
  if (sources.size() != 3)
    root.Fail("sources", "the three table scenarios [table15.yaml, table16.yaml, table17.yaml]");
  for (std::size_t i = 0; i < sources.size(); ++i) {
    o.sources.push_back(LoadNamedScenario(RelativeToScenario(s.file, sources[i]),
                                          Kind::kOptimisation, root, "sources")
                            .Spec<OptimisationScenario>());
    if (o.sources.back().table != int(15 + i))
      root.Fail("sources", "Tables 15, 16, 17 in that order");
  }
  o.sea = o.sources[0].sea;
  YamlMap fs_ = root.Map("full_state");
  YamlMap opt = fs_.Map("optimisation");
  o.setup = ParseSetup(opt, false, &o.threads);
  const auto hf = fs_.Vector("H_F_klb", 2);
  YamlMap rows = fs_.Map("schemes");
  for (const Scheme sc : {Scheme::kFullState, Scheme::kFullStateFeedforward, Scheme::kFullStateIntegral}) {
    YamlMap r = rows.Map(periscope::ToString(sc));
    FullStateRow row;
    row.scheme = sc;
    row.objective = ParseObjective(r, "objective");
    row.initial = periscope::EmptyDesign(sc);
    row.initial.log10_Q = r.Vector("log10_Q", periscope::HasIntegral(sc) ? 5 : 4);
    const std::vector<double> R = r.Vector("R_diag", 2);
    if (!(R[0] > 0 && R[1] > 0)) r.Fail("R_diag", "two positive control weights");
    row.initial.R_diag = Eigen::Vector2d(R[0], R[1]);
    row.initial.trim = {hf[0], hf[1]};
    if (periscope::HasFeedforward(sc)) {
      row.initial.w_co_rad_s = r.Number("w_co_rad_s");
      if (!(row.initial.w_co_rad_s > 0)) r.Fail("w_co_rad_s", "a positive cut-off in rad/s");
    }
    r.Finish();
    o.full_state.push_back(row);
  }
  rows.Finish();
  fs_.Finish();
  YamlMap cl = root.Map("claims");
  o.mean_depth_tolerance_ft = cl.Number("mean_depth_tolerance_ft");
  if (!(o.mean_depth_tolerance_ft >= 0)) cl.Fail("mean_depth_tolerance_ft", "a non-negative depth in ft");
  cl.Finish();
  o.spread = ParseSpread(root);
  o.protocol_verdict = root.BoolOr("protocol_verdict", false);
  if (root.Has("calibration_studies"))
    for (const std::string& f : root.Strings("calibration_studies"))
      o.calibration_studies.push_back(RelativeToScenario(s.file, f));
  return o;
}

}  // namespace smc::scenario
