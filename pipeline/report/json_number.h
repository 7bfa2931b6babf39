#pragma once
// The one encoding of a number in result.json (docs/report_diff.md, "Numbers in result.json"):
// a finite double is a JSON number; +infinity and -infinity, which JSON cannot hold, are the
// strings "inf" and "-inf" (a steady state whose depth drifts has z_ss = inf, Tables 13-14);
// NaN, which means "no value" (a failed run, a spread of one member's sd), is null. Every job
// writes its numbers through JsonNumber; `smc_repro diff` reads "inf" back as infinity.
#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>
#include <optional>

namespace smc::report {

inline nlohmann::json JsonNumber(double v) {
  if (std::isnan(v)) return nullptr;
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  return v;
}

// The inverse: a JSON number as itself, "inf" and "-inf" as the infinities, null as NaN;
// nullopt for anything else (another string, a boolean, an object).
inline std::optional<double> FromJsonNumber(const nlohmann::json& j) {
  if (j.is_null()) return std::numeric_limits<double>::quiet_NaN();
  if (j.is_number()) return j.get<double>();
  if (j.is_string()) {
    const std::string& s = j.get_ref<const std::string&>();
    if (s == "inf") return std::numeric_limits<double>::infinity();
    if (s == "-inf") return -std::numeric_limits<double>::infinity();
  }
  return std::nullopt;
}

}  // namespace smc::report
