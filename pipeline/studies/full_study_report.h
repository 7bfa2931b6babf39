#pragma once
// Report forms of the committed full-size replicate studies (studies/full_study.h, which reads
// them): per case of Tables 15-17 the study's distributions, where the printed ratio lies under
// each protocol and the verdict, and the verdict per optimiser beside the SQP study.
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "pipeline/studies/full_study.h"

namespace smc::studies {

// A printed ratio's percentile in result.json: the number, or null when it was not placed.
nlohmann::json PercentileJson(double percentile);

// "from the full-size study at commit 7300a84 (R = 64, reports/studies/replicates_r64)"
std::string FullStudyLabel(const FullStudy& s);

// The paragraph of one case in Tables 15-17: the study's distributions, where the printed ratio
// lies under each protocol, and its verdict; JSON of the same numbers into *json.
std::string FullStudyCaseMarkdown(const FullStudy& s, const FullStudyCase& c, nlohmann::json* json);

// "COBYLA", "SQP": an optimiser as the prose names it.
std::string OptimiserName(const std::string& optimiser);

// "16" or "n/a" (not placed) or "not run": the percentile of the printed ratio under `protocol`.
std::string PercentileText(const FullStudyCase& c, const std::string& protocol);

// The per-optimiser line of one case in Tables 15-17 (after each study's paragraph): the
// percentile under fixed and redraw per optimiser, and whether the verdict depends on it.
// "" with fewer than two studies holding the case.
std::string OptimiserVerdictMarkdown(const std::vector<StudyCase>& per_optimiser, nlohmann::json* json);

// Tables 15-17, per case (items 5 and 7): the paragraph of the SQP study (`replicates.full_study_sqp`)
// and the verdict per optimiser beside the first study's; a sentence when the folder is named but
// absent; "" when none is named. JSON into (*replicate_json)["full_study_sqp"], ["per_optimiser"].
std::string SqpStudyCaseMarkdown(const std::optional<FullStudy>& first, const std::optional<FullStudy>& sqp,
                                 const std::string& sqp_folder, const std::string& case_name,
                                 nlohmann::json* replicate_json);

}  // namespace smc::studies
