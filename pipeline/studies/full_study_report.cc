// Report forms of the committed full-size replicate studies (full_study.h).
#include "pipeline/studies/full_study_report.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <sstream>

#include "pipeline/compare/cells.h"
#include "pipeline/report/markdown.h"

namespace smc::studies {
namespace {

using compare::FormatNumber;

std::string FullStudyRatioText(const FullStudyProtocol& p) {
  return FormatNumber(p.mean, 3) + " +- " + FormatNumber(p.sd, 3) + " [" + FormatNumber(p.min, 3) + ", " +
         FormatNumber(p.max, 3) + "], 10th-90th percentiles " + FormatNumber(p.p10, 3) + " to " +
         FormatNumber(p.p90, 3);
}

// What the study's verdict says about the printed number.
const char* FullStudyVerdictMeaning(const std::string& protocol) {
  if (protocol == "none")
    return "Neither one fixed sea per search nor a fresh sea per evaluation, in this pipeline's rebuilt sea and "
           "with its optimiser, reaches the printed ratio: the published number is not explained here.";
  if (protocol == "redraw")
    return "Selecting the best of many noisy evaluations (a fresh sea per simulation) reproduces the printed "
           "ratio; it then measures the search's luck, not the printed optimised design.";
  return "One fixed sea per search places the printed ratio best: the printed gain is what a search in one "
         "realisation finds.";
}

}  // namespace

nlohmann::json PercentileJson(double percentile) {
  return std::isfinite(percentile) ? nlohmann::json(percentile) : nlohmann::json(nullptr);
}

std::string FullStudyLabel(const FullStudy& s) {
  return "from the full-size study at commit " + s.commit.substr(0, 12) + " (R = " + std::to_string(s.replicates) +
         ", `" + s.folder + "`)";
}

std::string FullStudyCaseMarkdown(const FullStudy& s, const FullStudyCase& c, nlohmann::json* json) {
  std::ostringstream md;
  md << "\n**Verdict " << FullStudyLabel(s) << ".** " << c.optimiser << ", R = " << c.replicates
     << " searches per protocol (this report's own replicates above use a reduced R; the study's numbers are read "
        "from its committed result.json, not recomputed).\n\n";
  report::Table t({"protocol", "ratio best seen / first draw over the R searches", "mean evaluations",
                   "printed ratio " + FormatNumber(c.printed_ratio, 3) + " lies"});
  nlohmann::json j = {{"source", s.folder}, {"commit", s.commit}, {"replicates", c.replicates},
                      {"optimiser", c.optimiser}, {"printed_ratio", c.printed_ratio}};
  for (const auto& [name, p] : c.protocols) {
    t.Row({name, FullStudyRatioText(p), FormatNumber(p.evaluations_mean, 0), p.lies});
    j["percentile_" + name] = PercentileJson(p.printed_percentile);
  }
  md << t.Markdown() << "\n- In words: " << c.verdict_words << ". " << FullStudyVerdictMeaning(c.verdict_protocol)
     << " Limits: the sea is rebuilt (Chapter III is not in the seed), "
     << periscope::CalibrationCountWords(s.calibration) << ", and a percentile from R = " << c.replicates
     << " resolves steps of " << FormatNumber(100.0 / std::max(1, c.replicates), 1)
     << ": one in a far tail rests on the few searches beside it.\n";
  j["verdict"] = {{"protocol", c.verdict_protocol}, {"words", c.verdict_words}};
  *json = j;
  return md.str();
}

std::string OptimiserName(const std::string& optimiser) {
  std::string u = optimiser;
  for (char& ch : u) ch = static_cast<char>(std::toupper(static_cast<unsigned char>(ch)));
  return u;
}

std::string PercentileText(const FullStudyCase& c, const std::string& protocol) {
  const auto it = c.protocols.find(protocol);
  if (it == c.protocols.end()) return "not run";
  return std::isfinite(it->second.printed_percentile) ? FormatNumber(it->second.printed_percentile, 0) : "n/a";
}

std::string OptimiserVerdictMarkdown(const std::vector<StudyCase>& per_optimiser, nlohmann::json* json) {
  int held = 0;
  for (const StudyCase& s : per_optimiser) held += s.c != nullptr;
  if (held < 2) return "";
  std::ostringstream md;
  nlohmann::json j = nlohmann::json::array();
  md << "\n- **Verdict per optimiser** (the full-size studies above; percentile of the printed ratio "
     << FormatNumber(per_optimiser[0].c ? per_optimiser[0].c->printed_ratio : NAN, 3) << "): ";
  bool first = true;
  for (const StudyCase& s : per_optimiser) {
    if (!s.c) continue;
    md << (first ? "" : "; ") << OptimiserName(s.c->optimiser) << " (R = " << s.c->replicates << ", commit "
       << s.study->commit.substr(0, 12) << ") " << PercentileText(*s.c, "fixed") << " under `fixed`, "
       << PercentileText(*s.c, "redraw") << " under `redraw`, placed best by `" << s.c->verdict_protocol << "`";
    j.push_back({{"optimiser", s.c->optimiser}, {"commit", s.study->commit}, {"replicates", s.c->replicates},
                 {"verdict", s.c->verdict_protocol}});
    for (const auto& [name, q] : s.c->protocols) j.back()["percentile_" + name] = PercentileJson(q.printed_percentile);
    first = false;
  }
  const bool depends = VerdictDependsOnOptimiser(per_optimiser);
  md << ". " << (depends ? "The verdict DEPENDS on the optimiser: which protocol explains the printed number "
                           "changes with how the search steers through a noisy objective."
                         : "The verdict does not depend on the optimiser.");
  if (NoProtocolExplains(per_optimiser)) md << " No protocol here explains the printed ratio under either optimiser.";
  md << "\n";
  *json = {{"per_optimiser", j}, {"depends_on_optimiser", depends},
           {"no_protocol_explains", NoProtocolExplains(per_optimiser)}};
  return md.str();
}

std::string SqpStudyCaseMarkdown(const std::optional<FullStudy>& first, const std::optional<FullStudy>& sqp,
                                 const std::string& sqp_folder, const std::string& case_name,
                                 nlohmann::json* replicate_json) {
  if (sqp_folder.empty()) return "";
  if (!sqp)
    return "\n- The SQP full-size study named by `replicates.full_study_sqp` (`" + sqp_folder +
           "`) is not in this checkout: no verdict from it here.\n";
  const FullStudyCase* c = sqp->Find(case_name);
  if (!c) return "";
  std::string md = FullStudyCaseMarkdown(*sqp, *c, &(*replicate_json)["full_study_sqp"]);
  nlohmann::json per = nullptr;
  md += OptimiserVerdictMarkdown({{first ? &*first : nullptr, first ? first->Find(case_name) : nullptr}, {&*sqp, c}},
                                 &per);
  if (!per.is_null()) (*replicate_json)["per_optimiser"] = per;
  return md;
}

}  // namespace smc::studies
