#pragma once
// Tables 13-14 set against the published ones, cell by cell (docs/steady_states.md): each
// verdict the report prints is a field here, and steady_report.h only words it.
//   - a cell is within the tolerance of its column or not (compare::CompareCell);
//   - its published value is inside the cell's rounding interval or not (rounding.h);
//   - where the as-printed and the consistent values part by more than the tolerance, the
//     cause (deviation.h's PartsCause);
//   - eta_crit's note: it parts from the consistent one (it follows delta_ss of Eq. 177), or
//     the consistent one alone is off (it follows delta_ss of Eq. 169).
#include <map>
#include <string>
#include <vector>

#include "pipeline/compare/cells.h"
#include "pipeline/compare/reference.h"
#include "pipeline/steady_state/deviation.h"
#include "pipeline/steady_state/rounding.h"
#include "pipeline/steady_state/steady_state.h"

namespace smc::steady {

// The published table a result is compared with.
struct PublishedTable {
  const compare::Reference* ref = nullptr;         // null: nothing published (no compare section)
  std::string table;                               // "table13"
  std::map<std::string, double> tolerance_percent; // per column key; a missing key is 0
  double Tolerance(const std::string& key) const;
};

// A column of the tables: its reference name, printed decimals, value of a row, rounding cell.
struct Column {
  std::string key;
  int decimals;
  double (*get)(const Row&);  // theta in degrees, as the table prints it
  Cell cell;
};
const std::vector<Column>& Columns();

enum class EtaCritNote { kNone, kPartsFollowsDelta, kConsistentOff };

struct EtaCritComparison {
  double as_printed_value = 0, consistent_value = 0, linear_value = 0;  // the three modes
  compare::Printed published;
  compare::CellComparison as_printed, consistent;
  EtaCritNote note = EtaCritNote::kNone;
  Interval span;               // the as-printed value's rounding interval
  bool inside = false;         // the published value inside it (rounding ok and published)
};

// One steady-state cell in the three modes, published beside reproduced.
struct CellComparison {
  const Column* column = nullptr;
  double ratio = 0.0;                    // eta / eta_crit
  const Row* as_printed = nullptr;       // never null: a missing row is a failed one
  const Row* consistent = nullptr;
  const Row* linear = nullptr;
  compare::Printed published;
  double vp = 0, vc = 0, vl = 0;         // the column's value in each mode (NaN: failed)
  compare::CellComparison cp;            // the as-printed value against the published one
  Interval span;                         // the as-printed cell's rounding interval
  bool inside = false;                   // the published value inside it
  bool parts = false;                    // as printed and consistent part beyond the tolerance
  PartsCause cause = PartsCause::kDifferentEquations;  // why, when parts
};

struct Comparison {
  EtaCritComparison eta_crit;
  std::vector<CellComparison> cells;     // ratio by ratio, column by column
  RoundingTally rounding;                // the published cells against their intervals
  int compared = 0, exceeding = 0;       // published cells, and those outside the tolerance
};

// `result` and `rounding` (both of `request`) against `published`. The result must outlive
// the comparison (cells point at its rows).
Comparison Compare(const Request& request, const Result& result, const RoundingResult& rounding,
                   const PublishedTable& published);

}  // namespace smc::steady
