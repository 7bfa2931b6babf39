// Command-line overrides of a periscope ensemble's speed choices (ensemble_speed_spec.h).
#include "pipeline/scenario/ensemble_speed_spec.h"

#include <algorithm>
#include <vector>

#include "pipeline/common/input_error.h"

namespace smc::scenario {
namespace {
namespace speed_overrides {  // (the unity build shares one anonymous namespace)

// One override: its value checked against `allowed` (the first meaning false), written into
// the resolved scenario, the flag recorded in `overrides`. Returns the choice (index 1 true).
bool Override(const std::string& file, const char* flag, const char* key, const std::string& value,
              const char* expected, const std::vector<std::string>& allowed, bool current,
              nlohmann::json& periscope_json, nlohmann::json& overrides) {
  if (value.empty()) return current;
  if (std::find(allowed.begin(), allowed.end(), value) == allowed.end())
    throw InputError("command line", flag, 0, "expected " + std::string(expected) + " (got '" + value + "')");
  if (periscope_json.is_null())
    throw InputError(file, flag, 0,
                     "expected a periscope ensemble (ensemble.periscope): stern-plane members have no wave loads");
  periscope_json[key] = value;
  overrides[flag] = value;
  return value == allowed[1];
}

}  // namespace speed_overrides
}  // namespace

void ApplyEnsembleSpeedOverrides(const std::string& file, const EnsembleSpeedOverrides& o,
                                 ensemble::PeriscopeSetup& setup, nlohmann::json& resolved,
                                 nlohmann::json& overrides) {
  using speed_overrides::Override;
  nlohmann::json& pj = resolved["ensemble"]["periscope"];
  setup.vectorised_loads = Override(file, "--wave-loads", "wave_loads", o.wave_loads, "libm or vectorised",
                                    {"libm", "vectorised"}, setup.vectorised_loads, pj, overrides);
  setup.phases_only = Override(file, "--sea-redraw", "sea_redraw", o.sea_redraw, "realisation or phases",
                               {"realisation", "phases"}, setup.phases_only, pj, overrides);
  if (pj.is_null()) resolved["ensemble"].erase("periscope");
  if (setup.phases_only && !setup.sea_per_member)
    throw InputError(file, "--sea-redraw", 0,
                     "expected realisation when sea_per_member is false (phases are redrawn per member)");
}

}  // namespace smc::scenario
