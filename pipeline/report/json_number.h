#pragma once
// The one encoding of a number in result.json (docs/report_diff.md, "Numbers in result.json"):
// a finite double is a JSON number; +infinity and -infinity, which JSON cannot hold, are the
// strings "inf" and "-inf" (a steady state whose depth drifts has z_ss = inf, Tables 13-14);
// NaN, which means "no value" (a failed run, a spread of one member's sd), is null. Every job
// writes its numbers through JsonNumber; `smc_repro diff` reads "inf" back as infinity.
#include <cmath>
#include <nlohmann/json.hpp>

namespace smc::report {

inline nlohmann::json JsonNumber(double v) {
  if (std::isnan(v)) return nullptr;
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  return v;
}

}  // namespace smc::report
