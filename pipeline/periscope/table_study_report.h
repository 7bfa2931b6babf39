#pragma once
// The report forms of Tables 15-17 and Figures 37-39 (table_study.h): a case's table, published
// beside reproduced, and the sentences under it, each built from a field of the study's result
// (TableCaseResult, PrintedVerdict, CalibrationResult::BriefReport) in one place. The runner's
// optimisation job (pipeline/runner/optimisation_job.cc) only assembles them into the report.
#include <nlohmann/json.hpp>
#include <string>

#include "pipeline/compare/reference.h"
#include "pipeline/periscope/table_study.h"
#include "pipeline/report/markdown.h"

namespace smc::periscope {

// The printed numbers of one column of a table for one case, as text ("n/a" when absent,
// "n/a (unreadable)" when the OCR cell does not parse).
struct PublishedCells {
  const compare::Reference* ref;
  std::string base;  // e.g. "table15.initial."
  std::string c;     // case
  std::string Num(const std::string& key, int decimals = -1) const;
  double Value(const std::string& key) const;  // NaN: absent
  std::string Row(const std::string& key, int row) const;  // a matrix row, ", "-separated
  std::string Eig() const;                                  // the eigenvalue list
  std::string List(const std::string& key) const;          // a list, " / "-separated
};

// A case's table: S, K^T, eta, H / F, (w_co), mean depth, RMS and max error, planes at their
// limit and the sliding-surface eigenvalues; published beside reproduced for the initial and
// optimised designs and the printed optimum in the rebuilt sea.
report::Table CaseTable(Scheme scheme, const TableCaseResult& r, const PublishedCells& pi,
                        const PublishedCells& po);

// A run's mean depth, RMS and max error in result.json.
nlohmann::json MetricsJson(const ErrorMetrics& m);

// The realisation-spread paragraph of one case (a table of the three designs over the members,
// where the published numbers lie among them, the paired ratios) and its JSON into `*json`.
std::string SpreadMarkdown(const TableCaseResult& r, const PublishedCells& pi, const PublishedCells& po,
                           nlohmann::json* json);

// The optimiser's and the sea's lines under a case's table (status, evaluations, the constraint
// max Re(eig) < E met or not, the calibrated scales and the calibration's BriefReport).
std::string SearchLines(double max_real_eigenvalue, CalibrationMode mode, const Case& sea,
                        const TableCaseResult& r);

// The sentence of r.printed->verdict: why the printed optimum does not beat the printed initial
// design in the rebuilt sea; "" for kBeatsInitial or without a printed optimum.
std::string PrintedVerdictLine(const TableCaseResult& r);

// The "- Labels: ..." line: which reproduced numbers the calibration mode makes CALIBRATED.
std::string CalibrationLabelsLine(CalibrationMode mode);

// "RMS of depth about its own mean over the window (Eq. 220)" or about the command (Eq. 228, 233).
std::string ObjectiveWords(ObjectiveKind k);

// The words of a sliding mode scheme in titles ("basic sliding mode", ...).
std::string SchemeWords(Scheme scheme);

// One case's part of the summary line: RMS initial -> optimised, beside the published pair.
std::string CaseSummary(const TableCaseResult& r, const PublishedCells& pi, const PublishedCells& po);

// How a figure's waves were scaled, in the sea's calibration mode.
std::string FigureSeaWords(CalibrationMode mode);

}  // namespace smc::periscope
