#pragma once
// `kind: control_laws` (Eq. 186-187, 201-202, 216-217; scenarios/README.md): printed laws
// re-derived from A, B, Q and compared with the reference's printed ones.
#include <string>
#include <vector>

#include "pipeline/design/law_builder.h"
#include "pipeline/scenario/kind.h"

namespace smc::scenario {

struct DesignCase {
  std::string name;
  std::string equations;  // e.g. "Eq. 186-187"
  design::LawRequest law;
  std::string printed;    // reference key: control_laws.NAME or tableNN.STAGE.CASE
  double tolerance_percent = 2.0;
};

struct ControlLawsSpec {
  static constexpr Kind kKind = Kind::kControlLaws;
  std::vector<DesignCase> designs;
};

// designs: [{name, equations, planes, integral, law, printed, tolerance_percent}, ...];
// the scenario needs a `reference` (the printed laws).
template <>
ControlLawsSpec ParseSpec<ControlLawsSpec>(const Scenario& header, YamlMap& root);

}  // namespace smc::scenario
