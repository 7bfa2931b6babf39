// Tables 13-14: steady states and the critical gain, as printed / consistent / linear.
#include <cmath>

#include "pipeline/common/units.h"
#include "pipeline/compare/cells.h"
#include "pipeline/compare/reference.h"
#include "pipeline/report/markdown.h"
#include "pipeline/report/json_number.h"
#include "pipeline/runner/job.h"
#include "pipeline/steady_state/deviation.h"
#include "pipeline/steady_state/rounding.h"
#include "pipeline/steady_state/steady_state.h"

namespace smc::runner {
namespace {

using compare::FormatNumber;
using compare::FormatPercent;
using steady::Mode;
using steady::Row;

using units::kRadToDeg;

struct Column {
  std::string key;    // reference column name
  int decimals;
  double (*get)(const Row&);
  steady::Cell cell;  // the stage's name of the quantity
};

const std::vector<Column>& Columns() {
  using steady::Cell;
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

nlohmann::json RowJson(const Row& r) {
  nlohmann::json j = {{"mode", steady::ToString(r.mode)},
                      {"eta_over_eta_crit", r.eta_over_eta_crit},
                      {"eta", r.eta},
                      {"ok", r.ok()},
                      {"status", r.message}};
  if (!r.ok()) return j;  // a failed solve carries its status, never numbers
  j["w_ss"] = r.w_ft_s;
  j["q_ss"] = r.q_rad_s;
  j["theta_ss_deg"] = r.theta_rad * kRadToDeg;
  j["z_ss"] = report::JsonNumber(r.z_ft);
  j["delta_ss"] = r.delta_rad;
  j["zdot_ss"] = r.zdot_ft_s;
  j["sigma"] = report::JsonNumber(r.sigma);
  j["sign_sigma"] = r.sign_sigma;
  if (r.mode == Mode::kConsistent) j["max_equation_residual"] = r.max_equation_residual;
  if (std::isinf(r.zI_ft_s) || r.zI_ft_s != 0.0) j["zI_ss"] = report::JsonNumber(r.zI_ft_s);
  return j;
}

// The rounding intervals' moved solves (about 60 steady-state and critical-gain solves for
// Table 13, most of the report's computation) run on both cores of the target machine.
constexpr int kRoundingThreads = 2;

// The interval each as-printed cell spans under the rounding of the printed coefficients
// (pipeline/steady_state/rounding.h, docs/steady_states.md).
steady::RoundingResult AsPrintedRounding(const scenario::Scenario& s, const steady::Request& rq) {
  const steady::PrintedText text = steady::ReadPrintedText(s.model_file, s.file, s.source_text.get());
  return steady::RoundingIntervals(rq, Mode::kAsPrinted,
                                   steady::RoundedCoefficients(text, rq.law.planes.at(0)),
                                   kRoundingThreads);
}

// The interval of a report column (theta in degrees, as the table prints it).
steady::Interval IntervalOf(const std::array<steady::Interval, steady::kCells>& row, steady::Cell cell) {
  const steady::Interval& i = row[int(cell)];
  if (cell == steady::Cell::kTheta) return {i.low * kRadToDeg, i.high * kRadToDeg, i.dominant};
  return i;
}

// "[low, high]" ("inf" cells have no width).
std::string IntervalText(const steady::Interval& i, int decimals) {
  if (!std::isfinite(i.low)) return FormatNumber(i.low, decimals);
  return "[" + FormatNumber(i.low, decimals + 1) + ", " + FormatNumber(i.high, decimals + 1) + "]" +
         (i.dominant.empty() ? "" : " (mostly " + i.dominant + ")");
}

nlohmann::json IntervalJson(const steady::Interval& i) {
  return {{"low", report::JsonNumber(i.low)}, {"high", report::JsonNumber(i.high)}, {"dominant", i.dominant}};
}

// "A(q,w) (in 21 of them); A(q,w) is printed as 0.0006, one significant digit, so its
// rounding alone is +-8 %." for the coefficient that moves most compared cells.
std::string DominantText(const steady::RoundingResult& r, const steady::RoundingTally& n) {
  const std::string most = n.MostDominant();
  const std::string cells =
      most + " (in " + std::to_string(n.cells_moved_most.at(most)) + " of them)";
  const steady::CoefficientPrecision* p = r.PrecisionOf(most);
  if (!p || p->significant_digits != 1) return cells + ".";
  return cells + "; " + most + " is printed as " + p->printed +
         ", one significant digit, so its rounding alone is +-" +
         FormatNumber(p->half_unit_percent, 0) + " %.";
}

std::string RoundingNote(const steady::RoundingResult& r, const steady::RoundingTally& n) {
  if (!r.ok) return "\nRounding intervals not computed: " + r.status + ".\n";
  return "\n**Rounding intervals.** `rounding interval` is the span of each as-printed cell when "
         "the " + std::to_string(r.coefficients) +
         " printed coefficients (rows w', q' and u of A, the stern column of B, S and K) each move "
         "by half a unit of their last printed digit: propagated to first order (the sum over "
         "coefficients of half the change between the two moves, as the gain audit does for K) "
         "and widened to the exact values at the two corners of the rounding box that those "
         "changes point to (the cells are not linear in the coefficients). "
         "Exact values are not moved: S_w = 1, the zeros of A, B and K, phi and the disturbance. A "
         "published value inside the interval (widened by its own half unit) agrees within the "
         "rounding of the printed coefficients; outside it is a real difference. " +
         std::to_string(n.inside) + " published cells inside, " + std::to_string(n.outside) +
         " outside." +
         (n.MostDominant().empty()
              ? std::string()
              : " The coefficient whose rounding moves a cell most: " + DominantText(r, n)) +
         "\n";
}

std::string RoundingVerdict(bool inside) {
  return inside ? "agrees within the rounding of the printed coefficients"
                : "outside the rounding interval: a real difference";
}

// What every compared cell reads: the reproduction, the rounding study and the reference.
struct Comparison {
  const scenario::Scenario& s;
  const steady::Request& rq;
  const steady::Result& res;
  const steady::RoundingResult& rounding;
  const compare::Reference* ref;  // null without a compare section
  std::string table;
  double Tolerance(const std::string& key) const {
    if (!s.compare) return 0.0;
    auto it = s.compare->tolerance.find(key);
    return it == s.compare->tolerance.end() ? 0.0 : it->second;
  }
};

// The two comparison tables as they fill, their cells in result.json, the rounding count.
struct ComparisonTables {
  report::Table crit{{"quantity", "Published", "Reproduced as printed", "deviation %",
                      "Consistent", "deviation %", "Linear (Eq. 163)", "flag",
                      "rounding interval", "rounding"}};
  report::Table cells{{"eta/eta_crit", "quantity", "Published", "Reproduced as printed",
                       "deviation %", "Consistent", "Linear", "flag", "rounding interval",
                       "rounding"}};
  nlohmann::json json = nlohmann::json::array();
  steady::RoundingTally rounding_count;
};

JobOutput LawNotBuilt(const scenario::Scenario& s, const design::BuiltLaw& built) {
  JobOutput out;
  out.solver_failures = true;
  out.result["steady_state"] = {{"status", "law not built: " + built.message}};
  out.summary = "law not built: " + built.message;
  out.title = s.name + ": control law not built";
  out.markdown = "The control law could not be built: " + built.message + "\n";
  return out;
}

// result.json "steady_state": critical gains, law, disturbance and every solved row.
nlohmann::json SteadyJson(const ControlLaw& law, const steady::Request& rq,
                          const steady::Result& res, JobOutput& out) {
  nlohmann::json ss;
  auto crit_json = [](const steady::EtaCrit& c) -> nlohmann::json {
    if (!c.ok()) return {{"status", c.message}};
    return c.value;
  };
  ss["eta_crit"] = {{"as_printed", crit_json(res.eta_crit_as_printed)},
                    {"consistent", crit_json(res.eta_crit_consistent)},
                    {"linear", crit_json(res.eta_crit_linear)}};
  ss["law"] = {{"S", law.S.col(0).transpose().eval()}, {"K", law.K.row(0).eval()},
               {"Ks", law.Ks(0, 0)}, {"phi", law.phi(0)}};
  ss["disturbance"] = {{"F_d", rq.F_d}, {"M_d", rq.M_d}};
  for (const Row& r : res.rows) {
    ss["rows"].push_back(RowJson(r));
    if (!r.ok()) out.solver_failures = true;
  }
  return ss;
}

// The critical gain row (Eq. 163, 179): published beside as printed, consistent and linear.
void EtaCritRow(const Comparison& cmp, ComparisonTables& t, JobOutput& out) {
  const steady::Result& res = cmp.res;
  const double tol = cmp.Tolerance("eta_crit");
  const compare::Printed pub = cmp.ref ? cmp.ref->Number(cmp.table + ".eta_crit") : compare::Printed{};
  const auto cp = compare::CompareCell(pub, res.eta_crit_as_printed.value, tol);
  const auto cc = compare::CompareCell(pub, res.eta_crit_consistent.value, tol);
  out.cells_compared += cp.has_published;
  out.cells_exceeding += cp.has_published && !cp.within;
  std::string flag = cp.Verdict();
  if (cp.has_published && std::abs(cp.deviation_percent - cc.deviation_percent) > tol)
    flag += "; PARTS: eta_crit follows delta_ss, which Eq. 177 computes without cos(theta) on F_d";
  else if (cc.has_published && !cc.within)
    flag += "; the consistent eta_crit is " + FormatPercent(cc.deviation_percent) +
            " % off: it follows delta_ss of Eq. 169 (with cos(theta) on F_d), smaller than "
            "Eq. 177's";
  const steady::RoundingResult& rounding = cmp.rounding;
  const steady::Interval span = rounding.eta_crit;
  const bool inside = rounding.ok && pub.present &&
                      steady::InsideRounding(pub.value, pub.HalfUnit(), span);
  t.crit.Row({"eta_crit", pub.present ? pub.text : "", FormatNumber(res.eta_crit_as_printed.value, 5),
              FormatPercent(cp.deviation_percent), FormatNumber(res.eta_crit_consistent.value, 5),
              FormatPercent(cc.deviation_percent), FormatNumber(res.eta_crit_linear.value, 5), flag,
              rounding.ok ? IntervalText(span, 5) : "",
              rounding.ok && pub.present ? RoundingVerdict(inside) : ""});
  nlohmann::json cell = {{"row", "eta_crit"}, {"quantity", "eta_crit"}, {"published", pub.value},
                         {"as_printed", res.eta_crit_as_printed.value},
                         {"consistent", res.eta_crit_consistent.value},
                         {"deviation_percent", cp.deviation_percent}, {"within", cp.within}};
  if (rounding.ok && pub.present) t.rounding_count.Add(inside, span.dominant);
  if (rounding.ok) {
    cell["rounding_interval"] = IntervalJson(span);
    cell["inside_rounding"] = inside;
  }
  t.json.push_back(cell);
}

// One steady-state cell in the three modes, published beside reproduced.
struct SteadyCell {
  const Column& col;
  double ratio;                  // eta / eta_crit
  const Row &p, &c, &l;          // as printed, consistent, linear
  compare::Printed published;
  double vp, vc, vl;             // the column's value in each mode (NaN: failed)
  compare::CellComparison cp;    // the as-printed value against the published one
  steady::Interval span;         // the as-printed cell's rounding interval
  bool inside = false;           // the published value inside it
};

// The flag of a cell: its verdict, what explains a difference, and where the modes part.
std::string CellFlag(const Comparison& cmp, const SteadyCell& x) {
  std::string flag = x.p.ok() ? x.cp.Verdict() : "SOLVER FAILED: " + x.p.message;
  if (x.p.ok() && x.cp.has_published && !x.cp.within)
    flag += x.inside ? ": the thesis's own formulas with the printed coefficients give this "
                       "value; the gap is the rounding of the printed A, B and K (3-4 digits, "
                       "docs/steady_states.md): the published value is inside the rounding interval"
                     : ": the thesis's own formulas with the printed coefficients give this "
                       "value, and the published one lies outside its rounding interval";
  if (!x.c.ok()) flag += "; consistent solve failed: " + x.c.message;
  // Where as printed and consistent part by more than the tolerance, say why.
  if (x.p.ok() && x.c.ok() && x.published.present) {
    const compare::Printed& pub = x.published;
    const double scale = pub.infinite ? 1.0 : std::max(std::abs(pub.value), 1e-12);
    const bool both_inf = std::isinf(x.vp) && std::isinf(x.vc) && (x.vp > 0) == (x.vc > 0);
    const double gap = both_inf ? 0.0 : 100.0 * std::abs(x.vp - x.vc) / scale;
    const bool parts = pub.value == 0.0 ? std::abs(x.vp - x.vc) > pub.HalfUnit()
                                        : gap > cmp.Tolerance(x.col.key);
    if (parts)
      flag += "; PARTS from consistent: " +
              steady::PartsWords(steady::WhyPart(x.col.cell, x.p, x.c, cmp.rq.F_d), x.p, x.c);
  }
  return flag;
}

nlohmann::json CellJson(const steady::RoundingResult& rounding, const SteadyCell& x,
                        const std::string& flag) {
  nlohmann::json cell = {{"eta_over_eta_crit", x.ratio},
                         {"quantity", x.col.key},
                         {"as_printed", report::JsonNumber(x.vp)},
                         {"consistent", report::JsonNumber(x.vc)},
                         {"within", x.cp.within},
                         {"flag", flag}};
  if (rounding.ok && x.p.ok()) {
    cell["rounding_interval"] = IntervalJson(x.span);
    if (x.published.present) cell["inside_rounding"] = x.inside;
  }
  if (x.published.present) {
    cell["published"] = report::JsonNumber(x.published.value);
    cell["deviation_percent"] = report::JsonNumber(x.cp.deviation_percent);
  }
  return cell;
}

void CellRow(const Comparison& cmp, const SteadyCell& x, ComparisonTables& t, JobOutput& out) {
  const steady::RoundingResult& rounding = cmp.rounding;
  out.cells_compared += x.cp.has_published;
  out.cells_exceeding += x.cp.has_published && !x.cp.within;
  const std::string flag = CellFlag(cmp, x);
  const int d = x.col.decimals;
  t.cells.Row({FormatNumber(x.ratio, 1), x.col.key, x.published.present ? x.published.text : "",
               FormatNumber(x.vp, d), x.cp.has_published ? FormatPercent(x.cp.deviation_percent) : "",
               FormatNumber(x.vc, d), FormatNumber(x.vl, d), flag,
               rounding.ok && x.p.ok() ? IntervalText(x.span, d) : "",
               rounding.ok && x.p.ok() && x.published.present ? RoundingVerdict(x.inside) : ""});
  if (rounding.ok && x.p.ok() && x.published.present)
    t.rounding_count.Add(x.inside, x.span.dominant);
  t.json.push_back(CellJson(rounding, x, flag));
}

// The row of a ratio and mode, or a failed row that says it is missing (a cell then reads
// SOLVER FAILED with that status, never a number).
const Row& RowOrMissing(const steady::Result& res, std::size_t ratio, Mode mode) {
  static const Row kMissing = [] {
    Row r;
    r.message = "no row of this mode in the solved result";
    return r;
  }();
  const Row* row = steady::RowOf(res, ratio, mode);
  return row ? *row : kMissing;
}

// Every column of every eta/eta_crit ratio (Eq. 174-184), matched to the printed row.
void CellRows(const Comparison& cmp, const std::vector<double>& ratios, ComparisonTables& t,
              JobOutput& out) {
  std::vector<std::vector<compare::Printed>> pub_rows;
  if (cmp.ref) pub_rows = cmp.ref->Matrix(cmp.table + ".rows");
  for (size_t i = 0; i < ratios.size(); ++i) {
    const Row& p = RowOrMissing(cmp.res, i, Mode::kAsPrinted);
    const Row& c = RowOrMissing(cmp.res, i, Mode::kConsistent);
    const Row& l = RowOrMissing(cmp.res, i, Mode::kLinear);
    const std::vector<compare::Printed>* pub = nullptr;
    for (const auto& pr : pub_rows)
      if (!pr.empty() && std::abs(pr[0].value - ratios[i]) < 1e-9) pub = &pr;
    for (size_t k = 0; k < Columns().size(); ++k) {
      const Column& col = Columns()[k];
      SteadyCell x{col, ratios[i], p, c, l, pub ? (*pub)[k + 1] : compare::Printed{},
                   p.ok() ? col.get(p) : NAN, c.ok() ? col.get(c) : NAN, l.ok() ? col.get(l) : NAN,
                   {}, {}, false};
      x.cp = compare::CompareCell(x.published, x.vp, cmp.Tolerance(col.key));
      x.span = cmp.rounding.ok ? IntervalOf(cmp.rounding.rows[i], col.cell)
                               : steady::Interval{x.vp, x.vp, ""};
      x.inside = cmp.rounding.ok && p.ok() && x.published.present &&
                 steady::InsideRounding(x.published.value, x.published.HalfUnit(), x.span);
      CellRow(cmp, x, t, out);
    }
  }
}

std::string ModesProse(const scenario::SteadyStateSpec& spec, const ControlLaw& law) {
  std::string md =
      "## Modes\n\n"
      "- **As printed**: the thesis's own formulas. theta from Eq. 174, w = u tan(theta) "
      "(Eq. 175), delta from Eq. 177 as printed (without the cos(theta) on F_d), z from the "
      "law (Eq. 178); below eta_crit Eq. 181-184 with sign(sigma) = " +
      std::to_string(spec.as_printed_sign_sigma) +
      " (the thesis's choice).\n"
      "- **Consistent**: the full nonlinear equilibrium of Eq. 169-173 under the law, solved "
      "with Ceres (autodiff); below eta_crit with the sign of sigma that the drift produces.\n"
      "- **Linear**: the linear analysis of Eq. 153-168 (closed form); it also seeds the "
      "nonlinear roots.\n\n"
      "The law is the printed one: S = ";
  for (int i = 0; i < law.S.rows(); ++i) md += (i ? ", " : "[") + FormatNumber(law.S(i, 0), 4);
  md += "], K = ";
  for (int i = 0; i < law.K.cols(); ++i) md += (i ? ", " : "[") + FormatNumber(law.K(0, i), 4);
  md += "], Ks = -(S^T B)^-1 = " + FormatNumber(law.Ks(0, 0), 4) +
        " (not printed; from the decoded B), phi = " + FormatNumber(law.phi(0), 2) + ".\n\n";
  return md;
}

std::string SteadyMarkdown(const Comparison& cmp, const scenario::SteadyStateSpec& spec,
                           const ControlLaw& law, const ComparisonTables& t) {
  std::string md = "## Critical switching gain (Eq. 163, 179)\n\n" + t.crit.Markdown() + "\n";
  md += "## Steady states (Eq. 174-184), published beside reproduced\n\n";
  md += "Tolerance: " + FormatNumber(cmp.Tolerance("w_ss"), 1) +
        " % on the as-printed cells. Angles in degrees, w and z' in ft/s, z in ft, delta in rad. "
        "`inf`: depth drifts (\"Infinity\" in the thesis).\n\n";
  md += t.cells.Markdown() + "\n";
  md += RoundingNote(cmp.rounding, t.rounding_count);
  md += ModesProse(spec, law);
  md += "Solver status per row is in result.json (`rows[].status`).\n";
  return md;
}

}  // namespace

JobOutput RunSteadyState(const scenario::Scenario& s, const scenario::SteadyStateSpec& spec) {
  design::LawRequest lr = spec.controller.law;
  lr.eta.assign(lr.planes.size(), 1.0);
  const design::BuiltLaw built = design::BuildLaw(s.model, lr);
  if (!built.ok) return LawNotBuilt(s, built);
  JobOutput out;
  const steady::Request rq{s.model, built.law, spec.disturbance.F_d_ft_s2,
                           spec.disturbance.M_d_rad_s2, spec.eta_over_eta_crit,
                           spec.as_printed_sign_sigma};
  const steady::Result res = steady::SolveAll(rq);
  const steady::RoundingResult rounding = AsPrintedRounding(s, rq);
  const Comparison cmp{s, rq, res, rounding, s.compare ? &s.reference() : nullptr,  // parsed once, at load
                       s.compare ? s.compare->table : ""};
  nlohmann::json ss = SteadyJson(built.law, rq, res, out);
  ComparisonTables t;
  EtaCritRow(cmp, t, out);
  CellRows(cmp, spec.eta_over_eta_crit, t, out);
  ss["comparison"] = t.json;
  ss["rounding"] = {{"mode", "as_printed"}, {"ok", rounding.ok}, {"status", rounding.status},
                    {"coefficients_moved", rounding.coefficients}};
  out.result["steady_state"] = ss;
  const auto& d = spec.disturbance;
  out.title = s.name + ": steady states under F_d = " + FormatNumber(d.F_d_ft_s2, 3) +
              " ft/s^2, M_d = " + FormatNumber(d.M_d_rad_s2, 4) + " rad/s^2";
  out.markdown = SteadyMarkdown(cmp, spec, built.law, t);
  out.files.Add("table.csv", t.cells.Csv());
  out.summary = std::to_string(out.cells_compared) + " published cells, " +
                std::to_string(out.cells_exceeding) + " outside tolerance; eta_crit as printed " +
                FormatNumber(res.eta_crit_as_printed.value, 4) + " (published " +
                (cmp.ref ? cmp.ref->Number(cmp.table + ".eta_crit").text : std::string("-")) + ")";
  return out;
}

}  // namespace smc::runner
