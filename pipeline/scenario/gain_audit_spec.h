#pragma once
// `kind: gain_audit` (Tables 15-17; scenarios/README.md): K^T and the sliding-surface
// eigenvalues recomputed from every printed surface of the reference.
#include <string>
#include <vector>

#include "pipeline/scenario/kind.h"

namespace smc::scenario {

struct AuditSpec {
  static constexpr Kind kKind = Kind::kGainAudit;
  std::vector<std::string> tables;  // drawn from table15, table16, table17
  double K_tolerance_percent = 0.5;
  double eigenvalue_tolerance = 0.001;
};

// audit: {tables, K_tolerance_percent, eigenvalue_tolerance}; the scenario needs a
// `reference` (the printed surfaces under audit).
template <>
AuditSpec ParseSpec<AuditSpec>(const Scenario& header, YamlMap& root);

}  // namespace smc::scenario
