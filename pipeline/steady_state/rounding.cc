#include "pipeline/steady_state/rounding.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "pipeline/common/dense_decompositions.h"
#include "pipeline/common/input_error.h"
#include "pipeline/common/parallel_map.h"
#include "pipeline/common/strict_yaml.h"
#include "pipeline/common/yaml_limits.h"

namespace smc::steady {
namespace {

const char* const kStateNames[] = {"w", "q", "theta", "z", "zI"};

// Half a unit of the last printed digit of a decimal text ("-0.0680" -> 5e-5); 0 for a
// text that is not a finite number, or whose value is 0 (structural zeros are exact).
double HalfUnitOfText(const std::string& text) {
  if (text.empty()) return 0.0;
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (end == text.c_str() || !std::isfinite(v) || v == 0.0) return 0.0;
  const auto e = text.find_first_of("eE");
  const std::string mantissa = text.substr(0, e);
  const int exponent = e == std::string::npos ? 0 : std::atoi(text.c_str() + e + 1);
  const auto dot = mantissa.find('.');
  const int decimals = dot == std::string::npos ? 0 : static_cast<int>(mantissa.size() - dot - 1);
  return 0.5 * std::pow(10.0, -(decimals - exponent));
}

std::vector<std::string> RowText(const YAML::Node& row) {
  std::vector<std::string> out;
  if (!row || !row.IsSequence()) return out;
  for (const auto& cell : row) out.push_back(cell.IsScalar() ? cell.Scalar() : "");
  return out;
}

std::vector<std::vector<std::string>> MatrixText(const YAML::Node& m) {
  std::vector<std::vector<std::string>> out;
  if (!m || !m.IsSequence()) return out;
  for (const auto& row : m) out.push_back(RowText(row));
  return out;
}

YAML::Node LoadFile(const std::string& path) {
  try {
    return YAML::Load(ReadInputFile(path));  // ReadInputFile records the read (input_log.h)
  } catch (const YAML::Exception& e) {
    throw InputError(path, "", static_cast<int>(e.mark.line) + 1, "a readable YAML file");
  }
}

// Ks = -(S^T B)^-1 for the law's planes (Eq. 151); B has no zI row.
void RefreshKs(Request& rq) {
  Eigen::MatrixXd Bp = Eigen::MatrixXd::Zero(rq.law.states(), rq.law.controls());
  for (int j = 0; j < rq.law.controls(); ++j) Bp.col(j).head(4) = rq.model.B.col(rq.law.planes[j]);
  rq.law.Ks = -(rq.law.S.transpose() * Bp).inverse();
}

// Critical gain and rows of one mode; ok = false with the failing status.
struct ModeSolution {
  bool ok = false;
  std::string status;
  double eta_crit = 0.0;
  std::vector<Row> rows;
};

ModeSolution SolveMode(const Request& rq, Mode mode) {
  ModeSolution out;
  const EtaCrit crit = CriticalGain(rq, mode);
  if (!crit.ok()) {
    out.status = "critical gain: " + crit.message;
    return out;
  }
  out.eta_crit = crit.value;
  for (double ratio : rq.eta_over_eta_crit) {
    Row r = SolveSteadyState(rq, mode, ratio * crit.value);
    if (!r.ok()) {
      out.status = r.message;
      return out;
    }
    out.rows.push_back(r);
  }
  out.ok = true;
  return out;
}

// Finite a, b: their difference; otherwise 0 (an infinite cell does not move).
double Change(double a, double b) {
  if (!std::isfinite(a) || !std::isfinite(b)) return 0.0;
  return a - b;
}

Interval Widen(Interval i, double v) {
  if (!std::isfinite(v)) return i;
  return {std::min(i.low, v), std::max(i.high, v), i.dominant};
}

}  // namespace

PrintedText ReadPrintedText(const std::string& model_file, const std::string& scenario_file,
                            const std::string* scenario_text) {
  PrintedText t;
  const YAML::Node model = LoadFile(model_file);
  t.A = MatrixText(model["A"]);
  t.B = MatrixText(model["B"]);
  const YAML::Node scenario = scenario_text ? ParseYamlText(*scenario_text, scenario_file) : LoadFile(scenario_file);
  const YAML::Node law = scenario["controller"] ? scenario["controller"]["law"] : YAML::Node();
  if (law && law.IsMap() && law["source"] && law["source"].Scalar() == "printed") {
    const auto S = MatrixText(law["S_T"]);
    const auto K = MatrixText(law["K"]);
    if (S.size() == 1) t.S_T = S[0];
    if (K.size() == 1) t.K = K[0];
  }
  return t;
}

std::vector<PrintedCoefficient> RoundedCoefficients(const PrintedText& text, int plane) {
  std::vector<PrintedCoefficient> out;
  auto add = [&](std::string name, const std::string& printed, auto shift) {
    const double h = HalfUnitOfText(printed);
    if (h > 0.0) out.push_back({std::move(name), h, shift, printed});
  };
  // Rows w', q' of A (Eq. 185); rows theta', z' are kinematics, but for u = -A(z,theta).
  for (int i = 0; i < 2 && i < static_cast<int>(text.A.size()); ++i)
    for (int j = 0; j < 3 && j < static_cast<int>(text.A[i].size()); ++j)
      add(std::string("A(") + kStateNames[i] + "," + kStateNames[j] + ")", text.A[i][j],
          [i, j](Request& rq, double d) { rq.model.A(i, j) += d; });
  if (text.A.size() > 3 && text.A[3].size() > 2)
    add("u", text.A[3][2], [](Request& rq, double d) {
      rq.model.speed_ft_s += d;
      rq.model.A(3, 2) -= d;
    });
  for (int i = 0; i < 2 && i < static_cast<int>(text.B.size()); ++i)
    if (plane < static_cast<int>(text.B[i].size()))
      add(std::string("B(") + kStateNames[i] + ")", text.B[i][plane], [i, plane](Request& rq, double d) {
        rq.model.B(i, plane) += d;
        RefreshKs(rq);
      });
  // S_w = 1 is the normalisation of the surface, not a rounded number.
  for (size_t i = 1; i < text.S_T.size(); ++i)
    add(std::string("S(") + kStateNames[i] + ")", text.S_T[i], [i](Request& rq, double d) {
      rq.law.S(static_cast<int>(i), 0) += d;
      RefreshKs(rq);
    });
  for (size_t i = 0; i < text.K.size(); ++i)
    add(std::string("K(") + kStateNames[i] + ")", text.K[i],
        [i](Request& rq, double d) { rq.law.K(0, static_cast<int>(i)) += d; });
  return out;
}

double CellValue(const Row& r, Cell cell) {
  switch (cell) {
    case Cell::kW: return r.w_ft_s;
    case Cell::kQ: return r.q_rad_s;
    case Cell::kTheta: return r.theta_rad;
    case Cell::kZ: return r.z_ft;
    case Cell::kDelta: return r.delta_rad;
    case Cell::kZdot: return r.zdot_ft_s;
  }
  return 0.0;
}

namespace {

// The moved solves of RoundingIntervals, each independent of the others: they run on
// `threads` threads (ParallelMap: in order, one call per item, so any thread count gives the
// same numbers).
struct ShiftedPair {
  ModeSolution up, down;  // coefficient c moved by +h_c and by -h_c
};

std::vector<ShiftedPair> SolveShifted(const Request& rq, Mode mode,
                                      const std::vector<PrintedCoefficient>& coefficients,
                                      int threads) {
  std::vector<std::size_t> ids(coefficients.size());
  for (std::size_t c = 0; c < ids.size(); ++c) ids[c] = c;
  return ParallelMap(ids, threads, [&](std::size_t c) {
    Request up = rq, dn = rq;
    coefficients[c].shift(up, +coefficients[c].half_unit);
    coefficients[c].shift(dn, -coefficients[c].half_unit);
    return ShiftedPair{SolveMode(up, mode), SolveMode(dn, mode)};
  });
}

// One corner of the box of an interval: every coefficient moved by half a unit along the
// sign of its change of cell k of row r (k == kCells: eta_crit), times `sign`.
struct Corner {
  std::size_t r;
  int k;
  double sign;
};

}  // namespace

RoundingResult RoundingIntervals(const Request& rq, Mode mode,
                                 const std::vector<PrintedCoefficient>& coefficients, int threads) {
  RoundingResult out;
  const ModeSolution base = SolveMode(rq, mode);
  if (!base.ok) {
    out.status = "unmoved coefficients: " + base.status;
    return out;
  }
  const std::size_t n_rows = rq.eta_over_eta_crit.size(), n_c = coefficients.size();
  // Change of each cell (and of eta_crit, index kCells) between c + h_c and c - h_c.
  std::vector<std::vector<std::array<double, kCells + 1>>> change(n_rows,
      std::vector<std::array<double, kCells + 1>>(n_c));
  const std::vector<ShiftedPair> shifted = SolveShifted(rq, mode, coefficients, threads);
  for (std::size_t c = 0; c < n_c; ++c) {
    const ModeSolution& su = shifted[c].up;
    const ModeSolution& sd = shifted[c].down;
    if (!su.ok || !sd.ok) {
      out.status = coefficients[c].name + " moved by half a unit: " + (su.ok ? sd.status : su.status);
      return out;
    }
    for (std::size_t r = 0; r < n_rows; ++r) {
      for (int k = 0; k < kCells; ++k)
        change[r][c][k] = Change(CellValue(su.rows[r], Cell(k)), CellValue(sd.rows[r], Cell(k)));
      change[r][c][kCells] = Change(su.eta_crit, sd.eta_crit);
    }
  }
  // The corners that the intervals of finite cells (and of eta_crit) are widened to: the
  // pair of cell k of row r starts at first_corner[r][k] (kNone: the cell is not finite).
  constexpr std::size_t kNone = static_cast<std::size_t>(-1);
  std::vector<Corner> corners;
  std::vector<std::array<std::size_t, kCells + 1>> first_corner(n_rows);
  for (std::size_t r = 0; r < n_rows; ++r) {
    for (int k = 0; k <= kCells; ++k) {
      const double value = k == kCells ? base.eta_crit : CellValue(base.rows[r], Cell(k));
      first_corner[r][k] = kNone;
      if ((k == kCells && r != 0) || !std::isfinite(value)) continue;
      first_corner[r][k] = corners.size();
      for (double sign : {1.0, -1.0}) corners.push_back({r, k, sign});
    }
  }
  const std::vector<ModeSolution> corner_solutions =
      ParallelMap(corners, threads, [&](const Corner& x) {
        Request q = rq;
        for (std::size_t c = 0; c < n_c; ++c)
          coefficients[c].shift(
              q, (change[x.r][c][x.k] >= 0 ? x.sign : -x.sign) * coefficients[c].half_unit);
        return SolveMode(q, mode);
      });
  auto interval = [&](std::size_t r, int k, double value, auto pick) {
    if (!std::isfinite(value)) return Interval{value, value, ""};
    double half = 0.0, largest = 0.0;
    std::string dominant;
    for (std::size_t c = 0; c < n_c; ++c) {
      half += 0.5 * std::abs(change[r][c][k]);
      if (std::abs(change[r][c][k]) > largest) {
        largest = std::abs(change[r][c][k]);
        dominant = coefficients[c].name;
      }
    }
    Interval i{value - half, value + half, dominant};
    for (std::size_t j = first_corner[r][k]; j < first_corner[r][k] + 2; ++j)
      if (corner_solutions[j].ok) i = Widen(i, pick(corner_solutions[j]));
    return i;
  };
  for (std::size_t r = 0; r < n_rows; ++r) {
    std::array<Interval, kCells> row;
    for (int k = 0; k < kCells; ++k)
      row[k] = interval(r, k, CellValue(base.rows[r], Cell(k)),
                        [&](const ModeSolution& s) { return CellValue(s.rows[r], Cell(k)); });
    out.rows.push_back(row);
  }
  out.eta_crit = n_rows ? interval(0, kCells, base.eta_crit,
                                   [](const ModeSolution& s) { return s.eta_crit; })
                        : Interval{base.eta_crit, base.eta_crit, ""};
  out.coefficients = static_cast<int>(n_c);
  for (const PrintedCoefficient& c : coefficients)
    if (!c.printed.empty()) out.precision.push_back(PrecisionOf(c.name, c.printed));
  out.ok = true;
  return out;
}

CoefficientPrecision PrecisionOf(const std::string& name, const std::string& printed) {
  CoefficientPrecision p{name, printed, 0, 0.0};
  const double half_unit = HalfUnitOfText(printed);
  if (half_unit == 0.0) return p;
  const std::string mantissa = printed.substr(0, printed.find_first_of("eE"));
  bool leading = true;  // zeros before the first nonzero digit are not significant
  for (char ch : mantissa) {
    if (ch < '0' || ch > '9') continue;
    if (ch != '0') leading = false;
    if (!leading) ++p.significant_digits;
  }
  p.half_unit_percent = 100.0 * half_unit / std::abs(std::strtod(printed.c_str(), nullptr));
  return p;
}

const CoefficientPrecision* RoundingResult::PrecisionOf(const std::string& name) const {
  for (const CoefficientPrecision& p : precision)
    if (p.name == name) return &p;
  return nullptr;
}

void RoundingTally::Add(bool published_inside, const std::string& dominant) {
  (published_inside ? inside : outside) += 1;
  if (!dominant.empty()) ++cells_moved_most[dominant];
}

std::string RoundingTally::MostDominant() const {
  std::string best;
  for (const auto& [name, n] : cells_moved_most)
    if (best.empty() || n > cells_moved_most.at(best)) best = name;
  return best;
}

bool InsideRounding(double published, double published_half_unit, const Interval& i) {
  if (std::isinf(published) || std::isinf(i.low) || std::isinf(i.high))
    return std::isinf(published) && std::isinf(i.low) && i.low == i.high && published == i.low;
  return published >= i.low - published_half_unit - 1e-12 &&
         published <= i.high + published_half_unit + 1e-12;
}

}  // namespace smc::steady
