#include "pipeline/scenario/simulation_spec.h"

#include "pipeline/scenario/integrator_spec.h"

#include <algorithm>

#include <cmath>
#include <numbers>
#include <sstream>

namespace smc::scenario {
namespace {

constexpr double kDegToRad = std::numbers::pi / 180.0;

YamlMap Section(const Scenario& s, const std::string& key) {
  const YAML::Node node = s.extra[key];
  if (!node.IsDefined())
    throw InputError(s.file, key, 0, "a '" + key + "' section (kind simulation)");
  return YamlMap(node, s.file, key);
}

InitialState ParseInitial(YamlMap map, bool integral) {
  InitialState x;
  x.w_ft_s = map.Number("w");
  x.q_rad_s = map.Number("q");
  x.theta_rad = map.Number("theta_deg") * kDegToRad;
  if (std::abs(x.theta_rad) >= std::numbers::pi / 2)
    map.Fail("theta_deg", "a pitch angle strictly between -90 and 90 deg");
  x.z_ft = map.Number("z");
  x.x_e_ft = map.Number("x_e");
  if (integral) x.zI_ft_s = map.Number("zI");
  else if (map.Has("zI")) map.Fail("zI", "no zI: the controller has no integral state");
  map.Finish();
  return x;
}

std::string Ratio(double r) {
  std::ostringstream out;
  out << r;
  return out.str();
}

std::vector<SimulationRun> ParseRuns(YamlMap& runs, const ControllerSpec& ctrl) {
  const YAML::Node list = runs.Raw("cases");
  if (!list.IsSequence() || list.size() == 0)
    runs.Fail("cases", "a list of runs, each {eta_over_eta_crit: R[, variant: V][, label: L]}");
  const bool integral = ctrl.variant == "integral";
  const std::vector<std::string> allowed =
      integral ? std::vector<std::string>{"integral"}
               : std::vector<std::string>{"basic", "feedforward_nonlinear", "feedforward_linear",
                                          "linear"};
  std::vector<SimulationRun> out;
  for (size_t i = 0; i < list.size(); ++i) {
    YamlMap c(list[i], runs.file(), runs.KeyPath("cases") + "[" + std::to_string(i) + "]");
    SimulationRun r;
    r.eta_over_eta_crit = c.Number("eta_over_eta_crit");
    if (r.eta_over_eta_crit < 0) c.Fail("eta_over_eta_crit", "a non-negative ratio");
    r.variant = c.Has("variant") ? c.Choice("variant", allowed) : ctrl.variant;
    if (r.variant == "linear" && r.eta_over_eta_crit != 0)
      c.Fail("eta_over_eta_crit", "0 for the variant 'linear' (state feedback alone, eta = 0)");
    if (r.variant.rfind("feedforward", 0) == 0 && r.eta_over_eta_crit == 0)
      c.Fail("eta_over_eta_crit",
             "a positive ratio with feedforward: S_f (Eq. 190) divides by eta");
    std::string fallback = "eta/eta_crit=" + Ratio(r.eta_over_eta_crit);
    if (r.variant != ctrl.variant) fallback += " " + r.variant;
    r.label = c.Has("label") ? c.String("label") : fallback;
    for (char ch : r.label)
      if (ch == ',' || ch == '"' || ch == '\n' || static_cast<unsigned char>(ch) >= 0x80)
        c.Fail("label", "an ASCII label without commas or quotes (it is a CSV field)");
    for (const SimulationRun& prev : out)
      if (prev.label == r.label) c.Fail("label", "a label no other run has ('" + r.label + "')");
    c.Finish();
    out.push_back(r);
  }
  return out;
}

bool ReferenceHas(const std::string& file, const std::string& dotted) {
  YAML::Node node = LoadYamlFile(file);
  std::stringstream parts(dotted);
  std::string part;
  while (std::getline(parts, part, '.')) {
    if (!node.IsMap() || !node[part]) return false;
    node = node[part];
  }
  return node.IsScalar();
}

}  // namespace

SimulationSpec ParseSimulationSpec(const Scenario& s) {
  SimulationSpec spec;
  // A section that belongs to another kind is an error, not silently ignored.
  static const std::vector<std::string> kSections = {
      "name",       "kind",       "description", "model",  "reference", "compare",
      "controller", "crosscheck", "disturbance", "figure", "runs",      "simulation"};
  for (const auto& kv : s.extra) {
    const std::string key = kv.first.Scalar();
    if (std::find(kSections.begin(), kSections.end(), key) == kSections.end()) {
      const YAML::Mark mark = kv.second.Mark();
      throw InputError(s.file, key, mark.line >= 0 ? mark.line + 1 : 0,
                       "a section of kind simulation (controller, crosscheck, disturbance, "
                       "figure, runs, simulation)");
    }
  }
  {
    YamlMap ctrl = Section(s, "controller");
    spec.controller = ParseController(ctrl, s.model);
    if (spec.controller.law.planes != std::vector<int>{kStern})
      ctrl.Fail("planes", "[stern]: Figures 28-33 use the stern planes alone (Eq. 186-203)");
    if (spec.controller.family_name != "sliding_mode")
      ctrl.Fail("family", "sliding_mode (Figures 28-33)");
  }
  {
    YamlMap d = Section(s, "disturbance");
    spec.disturbance.F_d_ft_s2 = d.Number("F_d");
    spec.disturbance.M_d_rad_s2 = d.Number("M_d");
    d.Finish();
  }
  {
    YamlMap sim = Section(s, "simulation");
    spec.integrator = ParseIntegrator(sim);
    spec.duration_reason = sim.String("duration_reason");
    spec.initial = ParseInitial(sim.Map("initial_state"), spec.controller.law.integral);
    sim.Finish();
  }
  {
    YamlMap runs = Section(s, "runs");
    spec.eta_crit_mode = runs.Choice("eta_crit_mode", {"consistent", "as_printed"});
    if (runs.Has("published_eta_crit")) {
      spec.published_eta_crit = runs.String("published_eta_crit");
      if (s.reference_file.empty())
        runs.Fail("published_eta_crit", "a top-level 'reference' file that holds it");
      if (!ReferenceHas(s.reference_file, spec.published_eta_crit))
        runs.Fail("published_eta_crit",
                  "a dotted key of a number in '" + s.reference_file + "', e.g. table13.eta_crit");
      spec.checked_eta_crit_mode = runs.Choice("checked_eta_crit_mode", {"consistent", "as_printed"});
      spec.eta_crit_tolerance_percent = runs.Number("eta_crit_tolerance_percent");
      if (!(spec.eta_crit_tolerance_percent >= 0))
        runs.Fail("eta_crit_tolerance_percent", "a non-negative tolerance in percent");
    }
    spec.runs = ParseRuns(runs, spec.controller);
    runs.Finish();
  }
  {
    YamlMap cc = Section(s, "crosscheck");
    spec.crosscheck.relative = cc.Number("relative");
    if (!(spec.crosscheck.relative > 0 && spec.crosscheck.relative < 1))
      cc.Fail("relative", "a relative tolerance with 0 < relative < 1");
    spec.crosscheck.absolute = cc.Number("absolute");
    if (!(spec.crosscheck.absolute > 0)) cc.Fail("absolute", "a positive absolute tolerance");
    spec.crosscheck.drift_window_fraction = cc.Number("drift_window_fraction");
    if (!(spec.crosscheck.drift_window_fraction > 0 && spec.crosscheck.drift_window_fraction < 1))
      cc.Fail("drift_window_fraction", "a fraction of the run with 0 < fraction < 1");
    cc.Finish();
  }
  {
    YamlMap f = Section(s, "figure");
    spec.figure.number = f.Integer("number");
    spec.figure.title = f.String("title");
    spec.figure.x_max_ft = f.Number("x_max_ft");
    if (!(spec.figure.x_max_ft > 0)) f.Fail("x_max_ft", "a positive horizontal extent in ft");
    spec.figure.depth_min_ft = f.OptionalNumber("depth_min_ft");
    spec.figure.depth_max_ft = f.OptionalNumber("depth_max_ft");
    if (spec.figure.depth_min_ft && spec.figure.depth_max_ft &&
        !(*spec.figure.depth_min_ft < *spec.figure.depth_max_ft))
      f.Fail("depth_max_ft", "a depth window with depth_min_ft < depth_max_ft");
    f.Finish();
  }
  return spec;
}

}  // namespace smc::scenario
