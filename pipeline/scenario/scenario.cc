#include "pipeline/scenario/scenario.h"

#include <cmath>
#include <filesystem>

#include "models/model_loader.h"
#include "pipeline/scenario/diagram_spec.h"
#include "pipeline/scenario/ensemble_spec.h"
#include "pipeline/scenario/optimisation_spec.h"
#include "pipeline/scenario/periscope_spec.h"
#include "pipeline/scenario/simulation_spec.h"

namespace smc::scenario {
namespace fs = std::filesystem;

namespace {

const std::vector<std::string> kKinds = {"steady_state", "control_laws", "gain_audit",
                                         "simulation", "approach", "optimisation",
                                         "comparison_summary", "ensemble",
                                         "block_diagram"};

std::string Relative(const std::string& scenario_file, const std::string& path) {
  const fs::path p(path);
  if (p.is_absolute()) return p.lexically_normal().string();
  return (fs::path(scenario_file).parent_path() / p).lexically_normal().string();
}

std::vector<int> ParsePlanes(YamlMap& map) {
  const std::vector<std::string> names = map.Strings("planes");
  std::vector<int> planes;
  for (const auto& n : names) {
    if (n == "bow") planes.push_back(kBow);
    else if (n == "stern") planes.push_back(kStern);
    else map.Fail("planes", "a list of 'bow' and/or 'stern', got '" + n + "'");
  }
  if (planes.size() > 2 || (planes.size() == 2 && planes[0] == planes[1]))
    map.Fail("planes", "[stern] or [bow, stern]");
  return planes;
}

design::LawSpec ParseLaw(YamlMap& law, int n, int m, bool state_feedback) {
  design::LawSpec spec;
  const std::vector<std::string> sources =
      state_feedback ? std::vector<std::string>{"lqr", "printed"}
                     : std::vector<std::string>{"printed", "utkin_lqr", "utkin_placement"};
  spec.source = law.Choice("source", sources);
  if (spec.source == "printed") {
    if (!state_feedback) spec.S_T = law.Matrix("S_T", m, n);
    if (law.Has("K") || state_feedback) spec.K = law.Matrix("K", m, n);
  } else if (spec.source == "utkin_lqr" || spec.source == "lqr") {
    spec.Q_diag = law.Vector("Q_diag", n);
    for (double q : spec.Q_diag)
      if (q < 0) law.Fail("Q_diag", "non-negative weights");
    if (spec.source == "lqr") {
      spec.R_diag = law.Vector("R_diag", m);
      for (double r : spec.R_diag)
        if (r <= 0) law.Fail("R_diag", "positive weights");
    } else if (spec.Q_diag[0] <= 0 || (m == 2 && spec.Q_diag[1] <= 0)) {
      law.Fail("Q_diag", "positive weights on the actuated states (Q11 must be invertible)");
    }
  } else {
    const Eigen::MatrixXd poles = law.Matrix("poles", n - m, 2);
    for (int i = 0; i < poles.rows(); ++i) spec.poles.emplace_back(poles(i, 0), poles(i, 1));
  }
  law.Finish();
  return spec;
}

Disturbance ParseDisturbance(YamlMap map) {
  Disturbance d;
  d.F_d_ft_s2 = map.Number("F_d");
  d.M_d_rad_s2 = map.Number("M_d");
  map.Finish();
  return d;
}

Comparison ParseCompare(YamlMap map) {
  Comparison c;
  c.table = map.String("table");
  YamlMap tol = map.Map("tolerance_percent");
  for (const auto& kv : tol.node()) {
    const std::string key = kv.first.Scalar();
    const double v = tol.Number(key);
    if (v < 0) tol.Fail(key, "a non-negative tolerance in percent");
    c.tolerance[key] = v;
  }
  tol.Finish();
  map.Finish();
  return c;
}

SteadyStateSpec ParseSteadyState(YamlMap& root, const SuboffModel& model) {
  SteadyStateSpec spec;
  YamlMap ctrl = root.Map("controller");
  spec.controller = ParseController(ctrl, model);
  if (spec.controller.law.planes.size() != 1)
    ctrl.Fail("planes", "one plane for the steady-state analysis (Eq. 150-184): [stern]");
  spec.disturbance = ParseDisturbance(root.Map("disturbance"));
  YamlMap ss = root.Map("steady_state");
  spec.eta_over_eta_crit = ss.Vector("eta_over_eta_crit");
  for (double r : spec.eta_over_eta_crit)
    if (r < 0) ss.Fail("eta_over_eta_crit", "non-negative ratios");
  spec.as_printed_sign_sigma = ss.Integer("as_printed_sign_sigma");
  if (std::abs(spec.as_printed_sign_sigma) != 1) ss.Fail("as_printed_sign_sigma", "+1 or -1");
  ss.Finish();
  return spec;
}

std::vector<DesignCase> ParseDesigns(YamlMap& root, const SuboffModel& model) {
  YAML::Node list = root.Raw("designs");
  if (!list.IsSequence() || list.size() == 0)
    root.Fail("designs", "a list of designs");
  std::vector<DesignCase> out;
  for (size_t i = 0; i < list.size(); ++i) {
    YamlMap d(list[i], root.file(), "designs[" + std::to_string(i) + "]");
    DesignCase c;
    c.name = d.String("name");
    c.equations = d.String("equations");
    c.law.planes = ParsePlanes(d);
    c.law.integral = d.Bool("integral");
    const int n = c.law.integral ? 5 : 4;
    const int m = static_cast<int>(c.law.planes.size());
    YamlMap law = d.Map("law");
    c.law.spec = ParseLaw(law, n, m, false);
    c.law.phi.assign(m, 1.0);
    c.law.eta.assign(m, 0.0);
    c.law.delta_max_rad = model.delta_max_rad;
    c.printed = d.String("printed");
    c.tolerance_percent = d.Number("tolerance_percent");
    d.Finish();
    out.push_back(c);
  }
  return out;
}

AuditSpec ParseAudit(YamlMap map) {
  AuditSpec a;
  a.tables = map.Strings("tables");
  for (const auto& t : a.tables)
    if (t != "table15" && t != "table16" && t != "table17")
      map.Fail("tables", "a list drawn from table15, table16, table17, got '" + t + "'");
  a.K_tolerance_percent = map.Number("K_tolerance_percent");
  a.eigenvalue_tolerance = map.Number("eigenvalue_tolerance");
  map.Finish();
  return a;
}

}  // namespace

ControllerSpec ParseController(YamlMap& ctrl, const SuboffModel& model) {
  ControllerSpec c;
  c.family_name = ctrl.Choice("family", {"sliding_mode", "state_feedback"});
  const bool sf = c.family_name == "state_feedback";
  c.law.family = sf ? LawFamily::kStateFeedback : LawFamily::kSlidingMode;
  c.variant = ctrl.Choice("variant", {"basic", "feedforward_nonlinear", "feedforward_linear",
                                      "integral", "linear"});
  c.law.planes = ParsePlanes(ctrl);
  c.law.integral = c.variant == "integral";
  const int n = c.law.integral ? 5 : 4;
  const int m = static_cast<int>(c.law.planes.size());
  YamlMap law = ctrl.Map("law");
  c.law.spec = ParseLaw(law, n, m, sf);
  if (!sf) {
    c.law.phi = ctrl.Vector("phi", m);
    for (double p : c.law.phi)
      if (p <= 0) ctrl.Fail("phi", "positive boundary-layer thicknesses");
  }
  c.law.eta.assign(m, 0.0);
  if (ctrl.Has("eta")) {
    c.law.eta = ctrl.Vector("eta", m);
    for (double e : c.law.eta)
      if (e < 0) ctrl.Fail("eta", "non-negative switching gains");
  }
  c.law.delta_max_rad = ctrl.NumberOr("delta_max_rad", model.delta_max_rad);
  if (c.law.delta_max_rad <= 0) ctrl.Fail("delta_max_rad", "a positive plane limit in rad");
  ctrl.Finish();
  return c;
}

nlohmann::json YamlToJson(const YAML::Node& node) {
  if (!node.IsDefined() || node.IsNull()) return nullptr;
  if (node.IsScalar()) {
    const std::string& s = node.Scalar();
    if (node.Tag() == "!" ) return s;  // quoted
    if (s == "true") return true;
    if (s == "false") return false;
    try {
      size_t used = 0;
      const double v = std::stod(s, &used);
      if (used == s.size() && std::isfinite(v)) return v;
    } catch (const std::exception&) {
    }
    return s;
  }
  if (node.IsSequence()) {
    nlohmann::json a = nlohmann::json::array();
    for (const auto& item : node) a.push_back(YamlToJson(item));
    return a;
  }
  nlohmann::json o = nlohmann::json::object();
  for (const auto& kv : node) o[kv.first.Scalar()] = YamlToJson(kv.second);
  return o;
}

Scenario LoadScenario(const std::string& path) {
  YAML::Node doc = LoadYamlFile(path);
  YamlMap root(doc, path, "");
  Scenario s;
  s.file = path;
  s.name = root.PathComponent("name");
  s.kind = root.Choice("kind", kKinds);
  s.description = root.String("description");
  s.model_file = Relative(path, root.String("model"));
  try {
    s.model = LoadModel(s.model_file);
  } catch (const InputError& e) {
    throw InputError(path, "model", root.LineOf("model"),
                     "a valid model file; " + std::string(e.what()));
  }
  if (root.Has("reference")) {
    s.reference_file = Relative(path, root.String("reference"));
    if (!fs::exists(s.reference_file))
      root.Fail("reference", "an existing reference file, '" + s.reference_file + "' is missing");
  } else {
    root.StringOr("reference", "");
  }
  if (root.Has("compare")) {
    if (s.reference_file.empty()) root.Fail("reference", "a reference file to compare against");
    s.compare = ParseCompare(root.Map("compare"));
  }
  if (s.kind == "steady_state") {
    s.steady_state = ParseSteadyState(root, s.model);
  } else if (s.kind == "control_laws") {
    if (s.reference_file.empty()) root.Fail("reference", "the reference file with the printed laws");
    s.designs = ParseDesigns(root, s.model);
  } else if (s.kind == "gain_audit") {
    if (s.reference_file.empty()) root.Fail("reference", "the reference file with the printed surfaces");
    s.audit = ParseAudit(root.Map("audit"));
  } else {
    // Simulation-type kinds keep their sections for their own stage parsers.
    for (const auto& kv : doc) {
      const std::string key = kv.first.Scalar();
      if (!root.Has(key)) continue;
      s.extra[key] = kv.second;
    }
    for (const std::string key : {"controller", "controllers", "disturbance", "simulation",
                                  "runs", "figure", "waves", "cases", "optimisation", "approach",
                                  "calibration", "sources", "designs_compared", "crosscheck",
                                  "table", "scheme", "sea_from", "initial_designs", "full_state",
                                  "case", "chapter_claims", "claims",
                                  "printed_optimised_designs", "realisation_spread", "ensemble",
                                  "replicates", "protocol_verdict", "diagram"})
      if (root.Has(key)) root.Raw(key);
  }
  root.Finish();
  // Every kind's sections are parsed here too, so that a bad scenario fails at load time
  // (before any report is written, and for `smc_repro check`).
  if (s.kind == "simulation") ParseSimulationSpec(s);
  if (s.kind == "approach") ParseApproachScenario(s);
  if (s.kind == "optimisation") ParseOptimisationScenario(s);
  if (s.kind == "comparison_summary") ParseSummaryScenario(s);
  if (s.kind == "ensemble") ParseEnsembleSpec(s);
  if (s.kind == "block_diagram") ParseDiagramSpec(s);
  s.resolved = YamlToJson(doc);
  s.resolved["model"] = s.model_file;
  if (!s.reference_file.empty()) s.resolved["reference"] = s.reference_file;
  return s;
}

}  // namespace smc::scenario
