// The chapter's claims and comparisons judged on an ensemble (claims.h).
#include "pipeline/ensemble/claims.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <stdexcept>

#include "pipeline/common/name_table.h"

namespace smc::ensemble {

namespace {

// The one name table of the claim quantities.
constexpr NameEntry<ClaimQuantity> kClaimQuantities[] = {
    {ClaimQuantity::kSettled, "settled"},
    {ClaimQuantity::kWithin, "within"},
    {ClaimQuantity::kNotDiverged, "not_diverged"},
    {ClaimQuantity::kNotBroached, "not_broached"},
    {ClaimQuantity::kNoOvershoot, "no_overshoot"},
};

Proportion Complement(const Proportion& p) {
  return {p.n - p.k, p.n, 1.0 - p.estimate, {1.0 - p.ci.high, 1.0 - p.ci.low}};
}

}  // namespace

const char* ToString(ClaimQuantity q) { return NameOf(kClaimQuantities, q); }

std::optional<ClaimQuantity> ClaimQuantityNamed(std::string_view name) {
  return ValueNamed(kClaimQuantities, name);
}

const std::vector<std::string>& ClaimQuantityNames() {
  static const std::vector<std::string> kNames = NamesOf(kClaimQuantities);
  return kNames;
}

const char* ToString(Verdict v) {
  switch (v) {
    case Verdict::kHolds: return "holds";
    case Verdict::kFails: return "fails";
    case Verdict::kUndecided: return "undecided";
  }
  return "?";
}

void VerdictCount::Add(Verdict v) {
  (v == Verdict::kHolds ? holds : v == Verdict::kFails ? fails : undecided) += 1;
}

std::size_t DesignIndex(const EnsemblePlan& plan, const std::string& label) {
  for (std::size_t d = 0; d < plan.designs.size(); ++d)
    if (plan.designs[d].label == label) return d;
  throw std::invalid_argument("ensemble: no design labelled '" + label + "'");
}

std::size_t CaseIndex(const EnsemblePlan& plan, const std::string& label) {
  for (std::size_t c = 0; c < plan.cases.size(); ++c)
    if (plan.cases[c].label == label) return c;
  throw std::invalid_argument("ensemble: no case labelled '" + label + "'");
}

Proportion ClaimProbability(const DesignAggregate& a, ClaimQuantity quantity) {
  switch (quantity) {
    case ClaimQuantity::kSettled:
    case ClaimQuantity::kNoOvershoot: return a.settled;
    case ClaimQuantity::kWithin: return a.within;
    case ClaimQuantity::kNotDiverged: return Complement(a.diverged);
    case ClaimQuantity::kNotBroached: return Complement(a.broached);
  }
  std::abort();  // every quantity is handled above
}

Verdict ClaimVerdict(const Proportion& p, double at_least) {
  if (p.n == 0) return Verdict::kUndecided;
  if (p.ci.low >= at_least) return Verdict::kHolds;
  if (p.ci.high < at_least) return Verdict::kFails;
  return Verdict::kUndecided;
}

Verdict ComparisonVerdict(const Proportion& p, double at_least) {
  if (p.n == 0) return Verdict::kUndecided;
  if (p.ci.low > at_least) return Verdict::kHolds;
  if (p.ci.high < at_least) return Verdict::kFails;
  return Verdict::kUndecided;
}

Proportion PairedLower(const std::vector<MemberResult>& members, std::size_t c, std::size_t a,
                       std::size_t b, Metric quantity) {
  std::size_t k = 0, n = 0;
  for (const auto& m : members) {
    const double va = MetricValue(m.records[c][a], quantity);
    const double vb = MetricValue(m.records[c][b], quantity);
    if (std::isnan(va) && std::isnan(vb)) continue;
    ++n;
    if (!std::isnan(va) && (std::isnan(vb) || va < vb)) ++k;
  }
  return Wilson(k, n);
}

std::vector<ClaimRow> JudgeClaim(const EnsemblePlan& plan, ClaimQuantity quantity,
                                 double at_least, const std::vector<std::string>& designs,
                                 const std::vector<CaseAggregate>& agg) {
  std::vector<ClaimRow> rows;
  for (std::size_t c = 0; c < plan.cases.size(); ++c)
    for (std::size_t d = 0; d < plan.designs.size(); ++d) {
      const std::string& label = plan.designs[d].label;
      if (std::find(designs.begin(), designs.end(), label) == designs.end()) continue;
      const Proportion p = ClaimProbability(agg.at(c).designs.at(d), quantity);
      rows.push_back({plan.cases[c].label, label, p, ClaimVerdict(p, at_least)});
    }
  return rows;
}

std::vector<ComparisonRow> JudgeComparison(const EnsemblePlan& plan, Metric quantity,
                                           const std::string& design,
                                           const std::vector<std::string>& against, double at_least,
                                           const std::vector<MemberResult>& members) {
  std::vector<ComparisonRow> rows;
  const std::size_t a = DesignIndex(plan, design);
  for (std::size_t c = 0; c < plan.cases.size(); ++c)
    for (const std::string& b : against) {
      const Proportion p = PairedLower(members, c, a, DesignIndex(plan, b), quantity);
      rows.push_back({plan.cases[c].label, b, p, ComparisonVerdict(p, at_least)});
    }
  return rows;
}

const char* ToString(ClaimKind k) {
  return k == ClaimKind::kProbabilityAtLeast ? "probability_at_least" : "paired_lower";
}

ClaimResult Judge(const ClaimSpec& spec, const EnsemblePlan& plan,
                  const std::vector<CaseAggregate>& agg, const std::vector<MemberResult>& members) {
  ClaimResult r{spec, {}, {}, {}};
  if (spec.kind == ClaimKind::kProbabilityAtLeast) {
    r.claim_rows = JudgeClaim(plan, spec.quantity, spec.at_least, spec.designs, agg);
    for (const ClaimRow& row : r.claim_rows) r.count.Add(row.verdict);
  } else {
    r.comparison_rows = JudgeComparison(plan, spec.metric, spec.design, spec.designs, spec.at_least, members);
    for (const ComparisonRow& row : r.comparison_rows) r.count.Add(row.verdict);
  }
  return r;
}

namespace {
void AddCount(VerdictCount& total, const VerdictCount& n) {
  total.holds += n.holds, total.fails += n.fails, total.undecided += n.undecided;
}
}  // namespace

EnsembleVerdicts JudgeAll(const EnsemblePlan& plan, const std::vector<ClaimSpec>& claims,
                          const std::vector<ClaimSpec>& comparisons,
                          const std::vector<CaseAggregate>& agg,
                          const std::vector<MemberResult>& members) {
  EnsembleVerdicts v;
  for (const ClaimSpec& c : claims) {
    v.claims.push_back(Judge(c, plan, agg, members));
    AddCount(v.claim_count, v.claims.back().count);
  }
  for (const ClaimSpec& c : comparisons) {
    v.comparisons.push_back(Judge(c, plan, agg, members));
    AddCount(v.comparison_count, v.comparisons.back().count);
  }
  return v;
}

}  // namespace smc::ensemble
