#pragma once
// Scenario files (scenarios/*.yaml, format in scenarios/README.md): what to compute, loaded
// strictly, once, into an immutable Scenario. The keys every kind has are fields here; the
// kind's own sections are parsed at load time into one typed spec, an alternative of
// KindSpec, which the kind's job receives (pipeline/runner/job.h dispatches by type).
// Paths inside a scenario are relative to the scenario file. Every defaulted key is
// written back into `resolved()`, which the reports store beside their numbers.
//
// Adding a kind (scenarios/README.md, "Adding a kind"): an enum value in kind.h (and its
// spelling in scenario.cc), a spec struct with `static constexpr Kind kKind` and its parser
// `ParseSpec<NewSpec>` (kind.h) in pipeline/scenario/NAME_spec.{h,cc},
// the struct appended to KindSpec below, and a job (runner/job.h).
#include <memory>
#include <nlohmann/json_fwd.hpp>
#include <optional>
#include <stdexcept>
#include <string>
#include <variant>

#include "models/suboff_model.h"
#include "pipeline/scenario/common_spec.h"
#include "pipeline/scenario/control_laws_spec.h"
#include "pipeline/scenario/diagram_spec.h"
#include "pipeline/scenario/ensemble_spec.h"
#include "pipeline/scenario/gain_audit_spec.h"
#include "pipeline/scenario/kind.h"
#include "pipeline/scenario/optimisation_spec.h"
#include "pipeline/scenario/periscope_spec.h"
#include "pipeline/scenario/sea_study_spec.h"
#include "pipeline/scenario/simulation_spec.h"
#include "pipeline/scenario/steady_state_spec.h"

namespace smc::compare {
class Reference;  // pipeline/compare/reference.h
}

namespace smc::scenario {

// In the order of Kind (checked at compile time in scenario.cc).
using KindSpec = std::variant<SteadyStateSpec, ControlLawsSpec, AuditSpec, SimulationSpec,
                              ApproachScenario, OptimisationScenario, SummaryScenario,
                              EnsembleSpec, DiagramSpec, SeaStudySpec>;

struct Scenario {
  std::string name;
  std::string description;
  std::string file;
  std::string model_file;
  std::string reference_file;  // "" when the scenario has none
  // reference_file parsed, once, at load (null when there is none): the jobs read the
  // published numbers from here instead of parsing the file again.
  std::shared_ptr<const compare::Reference> reference_tables;
  SuboffModel model;
  std::optional<Comparison> compare;
  KindSpec spec;  // the kind's sections, parsed

  Kind kind() const { return static_cast<Kind>(spec.index()); }
  // The scenario as run: the file's keys with every default filled in, paths resolved.
  const nlohmann::json& resolved() const;
  // The published tables of reference_file; InputError (naming the scenario file and the key
  // `reference`) when the scenario has none.
  const compare::Reference& reference() const;
  // The spec of kind T; std::logic_error when the scenario is of another kind.
  template <class T>
  const T& Spec() const {
    if (const T* p = std::get_if<T>(&spec)) return *p;
    throw std::logic_error("scenario " + file + " is of kind " + ToString(kind()) + ", not " +
                           ToString(T::kKind));
  }

  std::shared_ptr<const nlohmann::json> resolved_json;  // set by LoadScenario
  // The text of a scenario given in memory (LoadScenarioText), null for a file: what a job
  // that reads the scenario's printed digits (steady_state/rounding.h) reads instead of `file`.
  std::shared_ptr<const std::string> source_text;
};

// Throws InputError (file, key, line, expectation) on any defect.
Scenario LoadScenario(const std::string& path);
// The same rules for a scenario already in memory (YAML or JSON text; the Python module's
// scenarios given as dicts): `path` names it in messages, and its folder is the one the
// scenario's relative paths (model, reference, sources) are resolved against; no file is read
// at `path` itself.
Scenario LoadScenarioText(const std::string& text, const std::string& path);

// LoadScenario(path) for a scenario named by another one's `key` (sources, sea_from): an
// InputError at that key when it is not of kind `kind`.
// Any scenario that another names (diagram.of, sea_from, sources, summary_from) is loaded
// through LoadReferencedScenario: a chain of references that comes back to a scenario
// being loaded is an InputError at `key` of `from`, naming the chain
// ("a.yaml -> b.yaml -> a.yaml"); so is a chain deeper than kMaxScenarioReferences.
inline constexpr int kMaxScenarioReferences = 16;
Scenario LoadReferencedScenario(const std::string& path, YamlMap& from, const std::string& key);
Scenario LoadNamedScenario(const std::string& path, Kind kind, YamlMap& from, const std::string& key);

}  // namespace smc::scenario
