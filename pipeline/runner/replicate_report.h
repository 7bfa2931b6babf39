#pragma once
// Report forms of the replicate searches (replicates.h; issue 11, items 3, 4 and 7): per case the
// distributions over replicates under each protocol, where the printed ratio falls, the verdict in
// words, and replicates.csv.
#include <cmath>
#include <map>
#include <vector>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "pipeline/compare/cells.h"
#include "pipeline/report/markdown.h"
#include "pipeline/periscope/replicates.h"
#include "pipeline/runner/full_study.h"
#include "pipeline/runner/spread_report.h"

namespace smc::runner {

inline std::string ReplicatesCsvHeader() {
  return "table,case,optimiser,protocol,replicate,stream_seed,first_draw_rms_ft,best_seen_rms_ft,ratio,"
         "evaluations,scaled_distance,best_seen_index,best_seen_seed,status\n";
}

inline std::string ReplicatesCsvRows(int table, const periscope::ReplicateStudy& st) {
  std::ostringstream o;
  o.precision(10);
  auto num = [&](double v) {
    if (std::isfinite(v)) o << v;
  };
  for (const auto& d : st.protocols)
    for (const auto& r : d.searches) {
      o << table << ',' << st.case_name << ',' << st.optimiser << ',' << periscope::ToString(r.protocol)
        << ',' << r.replicate << ',' << r.stream_seed << ',';
      num(r.first_draw_rms_ft);
      o << ',';
      num(r.best_seen_rms_ft);
      o << ',';
      num(r.ratio);
      o << ',' << r.evaluations << ',';
      num(r.scaled_distance);
      o << ',' << r.best_seen_index << ',' << r.best_seen_seed << ',' << r.status << '\n';
    }
  return o.str();
}

// The verdict sentence of one case (item 7).
inline std::string VerdictWords(double printed_ratio, const periscope::ReplicateStudy& st) {
  using compare::FormatNumber;
  const periscope::Verdict v = periscope::BestPlacing(printed_ratio, st);
  if (!std::isfinite(printed_ratio)) return "no printed ratio to place";
  if (v.protocol == "none")
    return "no protocol here explains the printed ratio " + FormatNumber(printed_ratio, 3) +
           ": it lies outside every replicate of every protocol run";
  return "the printed ratio " + FormatNumber(printed_ratio, 3) + " is placed best by `" + v.protocol +
         "` (percentile " + FormatNumber(v.percentile, 0) + (v.middle ? ", inside the middle 90 %" : ", in a tail") +
         ")";
}

// The paragraph of one case in Tables 15-17, and its JSON.
inline std::string ReplicateMarkdown(const periscope::ReplicateStudy& st, double printed_ratio,
                                     nlohmann::json* json) {
  using compare::FormatNumber;
  std::ostringstream md;
  const int R = st.protocols.empty() ? 0 : static_cast<int>(st.protocols[0].searches.size());
  md << "\n**Replicate searches (" << st.optimiser << ", R = " << R
     << " per protocol).** Each replicate is a whole optimisation from the printed initial design in "
        "this case's calibrated sea with its own stream of realisations (replicates.h); ratio = best RMS "
        "seen over the feasible evaluations / the initial design's first draw (both at the search "
        "protocol). `fixed`: one realisation per replicate (replicate 0 is the search above); `redraw`: "
        "a fresh realisation per evaluation.\n\n";
  report::Table t({"protocol", "ratio best seen / first draw", "evaluations", "scaled distance of best seen",
                   "printed ratio " + FormatNumber(printed_ratio, 3) + " lies"});
  nlohmann::json j = {{"optimiser", st.optimiser}, {"replicates", R},
                      {"printed_ratio", JsonNumber(printed_ratio)}};
  for (const auto& d : st.protocols) {
    const std::string where = periscope::PlaceInWords(printed_ratio, d);
    t.Row({periscope::ToString(d.protocol), SpreadText(d.ratio, 3), SpreadText(d.evaluations, 0),
           SpreadText(d.scaled_distance, 2), where});
    nlohmann::json searches = nlohmann::json::array();
    for (const auto& r : d.searches)
      searches.push_back({{"replicate", r.replicate}, {"stream_seed", r.stream_seed},
                          {"first_draw_rms_ft", JsonNumber(r.first_draw_rms_ft)},
                          {"best_seen_rms_ft", JsonNumber(r.best_seen_rms_ft)},
                          {"ratio", JsonNumber(r.ratio)}, {"evaluations", r.evaluations},
                          {"scaled_distance", JsonNumber(r.scaled_distance)},
                          {"best_seen_index", r.best_seen_index}, {"best_seen_seed", r.best_seen_seed},
                          {"best_seen_x", r.best_seen_x}, {"status", r.status}});
    j["protocols"][periscope::ToString(d.protocol)] = {
        {"ratio", SpreadJson(d.ratio)}, {"evaluations", SpreadJson(d.evaluations)},
        {"scaled_distance", SpreadJson(d.scaled_distance)},
        {"printed_ratio_percentile", JsonNumber(periscope::PercentileOf(printed_ratio, periscope::Ratios(d)))},
        {"printed_ratio_lies", where}, {"searches", searches}};
  }
  md << t.Markdown() << "\n";
  const periscope::Verdict v = periscope::BestPlacing(printed_ratio, st);
  md << "- Verdict: " << VerdictWords(printed_ratio, st) << ". Limits: the sea is rebuilt (Chapter III is "
        "not in the seed), the calibration meets its targets in one case of four, and with R = "
     << R << " a percentile resolves steps of " << (R > 0 ? FormatNumber(100.0 / R, 0) : "-")
     << "; one in a far tail rests on the few replicates beside it.\n";
  j["verdict"] = {{"protocol", v.protocol}, {"percentile", JsonNumber(v.percentile)}, {"middle_90", v.middle},
                  {"words", VerdictWords(printed_ratio, st)}};
  *json = j;
  return md.str();
}

// Issue 11 item 3: how much of a redraw search's in-search gain survives out of sample.
inline std::string OutOfSampleMarkdown(const periscope::OutOfSample& o, double printed_ratio,
                                       nlohmann::json* json) {
  using compare::FormatNumber;
  std::ostringstream md;
  const std::size_t m = o.ratios.size();
  md << "- Out of sample (item 3): the best-seen design of `redraw` replicate " << o.replicate
     << " (in-search ratio best seen / first draw " << FormatNumber(o.in_search_ratio, 3)
     << ") re-evaluated in the " << m << " realisations of the realisation spread above, paired with "
        "the printed initial design there (reporting protocol): RMS ratio "
     << SpreadText(o.ratio, 3) << ", lower in " << o.lower << " of " << o.paired << " realisations where both ran";
  if (std::isfinite(o.surviving_gain)) {
    const double pct = std::abs(100.0 * o.surviving_gain) < 0.5 ? 0.0 : 100.0 * o.surviving_gain;  // no "-0 %"
    md << "; share of the in-search gain that survives: " << FormatNumber(pct, 0) << " %";
  }
  md << ". The thesis printed " << FormatNumber(printed_ratio, 3) << ": a gain seen only in the search's "
     << "own draws is selection on a noisy objective, one that survives is the design's.\n";
  *json = {{"replicate", o.replicate}, {"stream_seed", o.stream_seed},
           {"in_search_ratio", JsonNumber(o.in_search_ratio)}, {"ratios", [&] {
              nlohmann::json a = nlohmann::json::array();
              for (double r : o.ratios) a.push_back(JsonNumber(r));
              return a;
            }()},
           {"ratio", SpreadJson(o.ratio)}, {"lower", o.lower}, {"paired", o.paired},
           {"surviving_gain", JsonNumber(o.surviving_gain)}};
  return md.str();
}

// One printed ratio of Tables 15-17 and its replicate study, for Table 18's verdict section.
struct PlacedRatio {
  int table = 0;
  std::string case_name;
  double printed_ratio = 0.0;
  const periscope::ReplicateStudy* study = nullptr;
  std::string full_study;  // the table's `replicates.full_study` folder ("" when none; full_study.h)
};

// Table 18 (issue 11, item 7): the same verdict from the committed full-size study, per table and
// case, read from the study's own result.json files (full_study.h). "" when no table names one.
inline std::string FullStudyVerdictSection(const std::vector<PlacedRatio>& placed, nlohmann::json* json) {
  using compare::FormatNumber;
  std::map<int, FullStudy> studies;
  for (const PlacedRatio& p : placed)
    if (!p.full_study.empty() && FullStudyPresent(p.full_study) && !studies.count(p.table))
      studies.emplace(p.table, ReadFullStudy(p.full_study, "table" + std::to_string(p.table)));
  if (studies.empty()) return "";
  const FullStudy& any = studies.begin()->second;
  std::ostringstream md;
  md << "### The verdict " << FullStudyLabel(any) << "\n\n"
     << "The printed ratios placed among the full-size study's searches (its committed result.json files; not "
        "recomputed here). Percentile = mid-rank among the R searches of that protocol; the verdict is the "
        "protocol that places the ratio nearest its middle, `none` when it lies outside every search of both.\n\n";
  report::Table t({"table", "case", "optimiser", "R", "printed ratio", "fixed: ratio mean [min, max]",
                   "percentile under fixed", "redraw: ratio mean [min, max]", "percentile under redraw", "verdict"});
  nlohmann::json rows = nlohmann::json::array();
  std::map<std::string, int> count;
  std::vector<std::string> unexplained;
  for (const PlacedRatio& p : placed) {
    const auto it = studies.find(p.table);
    const FullStudyCase* c = it == studies.end() ? nullptr : it->second.Find(p.case_name);
    if (!c) continue;
    auto cell = [&](const std::string& name, bool pct) -> std::string {
      const auto pi = c->protocols.find(name);
      if (pi == c->protocols.end()) return "not run";
      const FullStudyProtocol& q = pi->second;
      if (pct) return std::isfinite(q.printed_percentile) ? FormatNumber(q.printed_percentile, 0) : "n/a";
      return FormatNumber(q.mean, 3) + " [" + FormatNumber(q.min, 3) + ", " + FormatNumber(q.max, 3) + "]";
    };
    ++count[c->verdict_protocol];
    if (c->verdict_protocol == "none") unexplained.push_back("Table " + std::to_string(p.table) + " " + p.case_name);
    t.Row({std::to_string(p.table), p.case_name, c->optimiser, std::to_string(c->replicates),
           FormatNumber(c->printed_ratio, 3), cell("fixed", false), cell("fixed", true), cell("redraw", false),
           cell("redraw", true), c->verdict_words});
    nlohmann::json jr = {{"table", p.table}, {"case", p.case_name}, {"optimiser", c->optimiser},
                         {"replicates", c->replicates}, {"verdict", c->verdict_protocol}};
    for (const auto& [name, q] : c->protocols)
      jr["percentile_" + name] = std::isfinite(q.printed_percentile) ? nlohmann::json(q.printed_percentile)
                                                                     : nlohmann::json(nullptr);
    rows.push_back(jr);
  }
  md << t.Markdown() << "\n- In the full-size study: placed best by `fixed` " << count["fixed"] << ", by `redraw` "
     << count["redraw"] << ", by no protocol here " << count["none"];
  if (!unexplained.empty()) {
    md << " (";
    for (std::size_t i = 0; i < unexplained.size(); ++i) md << (i ? ", " : "") << unexplained[i];
    md << ")";
  }
  md << ". Optimiser: COBYLA only (the study's; `optimiser: sqp` and the calibration modes shared / none are "
        "variants, scenarios/variants/). Limits as above: rebuilt sea, calibration meeting its targets in one case "
        "of four, and with R = "
     << any.replicates << " a tail percentile rests on the few searches beside it.\n\n";
  *json = {{"source", any.folder}, {"commit", any.commit}, {"replicates", any.replicates}, {"rows", rows},
           {"placed_by_fixed", count["fixed"]}, {"placed_by_redraw", count["redraw"]}, {"unexplained", count["none"]}};
  return md.str();
}

// Table 18: per table and case, the percentile of the printed ratio under each protocol and the
// verdict; then the count of cases each protocol places, and those no protocol explains.
inline std::string ProtocolVerdictSection(const std::vector<PlacedRatio>& placed, nlohmann::json* json) {
  using compare::FormatNumber;
  std::ostringstream md;
  md << "## Which protocol of the search produced the printed ratios (issue 11)\n\n"
        "Each printed ratio optimised / initial RMS of Tables 15-17 placed in the distribution of R replicate "
        "searches per case (the tables' `replicates` paragraphs; replicates.h): under `fixed` (one realisation "
        "per search, the control) and `redraw` (a fresh realisation per evaluation, best seen / first draw). "
        "The printed ratios are only placed, never fitted.\n\n";
  report::Table t({"table", "case", "optimiser", "R", "printed ratio", "percentile under fixed",
                   "percentile under redraw", "verdict"});
  nlohmann::json rows = nlohmann::json::array();
  std::map<std::string, int> count;
  std::vector<std::string> unexplained;
  for (const PlacedRatio& p : placed) {
    if (!p.study) continue;
    std::string pf = "not run", pr = "not run";
    nlohmann::json jr = {{"table", p.table}, {"case", p.case_name}, {"printed_ratio", JsonNumber(p.printed_ratio)},
                         {"optimiser", p.study->optimiser}};
    int R = 0;
    for (const auto& d : p.study->protocols) {
      R = static_cast<int>(d.searches.size());
      const double pct = periscope::PercentileOf(p.printed_ratio, periscope::Ratios(d));
      const std::string text = std::isfinite(pct) ? FormatNumber(pct, 0) : "n/a";
      (d.protocol == periscope::SeaPerEvaluation::kFixed ? pf : pr) = text;
      jr[std::string("percentile_") + periscope::ToString(d.protocol)] = JsonNumber(pct);
    }
    const periscope::Verdict v = periscope::BestPlacing(p.printed_ratio, *p.study);
    ++count[v.protocol];
    if (v.protocol == "none") unexplained.push_back("Table " + std::to_string(p.table) + " " + p.case_name);
    t.Row({std::to_string(p.table), p.case_name, p.study->optimiser, std::to_string(R),
           FormatNumber(p.printed_ratio, 3), pf, pr, VerdictWords(p.printed_ratio, *p.study)});
    jr["verdict"] = v.protocol;
    jr["verdict_percentile"] = JsonNumber(v.percentile);
    rows.push_back(jr);
  }
  md << t.Markdown() << "\n";
  md << "- Cases placed best by `fixed`: " << count["fixed"] << "; by `redraw`: " << count["redraw"]
     << "; explained by no protocol here: " << count["none"];
  if (!unexplained.empty()) {
    md << " (";
    for (std::size_t i = 0; i < unexplained.size(); ++i) md << (i ? ", " : "") << unexplained[i];
    md << ")";
  }
  md << ".\n- What it says about the published numbers: a printed ratio that only `redraw` places is what "
        "selecting the best of many noisy evaluations gives, not a property of the printed optimised design; "
        "one that no protocol places is not reached by this pipeline's sea and searches at all. Limits: the sea "
        "is rebuilt (Chapter III is not in the seed), the calibration meets its targets in one case of four, "
        "and a percentile from R replicates resolves steps of 100 / R, so a ratio in a far tail rests on few "
        "members. `make reproduce` runs a reduced R (the tables' `replicates.count`); the full-size study is "
        "documented in scenarios/README_periscope.md.\n\n";
  *json = {{"rows", rows}, {"placed_by_fixed", count["fixed"]}, {"placed_by_redraw", count["redraw"]},
           {"unexplained", count["none"]}};
  nlohmann::json full = nullptr;
  md << FullStudyVerdictSection(placed, &full);
  if (!full.is_null()) (*json)["full_study"] = full;
  return md.str();
}

}  // namespace smc::runner
