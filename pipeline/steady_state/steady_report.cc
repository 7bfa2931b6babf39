// The report forms of Tables 13-14 (steady_report.h).
#include "pipeline/steady_state/steady_report.h"

#include <cmath>

#include "pipeline/common/units.h"
#include "pipeline/report/json_number.h"
#include "pipeline/report/markdown.h"

namespace smc::steady {
namespace {

using compare::FormatNumber;
using compare::FormatPercent;
using units::kRadToDeg;

nlohmann::json RowJson(const Row& r) {
  nlohmann::json j = {{"mode", ToString(r.mode)},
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

// "[low, high]" ("inf" cells have no width).
std::string IntervalText(const Interval& i, int decimals) {
  if (!std::isfinite(i.low)) return FormatNumber(i.low, decimals);
  return "[" + FormatNumber(i.low, decimals + 1) + ", " + FormatNumber(i.high, decimals + 1) + "]" +
         (i.dominant.empty() ? "" : " (mostly " + i.dominant + ")");
}

nlohmann::json IntervalJson(const Interval& i) {
  return {{"low", report::JsonNumber(i.low)}, {"high", report::JsonNumber(i.high)}, {"dominant", i.dominant}};
}

// "A(q,w) (in 21 of them); A(q,w) is printed as 0.0006, one significant digit, so its
// rounding alone is +-8 %." for the coefficient that moves most compared cells.
std::string DominantText(const RoundingResult& r, const RoundingTally& n) {
  const std::string most = n.MostDominant();
  const std::string cells =
      most + " (in " + std::to_string(n.cells_moved_most.at(most)) + " of them)";
  const CoefficientPrecision* p = r.PrecisionOf(most);
  if (!p || p->significant_digits != 1) return cells + ".";
  return cells + "; " + most + " is printed as " + p->printed +
         ", one significant digit, so its rounding alone is +-" +
         FormatNumber(p->half_unit_percent, 0) + " %.";
}

std::string RoundingNote(const RoundingResult& r, const RoundingTally& n) {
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

report::Table EtaCritTable(const Comparison& cmp, const RoundingResult& rounding) {
  report::Table crit{{"quantity", "Published", "Reproduced as printed", "deviation %",
                      "Consistent", "deviation %", "Linear (Eq. 163)", "flag",
                      "rounding interval", "rounding"}};
  const EtaCritComparison& e = cmp.eta_crit;
  const compare::Printed& pub = e.published;
  crit.Row({"eta_crit", pub.present ? pub.text : "", FormatNumber(e.as_printed_value, 5),
            FormatPercent(e.as_printed.deviation_percent), FormatNumber(e.consistent_value, 5),
            FormatPercent(e.consistent.deviation_percent), FormatNumber(e.linear_value, 5),
            EtaCritFlag(e), rounding.ok ? IntervalText(e.span, 5) : "",
            rounding.ok && pub.present ? RoundingVerdict(e.inside) : ""});
  return crit;
}

report::Table CellsTable(const Comparison& cmp, const RoundingResult& rounding) {
  report::Table t{{"eta/eta_crit", "quantity", "Published", "Reproduced as printed",
                   "deviation %", "Consistent", "Linear", "flag", "rounding interval",
                   "rounding"}};
  for (const CellComparison& x : cmp.cells) {
    const bool solved = x.as_printed->ok();
    const int d = x.column->decimals;
    t.Row({FormatNumber(x.ratio, 1), x.column->key, x.published.present ? x.published.text : "",
           FormatNumber(x.vp, d), x.cp.has_published ? FormatPercent(x.cp.deviation_percent) : "",
           FormatNumber(x.vc, d), FormatNumber(x.vl, d), CellFlag(x),
           rounding.ok && solved ? IntervalText(x.span, d) : "",
           rounding.ok && solved && x.published.present ? RoundingVerdict(x.inside) : ""});
  }
  return t;
}

nlohmann::json EtaCritJson(const EtaCritComparison& e, const RoundingResult& rounding) {
  nlohmann::json cell = {{"row", "eta_crit"}, {"quantity", "eta_crit"}, {"published", e.published.value},
                         {"as_printed", e.as_printed_value}, {"consistent", e.consistent_value},
                         {"deviation_percent", e.as_printed.deviation_percent},
                         {"within", e.as_printed.within}};
  if (rounding.ok) {
    cell["rounding_interval"] = IntervalJson(e.span);
    cell["inside_rounding"] = e.inside;
  }
  return cell;
}

nlohmann::json CellJson(const CellComparison& x, const RoundingResult& rounding) {
  nlohmann::json cell = {{"eta_over_eta_crit", x.ratio},
                         {"quantity", x.column->key},
                         {"as_printed", report::JsonNumber(x.vp)},
                         {"consistent", report::JsonNumber(x.vc)},
                         {"within", x.cp.within},
                         {"flag", CellFlag(x)}};
  if (rounding.ok && x.as_printed->ok()) {
    cell["rounding_interval"] = IntervalJson(x.span);
    if (x.published.present) cell["inside_rounding"] = x.inside;
  }
  if (x.published.present) {
    cell["published"] = report::JsonNumber(x.published.value);
    cell["deviation_percent"] = report::JsonNumber(x.cp.deviation_percent);
  }
  return cell;
}

std::string ModesProse(int as_printed_sign_sigma, const ControlLaw& law) {
  std::string md =
      "## Modes\n\n"
      "- **As printed**: the thesis's own formulas. theta from Eq. 174, w = u tan(theta) "
      "(Eq. 175), delta from Eq. 177 as printed (without the cos(theta) on F_d), z from the "
      "law (Eq. 178); below eta_crit Eq. 181-184 with sign(sigma) = " +
      std::to_string(as_printed_sign_sigma) +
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

}  // namespace

std::string EtaCritFlag(const EtaCritComparison& e) {
  std::string flag = e.as_printed.Verdict();
  if (e.note == EtaCritNote::kPartsFollowsDelta)
    flag += "; PARTS: eta_crit follows delta_ss, which Eq. 177 computes without cos(theta) on F_d";
  else if (e.note == EtaCritNote::kConsistentOff)
    flag += "; the consistent eta_crit is " + FormatPercent(e.consistent.deviation_percent) +
            " % off: it follows delta_ss of Eq. 169 (with cos(theta) on F_d), smaller than "
            "Eq. 177's";
  return flag;
}

std::string CellFlag(const CellComparison& x) {
  const Row& p = *x.as_printed;
  const Row& c = *x.consistent;
  std::string flag = p.ok() ? x.cp.Verdict() : "SOLVER FAILED: " + p.message;
  if (p.ok() && x.cp.has_published && !x.cp.within)
    flag += x.inside ? ": the thesis's own formulas with the printed coefficients give this "
                       "value; the gap is the rounding of the printed A, B and K (3-4 digits, "
                       "docs/steady_states.md): the published value is inside the rounding interval"
                     : ": the thesis's own formulas with the printed coefficients give this "
                       "value, and the published one lies outside its rounding interval";
  if (!c.ok()) flag += "; consistent solve failed: " + c.message;
  if (x.parts) flag += "; PARTS from consistent: " + PartsWords(x.cause, p, c);
  return flag;
}

nlohmann::json SteadyJson(const ControlLaw& law, const Request& rq, const Result& res) {
  nlohmann::json ss;
  auto crit_json = [](const EtaCrit& c) -> nlohmann::json {
    if (!c.ok()) return {{"status", c.message}};
    return c.value;
  };
  ss["eta_crit"] = {{"as_printed", crit_json(res.eta_crit_as_printed)},
                    {"consistent", crit_json(res.eta_crit_consistent)},
                    {"linear", crit_json(res.eta_crit_linear)}};
  ss["law"] = {{"S", law.S.col(0).transpose().eval()}, {"K", law.K.row(0).eval()},
               {"Ks", law.Ks(0, 0)}, {"phi", law.phi(0)}};
  ss["disturbance"] = {{"F_d", rq.F_d}, {"M_d", rq.M_d}};
  for (const Row& r : res.rows) ss["rows"].push_back(RowJson(r));
  return ss;
}

nlohmann::json ComparisonJson(const Comparison& cmp, const RoundingResult& rounding) {
  nlohmann::json json = nlohmann::json::array();
  json.push_back(EtaCritJson(cmp.eta_crit, rounding));
  for (const CellComparison& x : cmp.cells) json.push_back(CellJson(x, rounding));
  return json;
}

std::string CellsCsv(const Comparison& cmp, const RoundingResult& rounding) {
  return CellsTable(cmp, rounding).Csv();
}

std::string SteadyMarkdown(const Comparison& cmp, const RoundingResult& rounding,
                           double tolerance_percent, const ControlLaw& law,
                           int as_printed_sign_sigma) {
  std::string md = "## Critical switching gain (Eq. 163, 179)\n\n" +
                   EtaCritTable(cmp, rounding).Markdown() + "\n";
  md += "## Steady states (Eq. 174-184), published beside reproduced\n\n";
  md += "Tolerance: " + FormatNumber(tolerance_percent, 1) +
        " % on the as-printed cells. Angles in degrees, w and z' in ft/s, z in ft, delta in rad. "
        "`inf`: depth drifts (\"Infinity\" in the thesis).\n\n";
  md += CellsTable(cmp, rounding).Markdown() + "\n";
  md += RoundingNote(rounding, cmp.rounding);
  md += ModesProse(as_printed_sign_sigma, law);
  md += "Solver status per row is in result.json (`rows[].status`).\n";
  return md;
}

}  // namespace smc::steady
