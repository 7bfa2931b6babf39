// Report forms of the replicate searches (replicate_report.h).
#include "pipeline/studies/replicate_report.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>

#include "pipeline/compare/cells.h"
#include "pipeline/report/markdown.h"
#include "pipeline/studies/spread_report.h"

namespace smc::studies {
namespace {

using compare::FormatNumber;

nlohmann::json SearchesJson(const periscope::ProtocolDistribution& d) {
  nlohmann::json searches = nlohmann::json::array();
  for (const auto& r : d.searches)
    searches.push_back({{"replicate", r.replicate}, {"stream_seed", r.stream_seed},
                        {"first_draw_rms_ft", JsonNumber(r.first_draw_rms_ft)},
                        {"best_seen_rms_ft", JsonNumber(r.best_seen_rms_ft)},
                        {"ratio", JsonNumber(r.ratio)}, {"evaluations", r.evaluations},
                        {"scaled_distance", JsonNumber(r.scaled_distance)},
                        {"best_seen_index", r.best_seen_index}, {"best_seen_seed", r.best_seen_seed},
                        {"best_seen_x", r.best_seen_x}, {"status", r.status}});
  return searches;
}

// "a, b, c", or "none" when empty.
std::string ListOrNone(const std::vector<std::string>& v) {
  std::string out;
  for (std::size_t i = 0; i < v.size(); ++i) out += (i ? ", " : "") + v[i];
  return v.empty() ? std::string("none") : out;
}

// " (Table 15 ss3_head, ...)" or "" when empty.
std::string InParentheses(const std::vector<std::string>& v) { return v.empty() ? "" : " (" + ListOrNone(v) + ")"; }

// "- Calibration mode of every verdict above: `per_case` ...": which wave-force scales the searches
// ran in (docs/periscope_depth.md). "" when no mode is known.
std::string CalibrationModeLine(const std::vector<std::string>& modes, const std::string& whose) {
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

// The committed studies named by `folder` of each table (full_study or full_study_sqp), by table.
std::map<int, FullStudy> ReadPlacedStudies(const std::vector<PlacedRatio>& placed, std::string PlacedRatio::*folder) {
  std::map<int, FullStudy> studies;
  for (const PlacedRatio& p : placed)
    if (!(p.*folder).empty() && FullStudyPresent(p.*folder) && !studies.count(p.table))
      studies.emplace(p.table, ReadFullStudy(p.*folder, "table" + std::to_string(p.table)));
  return studies;
}

// "0.182 [0.1, 0.3]" of a protocol in a study's case, or its percentile ("not run" when absent).
std::string StudyProtocolCell(const FullStudyCase& c, const std::string& name, bool percentile) {
  const auto pi = c.protocols.find(name);
  if (pi == c.protocols.end()) return "not run";
  const FullStudyProtocol& q = pi->second;
  if (percentile) return std::isfinite(q.printed_percentile) ? FormatNumber(q.printed_percentile, 0) : "n/a";
  return FormatNumber(q.mean, 3) + " [" + FormatNumber(q.min, 3) + ", " + FormatNumber(q.max, 3) + "]";
}

// The rows of the full-size study's verdict table, with the count per verdict and those unexplained.
struct StudyVerdictRows {
  report::Table table{{"table", "case", "optimiser", "R", "printed ratio", "fixed: ratio mean [min, max]",
                       "percentile under fixed", "redraw: ratio mean [min, max]", "percentile under redraw",
                       "verdict"}};
  nlohmann::json rows = nlohmann::json::array();
  std::map<std::string, int> count;
  std::vector<std::string> unexplained;
};

StudyVerdictRows FullStudyRows(const std::vector<PlacedRatio>& placed, const std::map<int, FullStudy>& studies) {
  StudyVerdictRows v;
  for (const PlacedRatio& p : placed) {
    const auto it = studies.find(p.table);
    const FullStudyCase* c = it == studies.end() ? nullptr : it->second.Find(p.case_name);
    if (!c) continue;
    ++v.count[c->verdict_protocol];
    if (c->verdict_protocol == "none") v.unexplained.push_back("Table " + std::to_string(p.table) + " " + p.case_name);
    v.table.Row({std::to_string(p.table), p.case_name, c->optimiser, std::to_string(c->replicates),
                 FormatNumber(c->printed_ratio, 3), StudyProtocolCell(*c, "fixed", false),
                 StudyProtocolCell(*c, "fixed", true), StudyProtocolCell(*c, "redraw", false),
                 StudyProtocolCell(*c, "redraw", true), c->verdict_words});
    nlohmann::json jr = {{"table", p.table}, {"case", p.case_name}, {"optimiser", c->optimiser},
                         {"replicates", c->replicates}, {"verdict", c->verdict_protocol}};
    for (const auto& [name, q] : c->protocols) jr["percentile_" + name] = PercentileJson(q.printed_percentile);
    v.rows.push_back(jr);
  }
  return v;
}

// Table 18 (docs/periscope_depth.md): the same verdict from the committed full-size study, per
// table and case, read from the study's own result.json files (full_study.h). "" when no
// table names one.
std::string FullStudyVerdictSection(const std::vector<PlacedRatio>& placed, nlohmann::json* json,
                                    std::string PlacedRatio::*folder) {
  const std::map<int, FullStudy> studies = ReadPlacedStudies(placed, folder);
  if (studies.empty()) return "";
  const FullStudy& any = studies.begin()->second;
  StudyVerdictRows v = FullStudyRows(placed, studies);
  std::ostringstream md;
  md << "### The verdict " << FullStudyLabel(any) << "\n\n"
     << "The printed ratios placed among the full-size study's searches (its committed result.json files; not "
        "recomputed here). Percentile = mid-rank among the R searches of that protocol; the verdict is the "
        "protocol that places the ratio nearest its middle, `none` when it lies outside every search of both.\n\n";
  md << v.table.Markdown() << "\n- In the full-size study: placed best by `fixed` " << v.count["fixed"]
     << ", by `redraw` " << v.count["redraw"] << ", by no protocol here " << v.count["none"]
     << InParentheses(v.unexplained);
  if (any.cases.empty() || any.cases[0].optimiser == "cobyla")
    md << ". Optimiser: COBYLA only (the study's; `optimiser: sqp` and the calibration modes shared / none are "
          "variants, scenarios/variants/).";
  else
    md << ". Optimiser: " << OptimiserName(any.cases[0].optimiser) << " only (the study's; COBYLA is the study named by "
          "`replicates.full_study`; the calibration modes shared / none are variants, scenarios/variants/).";
  md << " Limits as above: rebuilt sea, calibration meeting its targets in "
     << periscope::CasesOfWords(any.calibration.met, any.calibration.cases) << ", and with R = "
     << any.replicates << " a tail percentile rests on the few searches beside it.\n";
  std::vector<std::string> modes;
  for (const auto& [table, st] : studies) modes.push_back(st.calibration_mode);
  md << CalibrationModeLine(modes, "of the study (its result.json)") << "\n";
  *json = {{"source", any.folder}, {"commit", any.commit}, {"replicates", any.replicates}, {"rows", v.rows},
           {"placed_by_fixed", v.count["fixed"]}, {"placed_by_redraw", v.count["redraw"]},
           {"unexplained", v.count["none"]}};
  return md.str();
}

// The rows of the per-optimiser table and the cases it lists.
struct OptimiserVerdictRows {
  report::Table table{{"table", "case", "printed ratio", "optimiser A", "A: percentile under fixed", "A: under redraw",
                       "A: placed best by", "optimiser B", "B: percentile under fixed", "B: under redraw",
                       "B: placed best by", "verdict depends on the optimiser"}};
  nlohmann::json rows = nlohmann::json::array();
  std::vector<std::string> depends, unexplained, one_only;
  std::string label_a, label_b;
};

void AddOptimiserRow(const PlacedRatio& p, const std::vector<StudyCase>& per, OptimiserVerdictRows& v) {
  const std::string where = "Table " + std::to_string(p.table) + " " + p.case_name;
  const bool dep = VerdictDependsOnOptimiser(per);
  if (dep) v.depends.push_back(where);
  if (NoProtocolExplains(per)) v.unexplained.push_back(where);
  else if (per[0].c->verdict_protocol == "none" || per[1].c->verdict_protocol == "none") v.one_only.push_back(where);
  v.table.Row({std::to_string(p.table), p.case_name, FormatNumber(per[0].c->printed_ratio, 3),
               OptimiserName(per[0].c->optimiser), PercentileText(*per[0].c, "fixed"),
               PercentileText(*per[0].c, "redraw"), per[0].c->verdict_protocol, OptimiserName(per[1].c->optimiser),
               PercentileText(*per[1].c, "fixed"), PercentileText(*per[1].c, "redraw"), per[1].c->verdict_protocol,
               dep ? "yes" : "no"});
  nlohmann::json jr = {{"table", p.table}, {"case", p.case_name}, {"depends_on_optimiser", dep}};
  for (const StudyCase& s : per) {
    nlohmann::json o = {{"verdict", s.c->verdict_protocol}};
    for (const auto& [name, q] : s.c->protocols) o["percentile_" + name] = PercentileJson(q.printed_percentile);
    jr[s.c->optimiser] = o;
  }
  v.rows.push_back(jr);
}

// Table 18 (docs/periscope_depth.md): per table and case, the percentile of the printed ratio under
// fixed and redraw in each optimiser's full-size study (full_study: COBYLA, full_study_sqp: SQP),
// whether the verdict depends on the optimiser, and the cases no protocol explains under any.
// "" unless both studies are present for some table.
std::string OptimiserVerdictSection(const std::vector<PlacedRatio>& placed, nlohmann::json* json) {
  const std::map<int, FullStudy> a = ReadPlacedStudies(placed, &PlacedRatio::full_study);
  const std::map<int, FullStudy> b = ReadPlacedStudies(placed, &PlacedRatio::full_study_sqp);
  OptimiserVerdictRows v;
  const FullStudy* first = nullptr;
  for (const PlacedRatio& p : placed) {
    const auto ia = a.find(p.table), ib = b.find(p.table);
    if (ia == a.end() || ib == b.end()) continue;
    const std::vector<StudyCase> per = {{&ia->second, ia->second.Find(p.case_name)},
                                        {&ib->second, ib->second.Find(p.case_name)}};
    if (!per[0].c || !per[1].c) continue;
    if (!first) first = &ia->second;
    if (v.label_a.empty()) v.label_a = OptimiserName(per[0].c->optimiser) + " " + FullStudyLabel(ia->second);
    if (v.label_b.empty()) v.label_b = OptimiserName(per[1].c->optimiser) + " " + FullStudyLabel(ib->second);
    AddOptimiserRow(p, per, v);
  }
  if (v.rows.empty()) return "";
  std::ostringstream md;
  md << "### The verdict per optimiser\n\n"
     << "Optimiser A: " << v.label_a << ". Optimiser B: " << v.label_b
     << ". Both are read from the studies' committed result.json files, not recomputed here; percentile = mid-rank "
        "of the printed ratio among that protocol's searches.\n\n"
     << v.table.Markdown() << "\n- The verdict depends on the optimiser in " << v.depends.size() << " of "
     << v.rows.size() << " cases (" << ListOrNone(v.depends)
     << ").\n- No protocol explains the printed ratio under either optimiser in " << v.unexplained.size() << " ("
     << ListOrNone(v.unexplained) << "); under one optimiser only in " << v.one_only.size() << " ("
     << ListOrNone(v.one_only) << ").\n- What it says about the published numbers: a printed ratio whose best-placing "
        "protocol changes with the optimiser is not evidence for one simulation protocol; only a verdict shared by "
        "both optimisers speaks for how the thesis ran its searches. Limits: the sea is rebuilt (Chapter III is not "
        "in the seed), "
     << periscope::CalibrationCountWords(first->calibration)
     << ", and a percentile far in a tail rests on the few searches beside it (fewer where the printed initial design "
        "diverges in most realisations).\n\n";
  *json = {{"rows", v.rows}, {"depends_on_optimiser", v.depends.size()},
           {"unexplained_under_both", v.unexplained.size()}, {"unexplained_under_one", v.one_only.size()}};
  return md.str();
}

// This run's rows of the protocol verdict table (the placed ratios with a study).
StudyVerdictRows PlacedRows(const std::vector<PlacedRatio>& placed) {
  StudyVerdictRows v;
  v.table = report::Table({"table", "case", "optimiser", "R", "printed ratio", "percentile under fixed",
                           "percentile under redraw", "verdict"});
  for (const PlacedRatio& p : placed) {
    if (!p.study) continue;
    std::string pf = "not run", pr = "not run";
    nlohmann::json jr = {{"table", p.table}, {"case", p.case_name}, {"printed_ratio", JsonNumber(p.printed_ratio)},
                         {"optimiser", p.study->optimiser}};
    int R = 0;
    for (const auto& d : p.study->protocols) {
      R = static_cast<int>(d.searches.size());
      const double pct = periscope::PercentileOf(p.printed_ratio, periscope::Ratios(d));
      (d.protocol == periscope::SeaPerEvaluation::kFixed ? pf : pr) = std::isfinite(pct) ? FormatNumber(pct, 0) : "n/a";
      jr[std::string("percentile_") + periscope::ToString(d.protocol)] = JsonNumber(pct);
    }
    ++v.count[p.verdict.protocol];
    if (p.verdict.protocol == "none") v.unexplained.push_back("Table " + std::to_string(p.table) + " " + p.case_name);
    v.table.Row({std::to_string(p.table), p.case_name, p.study->optimiser, std::to_string(R),
                 FormatNumber(p.printed_ratio, 3), pf, pr, VerdictWords(p.printed_ratio, p.verdict)});
    jr["verdict"] = p.verdict.protocol;
    jr["verdict_percentile"] = JsonNumber(p.verdict.percentile);
    v.rows.push_back(jr);
  }
  return v;
}

}  // namespace

std::string ReplicatesCsvHeader() {
  return "table,case,optimiser,protocol,replicate,stream_seed,first_draw_rms_ft,best_seen_rms_ft,ratio,"
         "evaluations,scaled_distance,best_seen_index,best_seen_seed,status\n";
}

std::string ReplicatesCsvRows(int table, const periscope::ReplicateStudy& st) {
  std::ostringstream o;
  o.precision(10);
  auto num = [&](double v) {
    if (std::isfinite(v)) o << v;
  };
  for (const auto& d : st.protocols)
    for (const auto& r : d.searches) {
      o << table << ',' << st.case_name << ',' << st.optimiser << ',' << periscope::ToString(r.protocol) << ','
        << r.replicate << ',' << r.stream_seed << ',';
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

std::string VerdictWords(double printed_ratio, const periscope::Verdict& v) {
  if (!std::isfinite(printed_ratio)) return "no printed ratio to place";
  if (v.protocol == "none")
    return "no protocol here explains the printed ratio " + FormatNumber(printed_ratio, 3) +
           ": it lies outside every replicate of every protocol run";
  return "the printed ratio " + FormatNumber(printed_ratio, 3) + " is placed best by `" + v.protocol +
         "` (percentile " + FormatNumber(v.percentile, 0) + (v.middle ? ", inside the middle 90 %" : ", in a tail") +
         ")";
}

std::string ReplicateMarkdown(const periscope::ReplicateStudy& st, double printed_ratio,
                              const periscope::Verdict& v, const periscope::CalibrationCount& calibration,
                              nlohmann::json* json) {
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
  nlohmann::json j = {{"optimiser", st.optimiser}, {"replicates", R}, {"printed_ratio", JsonNumber(printed_ratio)}};
  for (const auto& d : st.protocols) {
    const std::string where = periscope::PlaceInWords(printed_ratio, d);
    t.Row({periscope::ToString(d.protocol), SpreadText(d.ratio, 3), SpreadText(d.evaluations, 0),
           SpreadText(d.scaled_distance, 2), where});
    j["protocols"][periscope::ToString(d.protocol)] = {
        {"ratio", SpreadJson(d.ratio)}, {"evaluations", SpreadJson(d.evaluations)},
        {"scaled_distance", SpreadJson(d.scaled_distance)},
        {"printed_ratio_percentile", JsonNumber(periscope::PercentileOf(printed_ratio, periscope::Ratios(d)))},
        {"printed_ratio_lies", where}, {"searches", SearchesJson(d)}};
  }
  md << t.Markdown() << "\n";
  md << "- Verdict: " << VerdictWords(printed_ratio, v) << ". Limits: the sea is rebuilt (Chapter III is "
     << "not in the seed), " << periscope::CalibrationCountWords(calibration) << ", and with R = " << R
     << " a percentile resolves steps of " << (R > 0 ? FormatNumber(100.0 / R, 0) : "-")
     << "; one in a far tail rests on the few replicates beside it.\n";
  j["verdict"] = {{"protocol", v.protocol}, {"percentile", JsonNumber(v.percentile)}, {"middle_90", v.middle},
                  {"words", VerdictWords(printed_ratio, v)}};
  *json = j;
  return md.str();
}

std::string OutOfSampleMarkdown(const periscope::OutOfSample& o, double printed_ratio, nlohmann::json* json) {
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
  nlohmann::json ratios = nlohmann::json::array();
  for (double r : o.ratios) ratios.push_back(JsonNumber(r));
  *json = {{"replicate", o.replicate}, {"stream_seed", o.stream_seed},
           {"in_search_ratio", JsonNumber(o.in_search_ratio)}, {"ratios", ratios},
           {"ratio", SpreadJson(o.ratio)}, {"lower", o.lower}, {"paired", o.paired},
           {"surviving_gain", JsonNumber(o.surviving_gain)}};
  return md.str();
}

std::string ProtocolVerdictSection(const std::vector<PlacedRatio>& placed,
                                   const periscope::CalibrationCount& calibration, nlohmann::json* json) {
  StudyVerdictRows v = PlacedRows(placed);
  std::ostringstream md;
  md << "## Which protocol of the search produced the printed ratios\n\n"
        "Each printed ratio optimised / initial RMS of Tables 15-17 placed in the distribution of R replicate "
        "searches per case (the tables' `replicates` paragraphs; replicates.h): under `fixed` (one realisation "
        "per search, the control) and `redraw` (a fresh realisation per evaluation, best seen / first draw). "
        "The printed ratios are only placed, never fitted.\n\n"
     << v.table.Markdown() << "\n";
  std::vector<std::string> modes;
  for (const PlacedRatio& p : placed)
    if (p.study) modes.push_back(p.calibration_mode);
  md << CalibrationModeLine(modes, "above");
  md << "- Cases placed best by `fixed`: " << v.count["fixed"] << "; by `redraw`: " << v.count["redraw"]
     << "; explained by no protocol here: " << v.count["none"] << InParentheses(v.unexplained);
  md << ".\n- What it says about the published numbers: a printed ratio that only `redraw` places is what "
        "selecting the best of many noisy evaluations gives, not a property of the printed optimised design; "
        "one that no protocol places is not reached by this pipeline's sea and searches at all. Limits: the sea "
        "is rebuilt (Chapter III is not in the seed), "
     << periscope::CalibrationCountWords(calibration)
     << ", and a percentile from R replicates resolves steps of 100 / R, so a ratio in a far tail rests on few "
        "members. `make reproduce` runs a reduced R (the tables' `replicates.count`); the full-size study is "
        "documented in scenarios/README_periscope.md.\n\n";
  *json = {{"rows", v.rows}, {"placed_by_fixed", v.count["fixed"]}, {"placed_by_redraw", v.count["redraw"]},
           {"unexplained", v.count["none"]}};
  nlohmann::json full = nullptr, sqp = nullptr, per_optimiser = nullptr;
  md << FullStudyVerdictSection(placed, &full, &PlacedRatio::full_study);
  if (!full.is_null()) (*json)["full_study"] = full;
  md << FullStudyVerdictSection(placed, &sqp, &PlacedRatio::full_study_sqp);
  if (!sqp.is_null()) (*json)["full_study_sqp"] = sqp;
  md << OptimiserVerdictSection(placed, &per_optimiser);
  if (!per_optimiser.is_null()) (*json)["per_optimiser"] = per_optimiser;
  return md.str();
}

}  // namespace smc::studies
