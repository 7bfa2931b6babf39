// The report forms of the re-derived control laws (laws_report.h).
#include "pipeline/design/laws_report.h"

namespace smc::design {

using compare::FormatNumber;
using compare::FormatPercent;

std::string QText(const std::vector<double>& Q_diag) {
  std::string text;
  for (double q : Q_diag)
    text += (text.empty() ? "" : ", ") + FormatNumber(q, q < 0.1 ? 3 : (q < 1 ? 2 : 0));
  return "diag(" + text + ")";
}

std::string LawCellsMarkdown(const LawComparison& lc) {
  report::Table cells{{"matrix", "entry", "Published", "Reproduced", "deviation %", "flag"}};
  for (const EntryComparison& e : lc.entries)
    cells.Row({e.matrix, e.entry, e.printed.text, FormatNumber(e.reproduced, 4),
               e.comparison.structural ? "" : FormatPercent(e.comparison.cell.deviation_percent),
               compare::CoefficientFlag(e.comparison.verdict)});
  return cells.Markdown();
}

nlohmann::json PrintedJson(const PrintedLaw& printed) {
  auto matrix = [](const PrintedMatrix& pub) {
    nlohmann::json pm = nlohmann::json::array();
    for (const auto& row : pub) {
      nlohmann::json prow = nlohmann::json::array();
      for (const compare::Printed& p : row)
        prow.push_back(p.present ? nlohmann::json(p.value) : nlohmann::json(nullptr));
      pm.push_back(prow);
    }
    return pm;
  };
  nlohmann::json j = {{"S", matrix(printed.S_T)}, {"K", matrix(printed.K)}};
  if (!printed.Ks.empty()) j["Ks"] = matrix(printed.Ks);
  return j;
}

report::Table LawsSummaryTable() {
  return report::Table({"design", "equations", "Q", "max deviation % (of cells not settled by rounding)",
                        "tolerance %", "flag"});
}

std::vector<std::string> LawsSummaryRow(const std::string& name, const std::string& equations,
                                        const std::vector<double>& Q_diag, const LawComparison& lc) {
  return {name, equations, QText(Q_diag), FormatPercent(lc.worst_percent),
          FormatNumber(lc.tolerance_percent, 1), lc.within_tolerance ? "ok" : "EXCEEDS"};
}

std::vector<std::string> FailedLawRow(const std::string& name, const std::string& equations,
                                      const std::vector<double>& Q_diag, const std::string& why) {
  return {name, equations, QText(Q_diag), "", "", "DESIGN FAILED: " + why};
}

std::string LawsMarkdown(const report::Table& summary, const std::string& sections) {
  return "## Summary\n\n" + summary.Markdown() +
         "\nEvery printed coefficient is compared (identity and structural zero "
         "entries of the printed form are checked to be exact). A cell agrees when it is "
         "within the tolerance or when the reproduced value rounds to the printed digits "
         "(some zI coefficients are printed with one significant figure). Utkin's reduced "
         "Riccati equation is solved with SLICOT SB02MD.\n\n" + sections;
}

std::string LawsSummaryLine(std::size_t laws, int compared, int exceeding) {
  return std::to_string(laws) + " laws, " + std::to_string(compared) + " printed coefficients, " +
         std::to_string(exceeding) + " outside tolerance";
}

}  // namespace smc::design
