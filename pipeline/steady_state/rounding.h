#pragma once
// Rounding intervals of the steady-state cells (Tables 13-14, docs/steady_states.md).
//
// The thesis printed its coefficients (A and B of Eq. 185, S and K of Eq. 186-187) to
// three or four digits. Every reproduced cell is a function of them, so each cell spans
// an interval when the printed coefficients move within half a unit of their last printed
// digit. As the gain audit does for K, the half-width is propagated to first order,
//
//   half_width(cell) = sum_c |cell(c + h_c) - cell(c - h_c)| / 2,   h_c = half unit of c
//
// (a secant over each coefficient's whole rounding range, not a tangent), and the interval
// [cell - half_width, cell + half_width] is widened to the exact values at the two corners of
// the rounding box that those first-order changes point to (every c at +-h_c with the sign of
// its change): the cells are not linear in the coefficients (Table 14, eta = 0, z' is a
// difference of two near-equal terms and its worst corner lies 5 % beyond the first-order
// bound). eta is
// eta/eta_crit times the critical gain of the moved coefficients, as the tables define it.
// Structural values are exact and not moved: the normalised S_w = 1, the zero entries of A,
// B and K (K_z = 0 because the z column of A is zero), and the kinematic rows of A except
// u. The disturbance (a scenario input) and phi (recovered, not printed) are not moved.
#include <array>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "pipeline/steady_state/steady_state.h"

namespace smc::steady {

// One printed coefficient: how to move it in a request, and half a unit of its last digit.
struct PrintedCoefficient {
  std::string name;           // e.g. "A(w,q)", "B(q)", "S(theta)", "K(q)", "u"
  double half_unit = 0.0;
  // Adds `offset` to the coefficient; a move of B or S keeps Ks = -(S^T B)^-1 (Eq. 151).
  std::function<void(Request&, double offset)> shift;
  std::string printed;  // the printed text ("0.0006"); "" for a coefficient built by hand
};

// How precisely one moved coefficient is printed.
struct CoefficientPrecision {
  std::string name, printed;
  int significant_digits = 0;      // of the printed text: 0.0006 has 1, -0.0680 has 3
  double half_unit_percent = 0.0;  // half a unit of its last digit relative to its value, %
};

// The precision of a printed decimal text ("" or a text that is not a nonzero number: 0 digits).
CoefficientPrecision PrecisionOf(const std::string& name, const std::string& printed);

// The printed numbers of the model and the law as text, "" where not printed. Row-major
// A (4x4), B (4x2, columns bow, stern), S_T and K of the one-control law.
struct PrintedText {
  std::vector<std::vector<std::string>> A, B;
  std::vector<std::string> S_T, K;
};

// Reads the printed text of `A`, `B` (model file) and `controller.law.S_T`, `controller.law.K`
// (scenario file, when the law is printed). InputError on an unreadable file. With
// `scenario_text` (a scenario given in memory, scenario.h source_text) that text is read
// instead of the scenario file.
PrintedText ReadPrintedText(const std::string& model_file, const std::string& scenario_file,
                            const std::string* scenario_text = nullptr);

// The coefficients that rounding moves, from their printed text (see the header comment).
std::vector<PrintedCoefficient> RoundedCoefficients(const PrintedText& text, int plane);

// The cells of one row, in this order.
enum class Cell { kW, kQ, kTheta, kZ, kDelta, kZdot };
constexpr int kCells = 6;
double CellValue(const Row& row, Cell cell);  // w ft/s, q rad/s, theta rad, z ft, delta rad, z' ft/s

// The span of one cell: [low, high] contains the cell's own value. An infinite cell (depth
// drifting) has low = high = its value: its sign does not move.
struct Interval {
  double low = 0.0, high = 0.0;
  std::string dominant;  // the coefficient whose rounding moves the cell most ("" if none does)
};

struct RoundingResult {
  bool ok = false;
  std::string status;                // which moved solve failed, if one did
  Interval eta_crit;
  std::vector<std::array<Interval, kCells>> rows;  // one per request.eta_over_eta_crit
  int coefficients = 0;              // how many were moved
  std::vector<CoefficientPrecision> precision;  // of each moved coefficient with a printed text
  // The precision of the coefficient `name`; null if it was not moved or has no printed text.
  const CoefficientPrecision* PrecisionOf(const std::string& name) const;
};

// The published cells set against their rounding intervals.
struct RoundingTally {
  int inside = 0, outside = 0;
  std::map<std::string, int> cells_moved_most;  // per coefficient: the compared cells it moves most
  // Counts one compared cell: whether its published value is inside, and its dominant coefficient.
  void Add(bool published_inside, const std::string& dominant);
  // The coefficient that moves the most compared cells ("" if none; on a tie the first by name).
  std::string MostDominant() const;
};

// Intervals of every cell of `mode` under the rounding of `coefficients`. The moved solves
// (two per coefficient, then two per finite cell) are independent and run on `threads`
// threads; the result does not depend on the thread count.
RoundingResult RoundingIntervals(const Request& request, Mode mode,
                                 const std::vector<PrintedCoefficient>& coefficients,
                                 int threads = 1);

// Whether a published value lies in the interval widened by its own printed half unit; an
// infinite value agrees with an infinite interval of the same sign.
bool InsideRounding(double published, double published_half_unit, const Interval& interval);

}  // namespace smc::steady
