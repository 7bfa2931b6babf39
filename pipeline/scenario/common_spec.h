#pragma once
// Scenario sections shared by several kinds (scenarios/README.md): the `controller:` law,
// the constant `disturbance:` and the `compare:` block. The parsers are strict (an unknown,
// missing or out-of-range key is an InputError naming file, key, line and expectation); a
// key left out is written back with its default into the document `resolved` comes from.
#include <map>
#include <string>
#include <vector>

#include "models/suboff_model.h"
#include "pipeline/design/law_builder.h"

namespace smc {
class YamlMap;  // pipeline/common/strict_yaml.h (only the parsers' .cc files need it)
}

namespace smc::compare {
class Reference;  // pipeline/compare/reference.h
}

namespace smc::scenario {

// `controller.variant`: basic (Eq. 150-152), feedforward_nonlinear (S_f of Eq. 190 from the
// consistent steady state), feedforward_linear (S_f = G_F F_d + G_M M_d, Eq. 191-193),
// integral (Eq. 194-203, five states), linear (eta = 0: the linear part alone).
enum class Variant { kBasic, kFeedforwardNonlinear, kFeedforwardLinear, kIntegral, kLinear };
std::string ToString(Variant variant);
bool IsFeedforward(Variant variant);

// `controller.family`.
std::string ToString(LawFamily family);

struct ControllerSpec {
  design::LawRequest law;  // planes, integral, law spec, phi, eta, delta_max, family
  Variant variant = Variant::kBasic;
};

struct Disturbance {
  double F_d_ft_s2 = 0.0;
  double M_d_rad_s2 = 0.0;
};

struct Comparison {
  std::string table;                        // key in the reference file, e.g. table13
  std::map<std::string, double> tolerance;  // per column: percent (or absolute, see README)
};

// `key` as one of `allowed` (by spelling), else an error listing them.
Variant ParseVariant(YamlMap& map, const std::string& key, const std::vector<Variant>& allowed);
// controller: {family, variant, planes, law, phi, eta (opt.), delta_max_rad (opt.)}; finished.
ControllerSpec ParseController(YamlMap& map, const SuboffModel& model);
// disturbance: {F_d, M_d}; finished.
Disturbance ParseDisturbance(YamlMap map);
// compare: {table, tolerance_percent: {column: percent}}; finished. `table` must be a table of
// `reference` and every tolerance key one of its quantities (an unknown key is an error).
Comparison ParseCompare(YamlMap map, const compare::Reference& reference);
// planes: [stern] or [bow, stern] (kBow / kStern).
std::vector<int> ParsePlanes(YamlMap& map);
// law: {source, ...} for n states and m planes (scenarios/README.md); finished.
design::LawSpec ParseLaw(YamlMap& law, int n, int m, bool state_feedback);
// `path` as written in the scenario file `scenario_file`: itself when absolute, else relative
// to the scenario's folder (lexically normal).
std::string RelativeToScenario(const std::string& scenario_file, const std::string& path);

}  // namespace smc::scenario
