#pragma once
// The `ensemble:` section of a `kind: ensemble` scenario (format in
// scenarios/README_ensemble.md), parsed strictly into the ensemble stage's plan
// (pipeline/ensemble/ensemble.h) plus what the report needs.
#include <cstdint>
#include <string>

#include "pipeline/common/resource_bounds.h"
#include "pipeline/ensemble/ensemble.h"
#include "pipeline/scenario/common_spec.h"
#include "pipeline/scenario/kind.h"

namespace smc::scenario {

// A claim of the chapter checked against a probability of the ensemble, per case and design:
// it holds when the Wilson 95 % interval of P(quantity) lies at or above `at_least`, fails
// when it lies below, and is undecided at this member count otherwise.
struct ClaimSpec {
  std::string text;                  // the chapter's words
  std::string quantity;              // settled | within | not_diverged | not_broached
  double at_least = 0.9;
  std::vector<std::string> designs;  // design labels the claim is about
};

struct EnsembleSpec {
  static constexpr Kind kKind = Kind::kEnsemble;
  ensemble::EnsemblePlan plan;
  double within_required_fraction = 0.95;  // "within +-1 ft" means at least this fraction of time
  std::uint64_t full_size_members = 0;     // the study's intended size (documented command)
  std::vector<ClaimSpec> claims;
  RunLimits limits;  // of ensemble.simulation (limit_samples, limit_steps)
};

// Throws InputError (file, key, line, expectation) on any defect, including a spread that
// is negative or too wide (member_plant.h ValidateSpread).
// An ensemble past its resource bounds (resource_bounds.h: members x cases x designs runs
// of duration / sample step samples, and their memory) is refused at `members`.
// Reads the root's `ensemble` section.
template <>
EnsembleSpec ParseSpec<EnsembleSpec>(const Scenario& header, YamlMap& root);

// Empty when `members` members of `spec` are within its bounds; otherwise the expectation
// with the estimate (a member count given on the command line is checked with it too).
std::string EnsembleSizeProblem(const EnsembleSpec& spec, std::uint64_t members);

}  // namespace smc::scenario
