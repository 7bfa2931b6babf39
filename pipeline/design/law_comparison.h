#pragma once
// A law re-derived by Utkin's method (Eq. 129, 149) set against the printed S, K and Ks of the
// chapter (docs/control_laws.md), entry by entry. Each entry's verdict is a field
// (compare::CoefficientVerdict: within the tolerance, rounds to the printed digits, exceeds,
// structural); the design's verdict is `within_tolerance`. laws_report.h words them.
#include <string>
#include <vector>

#include "pipeline/compare/cells.h"
#include "pipeline/compare/reference.h"
#include "pipeline/design/utkin.h"

namespace smc::design {

using PrintedMatrix = std::vector<std::vector<compare::Printed>>;

// Printed S^T (m x n), K (m x n) and, when printed, Ks (m x m); missing entries: !present.
struct PrintedLaw {
  PrintedMatrix S_T, K, Ks;
};

// The printed law under `key`: control_laws.NAME (S^T or its one row S, K as a matrix or one
// row, Ks when printed) or tableNN.STAGE.CASE (S_lower and K_T; S^T is [I_m, S_lower^T]).
PrintedLaw LoadPrintedLaw(const compare::Reference& ref, const std::string& key, int m);

// One printed entry against its reproduction.
struct EntryComparison {
  std::string matrix;                 // "S", "K" or "Ks"
  std::string entry;                  // "K[0][theta]"
  compare::Printed printed;
  double reproduced = 0.0;
  compare::CoefficientComparison comparison;
};

struct LawComparison {
  std::vector<EntryComparison> entries;  // every printed, non-structural entry in matrix order
  PrintedLaw printed;
  double worst_percent = 0.0;            // of the entries not settled by rounding
  int compared = 0, exceeding = 0;       // counted entries, and those that agree neither way
  double tolerance_percent = 0.0;
  bool within_tolerance = false;         // worst_percent <= tolerance_percent
};

// Every printed entry of S^T, K (and Ks) against the design's; state names of the columns
// w, q, theta, z (and zI when `integral`).
LawComparison CompareLaw(const SurfaceDesign& design, const PrintedLaw& printed, bool integral,
                         double tolerance_percent);

}  // namespace smc::design
