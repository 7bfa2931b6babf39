// Audit of Tables 15-17: K^T and the sliding-surface eigenvalues recomputed from
// every printed surface (K = -(S^T B)^-1 S^T A, eig(A22 - A21 S2^T)), cell by cell.
// A cell agrees within the relative tolerance, or within what the rounding of the
// printed S (half a unit of each printed digit, propagated to first order) and of
// the printed cell allows; a cell that agrees neither way is flagged as a misprint.
// The gains, eigenvalues, bounds, cell verdicts and each case's flag are the design stage's
// (pipeline/design/case_audit.h); this file reads the printed numbers and words the findings.
#include <cmath>

#include "pipeline/compare/cells.h"
#include "pipeline/compare/reference.h"
#include "pipeline/design/law_builder.h"
#include "pipeline/design/case_audit.h"
#include "pipeline/report/markdown.h"
#include "pipeline/runner/job.h"
#include "pipeline/report/matrix_json.h"

namespace smc::runner {
using report::Eigen;
using report::FormatComplex;
using report::Rows;
namespace {

using compare::FormatNumber;
using compare::FormatPercent;
using compare::Printed;

const std::vector<std::string>& StateNames(bool integral) {
  static const std::vector<std::string> four = {"w", "q", "theta", "z"};
  static const std::vector<std::string> five = {"w", "q", "theta", "z", "zI"};
  return integral ? five : four;
}

Eigen::MatrixXd PrintedKs(const compare::Reference& ref) {
  Eigen::MatrixXd Ks_printed(2, 2);
  const auto ks = ref.Matrix("control_laws.mimo_basic.Ks");
  for (int r = 0; r < 2; ++r)
    for (int c = 0; c < 2; ++c) Ks_printed(r, c) = ks[r][c].value;
  return Ks_printed;
}

std::string FlagText(design::CaseFlag flag) {
  switch (flag) {
    case design::CaseFlag::kMisprint: return "MISPRINT";
    case design::CaseFlag::kOkWithPrintedKs: return "ok with the printed Ks";
    case design::CaseFlag::kOk: return "ok";
  }
  return "?";
}

std::string CellName(const design::GainCellFinding& k, bool integral) {
  return "K_T[" + StateNames(integral)[k.row] + "][" + (k.col ? "stern" : "bow") + "] printed " +
         k.printed.text;
}

// The misprints of a case in words: K cells, eigenvalues, then unstable printed eigenvalues.
std::vector<std::string> Problems(const design::CaseAudit& f, bool integral) {
  std::vector<std::string> out;
  for (const auto& k : f.misprinted_cells)
    out.push_back(CellName(k, integral) + ", the printed S gives " + FormatNumber(k.reproduced, 4) +
                  " (" + FormatPercent(k.check.deviation_percent) + " %; rounding allows +-" +
                  FormatNumber(k.check.rounding_allowance, 4) + ")");
  for (const auto& e : f.misprinted_eigenvalues)
    out.push_back("eigenvalue " + FormatComplex(e.printed) + " printed, the printed S gives " +
                  FormatComplex(e.reproduced) + " (error " + FormatNumber(e.error, 4) + ")");
  for (const auto& e : f.unstable_printed)
    out.push_back("the printed optimum has an unstable sliding-surface eigenvalue " +
                  FormatComplex(e) + ": it breaks its own constraint real(eig) < E");
  return out;
}

// The cells that agree only through the printed Ks of Eq. 217, in words.
std::vector<std::string> Notes(const design::CaseAudit& f, bool integral) {
  std::vector<std::string> out;
  for (const auto& k : f.through_printed_Ks)
    out.push_back(CellName(k, integral) + ": " + FormatNumber(k.reproduced, 4) + " (" +
                  FormatPercent(k.check.deviation_percent) + " %) from the decoded B, " +
                  FormatNumber(k.via_printed_Ks, 4) + " with the printed Ks of Eq. 217");
  return out;
}

nlohmann::json CaseJson(nlohmann::json j, const design::CaseAudit& f, bool integral) {
  const design::SurfaceAudit& a = f.audit;
  j["K_T"] = Rows(a.K_T);
  nlohmann::json K_published = nlohmann::json::array();
  for (const auto& row : f.K_printed) {
    nlohmann::json r = nlohmann::json::array();
    for (const Printed& p : row) r.push_back(p.value);
    K_published.push_back(r);
  }
  j["K_T_published"] = K_published;
  j["K_T_rounding_bound"] = Rows(a.K_T_rounding_bound);
  j["max_deviation_percent"] = f.worst_K_percent;
  j["eigenvalues"] = Eigen(a.eigenvalues);
  nlohmann::json ep = nlohmann::json::array();
  for (const auto& e : f.eigenvalues_printed) ep.push_back({e.real(), e.imag()});
  j["eigenvalues_published"] = ep;
  j["max_eigenvalue_error"] = f.worst_eigenvalue_error;
  j["flag"] = FlagText(f.Flag());
  j["problems"] = Problems(f, integral);
  j["explained_by_rounding_of_B"] = Notes(f, integral);
  j["K_T_with_printed_Ks"] = Rows(a.K_T_printed_Ks);
  return j;
}

// "- **table stage case**: item; item\n"
std::string Bullet(const std::string& heading, const std::vector<std::string>& items) {
  std::string s = "- **" + heading + "**: ";
  for (size_t i = 0; i < items.size(); ++i) s += (i ? "; " : "") + items[i];
  return s + "\n";
}

// What the report is built from, case by case in table, stage, case order.
struct AuditTables {
  nlohmann::json audit = nlohmann::json::array();
  report::Table summary{{"table", "stage", "case", "max K deviation %", "max eigenvalue error",
                         "flag"}};
  std::string details, b_details;
  int flagged = 0, explained_by_B = 0;
};

struct TableModel {
  std::string table;
  bool integral = false;
  Eigen::MatrixXd A, B, Ks_printed;
};

void AuditOneCase(const compare::Reference& ref, const scenario::AuditSpec& spec,
                  const TableModel& t, const std::string& stage, const std::string& kase,
                  JobOutput& out, AuditTables& tables) {
  const std::string base = t.table + "." + stage;
  const auto lower = ref.Matrix(base + ".S_lower." + kase);
  const auto K_pub = ref.Matrix(base + ".K_T." + kase);
  const auto eig_pub = ref.Eigenvalues(base + ".eigenvalues." + kase);
  const design::CaseAudit f = design::AuditCase(t.A, t.B, t.Ks_printed, lower, K_pub, eig_pub,
                                                spec.K_tolerance_percent, spec.eigenvalue_tolerance);
  nlohmann::json j = {{"table", t.table}, {"stage", stage}, {"case", kase}};
  if (!f.audit.ok) {
    j["flag"] = "not evaluated: " + f.audit.message;
    out.solver_failures = true;
    tables.audit.push_back(j);
    return;
  }
  out.cells_compared += f.cells_compared;
  out.cells_exceeding += f.cells_exceeding;
  const std::string heading = t.table + " " + stage + " " + kase;
  tables.explained_by_B += static_cast<int>(f.through_printed_Ks.size());
  if (!f.through_printed_Ks.empty()) tables.b_details += Bullet(heading, Notes(f, t.integral));
  if (f.Problems() > 0) {
    ++tables.flagged;
    tables.details += Bullet(heading, Problems(f, t.integral));
  }
  tables.audit.push_back(CaseJson(j, f, t.integral));
  tables.summary.Row({t.table, stage, kase, FormatPercent(f.worst_K_percent),
                      FormatNumber(f.worst_eigenvalue_error, 4), FlagText(f.Flag())});
}

std::string AuditMarkdown(const scenario::AuditSpec& spec, const AuditTables& t) {
  return "Each printed surface S (rows w, q are the identity) gives K = -(S^T B)^-1 S^T A and the "
         "eigenvalues of A22 - A21 S2^T with the decoded A and B (Table 17 with zI appended). A cell "
         "agrees within " + FormatNumber(spec.K_tolerance_percent, 1) + " % (eigenvalues +-" +
         FormatNumber(spec.eigenvalue_tolerance, 3) +
         "), or within the first-order effect of half a unit in every printed digit of S plus half a "
         "unit of the printed cell. Anything else is flagged.\n\n" + t.summary.Markdown() +
         "\n## Flagged cases (misprints)\n\n" + (t.details.empty() ? std::string("None.\n") : t.details) +
         "\n## Cells that agree only through the printed Ks\n\n"
         "Where a surface makes K the small difference of large terms, the rounding of the printed B "
         "(0.00077 has two significant figures) shows. K is then recomputed a second way, as "
         "Ks S^T A with the five-digit Ks of Eq. 217 (S^T B = B1 for every printed surface); a cell "
         "that agrees that way is not a misprint.\n\n" +
         (t.b_details.empty() ? std::string("None.\n") : t.b_details);
}

}  // namespace

JobOutput RunGainAudit(const scenario::Scenario& s, const scenario::AuditSpec& spec) {
  JobOutput out;
  const compare::Reference& ref = s.reference();  // parsed once, at load
  const std::vector<int> planes = {kBow, kStern};
  const Eigen::MatrixXd Ks_printed = PrintedKs(ref);
  std::vector<std::string> cases;
  for (const auto& c : ref.At("cases")) cases.push_back(c.Scalar());
  AuditTables tables;
  for (const std::string& table : spec.tables) {
    const bool integral = table == "table17";
    const TableModel t{table, integral, design::DesignA(s.model, integral),
                       design::DesignB(s.model, planes, integral), Ks_printed};
    for (const std::string stage : {"initial", "optimized"})
      for (const std::string& kase : cases) AuditOneCase(ref, spec, t, stage, kase, out, tables);
  }
  out.result["audit"] = tables.audit;
  out.title = s.name + ": K^T and sliding-surface eigenvalues of Tables 15-17 recomputed from the printed surfaces";
  out.markdown = AuditMarkdown(spec, tables);
  out.files.Add("table.csv", tables.summary.Csv());
  out.summary = std::to_string(out.cells_compared) + " printed cells audited, " +
                std::to_string(tables.flagged) + " cases flagged as misprints (" +
                std::to_string(out.cells_exceeding) + " cells), " +
                std::to_string(tables.explained_by_B) + " cells agree only through the printed Ks";
  return out;
}

}  // namespace smc::runner
