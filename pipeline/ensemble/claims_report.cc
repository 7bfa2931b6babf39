// The words of an ensemble's verdicts and its speed line (ensemble_report.h).
#include "pipeline/compare/cells.h"
#include "pipeline/ensemble/ensemble_report.h"
#include "pipeline/report/markdown.h"

namespace smc::ensemble {

using compare::FormatNumber;
using nlohmann::json;

namespace {
namespace claim_forms {  // (a unity batch shares one anonymous namespace)

// "[low, high]" of a Wilson interval, for the verdict words.
std::string IntervalText(const Proportion& p) {
  return "[" + FormatNumber(p.ci.low, 3) + ", " + FormatNumber(p.ci.high, 3) + "]";
}

}  // namespace claim_forms
}  // namespace

using claim_forms::IntervalText;

// The verdict of a claim row in words (claims.h: holds when the interval lies at or above).
std::string ClaimWords(Verdict v, const Proportion& p, double at_least,
                       std::uint64_t members) {
  const std::string ci = IntervalText(p);
  if (v == Verdict::kHolds)
    return "holds: the 95 % interval " + ci + " lies at or above " + FormatNumber(at_least, 2);
  if (v == Verdict::kFails)
    return "fails: the 95 % interval " + ci + " lies below " + FormatNumber(at_least, 2);
  return "undecided at " + std::to_string(members) + " members: the 95 % interval " + ci +
         " contains " + FormatNumber(at_least, 2) + " (run the full size)";
}

// The verdict of a comparison row in words (claims.h: holds when the interval lies above).
std::string ComparisonWords(Verdict v, const Proportion& p, double at_least,
                            std::uint64_t members) {
  const std::string ci = IntervalText(p);
  if (v == Verdict::kHolds)
    return "holds: the 95 % interval " + ci + " lies above " + FormatNumber(at_least, 2);
  if (v == Verdict::kFails)
    return "fails: the 95 % interval " + ci + " lies below " + FormatNumber(at_least, 2);
  return "undecided at " + std::to_string(members) + " members: the 95 % interval " + ci +
         " contains " + FormatNumber(at_least, 2) + " (run the full size)";
}

std::string ClaimsMarkdown(const EnsembleVerdicts& v, std::uint64_t members) {
  if (v.claims.empty()) return "";
  std::string md = "## The chapter's claims\n\n";
  for (const ClaimResult& r : v.claims) {
    const ClaimSpec& claim = r.spec;
    md += "> " + claim.text + "\n\nChecked as P(" + ToString(claim.quantity) + ") >= " +
          FormatNumber(claim.at_least, 2) + " in every case, for each design named.\n\n";
    report::Table t({"case", "design", "P(" + std::string(ToString(claim.quantity)) + ") [Wilson 95 %]", "verdict"});
    for (const ClaimRow& row : r.claim_rows)
      t.Row({row.case_label, row.design_label, ProbText(row.probability),
             ClaimWords(row.verdict, row.probability, claim.at_least, members)});
    md += t.Markdown() + "\n";
  }
  return md;
}

json ClaimsJson(const EnsembleVerdicts& v) {
  json out = json::array();
  for (const ClaimResult& r : v.claims) {
    json rows = json::array();
    for (const ClaimRow& row : r.claim_rows)
      rows.push_back({{"case", row.case_label}, {"design", row.design_label},
                      {"probability", ProbJson(row.probability)}, {"verdict", ToString(row.verdict)}});
    out.push_back({{"text", r.spec.text}, {"quantity", ToString(r.spec.quantity)},
                   {"at_least", r.spec.at_least}, {"rows", rows}});
  }
  return out;
}

std::string ComparisonsMarkdown(const EnsembleVerdicts& v, std::uint64_t members) {
  if (v.comparisons.empty()) return "";
  std::string md = "## The chapter's comparisons (paired: the same plant and sea for both designs)\n\n";
  for (const ClaimResult& r : v.comparisons) {
    const ClaimSpec& cmp = r.spec;
    md += "> " + cmp.text + "\n\nChecked as P(" + cmp.design + " has the lower " + ToString(cmp.metric) +
          " on the same member) > " + FormatNumber(cmp.at_least, 2) +
          " in every case (a diverged run loses).\n\n";
    report::Table t({"case", "against", "P(lower) [Wilson 95 %]", "members compared", "verdict"});
    for (const ComparisonRow& row : r.comparison_rows)
      t.Row({row.case_label, row.against, ProbText(row.probability), std::to_string(row.probability.n),
             ComparisonWords(row.verdict, row.probability, cmp.at_least, members)});
    md += t.Markdown() + "\n";
  }
  return md;
}

json ComparisonsJson(const EnsembleVerdicts& v) {
  json out = json::array();
  for (const ClaimResult& r : v.comparisons) {
    json rows = json::array();
    for (const ComparisonRow& row : r.comparison_rows)
      rows.push_back({{"case", row.case_label}, {"against", row.against},
                      {"probability", ProbJson(row.probability)}, {"verdict", ToString(row.verdict)}});
    out.push_back({{"text", r.spec.text}, {"quantity", ToString(r.spec.metric)}, {"design", r.spec.design},
                   {"at_least", r.spec.at_least}, {"rows", rows}});
  }
  return out;
}

std::string SpeedSentence(std::uint64_t members_run, std::uint64_t runs_per_member, double cpu_s,
                          int threads, const std::string& none_computed_because) {
  // With nothing measured, the same line as a measured speed (a timing: the diff masks it), so
  // that a report merged from shards reads like one computed here.
  if (members_run == 0 || !(cpu_s > 0.0))
    return "Speed (a timing, not a result): not measured in this process (" +
           (members_run == 0 ? "no member was computed here: " + none_computed_because
                             : std::string("no CPU time was measured")) + ").";
  const double rate = static_cast<double>(members_run) / cpu_s;
  const double runs = rate * static_cast<double>(runs_per_member);
  return "Speed (a timing, not a result): " + FormatNumber(rate, 1) + " members per second per core, " +
         FormatNumber(runs, 1) + " simulations per second per core (" + std::to_string(members_run) +
         " members x " + std::to_string(runs_per_member) + " runs in " + FormatNumber(cpu_s, 3) +
         " s of CPU time on " + std::to_string(threads) + " threads).";
}

}  // namespace smc::ensemble
