#include "pipeline/scenario/optimisation_spec.h"

#include <filesystem>

#include "pipeline/common/schema_yaml.h"
#include "pipeline/common/strict_yaml.h"
#include "pipeline/scenario/periscope_spec.h"
#include "pipeline/scenario/scenario.h"
#include "pipeline/scenario/yaml_defaults.h"

namespace smc::scenario {
namespace {
namespace fs = std::filesystem;
using periscope::Scheme;

const std::vector<std::string> kCaseNames = {"ss3_head", "ss3_beam", "ss4_head", "ss4_beam"};

// waves: a periscope::Case's fields but its name (the list `cases`), the seed `seed_base`
// (case k of the chapter's four has seed seed_base + k, periscope_case.h).
std::vector<periscope::Case> ParseCases(YamlMap& w) {
  periscope::Case every;
  schema::Read(w, &every, {.required = {"components", "seed_base"}, .keys = {{"seed", "seed_base"}},
                           .skip = {"name"}});
  CheckComponents(w, every.realisation.components);
  std::vector<periscope::Case> all = periscope::ChapterCases(every.realisation, every.realisation.seed);
  for (auto& c : all) {
    c.slowly_varying_suction = every.slowly_varying_suction;
    c.structure = every.structure;  // docs/sea_study.md
  }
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

// Issue 20: `designs_table16`, `designs_table17` (the printed initial designs of those tables with
// their printed mean depth and RMS about the command, copied from the tables) and `joint`
// (the weights of the joint fit); required for mode joint, optional otherwise.
void ParseJointDesigns(YamlMap& c, SeaSpec* sea) {
  const bool joint = sea->calibration_mode == periscope::CalibrationMode::kJoint;
  for (const auto& sc : sea->cases) {
    const CalibrationCase& t15 = sea->calibration.at(sc.name);
    sea->joint_targets[sc.name].push_back({15, t15.design, periscope::ObjectiveKind::kRmsAboutMean,
                                           t15.target.mean_depth_ft, t15.target.rms_about_mean_ft});
  }
  bool any = false;
  for (const int table : {16, 17}) {
    const std::string key = "designs_table" + std::to_string(table);
    if (!c.Has(key)) {
      if (joint) c.Fail(key, "the printed Table " + std::to_string(table) +
                                 " initial designs per case with mean_depth_ft and rms_error_ft "
                                 "(calibration mode joint fits them)");
      continue;
    }
    any = true;
    YamlMap ds = c.Map(key);
    const Scheme scheme = table == 16 ? Scheme::kSmcFeedforward : Scheme::kSmcIntegral;
    for (const auto& sc : sea->cases) {
      YamlMap d = ds.Map(sc.name);
      periscope::JointTarget t;
      t.table = table;
      t.design = ParseSmcDesign(d, scheme);
      t.objective = periscope::ObjectiveKind::kRmsAboutCommand;
      t.mean_depth_ft = d.Number("mean_depth_ft");
      t.rms_ft = d.Number("rms_error_ft");
      if (!(t.rms_ft > 0)) d.Fail("rms_error_ft", "a positive RMS in ft");
      d.Finish();
      sea->joint_targets[sc.name].push_back(t);
    }
    for (const auto& kv : ds.node()) {  // cases declared, not run (reduced scenarios)
      bool listed = false;
      for (const auto& sc : sea->cases) listed |= sc.name == kv.first.Scalar();
      if (!listed) ds.Raw(kv.first.Scalar());
    }
    ds.Finish();
  }
  if (!any) sea->joint_targets.clear();
  if (c.Has("joint")) {
    YamlMap j = c.Map("joint");
    schema::Read(j, &sea->joint_options, {.required = {"mean_scale_ft", "rms_log_scale"}});
    j.Finish();
  }
}

// Optional `score: {realisations, seed_stride, cross_validate, approach_from}`: how the sea is
// scored against the printed initial designs of Tables 15-17 and Figure 35 (sea_score.h).
void ParseSeaScore(YamlMap& c, const std::string& file, SeaSpec* sea) {
  if (!c.Has("score")) return;
  YamlMap m = c.Map("score");
  sea->score.present = true;
  SeaSpec::ScoreOptions& o = sea->score.options;
  schema::Read(m, &o, {.required = {"realisations", "seed_stride", "cross_validate"}, .skip = {"approach_from"}});
  if (m.Has("approach_from")) o.approach_from = m.String("approach_from");
  if (o.cross_validate && sea->joint_targets.empty())
    m.Fail("cross_validate", "false, or designs_table16 and designs_table17 in the calibration");
  if (!o.approach_from.empty()) {
    o.approach_from = RelativeToScenario(file, o.approach_from);
    sea->score.approach = LoadApproachScoreSetup(o.approach_from, m, "approach_from");
  }
  m.Finish();
}

SeaSpec ParseSea(YamlMap& root, const std::string& file) {
  SeaSpec sea;
  sea.file = file;
  YamlMap w = root.Map("waves");
  sea.cases = ParseCases(w);
  YamlMap c = root.Map("calibration");
  YamlMap p = c.Map("protocol");
  sea.calibration_protocol = ParsePeriscopeProtocol(p);
  // Its search starts at CalibrationOptions' own start (a = b = 1), not at the box's centre.
  schema::Read(c, &sea.calibration_options,
               {.required = {"mean_tolerance_ft", "rms_tolerance_ft", "max_iterations"}});
  if (c.Has("mode")) {
    const std::string mode = c.Choice("mode", {"per_case", "shared", "none", "joint"});
    sea.calibration_mode = mode == "shared" ? periscope::CalibrationMode::kShared
                           : mode == "none" ? periscope::CalibrationMode::kNone
                           : mode == "joint" ? periscope::CalibrationMode::kJoint
                                             : periscope::CalibrationMode::kPerCase;
  }
  YamlMap designs = c.Map("designs");
  for (const auto& sc : sea.cases) {
    YamlMap d = designs.Map(sc.name);
    CalibrationCase cc;
    cc.design = ParseSmcDesign(d, Scheme::kSmcBasic);
    schema::Read(d, &cc.target, {.required = {"mean_depth_ft", "rms_error_ft"},
                                 .keys = {{"rms_about_mean_ft", "rms_error_ft"}}});
    d.Finish();
    sea.calibration[sc.name] = cc;
  }
  designs.Finish();
  ParseJointDesigns(c, &sea);
  ParseSeaScore(c, file, &sea);
  c.Finish();
  return sea;
}

periscope::ObjectiveKind ParseObjective(YamlMap& m, const std::string& key) {
  return m.Choice(key, {"rms_about_mean", "rms_about_command"}) == "rms_about_mean"
             ? periscope::ObjectiveKind::kRmsAboutMean
             : periscope::ObjectiveKind::kRmsAboutCommand;
}

// optimisation: the fields of periscope::OptimisationSetup and of its opt::Options in one map
// (`algorithm` is `optimiser`), and `threads`:
//   {objective, max_real_eigenvalue, search_protocol, reporting_protocol, max_evaluations,
//    xtol_rel_scaled, initial_step_scaled, threads, and optionally sea_per_evaluation, optimiser
//    (cobyla | sqp), fd_step_scaled (sqp), ftol_rel, constraint_tolerance, failure_penalty}
// Without an objective (Table 18's full-state rows name one per row) `objective` is not a key.
periscope::OptimisationSetup ParseSetup(YamlMap& o, bool with_objective, int* threads) {
  periscope::OptimisationSetup s;
  schema::ReadOptions how{.required = {"objective", "max_real_eigenvalue", "search_protocol",
                                       "reporting_protocol", "max_evaluations", "xtol_rel_scaled",
                                       "initial_step_scaled"},
                          .keys = {{"algorithm", "optimiser"}}};
  if (!with_objective) how.skip = {"objective"};
  schema::Read(o, &s, how);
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
  schema::Read(m, &r, {.required = {"count", "protocols"}, .keys = {{"replicates", "count"}}});
  if (r.replicates < 1) m.Fail("count", "an integer in [1, 4096]");  // 0: the section is absent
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
                               sea.calibration_options, sea.calibration_mode, {}, {}, {}};
  if (const auto it = sea.joint_targets.find(case_name); it != sea.joint_targets.end())
    c.joint_targets = it->second;
  c.joint_options = sea.joint_options;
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
    o.full_sea = std::make_shared<const SeaSpec>(t.sea);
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
