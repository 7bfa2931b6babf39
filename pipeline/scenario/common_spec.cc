#include "pipeline/scenario/common_spec.h"

#include <algorithm>
#include <array>
#include <filesystem>

#include "pipeline/common/strict_yaml.h"
#include "pipeline/compare/reference.h"
#include "pipeline/scenario/yaml_defaults.h"

namespace smc::scenario {
namespace {

const std::vector<std::string> kVariantNames = {"basic", "feedforward_nonlinear",
                                                "feedforward_linear", "integral", "linear"};

}  // namespace

std::string ToString(Variant variant) { return kVariantNames[static_cast<std::size_t>(variant)]; }

bool IsFeedforward(Variant variant) {
  return variant == Variant::kFeedforwardNonlinear || variant == Variant::kFeedforwardLinear;
}

std::string ToString(LawFamily family) {
  return family == LawFamily::kStateFeedback ? "state_feedback" : "sliding_mode";
}

Variant ParseVariant(YamlMap& map, const std::string& key, const std::vector<Variant>& allowed) {
  std::vector<std::string> names;
  for (Variant v : allowed) names.push_back(ToString(v));
  const std::string name = map.Choice(key, names);
  for (Variant v : allowed)
    if (ToString(v) == name) return v;
  return allowed.front();  // unreachable: Choice accepts only the names above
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
  using design::LawSource;
  const std::vector<LawSource> sources =
      state_feedback ? std::vector<LawSource>{LawSource::kLqr, LawSource::kPrinted}
                     : std::vector<LawSource>{LawSource::kPrinted, LawSource::kUtkinLqr,
                                              LawSource::kUtkinPlacement};
  std::vector<std::string> names;
  for (LawSource s : sources) names.push_back(design::ToString(s));
  design::LawSpec spec;
  const std::string source = law.Choice("source", names);
  for (LawSource s : sources)
    if (design::ToString(s) == source) spec.source = s;
  if (spec.source == LawSource::kPrinted) {
    if (!state_feedback) spec.S_T = law.Matrix("S_T", m, n);
    if (law.Has("K") || state_feedback) spec.K = law.Matrix("K", m, n);
  } else if (spec.source == LawSource::kUtkinLqr || spec.source == LawSource::kLqr) {
    spec.Q_diag = law.Vector("Q_diag", n);
    for (double q : spec.Q_diag)
      if (q < 0) law.Fail("Q_diag", "non-negative weights");
    if (spec.source == LawSource::kLqr) {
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

ControllerSpec ParseController(YamlMap& ctrl, const SuboffModel& model) {
  ControllerSpec c;
  const bool sf = ctrl.Choice("family", {"sliding_mode", "state_feedback"}) == "state_feedback";
  c.law.family = sf ? LawFamily::kStateFeedback : LawFamily::kSlidingMode;
  c.variant = ParseVariant(ctrl, "variant",
                           {Variant::kBasic, Variant::kFeedforwardNonlinear,
                            Variant::kFeedforwardLinear, Variant::kIntegral, Variant::kLinear});
  c.law.planes = ParsePlanes(ctrl);
  c.law.integral = c.variant == Variant::kIntegral;
  const int n = c.law.integral ? 5 : 4;
  const int m = static_cast<int>(c.law.planes.size());
  YamlMap law = ctrl.Map("law");
  c.law.spec = ParseLaw(law, n, m, sf);
  if (!sf) {
    c.law.phi = ctrl.Vector("phi", m);
    for (double p : c.law.phi)
      if (p <= 0) ctrl.Fail("phi", "positive boundary-layer thicknesses");
  }
  c.law.eta = VectorOr(ctrl, "eta", std::vector<double>(m, 0.0));
  for (double e : c.law.eta)
    if (e < 0) ctrl.Fail("eta", "non-negative switching gains");
  c.law.delta_max_rad = ctrl.NumberOr("delta_max_rad", model.delta_max_rad);
  if (c.law.delta_max_rad <= 0) ctrl.Fail("delta_max_rad", "a positive plane limit in rad");
  ctrl.Finish();
  return c;
}

Disturbance ParseDisturbance(YamlMap map) {
  Disturbance d;
  d.F_d_ft_s2 = map.Number("F_d");
  d.M_d_rad_s2 = map.Number("M_d");
  map.Finish();
  return d;
}

Comparison ParseCompare(YamlMap map, const compare::Reference& reference) {
  Comparison c;
  c.table = map.String("table");
  if (!reference.Has(c.table + ".columns"))
    map.Fail("table", "a table of " + reference.file() + " with columns, e.g. table13 (got '" + c.table + "')");
  // The keys a tolerance may be given for: the table's columns but the first (the row's
  // key) and its single numbers (eta_crit); any other key is a misspelling, never a default.
  std::vector<std::string> allowed;
  const YAML::Node columns = reference.At(c.table + ".columns");
  for (std::size_t i = 1; columns.IsSequence() && i < columns.size(); ++i) allowed.push_back(columns[i].Scalar());
  for (const auto& kv : reference.At(c.table))
    if (kv.second.IsScalar() && kv.first.Scalar() != "columns") allowed.push_back(kv.first.Scalar());
  std::string listed;
  for (const auto& a : allowed) listed += (listed.empty() ? "" : ", ") + a;
  YamlMap tol = map.Map("tolerance_percent");
  for (const auto& kv : tol.node()) {
    const std::string key = kv.first.Scalar();
    if (std::find(allowed.begin(), allowed.end(), key) == allowed.end())
      tol.Fail(key, "a quantity of " + c.table + " (" + listed + "), got the unknown key '" + key + "'");
    const double v = tol.Number(key);
    if (v < 0) tol.Fail(key, "a non-negative tolerance in percent");
    c.tolerance[key] = v;
  }
  tol.Finish();
  map.Finish();
  return c;
}

std::string RelativeToScenario(const std::string& scenario_file, const std::string& path) {
  namespace fs = std::filesystem;
  const fs::path p(path);
  if (p.is_absolute()) return p.lexically_normal().string();
  return (fs::path(scenario_file).parent_path() / p).lexically_normal().string();
}

}  // namespace smc::scenario
