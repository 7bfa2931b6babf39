// Report forms of a realisation spread (spread_report.h).
#include "pipeline/studies/spread_report.h"

#include <cmath>

#include "pipeline/compare/cells.h"

namespace smc::studies {

std::string SpreadText(const periscope::Spread& s, int decimals, const std::string& none) {
  using compare::FormatNumber;
  if (s.n == 0) return none;
  return FormatNumber(s.mean, decimals) + " +- " + (std::isfinite(s.sd) ? FormatNumber(s.sd, decimals) : "n/a") +
         " [" + FormatNumber(s.min, decimals) + ", " + FormatNumber(s.max, decimals) + "]";
}

nlohmann::json SpreadJson(const periscope::Spread& s) {
  return {{"n", s.n},
          {"mean", JsonNumber(s.mean)},
          {"sd", JsonNumber(s.sd)},
          {"min", JsonNumber(s.min)},
          {"p10", JsonNumber(s.p10)},
          {"p90", JsonNumber(s.p90)},
          {"max", JsonNumber(s.max)}};
}

}  // namespace smc::studies
