#pragma once
// Report forms shared by the jobs that show a realisation spread (realisation_spread.h):
// a spread as "mean +- sd [min, max]" and as JSON (numbers through report::JsonNumber).
#include <nlohmann/json.hpp>
#include <string>

#include "pipeline/periscope/realisation_spread.h"
#include "pipeline/report/json_number.h"

namespace smc::studies {

using report::JsonNumber;  // the one encoding of a number in result.json

// "mean +- sd [min, max]" to `decimals`; `none` when no value was summarised.
std::string SpreadText(const periscope::Spread& s, int decimals, const std::string& none = "n/a (every run failed)");

nlohmann::json SpreadJson(const periscope::Spread& s);

}  // namespace smc::studies
