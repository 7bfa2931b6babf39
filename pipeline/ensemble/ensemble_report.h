#pragma once
// The forms of an ensemble report (kind: ensemble): table.md's text, table.csv, result.json's
// "ensemble" entry and the summary line, from the stage's results alone (aggregate.h, claims.h).
// Every verdict the text states is a field of EnsembleVerdicts; the words are made here, in
// one place (ClaimWords, ComparisonWords). The runner (runner/ensemble_job.cc) adds the
// figures, the diagrams, the speed and the provenance.
#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "pipeline/ensemble/aggregate.h"
#include "pipeline/ensemble/claims.h"
#include "pipeline/ensemble/ensemble.h"

namespace smc::ensemble {

// What the report says of the scenario beyond the plan.
struct ReportContext {
  std::string scenario_file;           // named in the command that runs the full size
  std::uint64_t full_size_members = 0;  // the study's intended size
  double within_required_fraction = 0.95;
};

struct EnsembleReportForms {
  std::string markdown;       // table.md after its header: intro, claims, cases (no figures)
  std::string csv;            // table.csv
  nlohmann::json ensemble;    // result.json's "ensemble"
  std::string members_jsonl;  // members.jsonl
  std::string summary;        // "N members x C cases x D designs; claims: ..."
};

// The forms of an ensemble whose members are 0 .. members-1 in order (checked by the caller).
EnsembleReportForms FormEnsembleReport(const PreparedEnsemble& e, const ReportContext& context,
                                       const std::vector<CaseAggregate>& agg,
                                       const EnsembleVerdicts& verdicts,
                                       const std::vector<MemberResult>& members);

// A table cell of a statistic (NaN: "n/a"), of a probability ("p [low, high]") and its JSON.
std::string StatText(double v, int decimals);
std::string ProbText(const Proportion& p);
nlohmann::json ProbJson(const Proportion& p);

// The verdict of a claim row / comparison row in words (claims.h's rules), at `members`.
std::string ClaimWords(Verdict v, const Proportion& p, double at_least, std::uint64_t members);
std::string ComparisonWords(Verdict v, const Proportion& p, double at_least, std::uint64_t members);

// "## The chapter's claims" / "## The chapter's comparisons ..." (empty without any) and
// their result.json arrays.
std::string ClaimsMarkdown(const EnsembleVerdicts& v, std::uint64_t members);
std::string ComparisonsMarkdown(const EnsembleVerdicts& v, std::uint64_t members);
nlohmann::json ClaimsJson(const EnsembleVerdicts& v);
nlohmann::json ComparisonsJson(const EnsembleVerdicts& v);

// The speed line of a report (a timing: smc_repro diff masks it): members per second per core
// and simulations per second per core, or, with no member run or no CPU time, why not.
std::string SpeedSentence(std::uint64_t members_run, std::uint64_t runs_per_member, double cpu_s,
                          int threads, const std::string& none_computed_because);

}  // namespace smc::ensemble
