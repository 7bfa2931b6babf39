#include "pipeline/scenario/ensemble_spec.h"

#include "pipeline/common/units.h"
#include "pipeline/scenario/integrator_spec.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <numbers>

#include "pipeline/common/strict_yaml.h"
#include "pipeline/scenario/scenario.h"
#include "pipeline/ensemble/aggregate.h"
#include "pipeline/scenario/periscope_spec.h"
#include "pipeline/scenario/yaml_defaults.h"

namespace smc::scenario {
std::string DesignFileStem(const std::string& label) {
  std::string stem = "diagram_" + label;
  for (char& ch : stem)
    if (!std::isalnum(static_cast<unsigned char>(ch)) && ch != '_' && ch != '-') ch = '_';
  return stem;
}

namespace {

using ensemble::SpreadDistribution;
using ensemble::SpreadSpec;

using units::kDegToRad;

// Calls item(entry, i) for each entry i of the list `key` of root, which must be a list (and
// not empty when `non_empty`), else root.Fail(key, expected). Each entry is a map named by its
// key path ("designs[2]") and is Finish()ed after the call, so an unknown key in an entry is
// an error naming that entry.
template <typename F>
void ForEachItem(YamlMap& root, const std::string& key, bool non_empty, const std::string& expected,
                 F item) {
  const YAML::Node list = root.Raw(key);
  if (!list.IsSequence() || (non_empty && list.size() == 0)) root.Fail(key, expected);
  for (size_t i = 0; i < list.size(); ++i) {
    YamlMap entry(list[i], root.file(), root.KeyPath(key) + "[" + std::to_string(i) + "]");
    item(entry, i);
    entry.Finish();
  }
}

// The designs of an ensemble (a non-empty list, else `expected`): each entry's label, unique
// among the designs, then fill(entry, design) for the rest of the design.
template <typename F>
std::vector<ensemble::DesignSpec> ForEachDesign(YamlMap& root, const std::string& expected,
                                                F fill) {
  std::vector<ensemble::DesignSpec> out;
  ForEachItem(root, "designs", true, expected, [&](YamlMap& d, size_t) {
    ensemble::DesignSpec ds;
    ds.label = d.String("label");
    for (const auto& prev : out) {
      if (prev.label == ds.label) d.Fail("label", "a label no other design has");
      if (DesignFileStem(prev.label) == DesignFileStem(ds.label))
        d.Fail("label", "a label whose file name no other design's has ('" + ds.label + "' and '" + prev.label +
                            "' both give " + DesignFileStem(ds.label) + ".svg)");
    }
    fill(d, ds);
    out.push_back(ds);
  });
  return out;
}

std::array<double, kPlantStates> ParseInitial(YamlMap m) {
  std::array<double, kPlantStates> x{};
  x[kW] = m.Number("w");
  x[kQ] = m.Number("q");
  x[kTheta] = m.Number("theta_deg") * kDegToRad;
  if (std::abs(x[kTheta]) >= std::numbers::pi / 2)
    m.Fail("theta_deg", "a pitch angle strictly between -90 and 90 deg");
  x[kZ] = m.Number("z");
  x[kXe] = m.Number("x_e");
  m.Finish();
  return x;
}

std::vector<sim::DepthCommand> ParseCommands(YamlMap& root, double t_end_s) {
  std::vector<sim::DepthCommand> out;
  ForEachItem(root, "depth_commands", true, "a list of {t_s, z_ft}, the first at t_s = 0",
              [&](YamlMap& c, size_t i) {
                sim::DepthCommand d{c.Number("t_s"), c.Number("z_ft")};
                if (i == 0 && d.t_start_s != 0) c.Fail("t_s", "0 for the first command");
                if (i > 0 && !(d.t_start_s > out.back().t_start_s && d.t_start_s < t_end_s))
                  c.Fail("t_s", "increasing command times inside the run");
                out.push_back(d);
              });
  return out;
}

// Relative spreads of rows w', q' (2 x cols) from a list of lists.
template <int Cols>
void ParseRows(YamlMap& m, const std::string& key, Eigen::Matrix<double, 2, Cols>* out) {
  *out = m.Matrix(key, 2, Cols);
}

SpreadSpec ParseMemberSpread(YamlMap m) {
  SpreadSpec s;
  s.distribution = m.Choice("distribution", {"normal", "uniform"}) == "normal"
                       ? SpreadDistribution::kNormal
                       : SpreadDistribution::kUniform;
  const bool blanket = m.Has("blanket");
  if (blanket && (m.Has("A") || m.Has("B")))
    m.Fail("blanket", "either one blanket spread or per-entry A and B, not both");
  if (blanket) {
    const double b = m.Number("blanket");
    const SpreadDistribution d = s.distribution;
    s = SpreadSpec::Blanket(d, b);
  } else {
    if (m.Has("A")) ParseRows<4>(m, "A", &s.A);
    if (m.Has("B")) ParseRows<2>(m, "B", &s.B);
  }
  s.trim = m.NumberOr("trim", 0.0);
  if (const std::string why = ensemble::ValidateSpread(s); !why.empty()) {
    const std::string key = why.rfind("trim", 0) == 0 ? "trim" : blanket ? "blanket" : why.substr(0, 1);
    m.Fail(key, "meaningful relative spreads: " + why);
  }
  m.Finish();
  return s;
}

std::vector<ensemble::PlantCase> ParseCases(YamlMap& root, bool periscope) {
  std::vector<ensemble::PlantCase> out;
  ForEachItem(root, "cases", true, "a list of plant cases {label, disturbance, spread}",
              [&](YamlMap& c, size_t) {
                ensemble::PlantCase pc;
                pc.label = c.String("label");
                for (const auto& prev : out)
                  if (prev.label == pc.label) c.Fail("label", "a label no other case has");
                if (!periscope) {  // periscope members: the loads are the design's trim and the sea
                  YamlMap d = c.Map("disturbance");
                  pc.F_d_ft_s2 = d.Number("F_d");
                  pc.M_d_rad_s2 = d.Number("M_d");
                  d.Finish();
                }
                pc.spread = ParseMemberSpread(c.Map("spread"));
                if (periscope && pc.spread.trim != 0)
                  c.Fail("spread",
                         "no trim spread in a periscope ensemble (the trim is a design variable)");
                out.push_back(pc);
              });
  return out;
}

ensemble::Variant ToVariant(YamlMap& ctrl_owner, const ControllerSpec& c) {
  if (c.law.family == LawFamily::kStateFeedback) return ensemble::Variant::kStateFeedback;
  if (c.variant == Variant::kBasic) return ensemble::Variant::kBasic;
  if (c.variant == Variant::kIntegral) return ensemble::Variant::kIntegral;
  if (c.variant == Variant::kLinear) return ensemble::Variant::kLinear;
  if (c.variant == Variant::kFeedforwardNonlinear) return ensemble::Variant::kFeedforwardNonlinear;
  ctrl_owner.Fail("controller", "variant basic, feedforward_nonlinear, integral or linear "
                                "(feedforward_linear is not available in ensembles)");
}

MimoDesignRef ParseMimoRef(YamlMap m) {
  MimoDesignRef r;
  if (m.Has("declared")) {
    YamlMap d = m.Map("declared");
    r.declared = ParseSmcController(d);
    const auto hf = m.Vector("H_F_klb", 2);
    r.declared.trim = {hf[0], hf[1]};
    r.design = "declared";
    m.Finish();
    return r;
  }
  r.table = m.Integer("table");
  if (r.table < 15 || r.table > 18) m.Fail("table", "15, 16, 17 (sliding mode) or 18 (full state)");
  if (r.table == 18) {
    const std::string sc = m.Choice("scheme", {"full_state", "full_state_feedforward", "full_state_integral"});
    r.scheme = *periscope::SchemeFromString(sc);
    r.design = m.Choice("design", {"initial", "optimised"});
  } else {
    r.scheme = r.table == 15 ? periscope::Scheme::kSmcBasic
               : r.table == 16 ? periscope::Scheme::kSmcFeedforward
                               : periscope::Scheme::kSmcIntegral;
    r.design = m.Choice("design", {"initial", "printed_optimised", "optimised"});
  }
  m.Finish();
  return r;
}

std::vector<ensemble::DesignSpec> ParseMimoDesigns(YamlMap& root, std::vector<MimoDesignRef>* refs) {
  return ForEachDesign(root, "a list of designs {label, mimo: {...}}",
                       [&](YamlMap& d, ensemble::DesignSpec& ds) {
                         ds.variant = ensemble::Variant::kMimo;
                         refs->push_back(ParseMimoRef(d.Map("mimo")));
                       });
}

ensemble::PeriscopeSetup ParsePeriscopeSetup(YamlMap& m, const Scenario& s, PeriscopeEnsembleSpec* spec) {
  namespace fs = std::filesystem;
  const std::string from = m.String("summary_from");
  const fs::path p(from);
  const std::string path = p.is_absolute() ? from
                           : (fs::path(s.file).parent_path() / p).lexically_normal().string();
  spec->summary = LoadNamedScenario(path, Kind::kComparisonSummary, m, "summary_from").Spec<SummaryScenario>();
  spec->case_name = m.Choice("case", {"ss3_head", "ss3_beam", "ss4_head", "ss4_beam"});
  ensemble::PeriscopeSetup setup;
  bool found = false;
  for (const periscope::Case& c : spec->summary.sea.cases)
    if (c.name == spec->case_name) setup.sea = c, found = true;
  if (!found) m.Fail("case", "a case of " + spec->summary.sea.file);
  setup.sea_per_member = m.BoolOr("sea_per_member", true);
  setup.vectorised_loads = ChoiceOr(m, "wave_loads", {"libm", "vectorised"}, "libm") == "vectorised";
  setup.phases_only = ChoiceOr(m, "sea_redraw", {"realisation", "phases"}, "realisation") == "phases";
  if (setup.phases_only && !setup.sea_per_member)
    m.Fail("sea_redraw", "realisation when sea_per_member is false (phases are redrawn per member)");
  if (m.Has("protocol")) {
    YamlMap pr = m.Map("protocol");
    setup.protocol = ParsePeriscopeProtocol(pr);
  } else {
    setup.protocol = spec->summary.sources[0].setup.reporting;  // Table 15's reporting protocol
  }
  if (m.Has("approach")) {
    YamlMap a = m.Map("approach");
    setup.approach_spec = ParseApproach(a);
    setup.approach = true;
  }
  m.Finish();
  return setup;
}

std::vector<ensemble::DesignSpec> ParseDesigns(YamlMap& root, const SuboffModel& model) {
  return ForEachDesign(
      root, "a list of designs {label, controller[, eta_over_eta_crit]}",
      [&](YamlMap& d, ensemble::DesignSpec& ds) {
        YamlMap ctrl = d.Map("controller");
        const ControllerSpec c = ParseController(ctrl, model);
        ds.law = c.law;
        ds.variant = ToVariant(d, c);
        if (d.Has("eta_over_eta_crit")) {
          ds.eta_over_eta_crit = d.Number("eta_over_eta_crit");
          if (ds.eta_over_eta_crit < 0) d.Fail("eta_over_eta_crit", "a non-negative ratio");
          if (c.law.family != LawFamily::kSlidingMode || c.law.planes != std::vector<int>{kStern})
            d.Fail("eta_over_eta_crit", "a stern-plane sliding mode controller (Eq. 179)");
        }
        if (ds.variant == ensemble::Variant::kFeedforwardNonlinear && !(ds.eta_over_eta_crit > 0))
          d.Fail("eta_over_eta_crit",
                 "a positive ratio with feedforward: S_f (Eq. 190) divides by eta");
      });
}

ensemble::MetricOptions ParseMetrics(YamlMap m, double* required, double t_end_s) {
  ensemble::MetricOptions o;
  o.window_from_s = m.Number("window_from_s");
  if (!(o.window_from_s >= 0 && o.window_from_s < t_end_s))
    m.Fail("window_from_s", "a start of the evaluation window inside the run");
  o.within_band_ft = m.Number("within_band_ft");
  if (!(o.within_band_ft > 0)) m.Fail("within_band_ft", "a positive band in ft");
  *required = m.Number("within_required_fraction");
  if (!(*required > 0 && *required <= 1))
    m.Fail("within_required_fraction", "a fraction of time with 0 < f <= 1");
  o.reach_band_ft = m.NumberOr("reach_band_ft", 1.0);
  if (!(o.reach_band_ft > 0)) m.Fail("reach_band_ft", "a positive band in ft");
  if (m.Has("broach_depth_ft")) o.broach_depth_ft = m.Number("broach_depth_ft");
  o.settle_window_s = m.Number("settle_window_s");
  if (!(o.settle_window_s > 0 && o.settle_window_s < t_end_s))
    m.Fail("settle_window_s", "a positive window shorter than the run");
  o.settle_band_ft = m.Number("settle_band_ft");
  if (!(o.settle_band_ft > 0)) m.Fail("settle_band_ft", "a positive band in ft");
  o.divergence_ft = m.Number("divergence_ft");
  if (!(o.divergence_ft > 0)) m.Fail("divergence_ft", "a positive depth error in ft");
  m.Finish();
  return o;
}

void CheckLabel(YamlMap& c, const std::string& key, const std::string& label,
                const std::vector<ensemble::DesignSpec>& designs) {
  for (const auto& ds : designs)
    if (ds.label == label) return;
  c.Fail(key, "labels of the ensemble's designs, got '" + label + "'");
}

std::vector<ClaimSpec> ParseComparisons(YamlMap& root,
                                             const std::vector<ensemble::DesignSpec>& designs) {
  std::vector<ClaimSpec> out;
  if (!root.Has("comparisons")) return out;
  ForEachItem(root, "comparisons", false, "a list of {text, quantity, design, against, at_least}",
              [&](YamlMap& c, size_t) {
                ClaimSpec cmp;
                cmp.kind = ensemble::ClaimKind::kPairedLower;
                cmp.text = c.String("text");
                cmp.metric = *ensemble::MetricNamed(c.Choice("quantity", ensemble::AggregatedMetricNames()));
                cmp.design = c.String("design");
                CheckLabel(c, "design", cmp.design, designs);
                cmp.designs = c.Strings("against");
                for (const std::string& b : cmp.designs) {
                  CheckLabel(c, "against", b, designs);
                  if (b == cmp.design) c.Fail("against", "designs other than `design`");
                }
                cmp.at_least = c.Number("at_least");
                if (!(cmp.at_least > 0 && cmp.at_least < 1))
                  c.Fail("at_least", "a probability with 0 < p < 1");
                out.push_back(cmp);
              });
  return out;
}

std::vector<ClaimSpec> ParseClaims(YamlMap& root, const std::vector<ensemble::DesignSpec>& designs,
                                   bool approach) {
  std::vector<ClaimSpec> out;
  if (!root.Has("claims")) return out;
  ForEachItem(root, "claims", false, "a list of {text, quantity, at_least, designs}",
              [&](YamlMap& c, size_t) {
                ClaimSpec claim;
                claim.text = c.String("text");
                using ensemble::ClaimQuantity;
                claim.quantity =
                    *ensemble::ClaimQuantityNamed(c.Choice("quantity", ensemble::ClaimQuantityNames()));
                if (claim.quantity == ClaimQuantity::kNoOvershoot && !approach)
                  c.Fail("quantity",
                         "settled, within, not_diverged or not_broached (no_overshoot needs "
                         "periscope.approach)");
                if (claim.quantity == ClaimQuantity::kSettled && approach)
                  c.Fail("quantity",
                         "no_overshoot, within, not_diverged or not_broached for an approach (a "
                         "boat in waves never settles)");
                claim.at_least = c.Number("at_least");
                if (!(claim.at_least > 0 && claim.at_least <= 1))
                  c.Fail("at_least", "a probability with 0 < p <= 1");
                claim.designs = c.Strings("designs");
                for (const std::string& d : claim.designs) {
                  bool known = false;
                  for (const auto& ds : designs) known = known || ds.label == d;
                  if (!known)
                    c.Fail("designs", "labels of the ensemble's designs, got '" + d + "'");
                }
                out.push_back(claim);
              });
  return out;
}

}  // namespace

template <>
EnsembleSpec ParseSpec<EnsembleSpec>(const Scenario& s, YamlMap& scenario_root) {
  YamlMap root = scenario_root.Map("ensemble");
  EnsembleSpec spec;
  ensemble::EnsemblePlan& p = spec.plan;
  p.nominal = s.model;
  const int members = root.Integer("members");
  if (members < 1 || members > 10'000'000) root.Fail("members", "a member count in [1, 10^7]");
  p.members = static_cast<std::uint64_t>(members);
  p.seed = root.Unsigned("seed");
  const int full = root.Integer("full_size_members");
  if (full < members) root.Fail("full_size_members", "at least `members`");
  spec.full_size_members = static_cast<std::uint64_t>(full);
  const bool periscope = root.Has("periscope");
  if (periscope) {  // the run length, start and commands are the periscope protocol's
    YamlMap pm = root.Map("periscope");
    auto setup = std::make_shared<ensemble::PeriscopeSetup>(ParsePeriscopeSetup(pm, s, &spec.periscope));
    spec.periscope.enabled = true;
    spec.periscope.setup = *setup;
    p.periscope = setup;
    p.integrator = ensemble::PeriscopeIntegrator(*setup);
  } else {
    {
      YamlMap sim = root.Map("simulation");
      p.integrator = ParseIntegrator(sim, &spec.limits);
      sim.Finish();
    }
    p.initial_plant = ParseInitial(root.Map("initial_state"));
    if (root.Has("depth_commands")) p.depth_commands = ParseCommands(root, p.integrator.t_end_s);
    else p.depth_commands = {sim::DepthCommand{0.0, 0.0}};
  }
  p.metrics = ParseMetrics(root.Map("metrics"), &spec.within_required_fraction, p.integrator.t_end_s);
  p.member_critical_gain = root.BoolOr("member_critical_gain", false);
  if (periscope && p.member_critical_gain)
    root.Fail("member_critical_gain", "false in a periscope ensemble (Eq. 179 is a stern-plane gain)");
  p.cases = ParseCases(root, periscope);
  std::vector<std::string> case_labels;
  for (const ensemble::PlantCase& c : p.cases) case_labels.push_back(c.label);
  spec.diagram_case = ChoiceOr(root, "diagram_case", case_labels, case_labels.front());
  p.designs = periscope ? ParseMimoDesigns(root, &spec.periscope.designs) : ParseDesigns(root, s.model);
  const bool approach = periscope && spec.periscope.setup.approach;
  spec.claims = ParseClaims(root, p.designs, approach);
  spec.comparisons = ParseComparisons(root, p.designs);
  if (const std::string why = EnsembleSizeProblem(spec, p.members); !why.empty())
    root.Fail("members", why);
  root.Finish();
  return spec;
}

std::string EnsembleSizeProblem(const EnsembleSpec& spec, std::uint64_t members) {
  const ensemble::EnsemblePlan& p = spec.plan;
  return smc::EnsembleSizeProblem(spec.limits, p.integrator.t_end_s, p.integrator.sample_dt_s,
                                  members, p.cases.size() * p.designs.size());
}

}  // namespace smc::scenario
