#pragma once
// The report forms of the printed control laws re-derived (law_comparison.h's fields as text):
// each design's cell table, its printed values in result.json, the summary table and line.
// Nothing here judges: the verdicts are LawComparison's fields. The job
// (runner/control_laws_job.cc) builds the laws, compares them and stores the report.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "pipeline/design/law_comparison.h"
#include "pipeline/report/markdown.h"

namespace smc::design {

// "diag(...)" of a design's Q diagonal.
std::string QText(const std::vector<double>& Q_diag);

// One design's cell table: matrix, entry, published, reproduced, deviation %, flag.
std::string LawCellsMarkdown(const LawComparison& lc);

// result.json "printed": matrix name -> rows of printed values (null: unreadable).
nlohmann::json PrintedJson(const PrintedLaw& printed);

// The summary table: a row per design, compared or failed.
report::Table LawsSummaryTable();
std::vector<std::string> LawsSummaryRow(const std::string& name, const std::string& equations,
                                        const std::vector<double>& Q_diag, const LawComparison& lc);
std::vector<std::string> FailedLawRow(const std::string& name, const std::string& equations,
                                      const std::vector<double>& Q_diag, const std::string& why);

// table.md's body: the summary table, how a cell agrees, then each design's section.
std::string LawsMarkdown(const report::Table& summary, const std::string& sections);

// The line of reports/index.md.
std::string LawsSummaryLine(std::size_t laws, int compared, int exceeding);

}  // namespace smc::design
