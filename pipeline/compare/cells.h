#pragma once
// Cell-by-cell comparison of a reproduced number with a published one.
#include <optional>
#include <string>

#include "pipeline/compare/reference.h"

namespace smc::compare {

struct CellComparison {
  bool has_published = false;
  bool within = false;
  double deviation_percent = 0.0;  // 100 |reproduced - published| / |published|
  std::string Verdict() const;     // "ok", "EXCEEDS", "n/a"
};

// Infinite cells agree when both are infinite (the thesis prints an unsigned "Infinity").
CellComparison CompareCell(const Printed& published, double reproduced, double tolerance_percent);

// Formats a number for the tables: fixed with `decimals`, "inf"/"-inf", or "failed".
std::string FormatNumber(double value, int decimals);
std::string FormatPercent(double percent);

}  // namespace smc::compare
