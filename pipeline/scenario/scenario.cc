#include "pipeline/scenario/scenario.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "models/model_loader.h"
#include "pipeline/common/input_error.h"
#include "pipeline/compare/reference.h"
#include "pipeline/common/strict_yaml.h"

namespace smc::scenario {
namespace fs = std::filesystem;

namespace {

static_assert(std::variant_size_v<KindSpec> == static_cast<std::size_t>(Kind::kSeaStudy) + 1,
              "KindSpec has one alternative per Kind");

// YAML -> JSON (numbers stay numbers, .inf stays a string).
nlohmann::json YamlToJson(const YAML::Node& node) {
  if (!node.IsDefined() || node.IsNull()) return nullptr;
  if (node.IsScalar()) {
    const std::string& s = node.Scalar();
    if (node.Tag() == "!") return s;  // quoted
    if (s == "true") return true;
    if (s == "false") return false;
    try {
      size_t used = 0;
      const double v = std::stod(s, &used);
      // A whole number past 2^53 (a seed) stays exact.
      if (used == s.size() && v > 9007199254740992.0 && s.find_first_not_of("0123456789") == std::string::npos)
        return static_cast<std::uint64_t>(std::stoull(s));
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

// The parser of the kind's spec: the I-th alternative of KindSpec parses kind I.
template <std::size_t I = 0>
KindSpec ParseKindSpec(Kind kind, const Scenario& header, YamlMap& root) {
  if constexpr (I < std::variant_size_v<KindSpec>) {
    using T = std::variant_alternative_t<I, KindSpec>;
    static_assert(T::kKind == static_cast<Kind>(I), "KindSpec lists the specs in Kind order");
    if (kind == T::kKind) return KindSpec(std::in_place_index<I>, ParseSpec<T>(header, root));
    return ParseKindSpec<I + 1>(kind, header, root);
  } else {
    throw std::logic_error("ParseKindSpec: kind without a spec");
  }
}

Kind ParseKind(YamlMap& root) {
  const std::string name = root.Choice("kind", KindNames());
  for (std::size_t i = 0; i < KindNames().size(); ++i)
    if (KindNames()[i] == name) return static_cast<Kind>(i);
  return Kind::kSteadyState;  // unreachable: Choice accepts only KindNames()
}

// The keys every kind has: name, kind (returned), description, model, reference, compare.
Kind ParseCommon(YamlMap& root, const std::string& path, Scenario& s) {
  s.file = path;
  s.name = root.PathComponent("name");
  if (s.name == "index.md")
    root.Fail("name", "a name other than index.md (reproduce writes the reports' index as <out>/index.md)");
  const Kind kind = ParseKind(root);
  s.description = root.String("description");
  s.model_file = RelativeToScenario(path, root.String("model"));
  try {
    s.model = LoadModel(s.model_file);
  } catch (const InputError& e) {
    throw InputError(path, "model", root.LineOf("model"),
                     "a valid model file; " + std::string(e.what()));
  }
  if (root.Has("reference")) {
    s.reference_file = RelativeToScenario(path, root.String("reference"));
    if (!fs::exists(s.reference_file))
      root.Fail("reference", "an existing reference file, '" + s.reference_file + "' is missing");
    s.reference_tables = std::make_shared<const compare::Reference>(s.reference_file);
  } else {
    root.StringOr("reference", "");  // resolved shows that there is none
  }
  if (root.Has("compare")) {
    if (s.reference_file.empty()) root.Fail("reference", "a reference file to compare against");
    s.compare = ParseCompare(root.Map("compare"), *s.reference_tables);
  }
  return kind;
}

// root.Finish(), with a top-level key no parser read named as a section of another kind.
void FinishRoot(const YamlMap& root, Kind kind) {
  try {
    root.Finish();
  } catch (const InputError& e) {
    std::string expected = e.expected();
    const std::string unknown = "unknown key ";
    if (expected.rfind(unknown, 0) == 0) expected = expected.substr(unknown.size());
    throw InputError(e.file(), e.key(), e.line(),
                     "a section of kind " + ToString(kind) + " " + expected);
  }
}

}  // namespace

const std::vector<std::string>& KindNames() {
  static const std::vector<std::string> names = {"steady_state", "control_laws", "gain_audit",
                                                 "simulation",   "approach",     "optimisation",
                                                 "comparison_summary", "ensemble",
                                                 "block_diagram", "sea_study"};
  return names;
}

std::string ToString(Kind kind) { return KindNames().at(static_cast<std::size_t>(kind)); }

const nlohmann::json& Scenario::resolved() const {
  static const nlohmann::json empty = nlohmann::json::object();
  return resolved_json ? *resolved_json : empty;
}

const compare::Reference& Scenario::reference() const {
  if (!reference_tables) throw InputError(file, "reference", 0, "a reference file with the published tables");
  return *reference_tables;
}

namespace {

// The scenarios being loaded on this thread, outermost first (their canonical paths).
thread_local std::vector<std::string> loading;

std::string Canonical(const std::string& path) {
  std::error_code ec;
  const fs::path p = fs::weakly_canonical(fs::path(path), ec);
  return ec ? fs::absolute(path).lexically_normal().string() : p.string();
}

// Marks `path` as being loaded for the lifetime of the object.
class Loading {
 public:
  explicit Loading(const std::string& path) { loading.push_back(Canonical(path)); }
  ~Loading() { loading.pop_back(); }
  Loading(const Loading&) = delete;
  Loading& operator=(const Loading&) = delete;
};

}  // namespace

Scenario LoadReferencedScenario(const std::string& path, YamlMap& from, const std::string& key) {
  const std::string canonical = Canonical(path);
  const auto again = std::find(loading.begin(), loading.end(), canonical);
  if (again != loading.end()) {
    std::string chain;
    for (auto it = again; it != loading.end(); ++it) chain += fs::path(*it).filename().string() + " -> ";
    from.Fail(key, "a scenario that does not refer back to one being loaded (a cycle: " + chain +
                       fs::path(canonical).filename().string() + ")");
  }
  if (loading.size() > static_cast<std::size_t>(kMaxScenarioReferences))
    from.Fail(key, "scenario references at most " + std::to_string(kMaxScenarioReferences) + " deep");
  return LoadScenario(path);
}

namespace {

// A scenario from its parsed document (LoadScenario, LoadScenarioText).
Scenario FromDocument(YAML::Node doc, const std::string& path) {
  const Loading guard(path);
  YamlMap root(doc, path, "");
  Scenario s;
  const Kind kind = ParseCommon(root, path, s);
  s.spec = ParseKindSpec(kind, s, root);
  FinishRoot(root, kind);
  // The parsers wrote every default they used into `doc` (yaml_defaults.h).
  nlohmann::json resolved = YamlToJson(doc);
  resolved["model"] = s.model_file;
  if (!s.reference_file.empty()) resolved["reference"] = s.reference_file;
  s.resolved_json = std::make_shared<const nlohmann::json>(std::move(resolved));
  return s;
}

}  // namespace

Scenario LoadScenario(const std::string& path) { return FromDocument(LoadYamlFile(path), path); }

Scenario LoadScenarioText(const std::string& text, const std::string& path) {
  Scenario s = FromDocument(ParseYamlText(text, path), path);
  s.source_text = std::make_shared<const std::string>(text);
  return s;
}

Scenario LoadNamedScenario(const std::string& path, Kind kind, YamlMap& from, const std::string& key) {
  Scenario s = LoadReferencedScenario(path, from, key);
  if (s.kind() != kind)
    from.Fail(key, "a scenario of kind " + ToString(kind) + ", '" + path + "' is of kind " +
                       ToString(s.kind()));
  return s;
}

}  // namespace smc::scenario
