#pragma once
// Cell-by-cell comparison of a reproduced number with a published one.
#include <optional>
#include <string>
#include <string_view>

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

// A printed coefficient of a law (S^T, K, Ks) against its reproduction (docs/control_laws.md).
// A coefficient printed with one or two significant figures carries no more than its last digit:
// reproducing that digit (|reproduced - printed| <= half a unit of it) is agreement too. An exact
// zero, or an entry that `identity` marks (the normalised 1 of S), is structural: not a printed
// coefficient, not counted.
enum class CoefficientVerdict { kAgrees, kRoundsToPrinted, kExceeds, kStructural, kStructuralDiffers };
struct CoefficientComparison {
  CellComparison cell;           // within also when it rounds to the printed digit
  bool structural = false;
  bool rounds_to_print = false;
  CoefficientVerdict verdict = CoefficientVerdict::kAgrees;
  bool counted() const { return !structural; }
};
CoefficientComparison CompareCoefficient(const Printed& printed, double reproduced, double tolerance_percent,
                                         bool identity);
// The flag of a compared coefficient: "ok", "ok (rounds to the printed digit)", "EXCEEDS",
// "structural zero differs" ("" for a structural entry that matches).
std::string CoefficientFlag(CoefficientVerdict verdict);

// Formats a number for the tables (the one table-cell spelling, common/number_text.h): fixed
// with `decimals` ("%.6g" from 1e15 on, never hundreds of digits), "inf"/"-inf", and NaN as
// `nan_text`: "failed" by default (NaN marks a run or solve that failed); callers where NaN
// marks a number that does not exist (a statistic of no members) pass "n/a".
std::string FormatNumber(double value, int decimals, std::string_view nan_text = "failed");
// A deviation in percent, two decimals; "inf", and NaN (a failed number) as "failed".
std::string FormatPercent(double percent);

}  // namespace smc::compare
