#pragma once
// The `ensemble:` section of a `kind: ensemble` scenario (format in
// scenarios/README_ensemble.md), parsed strictly into the ensemble stage's plan
// (pipeline/ensemble/ensemble.h) plus what the report needs.
#include <cstdint>
#include <string>

#include "pipeline/common/resource_bounds.h"
#include "pipeline/ensemble/aggregate.h"
#include "pipeline/ensemble/claims.h"
#include "pipeline/ensemble/ensemble.h"
#include "pipeline/scenario/common_spec.h"
#include "pipeline/scenario/kind.h"
#include "pipeline/scenario/optimisation_spec.h"

namespace smc::scenario {

// A claim of the chapter (`claims:`, kind kProbabilityAtLeast) or a paired comparison
// (`comparisons:`, kind kPairedLower), as the ensemble stage judges it (ensemble/claims.h).
using ClaimSpec = ensemble::ClaimSpec;

// Where a two-plane design of a periscope ensemble comes from (`mimo:` of a design):
//   {table: 15|16|17, design: initial | printed_optimised | optimised}
//   {table: 18, scheme: full_state | full_state_feedforward | full_state_integral,
//    design: initial | optimised}
//   {declared: {scheme: smc_basic, S_lower, eta, phi}, H_F_klb: [H, F]}
// `optimised` is the pipeline's own optimum of that table in the ensemble's case (computed,
// or shared with the table's own job in the same process); the rest are scenario inputs.
struct MimoDesignRef {
  int table = 0;  // 0: declared
  std::string design;  // initial | printed_optimised | optimised | declared
  periscope::Scheme scheme = periscope::Scheme::kSmcBasic;
  periscope::Design declared;
};

// `periscope:` of an ensemble (scenarios/README_ensemble.md): the sea and its calibration and
// the table scenarios the designs come from (`summary_from: table18.yaml`: Tables 15-17 as
// its sources, the full-state rows, the sea of table15.yaml), the case, and the protocol.
struct PeriscopeEnsembleSpec {
  bool enabled = false;
  SummaryScenario summary;
  std::string case_name;
  ensemble::PeriscopeSetup setup;     // sea without calibrated scales until resolved
  std::vector<MimoDesignRef> designs;  // parallel to plan.designs
};

struct EnsembleSpec {
  static constexpr Kind kKind = Kind::kEnsemble;
  ensemble::EnsemblePlan plan;
  double within_required_fraction = 0.95;  // "within +-1 ft" means at least this fraction of time
  std::uint64_t full_size_members = 0;     // the study's intended size (documented command)
  // `diagram_case`: the case (a `cases` label) on whose nominal plant each design's block
  // diagram is drawn; the first case when the key is absent (written back into `resolved`).
  std::string diagram_case;
  std::vector<ClaimSpec> claims;  // kind kProbabilityAtLeast
  RunLimits limits;  // of ensemble.simulation (limit_samples, limit_steps)
  std::vector<ClaimSpec> comparisons;  // kind kPairedLower
  PeriscopeEnsembleSpec periscope;
};

// Throws InputError (file, key, line, expectation) on any defect, including a spread that
// is negative or too wide (member_plant.h ValidateSpread).
// An ensemble past its resource bounds (resource_bounds.h: members x cases x designs runs
// of duration / sample step samples, and their memory) is refused at `members`.
// Reads the root's `ensemble` section. A periscope ensemble's plan is complete only after
// ResolvePeriscopeEnsemble (pipeline/runner/periscope_ensemble_job.h) has calibrated the sea
// and fetched the designs.
template <>
EnsembleSpec ParseSpec<EnsembleSpec>(const Scenario& header, YamlMap& root);

// Empty when `members` members of `spec` are within its bounds; otherwise the expectation
// with the estimate (a member count given on the command line is checked with it too).
std::string EnsembleSizeProblem(const EnsembleSpec& spec, std::uint64_t members);

// The file stem of a design's block diagram in the report (diagram_<label>, every character
// but letters, digits, '_' and '-' as '_'): two designs whose stems agree are refused.
std::string DesignFileStem(const std::string& label);

}  // namespace smc::scenario
