// The printed control laws (Eq. 186-187, 201-202, 216-217, Table 17 initial) re-derived from
// A, B and Q by Utkin's method, beside the printed coefficients. The comparison is the design
// stage's (pipeline/design/law_comparison.h), its forms are design/laws_report.h; this job
// builds each law, calls them and stores the report.
#include <cstdio>

#include "pipeline/compare/cells.h"
#include "pipeline/design/law_comparison.h"
#include "pipeline/design/laws_report.h"
#include "pipeline/runner/job.h"
#include "pipeline/report/matrix_json.h"

namespace smc::runner {
using report::Eigen;
using report::FormatComplex;
using report::Rows;
namespace {

using compare::FormatNumber;

std::string Scientific(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1e", v);
  return buf;
}

nlohmann::json DesignJson(const scenario::DesignCase& d, const design::SurfaceDesign& sd,
                          const design::LawComparison& lc) {
  nlohmann::json j = {{"name", d.name}, {"equations", d.equations}, {"printed_key", d.printed}};
  j["S"] = Rows(sd.S.transpose());
  j["K"] = Rows(sd.K);
  j["Ks"] = Rows(sd.Ks);
  j["eigenvalues"] = Eigen(sd.eigenvalues);
  j["used_qr_transform"] = sd.used_qr_transform;
  j["invariance_residual"] = sd.invariance_residual;
  j["riccati_relative_residual"] = sd.riccati_relative_residual;
  j["status"] = sd.message;
  j["printed"] = design::PrintedJson(lc.printed);
  j["max_deviation_percent"] = lc.worst_percent;
  return j;
}

// Method, sliding-surface eigenvalues and Ks of one design, before its cell table.
std::string DesignProse(const design::SurfaceDesign& sd) {
  std::string md = "Method: Utkin LQR" +
                   std::string(sd.used_qr_transform ? " with the QR transform (B is not [B1; 0])" : "") +
                   "; " + sd.message + "; invariance residual max|S^T (A + B K)| = " +
                   Scientific(sd.invariance_residual) + ".\n\n";
  md += "Sliding-surface eigenvalues:";
  for (const auto& e : sd.eigenvalues) md += " " + FormatComplex(e);
  md += "\n\nKs = -(S^T B)^-1:";
  for (int r = 0; r < sd.Ks.rows(); ++r) {
    md += " [";
    for (int c = 0; c < sd.Ks.cols(); ++c) md += (c ? ", " : "") + FormatNumber(sd.Ks(r, c), 4);
    md += "]";
  }
  return md;
}

// One design's section of the report: its JSON, its markdown and its summary row.
void AddDesign(JobOutput& out, const scenario::Scenario& s, const scenario::DesignCase& d,
               nlohmann::json& designs, std::string& md, report::Table& summary) {
  const design::BuiltLaw built = design::BuildLaw(s.model, d.law);
  md += "## " + d.name + " (" + d.equations + ")\n\n";
  if (!built.ok) {
    out.solver_failures = true;
    designs.push_back({{"name", d.name}, {"equations", d.equations}, {"printed_key", d.printed},
                       {"status", built.message}});
    md += "Design failed: " + built.message + "\n\n";
    summary.Row(design::FailedLawRow(d.name, d.equations, d.law.spec.Q_diag, built.message));
    return;
  }
  const int m = static_cast<int>(d.law.planes.size());
  const design::LawComparison lc =
      design::CompareLaw(built.design, design::LoadPrintedLaw(s.reference(), d.printed, m),
                         d.law.integral, d.tolerance_percent);
  out.cells_compared += lc.compared;
  out.cells_exceeding += lc.exceeding;
  designs.push_back(DesignJson(d, built.design, lc));
  summary.Row(design::LawsSummaryRow(d.name, d.equations, d.law.spec.Q_diag, lc));
  md += DesignProse(built.design) + "\n\n" + design::LawCellsMarkdown(lc) + "\n";
}

}  // namespace

JobOutput RunControlLaws(const scenario::Scenario& s, const scenario::ControlLawsSpec& spec) {
  JobOutput out;
  nlohmann::json designs = nlohmann::json::array();
  std::string md;
  report::Table summary = design::LawsSummaryTable();
  for (const scenario::DesignCase& d : spec.designs) AddDesign(out, s, d, designs, md, summary);
  out.result["designs"] = designs;
  out.title = s.name + ": the printed control laws re-derived from A, B and Q";
  out.markdown = design::LawsMarkdown(summary, md);
  out.files.Add("table.csv", summary.Csv());
  out.summary = design::LawsSummaryLine(spec.designs.size(), out.cells_compared, out.cells_exceeding);
  return out;
}

}  // namespace smc::runner
