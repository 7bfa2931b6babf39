#pragma once
// The chapter's claims and paired comparisons judged on an ensemble (scenario keys `claims:`
// and `comparisons:`, scenarios/README_ensemble.md). Each verdict comes from where a Wilson
// 95 % interval (statistics.h) lies against the claim's threshold:
//   claim       P(quantity) >= at_least, per case and per design named: holds when the
//               interval's low end is >= at_least, fails when its high end is < at_least;
//   comparison  P(design A's quantity < design B's on the same member) > at_least, per case
//               and per design B in `against`: holds when low > at_least, fails when
//               high < at_least. A diverged run (NaN) loses; members where both diverged
//               are left out;
// otherwise (or with no member) undecided at this member count. The report
// (ensemble_report.h) only words these results.
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "pipeline/ensemble/aggregate.h"

namespace smc::ensemble {

// What a claim is the probability of (scenario `claims: quantity:`; one name table,
// claims.cc): settled | within | not_diverged | not_broached | no_overshoot (approach
// ensembles: their members' `settled`, which for an approach is reaching the band without
// overshoot). Claims are worded positively: not_diverged and not_broached are complements.
enum class ClaimQuantity { kSettled, kWithin, kNotDiverged, kNotBroached, kNoOvershoot };
const char* ToString(ClaimQuantity q);
std::optional<ClaimQuantity> ClaimQuantityNamed(std::string_view name);  // nullopt: none
const std::vector<std::string>& ClaimQuantityNames();                   // table order

enum class Verdict { kHolds, kFails, kUndecided };
const char* ToString(Verdict v);  // holds | fails | undecided

struct VerdictCount {
  int holds = 0, fails = 0, undecided = 0;
  void Add(Verdict v);
};

struct ClaimRow {
  std::string case_label, design_label;
  Proportion probability;  // P(quantity) with its Wilson interval
  Verdict verdict = Verdict::kUndecided;
};

struct ComparisonRow {
  std::string case_label, against;
  Proportion probability;  // P(design lower than `against`) with its Wilson interval
  Verdict verdict = Verdict::kUndecided;
};

// The design / case of `plan` labelled `label` (std::invalid_argument when there is none).
std::size_t DesignIndex(const EnsemblePlan& plan, const std::string& label);
std::size_t CaseIndex(const EnsemblePlan& plan, const std::string& label);

// P(quantity) of a claim: not_diverged and not_broached are the complements of P(diverged)
// and P(broached).
Proportion ClaimProbability(const DesignAggregate& a, ClaimQuantity quantity);

Verdict ClaimVerdict(const Proportion& p, double at_least);       // low >= at_least holds
Verdict ComparisonVerdict(const Proportion& p, double at_least);  // low > at_least holds

// P(design a's `quantity` < design b's on the same member) in case c, a diverged run losing.
Proportion PairedLower(const std::vector<MemberResult>& members, std::size_t c, std::size_t a,
                       std::size_t b, Metric quantity);

// One claim (P(quantity) >= at_least for each design labelled in `designs`) over every case:
// rows case by case, the named designs in the plan's order. `agg`: Aggregate(...), per case.
std::vector<ClaimRow> JudgeClaim(const EnsemblePlan& plan, ClaimQuantity quantity,
                                 double at_least, const std::vector<std::string>& designs,
                                 const std::vector<CaseAggregate>& agg);

// One comparison (`design` has the lower `quantity` than each design in `against`) over
// every case: rows case by case, then in `against` order.
std::vector<ComparisonRow> JudgeComparison(const EnsemblePlan& plan, Metric quantity,
                                           const std::string& design,
                                           const std::vector<std::string>& against, double at_least,
                                           const std::vector<MemberResult>& members);

// A claim as the scenario declares it (`claims:` are kProbabilityAtLeast, `comparisons:`
// kPairedLower), owned by this stage: its kind, the metric and the comparison's threshold.
enum class ClaimKind { kProbabilityAtLeast, kPairedLower };
const char* ToString(ClaimKind k);  // probability_at_least | paired_lower
struct ClaimSpec {
  ClaimKind kind = ClaimKind::kProbabilityAtLeast;
  std::string text;                                     // the chapter's words
  ClaimQuantity quantity = ClaimQuantity::kSettled;     // kProbabilityAtLeast
  Metric metric = Metric::kRmsAboutCommandFt;           // kPairedLower (lower is better)
  std::string design;                                   // kPairedLower: design A
  std::vector<std::string> designs;  // kProbabilityAtLeast: the designs; kPairedLower: against
  double at_least = 0.9;
};

// A claim judged: its rows (claim_rows for kProbabilityAtLeast, comparison_rows for
// kPairedLower), each with its verdict, and their count.
struct ClaimResult {
  ClaimSpec spec;
  std::vector<ClaimRow> claim_rows;
  std::vector<ComparisonRow> comparison_rows;
  VerdictCount count;
};
ClaimResult Judge(const ClaimSpec& spec, const EnsemblePlan& plan,
                  const std::vector<CaseAggregate>& agg, const std::vector<MemberResult>& members);

// Every claim and comparison of a scenario judged, with the counts the summary states.
struct EnsembleVerdicts {
  std::vector<ClaimResult> claims, comparisons;
  VerdictCount claim_count, comparison_count;
};
EnsembleVerdicts JudgeAll(const EnsemblePlan& plan, const std::vector<ClaimSpec>& claims,
                          const std::vector<ClaimSpec>& comparisons,
                          const std::vector<CaseAggregate>& agg,
                          const std::vector<MemberResult>& members);

}  // namespace smc::ensemble
