#pragma once
// The scenario kinds (the `kind:` key). Kind k is the k-th alternative of KindSpec
// (scenario.h); scenarios/README.md says how to add one.
#include <string>
#include <vector>

namespace smc {
class YamlMap;  // pipeline/common/strict_yaml.h
}

namespace smc::scenario {

enum class Kind {
  kSteadyState,        // Tables 13-14              steady_state_spec.h
  kControlLaws,        // Eq. 186-217               control_laws_spec.h
  kGainAudit,          // Tables 15-17: K^T, eig    gain_audit_spec.h
  kSimulation,         // Figures 28-33             simulation_spec.h
  kApproach,           // Figures 35-36             periscope_spec.h
  kOptimisation,       // Tables 15-17, Fig. 37-39  optimisation_spec.h
  kComparisonSummary,  // Table 18                  optimisation_spec.h
  kEnsemble,           // Monte Carlo over plants   ensemble_spec.h (docs/robustness.md)
  kBlockDiagram,       // Figures 27, 34            diagram_spec.h (pipeline/diagram/)
  kSeaStudy,           // the sea of Tables 15-18   sea_study_spec.h (docs/sea_study.md)
};

// The `kind:` spelling, e.g. "steady_state".
std::string ToString(Kind kind);
// Every spelling, in enum order.
const std::vector<std::string>& KindNames();

struct Scenario;
// The parser of one kind's sections: reads them from the scenario's root mapping (whose
// common keys name, kind, description, model, reference, compare are read already, and
// which LoadScenario finishes: a key no parser read is an error). `header` has every field
// but `spec` set. Each spec header declares its specialisation.
template <class Spec>
Spec ParseSpec(const Scenario& header, YamlMap& root);

}  // namespace smc::scenario
