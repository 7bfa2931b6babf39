// Audit of Tables 15-17: K^T and the sliding-surface eigenvalues recomputed from
// every printed surface (K = -(S^T B)^-1 S^T A, eig(A22 - A21 S2^T)), cell by cell.
// A cell agrees within the relative tolerance, or within what the rounding of the
// printed S (half a unit of each printed digit, propagated to first order) and of
// the printed cell allows; a cell that agrees neither way is flagged as a misprint.
// The gains, eigenvalues, bounds and cell verdicts are the design stage's
// (pipeline/design/surface_audit.h); this file reads the printed numbers and reports.
#include <cmath>

#include "pipeline/compare/cells.h"
#include "pipeline/compare/reference.h"
#include "pipeline/design/law_builder.h"
#include "pipeline/design/surface_audit.h"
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
using PrintedMatrix = std::vector<std::vector<Printed>>;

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

// The printed lower rows S2 of a surface and half a unit of each printed entry.
design::SurfaceAudit AuditSurface(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                                  const Eigen::MatrixXd& Ks_printed, const PrintedMatrix& lower) {
  const int m = 2, n = static_cast<int>(A.rows());
  Eigen::MatrixXd low(n - m, m), half(n - m, m);
  for (int i = 0; i < n - m; ++i)
    for (int j = 0; j < m; ++j) {
      low(i, j) = lower[i][j].value;
      half(i, j) = lower[i][j].HalfUnit();
    }
  return design::AuditPrintedSurface(A, B, Ks_printed, low, half);
}

// One table/stage/case: what was printed and what the audit found, cell by cell.
struct CaseFindings {
  std::vector<std::string> problems, notes;  // misprints; cells explained by the printed Ks
  double worst_K_percent = 0.0, worst_eigenvalue_error = 0.0;
  nlohmann::json K_published = nlohmann::json::array();
  std::string Flag() const {
    return !problems.empty() ? "MISPRINT" : (notes.empty() ? "ok" : "ok with the printed Ks");
  }
};

void CheckKCells(const design::SurfaceAudit& a, const PrintedMatrix& K_pub, bool integral,
                 double tolerance_percent, JobOutput& out, CaseFindings& f) {
  for (size_t r = 0; r < K_pub.size(); ++r) {
    nlohmann::json row = nlohmann::json::array();
    for (size_t c = 0; c < K_pub[r].size(); ++c) {
      const Printed& p = K_pub[r][c];
      row.push_back(p.value);
      const int ri = static_cast<int>(r), ci = static_cast<int>(c);
      const double v = a.K_T(ri, ci), alt = a.K_T_printed_Ks(ri, ci);
      const design::GainCellCheck k = design::CheckGainCell(
          v, alt, p.value, p.HalfUnit(), a.K_T_rounding_bound(ri, ci), tolerance_percent);
      if (p.value != 0.0) f.worst_K_percent = std::max(f.worst_K_percent, k.deviation_percent);
      ++out.cells_compared;
      const std::string cell = "K_T[" + StateNames(integral)[r] + "][" + (c ? "stern" : "bow") +
                               "] printed " + p.text;
      if (k.verdict == design::GainCellVerdict::kAgreesThroughPrintedKs)
        f.notes.push_back(cell + ": " + FormatNumber(v, 4) + " (" +
                          FormatPercent(k.deviation_percent) + " %) from the decoded B, " +
                          FormatNumber(alt, 4) + " with the printed Ks of Eq. 217");
      if (k.verdict == design::GainCellVerdict::kMisprint) {
        ++out.cells_exceeding;
        f.problems.push_back(cell + ", the printed S gives " + FormatNumber(v, 4) + " (" +
                             FormatPercent(k.deviation_percent) + " %; rounding allows +-" +
                             FormatNumber(k.rounding_allowance, 4) + ")");
      }
    }
    f.K_published.push_back(row);
  }
}

void CheckEigenvalues(const design::SurfaceAudit& a, const std::vector<std::complex<double>>& eig_pub,
                      double tolerance, JobOutput& out, CaseFindings& f) {
  for (size_t k = 0; k < eig_pub.size() && k < a.eigenvalues.size(); ++k) {
    const double err = std::abs(a.eigenvalues[k] - eig_pub[k]);
    f.worst_eigenvalue_error = std::max(f.worst_eigenvalue_error, err);
    ++out.cells_compared;
    if (design::EigenvalueMisprinted(err, tolerance, a.eigenvalue_rounding_bound[k])) {
      ++out.cells_exceeding;
      f.problems.push_back("eigenvalue " + FormatComplex(eig_pub[k]) +
                           " printed, the printed S gives " + FormatComplex(a.eigenvalues[k]) +
                           " (error " + FormatNumber(err, 4) + ")");
    }
  }
  for (const auto& e : design::UnstableEigenvalues(eig_pub))
    f.problems.push_back("the printed optimum has an unstable sliding-surface eigenvalue " +
                           FormatComplex(e) + ": it breaks its own constraint real(eig) < E");
}

nlohmann::json CaseJson(nlohmann::json j, const design::SurfaceAudit& a, const CaseFindings& f,
                        const std::vector<std::complex<double>>& eig_pub) {
  j["K_T"] = Rows(a.K_T);
  j["K_T_published"] = f.K_published;
  j["K_T_rounding_bound"] = Rows(a.K_T_rounding_bound);
  j["max_deviation_percent"] = f.worst_K_percent;
  j["eigenvalues"] = Eigen(a.eigenvalues);
  nlohmann::json ep = nlohmann::json::array();
  for (const auto& e : eig_pub) ep.push_back({e.real(), e.imag()});
  j["eigenvalues_published"] = ep;
  j["max_eigenvalue_error"] = f.worst_eigenvalue_error;
  j["flag"] = f.Flag();
  j["problems"] = f.problems;
  j["explained_by_rounding_of_B"] = f.notes;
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
  const design::SurfaceAudit a = AuditSurface(t.A, t.B, t.Ks_printed, lower);
  nlohmann::json j = {{"table", t.table}, {"stage", stage}, {"case", kase}};
  if (!a.ok) {
    j["flag"] = "not evaluated: " + a.message;
    out.solver_failures = true;
    tables.audit.push_back(j);
    return;
  }
  CaseFindings f;
  CheckKCells(a, K_pub, t.integral, spec.K_tolerance_percent, out, f);
  CheckEigenvalues(a, eig_pub, spec.eigenvalue_tolerance, out, f);
  const std::string heading = t.table + " " + stage + " " + kase;
  tables.explained_by_B += static_cast<int>(f.notes.size());
  if (!f.notes.empty()) tables.b_details += Bullet(heading, f.notes);
  if (!f.problems.empty()) {
    ++tables.flagged;
    tables.details += Bullet(heading, f.problems);
  }
  tables.audit.push_back(CaseJson(j, a, f, eig_pub));
  tables.summary.Row({t.table, stage, kase, FormatPercent(f.worst_K_percent),
                      FormatNumber(f.worst_eigenvalue_error, 4), f.Flag()});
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
