#pragma once
// Numbers as text in messages, cache keys and report prose: the one helper (docs/conventions.md)
// that stages and jobs use instead of a local copy. It lives in common/ because the lowest
// layer (the resource-bound messages of common/, the optimiser's and calibrations' messages)
// needs it as much as the reports do. Two spellings, both printf's:
//   Num(v, digits)      `digits` significant digits, shortest form ("%.*g", what a
//                       std::ostream prints at precision(digits)): 0.1235, 1.5e+06, inf, nan
//   Fixed(v, decimals)  `decimals` digits after the point ("%.*f"): 12.30, inf, nan
// Table cells use compare::FormatNumber (fixed decimals, "inf", "-inf", and for NaN "failed"
// or the text its caller names, e.g. "n/a" for a statistic of no members);
// result.json numbers use report::JsonNumber (report/json_number.h).
#include <cstdio>
#include <string>

namespace smc {

inline std::string Num(double v, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*g", digits, v);
  return buf;
}

inline std::string Fixed(double v, int decimals) {
  char buf[400];  // "%.0f" of 1.8e308 has 309 digits
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

}  // namespace smc
