#pragma once
// Report forms shared by the jobs that show a realisation spread (realisation_spread.h):
// a spread as "mean +- sd [min, max]" and as JSON (numbers through report::JsonNumber).
#include <cmath>
#include <nlohmann/json.hpp>
#include <string>

#include "pipeline/compare/cells.h"
#include "pipeline/periscope/realisation_spread.h"
#include "pipeline/report/json_number.h"

namespace smc::runner {

using report::JsonNumber;  // the one encoding of a number in result.json

// "mean +- sd [min, max]" to `decimals`; `none` when no value was summarised.
inline std::string SpreadText(const periscope::Spread& s, int decimals,
                              const std::string& none = "n/a (every run failed)") {
  using compare::FormatNumber;
  if (s.n == 0) return none;
  return FormatNumber(s.mean, decimals) + " +- " +
         (std::isfinite(s.sd) ? FormatNumber(s.sd, decimals) : "n/a") + " [" +
         FormatNumber(s.min, decimals) + ", " + FormatNumber(s.max, decimals) + "]";
}

inline nlohmann::json SpreadJson(const periscope::Spread& s) {
  return {{"n", s.n},
          {"mean", JsonNumber(s.mean)},
          {"sd", JsonNumber(s.sd)},
          {"min", JsonNumber(s.min)},
          {"p10", JsonNumber(s.p10)},
          {"p90", JsonNumber(s.p90)},
          {"max", JsonNumber(s.max)}};
}

}  // namespace smc::runner
