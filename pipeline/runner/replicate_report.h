#pragma once
// Report forms of the replicate searches (replicates.h; issue 11, items 3, 4 and 7): per case the
// distributions over replicates under each protocol, where the printed ratio falls, the verdict in
// words, and replicates.csv.
#include <algorithm>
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
  std::string calibration_mode;  // of the table's sea (per_case | shared | none; "" when not known)
  std::string full_study_sqp;    // the table's `replicates.full_study_sqp` folder ("" when none)
};

// "- Calibration mode of every verdict above: `per_case` ...": which wave-force scales the searches
// ran in (issue 11, item 6). "" when no mode is known.
inline std::string CalibrationModeLine(const std::vector<std::string>& modes, const std::string& whose) {
  std::vector<std::string> distinct;
  for (const std::string& m : modes)
    if (!m.empty() && std::find(distinct.begin(), distinct.end(), m) == distinct.end()) distinct.push_back(m);
  if (distinct.empty()) return "";
  std::string out = "- Calibration mode of every verdict " + whose + ": ";
  for (std::size_t i = 0; i < distinct.size(); ++i) out += (i ? ", `" : "`") + distinct[i] + "`";
  if (distinct.size() == 1 && distinct[0] == "per_case")
    out += " (each case its own two wave-force scales, fitted to the printed Table 15 initial design; the "
           "searches of each case ran in that case's calibrated sea)";
  return out + ".\n";
}

// Table 18 (issue 11, item 7): the same verdict from the committed full-size study, per table and
// case, read from the study's own result.json files (full_study.h). "" when no table names one.
// The committed studies named by `folder` of each table (full_study or full_study_sqp), by table.
inline std::map<int, FullStudy> ReadPlacedStudies(const std::vector<PlacedRatio>& placed,
                                                  std::string PlacedRatio::*folder) {
  std::map<int, FullStudy> studies;
  for (const PlacedRatio& p : placed)
    if (!(p.*folder).empty() && FullStudyPresent(p.*folder) && !studies.count(p.table))
      studies.emplace(p.table, ReadFullStudy(p.*folder, "table" + std::to_string(p.table)));
  return studies;
}

inline std::string FullStudyVerdictSection(const std::vector<PlacedRatio>& placed, nlohmann::json* json,
                                           std::string PlacedRatio::*folder = &PlacedRatio::full_study) {
  using compare::FormatNumber;
  const std::map<int, FullStudy> studies = ReadPlacedStudies(placed, folder);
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
  if (any.cases.empty() || any.cases[0].optimiser == "cobyla")
    md << ". Optimiser: COBYLA only (the study's; `optimiser: sqp` and the calibration modes shared / none are "
          "variants, scenarios/variants/).";
  else
    md << ". Optimiser: " << OptimiserName(any.cases[0].optimiser) << " only (the study's; COBYLA is the study named by "
          "`replicates.full_study`; the calibration modes shared / none are variants, scenarios/variants/).";
  md << " Limits as above: rebuilt sea, calibration meeting its targets in one case "
        "of four, and with R = "
     << any.replicates << " a tail percentile rests on the few searches beside it.\n";
  {
    std::vector<std::string> modes;
    for (const auto& [table, st] : studies) modes.push_back(st.calibration_mode);
    md << CalibrationModeLine(modes, "of the study (its result.json)");
  }
  md << "\n";
  *json = {{"source", any.folder}, {"commit", any.commit}, {"replicates", any.replicates}, {"rows", rows},
           {"placed_by_fixed", count["fixed"]}, {"placed_by_redraw", count["redraw"]}, {"unexplained", count["none"]}};
  return md.str();
}

// Table 18 (issue 11, items 5 and 7): per table and case, the percentile of the printed ratio under
// fixed and redraw in each optimiser's full-size study (full_study: COBYLA, full_study_sqp: SQP),
// whether the verdict depends on the optimiser, and the cases no protocol explains under any.
// "" unless both studies are present for some table.
inline std::string OptimiserVerdictSection(const std::vector<PlacedRatio>& placed, nlohmann::json* json) {
  using compare::FormatNumber;
  const std::map<int, FullStudy> a = ReadPlacedStudies(placed, &PlacedRatio::full_study);
  const std::map<int, FullStudy> b = ReadPlacedStudies(placed, &PlacedRatio::full_study_sqp);
  std::vector<std::string> depends, unexplained, one_only;
  report::Table t({"table", "case", "printed ratio", "optimiser A", "A: percentile under fixed", "A: under redraw",
                   "A: placed best by", "optimiser B", "B: percentile under fixed", "B: under redraw",
                   "B: placed best by", "verdict depends on the optimiser"});
  nlohmann::json rows = nlohmann::json::array();
  std::string label_a, label_b;
  for (const PlacedRatio& p : placed) {
    const auto ia = a.find(p.table), ib = b.find(p.table);
    if (ia == a.end() || ib == b.end()) continue;
    const std::vector<StudyCase> per = {{&ia->second, ia->second.Find(p.case_name)},
                                        {&ib->second, ib->second.Find(p.case_name)}};
    if (!per[0].c || !per[1].c) continue;
    if (label_a.empty()) label_a = OptimiserName(per[0].c->optimiser) + " " + FullStudyLabel(ia->second);
    if (label_b.empty()) label_b = OptimiserName(per[1].c->optimiser) + " " + FullStudyLabel(ib->second);
    const std::string where = "Table " + std::to_string(p.table) + " " + p.case_name;
    const bool dep = VerdictDependsOnOptimiser(per);
    if (dep) depends.push_back(where);
    if (NoProtocolExplains(per)) unexplained.push_back(where);
    else if (per[0].c->verdict_protocol == "none" || per[1].c->verdict_protocol == "none") one_only.push_back(where);
    t.Row({std::to_string(p.table), p.case_name, FormatNumber(per[0].c->printed_ratio, 3),
           OptimiserName(per[0].c->optimiser), PercentileText(*per[0].c, "fixed"), PercentileText(*per[0].c, "redraw"),
           per[0].c->verdict_protocol, OptimiserName(per[1].c->optimiser), PercentileText(*per[1].c, "fixed"),
           PercentileText(*per[1].c, "redraw"), per[1].c->verdict_protocol, dep ? "yes" : "no"});
    nlohmann::json jr = {{"table", p.table}, {"case", p.case_name}, {"depends_on_optimiser", dep}};
    for (const StudyCase& s : per) {
      nlohmann::json o = {{"verdict", s.c->verdict_protocol}};
      for (const auto& [name, q] : s.c->protocols)
        o["percentile_" + name] = std::isfinite(q.printed_percentile) ? nlohmann::json(q.printed_percentile)
                                                                      : nlohmann::json(nullptr);
      jr[s.c->optimiser] = o;
    }
    rows.push_back(jr);
  }
  if (rows.empty()) return "";
  auto list = [](const std::vector<std::string>& v) {
    std::string out;
    for (std::size_t i = 0; i < v.size(); ++i) out += (i ? ", " : "") + v[i];
    return v.empty() ? std::string("none") : out;
  };
  std::ostringstream md;
  md << "### The verdict per optimiser (issue 11, items 5 and 7)\n\n"
     << "Optimiser A: " << label_a << ". Optimiser B: " << label_b
     << ". Both are read from the studies' committed result.json files, not recomputed here; percentile = mid-rank "
        "of the printed ratio among that protocol's searches.\n\n"
     << t.Markdown() << "\n- The verdict depends on the optimiser in " << depends.size() << " of " << rows.size()
     << " cases (" << list(depends) << ").\n- No protocol explains the printed ratio under either optimiser in "
     << unexplained.size() << " (" << list(unexplained) << "); under one optimiser only in " << one_only.size() << " ("
     << list(one_only) << ").\n- What it says about the published numbers: a printed ratio whose best-placing "
        "protocol changes with the optimiser is not evidence for one simulation protocol; only a verdict shared by "
        "both optimisers speaks for how the thesis ran its searches. Limits: the sea is rebuilt (Chapter III is not "
        "in the seed), the calibration meets its targets in one case of four, and a percentile far in a tail rests "
        "on the few searches beside it (fewer where the printed initial design diverges in most realisations).\n\n";
  *json = {{"rows", rows}, {"depends_on_optimiser", depends.size()}, {"unexplained_under_both", unexplained.size()},
           {"unexplained_under_one", one_only.size()}};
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
  {
    std::vector<std::string> modes;
    for (const PlacedRatio& p : placed)
      if (p.study) modes.push_back(p.calibration_mode);
    md << CalibrationModeLine(modes, "above");
  }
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
  nlohmann::json full = nullptr, sqp = nullptr, per_optimiser = nullptr;
  md << FullStudyVerdictSection(placed, &full);
  if (!full.is_null()) (*json)["full_study"] = full;
  md << FullStudyVerdictSection(placed, &sqp, &PlacedRatio::full_study_sqp);
  if (!sqp.is_null()) (*json)["full_study_sqp"] = sqp;
  md << OptimiserVerdictSection(placed, &per_optimiser);
  if (!per_optimiser.is_null()) (*json)["per_optimiser"] = per_optimiser;
  return md.str();
}

}  // namespace smc::runner
