#pragma once
// The `ensemble:` section of a `kind: ensemble` scenario (format in
// scenarios/README_ensemble.md), parsed strictly into the ensemble stage's plan
// (pipeline/ensemble/ensemble.h) plus what the report needs.
#include <cstdint>
#include <string>

#include "pipeline/ensemble/ensemble.h"
#include "pipeline/scenario/scenario.h"

namespace smc::scenario {

struct EnsembleSpec {
  ensemble::EnsemblePlan plan;
  double within_required_fraction = 0.95;  // "within +-1 ft" means at least this fraction of time
  std::uint64_t full_size_members = 0;     // the study's intended size (documented command)
};

// Throws InputError (file, key, line, expectation) on any defect, including a spread that
// is negative or too wide (member_plant.h ValidateSpread).
EnsembleSpec ParseEnsembleSpec(const Scenario& s);

}  // namespace smc::scenario
