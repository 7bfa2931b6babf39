#include "pipeline/scenario/simulation_spec.h"

#include "pipeline/common/units.h"
#include "pipeline/scenario/integrator_spec.h"

#include <cmath>
#include <numbers>
#include <sstream>

#include "pipeline/common/schema_yaml.h"
#include "pipeline/common/strict_yaml.h"
#include "pipeline/compare/reference.h"
#include "pipeline/scenario/scenario.h"
#include "pipeline/scenario/yaml_defaults.h"

namespace smc::scenario {
namespace {

using units::kDegToRad;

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
  const bool integral = ctrl.variant == Variant::kIntegral;
  const std::vector<Variant> allowed =
      integral ? std::vector<Variant>{Variant::kIntegral}
               : std::vector<Variant>{Variant::kBasic, Variant::kFeedforwardNonlinear,
                                      Variant::kFeedforwardLinear, Variant::kLinear};
  std::vector<SimulationRun> out;
  for (size_t i = 0; i < list.size(); ++i) {
    YamlMap c(list[i], runs.file(), runs.KeyPath("cases") + "[" + std::to_string(i) + "]");
    SimulationRun r;
    r.eta_over_eta_crit = c.Number("eta_over_eta_crit");
    if (r.eta_over_eta_crit < 0) c.Fail("eta_over_eta_crit", "a non-negative ratio");
    c.StringOr("variant", ToString(ctrl.variant));  // the default, written back
    r.variant = ParseVariant(c, "variant", allowed);
    if (r.variant == Variant::kLinear && r.eta_over_eta_crit != 0)
      c.Fail("eta_over_eta_crit", "0 for the variant 'linear' (state feedback alone, eta = 0)");
    if (IsFeedforward(r.variant) && r.eta_over_eta_crit == 0)
      c.Fail("eta_over_eta_crit",
             "a positive ratio with feedforward: S_f (Eq. 190) divides by eta");
    std::string fallback = "eta/eta_crit=" + Ratio(r.eta_over_eta_crit);
    if (r.variant != ctrl.variant) fallback += " " + ToString(r.variant);
    r.label = c.StringOr("label", fallback);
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

steady::Mode ParseEtaCritMode(YamlMap& map, const std::string& key) {
  return map.Choice(key, {"consistent", "as_printed"}) == "consistent" ? steady::Mode::kConsistent
                                                                       : steady::Mode::kAsPrinted;
}

bool ReferenceHasNumber(const compare::Reference& ref, const std::string& dotted) {
  return ref.Has(dotted) && ref.At(dotted).IsScalar();
}

}  // namespace

template <>
SimulationSpec ParseSpec<SimulationSpec>(const Scenario& s, YamlMap& root) {
  SimulationSpec spec;
  {
    YamlMap ctrl = root.Map("controller");
    spec.controller = ParseController(ctrl, s.model);
    if (spec.controller.law.planes != std::vector<int>{kStern})
      ctrl.Fail("planes", "[stern]: Figures 28-33 use the stern planes alone (Eq. 186-203)");
    if (spec.controller.law.family != LawFamily::kSlidingMode)
      ctrl.Fail("family", "sliding_mode (Figures 28-33)");
  }
  spec.disturbance = ParseDisturbance(root.Map("disturbance"));
  {
    YamlMap sim = root.Map("simulation");
    spec.integrator = ParseIntegrator(sim);
    spec.duration_reason = sim.String("duration_reason");
    spec.initial = ParseInitial(sim.Map("initial_state"), spec.controller.law.integral);
    sim.Finish();
  }
  {
    YamlMap runs = root.Map("runs");
    spec.eta_crit_mode = ParseEtaCritMode(runs, "eta_crit_mode");
    if (runs.Has("published_eta_crit")) {
      spec.published_eta_crit = runs.String("published_eta_crit");
      if (s.reference_file.empty())
        runs.Fail("published_eta_crit", "a top-level 'reference' file that holds it");
      if (!ReferenceHasNumber(s.reference(), spec.published_eta_crit))
        runs.Fail("published_eta_crit",
                  "a dotted key of a number in '" + s.reference_file + "', e.g. table13.eta_crit");
      spec.checked_eta_crit_mode = ParseEtaCritMode(runs, "checked_eta_crit_mode");
      spec.eta_crit_tolerance_percent = runs.Number("eta_crit_tolerance_percent");
      if (!(spec.eta_crit_tolerance_percent >= 0))
        runs.Fail("eta_crit_tolerance_percent", "a non-negative tolerance in percent");
    }
    spec.runs = ParseRuns(runs, spec.controller);
    runs.Finish();
  }
  {
    YamlMap cc = root.Map("crosscheck");
    schema::Read(cc, &spec.crosscheck, {.required = {"relative", "absolute", "drift_window_fraction"}});
    cc.Finish();
  }
  {
    YamlMap f = root.Map("figure");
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
