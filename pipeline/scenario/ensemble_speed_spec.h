#pragma once
// The declared speed choices of a periscope ensemble (scenario keys ensemble.periscope.
// wave_loads and sea_redraw) overridden from the command line (`smc_repro ensemble` / `merge`
// --wave-loads libm|vectorised, --sea-redraw realisation|phases; "" keeps the scenario's).
#include <string>

#include <nlohmann/json.hpp>

#include "pipeline/ensemble/periscope_members.h"

namespace smc::scenario {

struct EnsembleSpeedOverrides {
  std::string wave_loads, sea_redraw;
};

// Applies `o` to `setup` and to the resolved scenario `resolved` (its ensemble.periscope; a
// stern-plane ensemble's resolved scenario keeps no periscope entry), recording each flag
// given in `overrides` (flag -> value). A bad value, or either flag on a stern-plane ensemble
// (`file`), is an InputError naming the flag; so is phases without sea_per_member.
void ApplyEnsembleSpeedOverrides(const std::string& file, const EnsembleSpeedOverrides& o,
                                 ensemble::PeriscopeSetup& setup, nlohmann::json& resolved,
                                 nlohmann::json& overrides);

}  // namespace smc::scenario
