#pragma once
// Report forms of the replicate searches (replicates.h; docs/periscope_depth.md): per case the
// distributions over replicates under each protocol, where the printed ratio falls, the verdict in
// words, and replicates.csv; in Table 18 the verdicts of every table and case, from this run and
// from the committed full-size studies (studies/full_study.h).
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "pipeline/periscope/replicates.h"
#include "pipeline/periscope/table_study.h"
#include "pipeline/studies/full_study_report.h"

namespace smc::studies {

std::string ReplicatesCsvHeader();
std::string ReplicatesCsvRows(int table, const periscope::ReplicateStudy& st);

// The verdict sentence of one case (item 7): `verdict` is BestPlacing(printed_ratio, study).
std::string VerdictWords(double printed_ratio, const periscope::Verdict& verdict);

// The paragraph of one case in Tables 15-17, and its JSON. `verdict` is the study's placing of
// the printed ratio (TableCaseResult::replicate_verdict), `calibration` the table's count.
std::string ReplicateMarkdown(const periscope::ReplicateStudy& st, double printed_ratio,
                              const periscope::Verdict& verdict, const periscope::CalibrationCount& calibration,
                              nlohmann::json* json);

// How much of a redraw search's in-search gain survives out of sample (docs/periscope_depth.md).
std::string OutOfSampleMarkdown(const periscope::OutOfSample& o, double printed_ratio, nlohmann::json* json);

// One printed ratio of Tables 15-17 and its replicate study, for Table 18's verdict section.
struct PlacedRatio {
  int table = 0;
  std::string case_name;
  double printed_ratio = 0.0;
  const periscope::ReplicateStudy* study = nullptr;
  std::string full_study;  // the table's `replicates.full_study` folder ("" when none; full_study.h)
  std::string calibration_mode;  // of the table's sea (per_case | shared | none; "" when not known)
  std::string full_study_sqp;    // the table's `replicates.full_study_sqp` folder ("" when none)
  periscope::Verdict verdict;    // BestPlacing(printed_ratio, *study)
};

// Table 18: per table and case, the percentile of the printed ratio under each protocol and the
// verdict; then the count of cases each protocol places, and those no protocol explains; then the
// same from the committed full-size studies (COBYLA and SQP) and the verdict per optimiser.
// `calibration`: how many of the cases' calibrations met their targets in this run.
std::string ProtocolVerdictSection(const std::vector<PlacedRatio>& placed,
                                   const periscope::CalibrationCount& calibration, nlohmann::json* json);

}  // namespace smc::studies
