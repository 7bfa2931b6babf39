// Tables 13-14: steady states and the critical gain, as printed / consistent / linear.
#include <cmath>
#include <map>

#include "pipeline/common/units.h"
#include "pipeline/compare/cells.h"
#include "pipeline/compare/reference.h"
#include "pipeline/report/markdown.h"
#include "pipeline/report/json_number.h"
#include "pipeline/runner/job.h"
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
};

const std::vector<Column>& Columns() {
  static const std::vector<Column> cols = {
      {"w_ss", 4, [](const Row& r) { return r.w_ft_s; }},
      {"q_ss", 4, [](const Row& r) { return r.q_rad_s; }},
      {"theta_ss_deg", 4, [](const Row& r) { return r.theta_rad * kRadToDeg; }},
      {"z_ss", 4, [](const Row& r) { return r.z_ft; }},
      {"delta_ss", 4, [](const Row& r) { return r.delta_rad; }},
      {"zdot_ss", 4, [](const Row& r) { return r.zdot_ft_s; }},
  };
  return cols;
}

nlohmann::json RowJson(const Row& r) {
  nlohmann::json j = {{"mode", steady::ToString(r.mode)},
                      {"eta_over_eta_crit", r.eta_over_eta_crit},
                      {"eta", r.eta},
                      {"ok", r.ok},
                      {"status", r.status}};
  if (!r.ok) return j;  // a failed solve carries its status, never numbers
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

// Why as printed and consistent part, in the thesis's terms.
std::string Why(const std::string& key, const Row& printed, const Row& consistent, double F_d) {
  if (printed.drifting && consistent.drifting && printed.sign_sigma != consistent.sign_sigma &&
      printed.sign_sigma != 0)
    return "printed for sign(sigma) = " + std::to_string(printed.sign_sigma) +
           ", but the drift (z' " + (consistent.zdot_ft_s > 0 ? "> 0" : "< 0") +
           ") drives sigma to " + (consistent.sign_sigma > 0 ? "+inf" : "-inf") +
           ": the physically consistent steady state is the other saturated branch";
  if (key == "delta_ss" && F_d != 0.0)
    return "Eq. 177 drops the cos(theta) on F_d that Eq. 169 has (cos " +
           FormatNumber(printed.theta_rad * kRadToDeg, 1) + " deg = " +
           FormatNumber(std::cos(printed.theta_rad), 4) + ")";
  if (key == "zdot_ss" || key == "w_ss")
    return "Eq. 183 takes w = u tan(theta) + z' where Eq. 172 gives u tan(theta) + z'/cos(theta)";
  if (key == "z_ss") return "z follows delta through the law (Eq. 178)";
  return "the two modes solve different equations (see the mode notes)";
}


// Item 8 of issue 11: the interval each as-printed cell spans under the rounding of the
// printed coefficients (pipeline/steady_state/rounding.h).
steady::RoundingResult AsPrintedRounding(const scenario::Scenario& s, const steady::Request& rq) {
  const steady::PrintedText text = steady::ReadPrintedText(s.model_file, s.file);
  return steady::RoundingIntervals(rq, Mode::kAsPrinted,
                                   steady::RoundedCoefficients(text, rq.law.planes.at(0)));
}

// The interval of a report column (theta in degrees, as the table prints it).
steady::Interval IntervalOf(const std::array<steady::Interval, steady::kCells>& row,
                            const std::string& key) {
  using steady::Cell;
  if (key == "theta_ss_deg")
    return {row[int(Cell::kTheta)].low * kRadToDeg, row[int(Cell::kTheta)].high * kRadToDeg,
            row[int(Cell::kTheta)].dominant};
  const Cell c = key == "w_ss" ? Cell::kW : key == "q_ss" ? Cell::kQ : key == "z_ss" ? Cell::kZ
                 : key == "delta_ss" ? Cell::kDelta : Cell::kZdot;
  return row[int(c)];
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

struct RoundingCount {
  int inside = 0, outside = 0;
  std::map<std::string, int> dominant;  // how many compared cells each coefficient moves most
  void Add(bool compared, bool in, const std::string& most) {
    if (!compared) return;
    (in ? inside : outside) += 1;
    if (!most.empty()) ++dominant[most];
  }
  std::string Dominant() const {
    std::string best;
    for (const auto& [name, n] : dominant)
      if (best.empty() || n > dominant.at(best)) best = name;
    return best.empty() ? "" : best + " (in " + std::to_string(dominant.at(best)) + " of them)";
  }
};

std::string RoundingNote(const steady::RoundingResult& r, const RoundingCount& n) {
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
         (n.Dominant().empty() ? std::string()
                               : " The coefficient whose rounding moves a cell most: " + n.Dominant() +
                                     (n.Dominant().rfind("A(q,w)", 0) == 0
                                          ? "; A(q,w) is printed as 0.0006, one significant digit, "
                                            "so its rounding alone is +-8 %."
                                          : ".")) +
         "\n";
}

std::string RoundingVerdict(bool inside) {
  return inside ? "agrees within the rounding of the printed coefficients"
                : "outside the rounding interval: a real difference";
}

}  // namespace

JobOutput RunSteadyState(const scenario::Scenario& s, const scenario::SteadyStateSpec& spec) {
  JobOutput out;
  design::LawRequest lr = spec.controller.law;
  lr.eta.assign(lr.planes.size(), 1.0);
  const design::BuiltLaw built = design::BuildLaw(s.model, lr);
  const std::string table = s.compare ? s.compare->table : "";
  const compare::Reference* ref = s.compare ? &s.reference() : nullptr;  // parsed once, at load
  auto tol = [&](const std::string& key) {
    if (!s.compare) return 0.0;
    auto it = s.compare->tolerance.find(key);
    return it == s.compare->tolerance.end() ? 0.0 : it->second;
  };

  std::string md;
  if (!built.ok) {
    out.solver_failures = true;
    out.result["steady_state"] = {{"status", "law not built: " + built.message}};
    out.summary = "law not built: " + built.message;
    out.title = s.name + ": control law not built";
    out.markdown = "The control law could not be built: " + built.message + "\n";
    return out;
  }
  steady::Request rq{s.model, built.law, spec.disturbance.F_d_ft_s2, spec.disturbance.M_d_rad_s2,
                     spec.eta_over_eta_crit, spec.as_printed_sign_sigma};
  const steady::Result res = steady::SolveAll(rq);
  const steady::RoundingResult rounding = AsPrintedRounding(s, rq);
  RoundingCount rounding_count;

  // ---- result.json
  nlohmann::json ss;
  auto crit_json = [](const steady::EtaCrit& c) -> nlohmann::json {
    if (!c.ok) return {{"status", c.status}};
    return c.value;
  };
  ss["eta_crit"] = {{"as_printed", crit_json(res.eta_crit_as_printed)},
                    {"consistent", crit_json(res.eta_crit_consistent)},
                    {"linear", crit_json(res.eta_crit_linear)}};
  ss["law"] = {{"S", built.law.S.col(0).transpose().eval()},
               {"K", built.law.K.row(0).eval()},
               {"Ks", built.law.Ks(0, 0)},
               {"phi", built.law.phi(0)}};
  ss["disturbance"] = {{"F_d", rq.F_d}, {"M_d", rq.M_d}};
  for (const Row& r : res.rows) {
    ss["rows"].push_back(RowJson(r));
    if (!r.ok) out.solver_failures = true;
  }

  // ---- comparison tables
  report::Table crit({"quantity", "Published", "Reproduced as printed", "deviation %",
                      "Consistent", "deviation %", "Linear (Eq. 163)", "flag",
                      "rounding interval", "rounding"});
  nlohmann::json cells = nlohmann::json::array();
  {
    const compare::Printed pub = ref ? ref->Number(table + ".eta_crit") : compare::Printed{};
    const auto cp = compare::CompareCell(pub, res.eta_crit_as_printed.value, tol("eta_crit"));
    const auto cc = compare::CompareCell(pub, res.eta_crit_consistent.value, tol("eta_crit"));
    out.cells_compared += cp.has_published;
    out.cells_exceeding += cp.has_published && !cp.within;
    std::string flag = cp.Verdict();
    if (cp.has_published && std::abs(cp.deviation_percent - cc.deviation_percent) > tol("eta_crit"))
      flag += "; PARTS: eta_crit follows delta_ss, which Eq. 177 computes without cos(theta) on F_d";
    else if (cc.has_published && !cc.within)
      flag += "; the consistent eta_crit is " + FormatPercent(cc.deviation_percent) +
              " % off: it follows delta_ss of Eq. 169 (with cos(theta) on F_d), smaller than "
              "Eq. 177's";
    const steady::Interval span = rounding.eta_crit;
    const bool inside = rounding.ok && pub.present &&
                        steady::InsideRounding(pub.value, pub.HalfUnit(), span);
    crit.Row({"eta_crit", pub.present ? pub.text : "", FormatNumber(res.eta_crit_as_printed.value, 5),
              FormatPercent(cp.deviation_percent), FormatNumber(res.eta_crit_consistent.value, 5),
              FormatPercent(cc.deviation_percent), FormatNumber(res.eta_crit_linear.value, 5), flag,
              rounding.ok ? IntervalText(span, 5) : "",
              rounding.ok && pub.present ? RoundingVerdict(inside) : ""});
    nlohmann::json cell = {{"row", "eta_crit"}, {"quantity", "eta_crit"}, {"published", pub.value},
                           {"as_printed", res.eta_crit_as_printed.value},
                           {"consistent", res.eta_crit_consistent.value},
                           {"deviation_percent", cp.deviation_percent}, {"within", cp.within}};
    rounding_count.Add(rounding.ok && pub.present, inside, span.dominant);
    if (rounding.ok) {
      cell["rounding_interval"] = IntervalJson(span);
      cell["inside_rounding"] = inside;
    }
    cells.push_back(cell);
  }

  report::Table cells_table({"eta/eta_crit", "quantity", "Published", "Reproduced as printed",
                             "deviation %", "Consistent", "Linear", "flag", "rounding interval",
                             "rounding"});
  std::vector<std::vector<compare::Printed>> pub_rows;
  if (ref) pub_rows = ref->Matrix(table + ".rows");
  for (size_t i = 0; i < spec.eta_over_eta_crit.size(); ++i) {
    const Row& p = res.rows[3 * i];
    const Row& c = res.rows[3 * i + 1];
    const Row& l = res.rows[3 * i + 2];
    const std::vector<compare::Printed>* pub = nullptr;
    for (const auto& pr : pub_rows)
      if (!pr.empty() && std::abs(pr[0].value - spec.eta_over_eta_crit[i]) < 1e-9) pub = &pr;
    for (size_t k = 0; k < Columns().size(); ++k) {
      const Column& col = Columns()[k];
      const compare::Printed published = pub ? (*pub)[k + 1] : compare::Printed{};
      const double vp = p.ok ? col.get(p) : NAN, vc = c.ok ? col.get(c) : NAN,
                   vl = l.ok ? col.get(l) : NAN;
      const auto cp = compare::CompareCell(published, vp, tol(col.key));
      const steady::Interval span = rounding.ok ? IntervalOf(rounding.rows[i], col.key)
                                                : steady::Interval{vp, vp, ""};
      const bool inside = rounding.ok && p.ok && published.present &&
                          steady::InsideRounding(published.value, published.HalfUnit(), span);
      out.cells_compared += cp.has_published;
      out.cells_exceeding += cp.has_published && !cp.within;
      std::string flag = p.ok ? cp.Verdict() : "SOLVER FAILED: " + p.status;
      if (p.ok && cp.has_published && !cp.within)
        flag += inside ? ": the thesis's own formulas with the printed coefficients give this "
                         "value; the gap is the rounding of the printed A, B and K (3-4 digits, "
                         "docs/steady_states.md): the published value is inside the rounding interval"
                       : ": the thesis's own formulas with the printed coefficients give this "
                         "value, and the published one lies outside its rounding interval";
      if (!c.ok) flag += "; consistent solve failed: " + c.status;
      // Where as printed and consistent part by more than the tolerance, say why.
      if (p.ok && c.ok && published.present) {
        const double scale = published.infinite ? 1.0 : std::max(std::abs(published.value), 1e-12);
        const bool both_inf = std::isinf(vp) && std::isinf(vc) && (vp > 0) == (vc > 0);
        const double gap = both_inf ? 0.0 : 100.0 * std::abs(vp - vc) / scale;
        const bool parts = published.value == 0.0 ? std::abs(vp - vc) > published.HalfUnit()
                                                  : gap > tol(col.key);
        if (parts) flag += "; PARTS from consistent: " + Why(col.key, p, c, rq.F_d);
      }
      cells_table.Row({FormatNumber(spec.eta_over_eta_crit[i], 1), col.key,
                       published.present ? published.text : "", FormatNumber(vp, col.decimals),
                       cp.has_published ? FormatPercent(cp.deviation_percent) : "",
                       FormatNumber(vc, col.decimals), FormatNumber(vl, col.decimals), flag,
                       rounding.ok && p.ok ? IntervalText(span, col.decimals) : "",
                       rounding.ok && p.ok && published.present ? RoundingVerdict(inside) : ""});
      nlohmann::json cell = {{"eta_over_eta_crit", spec.eta_over_eta_crit[i]},
                             {"quantity", col.key},
                             {"as_printed", report::JsonNumber(vp)},
                             {"consistent", report::JsonNumber(vc)},
                             {"within", cp.within},
                             {"flag", flag}};
      rounding_count.Add(rounding.ok && p.ok && published.present, inside, span.dominant);
      if (rounding.ok && p.ok) {
        cell["rounding_interval"] = IntervalJson(span);
        if (published.present) cell["inside_rounding"] = inside;
      }
      if (published.present) {
        cell["published"] = report::JsonNumber(published.value);
        cell["deviation_percent"] = report::JsonNumber(cp.deviation_percent);
      }
      cells.push_back(cell);
    }
  }
  ss["comparison"] = cells;
  ss["rounding"] = {{"mode", "as_printed"}, {"ok", rounding.ok}, {"status", rounding.status},
                    {"coefficients_moved", rounding.coefficients}};
  out.result["steady_state"] = ss;

  // ---- table.md
  const auto& d = spec.disturbance;
  out.title = s.name + ": steady states under F_d = " + FormatNumber(d.F_d_ft_s2, 3) +
              " ft/s^2, M_d = " + FormatNumber(d.M_d_rad_s2, 4) + " rad/s^2";
  md += "## Critical switching gain (Eq. 163, 179)\n\n" + crit.Markdown() + "\n";
  md += "## Steady states (Eq. 174-184), published beside reproduced\n\n";
  md += "Tolerance: " + FormatNumber(tol("w_ss"), 1) +
        " % on the as-printed cells. Angles in degrees, w and z' in ft/s, z in ft, delta in rad. "
        "`inf`: depth drifts (\"Infinity\" in the thesis).\n\n";
  md += cells_table.Markdown() + "\n";
  md += RoundingNote(rounding, rounding_count);
  md += "## Modes\n\n"
        "- **As printed**: the thesis's own formulas. theta from Eq. 174, w = u tan(theta) "
        "(Eq. 175), delta from Eq. 177 as printed (without the cos(theta) on F_d), z from the "
        "law (Eq. 178); below eta_crit Eq. 181-184 with sign(sigma) = " +
        std::to_string(spec.as_printed_sign_sigma) +
        " (the thesis's choice).\n"
        "- **Consistent**: the full nonlinear equilibrium of Eq. 169-173 under the law, solved "
        "with Ceres (autodiff); below eta_crit with the sign of sigma that the drift produces.\n"
        "- **Linear**: the linear analysis of Eq. 153-168 (closed form); it also seeds the "
        "nonlinear roots.\n\n"
        "The law is the printed one: S = " ;
  for (int i = 0; i < built.law.S.rows(); ++i)
    md += (i ? ", " : "[") + FormatNumber(built.law.S(i, 0), 4);
  md += "], K = ";
  for (int i = 0; i < built.law.K.cols(); ++i)
    md += (i ? ", " : "[") + FormatNumber(built.law.K(0, i), 4);
  md += "], Ks = -(S^T B)^-1 = " + FormatNumber(built.law.Ks(0, 0), 4) +
        " (not printed; from the decoded B), phi = " + FormatNumber(built.law.phi(0), 2) + ".\n\n";
  md += "Solver status per row is in result.json (`rows[].status`).\n";
  out.markdown = md;
  out.files.Add("table.csv", cells_table.Csv());
  out.summary = std::to_string(out.cells_compared) + " published cells, " +
                std::to_string(out.cells_exceeding) + " outside tolerance; eta_crit as printed " +
                FormatNumber(res.eta_crit_as_printed.value, 4) + " (published " +
                (ref ? ref->Number(table + ".eta_crit").text : std::string("-")) + ")";
  return out;
}

}  // namespace smc::runner
