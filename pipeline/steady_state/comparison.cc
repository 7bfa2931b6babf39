// Tables 13-14 against the published ones (comparison.h).
#include "pipeline/steady_state/comparison.h"

#include <cmath>

#include "pipeline/common/units.h"

namespace smc::steady {
namespace {

using units::kRadToDeg;

// The row of a ratio and mode, or a failed row that says it is missing (a cell then reads
// SOLVER FAILED with that status, never a number).
const Row& RowOrMissing(const Result& res, std::size_t ratio, Mode mode) {
  static const Row kMissing = [] {
    Row r;
    r.message = "no row of this mode in the solved result";
    return r;
  }();
  const Row* row = RowOf(res, ratio, mode);
  return row ? *row : kMissing;
}

// The interval of a report column (theta in degrees, as the table prints it).
Interval ColumnInterval(const std::array<Interval, kCells>& row, Cell cell) {
  const Interval& i = row[int(cell)];
  if (cell == Cell::kTheta) return {i.low * kRadToDeg, i.high * kRadToDeg, i.dominant};
  return i;
}

EtaCritComparison CompareEtaCrit(const Result& res, const RoundingResult& rounding,
                                 const PublishedTable& pt, Comparison& out) {
  EtaCritComparison e;
  e.as_printed_value = res.eta_crit_as_printed.value;
  e.consistent_value = res.eta_crit_consistent.value;
  e.linear_value = res.eta_crit_linear.value;
  const double tol = pt.Tolerance("eta_crit");
  e.published = pt.ref ? pt.ref->Number(pt.table + ".eta_crit") : compare::Printed{};
  e.as_printed = compare::CompareCell(e.published, res.eta_crit_as_printed.value, tol);
  e.consistent = compare::CompareCell(e.published, res.eta_crit_consistent.value, tol);
  out.compared += e.as_printed.has_published;
  out.exceeding += e.as_printed.has_published && !e.as_printed.within;
  if (e.as_printed.has_published &&
      std::abs(e.as_printed.deviation_percent - e.consistent.deviation_percent) > tol)
    e.note = EtaCritNote::kPartsFollowsDelta;
  else if (e.consistent.has_published && !e.consistent.within)
    e.note = EtaCritNote::kConsistentOff;
  e.span = rounding.eta_crit;
  e.inside = rounding.ok && e.published.present &&
             InsideRounding(e.published.value, e.published.HalfUnit(), e.span);
  if (rounding.ok && e.published.present) out.rounding.Add(e.inside, e.span.dominant);
  return e;
}

// Where both solved and a value is published: do as printed and consistent part by more than
// the column's tolerance (half a printed unit where the published value is 0)?
bool Parts(const CellComparison& x, double tolerance) {
  if (!x.as_printed->ok() || !x.consistent->ok() || !x.published.present) return false;
  const compare::Printed& pub = x.published;
  const double scale = pub.infinite ? 1.0 : std::max(std::abs(pub.value), 1e-12);
  const bool both_inf = std::isinf(x.vp) && std::isinf(x.vc) && (x.vp > 0) == (x.vc > 0);
  const double gap = both_inf ? 0.0 : 100.0 * std::abs(x.vp - x.vc) / scale;
  return pub.value == 0.0 ? std::abs(x.vp - x.vc) > pub.HalfUnit() : gap > tolerance;
}

CellComparison CompareOne(const Request& rq, const RoundingResult& rounding,
                          const PublishedTable& pt, const Column& col, std::size_t i,
                          const Row& p, const Row& c, const Row& l, compare::Printed published) {
  CellComparison x;
  x.column = &col;
  x.ratio = rq.eta_over_eta_crit[i];
  x.as_printed = &p;
  x.consistent = &c;
  x.linear = &l;
  x.published = published;
  x.vp = p.ok() ? col.get(p) : NAN;
  x.vc = c.ok() ? col.get(c) : NAN;
  x.vl = l.ok() ? col.get(l) : NAN;
  x.cp = compare::CompareCell(x.published, x.vp, pt.Tolerance(col.key));
  x.span = rounding.ok ? ColumnInterval(rounding.rows[i], col.cell) : Interval{x.vp, x.vp, ""};
  x.inside = rounding.ok && p.ok() && x.published.present &&
             InsideRounding(x.published.value, x.published.HalfUnit(), x.span);
  x.parts = Parts(x, pt.Tolerance(col.key));
  if (x.parts) x.cause = WhyPart(col.cell, p, c, rq.F_d);
  return x;
}

}  // namespace

double PublishedTable::Tolerance(const std::string& key) const {
  auto it = tolerance_percent.find(key);
  return it == tolerance_percent.end() ? 0.0 : it->second;
}

const std::vector<Column>& Columns() {
  static const std::vector<Column> cols = {
      {"w_ss", 4, [](const Row& r) { return r.w_ft_s; }, Cell::kW},
      {"q_ss", 4, [](const Row& r) { return r.q_rad_s; }, Cell::kQ},
      {"theta_ss_deg", 4, [](const Row& r) { return r.theta_rad * kRadToDeg; }, Cell::kTheta},
      {"z_ss", 4, [](const Row& r) { return r.z_ft; }, Cell::kZ},
      {"delta_ss", 4, [](const Row& r) { return r.delta_rad; }, Cell::kDelta},
      {"zdot_ss", 4, [](const Row& r) { return r.zdot_ft_s; }, Cell::kZdot},
  };
  return cols;
}

// Every column of every eta/eta_crit ratio (Eq. 174-184), matched to the printed row.
Comparison Compare(const Request& rq, const Result& res, const RoundingResult& rounding,
                   const PublishedTable& pt) {
  Comparison out;
  out.eta_crit = CompareEtaCrit(res, rounding, pt, out);
  std::vector<std::vector<compare::Printed>> pub_rows;
  if (pt.ref) pub_rows = pt.ref->Matrix(pt.table + ".rows");
  for (std::size_t i = 0; i < rq.eta_over_eta_crit.size(); ++i) {
    const Row& p = RowOrMissing(res, i, Mode::kAsPrinted);
    const Row& c = RowOrMissing(res, i, Mode::kConsistent);
    const Row& l = RowOrMissing(res, i, Mode::kLinear);
    const std::vector<compare::Printed>* pub = nullptr;
    for (const auto& pr : pub_rows)
      if (!pr.empty() && std::abs(pr[0].value - rq.eta_over_eta_crit[i]) < 1e-9) pub = &pr;
    for (std::size_t k = 0; k < Columns().size(); ++k) {
      const CellComparison x = CompareOne(rq, rounding, pt, Columns()[k], i, p, c, l,
                                          pub ? (*pub)[k + 1] : compare::Printed{});
      out.compared += x.cp.has_published;
      out.exceeding += x.cp.has_published && !x.cp.within;
      if (rounding.ok && p.ok() && x.published.present) out.rounding.Add(x.inside, x.span.dominant);
      out.cells.push_back(x);
    }
  }
  return out;
}

}  // namespace smc::steady
