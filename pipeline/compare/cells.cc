#include "pipeline/compare/cells.h"

#include <cmath>
#include <cstdio>

namespace smc::compare {

std::string CellComparison::Verdict() const {
  if (!has_published) return "n/a";
  return within ? "ok" : "EXCEEDS";
}

CellComparison CompareCell(const Printed& published, double reproduced, double tolerance_percent) {
  CellComparison c;
  if (!published.present) return c;
  c.has_published = true;
  if (published.infinite || std::isinf(reproduced)) {
    // The thesis prints an unsigned "Infinity" (a drifting depth): either sign agrees.
    c.within = published.infinite && std::isinf(reproduced);
    c.deviation_percent = c.within ? 0.0 : INFINITY;
    return c;
  }
  if (published.value == 0.0) {
    c.deviation_percent = reproduced == 0.0 ? 0.0 : INFINITY;
    c.within = std::abs(reproduced) <= published.HalfUnit();
    return c;
  }
  c.deviation_percent = 100.0 * std::abs(reproduced - published.value) / std::abs(published.value);
  c.within = c.deviation_percent <= tolerance_percent;
  return c;
}

std::string FormatNumber(double value, int decimals, std::string_view nan_text) {
  if (std::isnan(value)) return std::string(nan_text);
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  char buf[64];
  // Fixed point up to 1e15; beyond, "%.6g" (never hundreds of digits in a cell).
  if (std::abs(value) >= 1e15) std::snprintf(buf, sizeof buf, "%.6g", value);
  else std::snprintf(buf, sizeof buf, "%.*f", decimals, value);
  return buf;
}

std::string FormatPercent(double percent) {
  if (std::isnan(percent)) return "failed";  // a deviation of a number that failed (docs/conventions.md)
  if (std::isinf(percent)) return "inf";
  char buf[32];
  if (std::abs(percent) >= 1e15) std::snprintf(buf, sizeof buf, "%.6g", percent);
  else std::snprintf(buf, sizeof buf, "%.2f", percent);
  return buf;
}

CoefficientComparison CompareCoefficient(const Printed& printed, double reproduced, double tolerance_percent,
                                         bool identity) {
  CoefficientComparison c;
  c.cell = CompareCell(printed, reproduced, tolerance_percent);
  c.rounds_to_print = std::abs(reproduced - printed.value) <= printed.HalfUnit();
  if (c.rounds_to_print) c.cell.within = true;
  c.structural = printed.value == 0.0 || identity;
  if (c.structural && std::abs(reproduced - printed.value) < 1e-9)
    c.verdict = CoefficientVerdict::kStructural;
  else if (!c.cell.within)
    c.verdict = c.structural ? CoefficientVerdict::kStructuralDiffers : CoefficientVerdict::kExceeds;
  else
    c.verdict = c.rounds_to_print && c.cell.deviation_percent > tolerance_percent ? CoefficientVerdict::kRoundsToPrinted
                                                                                  : CoefficientVerdict::kAgrees;
  return c;
}

std::string CoefficientFlag(CoefficientVerdict verdict) {
  switch (verdict) {
    case CoefficientVerdict::kAgrees: return "ok";
    case CoefficientVerdict::kRoundsToPrinted: return "ok (rounds to the printed digit)";
    case CoefficientVerdict::kExceeds: return "EXCEEDS";
    case CoefficientVerdict::kStructuralDiffers: return "structural zero differs";
    case CoefficientVerdict::kStructural: break;
  }
  return "";
}

}  // namespace smc::compare
