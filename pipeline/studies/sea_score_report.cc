#include "pipeline/studies/sea_score_report.h"

#include <cmath>
#include <sstream>

#include "pipeline/common/number_text.h"
#include "pipeline/report/json_number.h"

namespace smc::studies {
namespace {

using periscope::SeaCell;
using periscope::SeaGroup;
using periscope::SeaScore;
using report::JsonNumber;

std::string ScalesText(const periscope::WaveScales& s) {
  return "a = " + Num(s.first_order, 4) + ", b = " + Num(s.suction, 4);
}

std::string QuantityUnit(const SeaCell& c) { return c.quantity == "max_trim_deg" ? " deg" : " ft"; }

std::string OffText(const SeaCell& c) {
  if (c.failed) return "failed";
  if (c.rms()) return Fixed(c.factor, 2) + "x";
  return (c.difference >= 0 ? "+" : "") + Fixed(c.difference, 2) + QuantityUnit(c);
}

std::string CellName(const SeaCell& c) {
  const std::string what = c.item == "figure35" ? "Figure 35" : "Table " + c.item.substr(5);
  const std::string q = c.quantity == "rms_ft"          ? "RMS"
                        : c.quantity == "mean_depth_ft" ? "mean depth"
                        : c.quantity == "max_trim_deg"  ? "largest trim"
                                                        : "overshoot";
  return what + " " + c.case_name + " " + q;
}

}  // namespace

nlohmann::json SeaCellJson(const SeaCell& c) {
  return {{"item", c.item},
          {"case", c.case_name},
          {"quantity", c.quantity},
          {"printed", JsonNumber(c.printed)},
          {"reproduced", JsonNumber(c.reproduced)},
          {"factor", JsonNumber(c.factor)},
          {"difference", JsonNumber(c.difference)},
          {"fitted", c.fitted},
          {"predicted_by", c.predicted_by},
          {"scales", {{"first_order", c.scales.first_order}, {"suction", c.scales.suction}}},
          {"failed", c.failed},
          {"status", c.status},
          {"realisations", {{"n", c.spread.n},
                            {"mean", JsonNumber(c.spread.mean)},
                            {"p10", JsonNumber(c.spread.p10)},
                            {"p90", JsonNumber(c.spread.p90)},
                            {"min", JsonNumber(c.spread.min)},
                            {"max", JsonNumber(c.spread.max)}}},
          {"printed_inside_p10_p90", c.inside_spread}};
}

nlohmann::json SeaGroupJson(const SeaScore& s, const SeaGroup& g) {
  nlohmann::json j = {{"cells", g.cells},
                      {"failed_runs", g.failed},
                      {"outside_realisation_band", g.misses},
                      {"inside_realisation_band", g.inside_spread},
                      {"geometric_mean_factor", JsonNumber(g.geomean_factor)},
                      {"mean_abs_difference", JsonNumber(g.mean_abs_difference)}};
  if (g.worst >= 0) j["worst"] = SeaCellJson(s.cells[static_cast<std::size_t>(g.worst)]);
  return j;
}

nlohmann::json SeaScoreJson(const SeaScore& s) {
  nlohmann::json j = {{"calibration_mode", periscope::ToString(s.mode)},
                      {"structure", s.structure},
                      {"rule", "docs/sea_study.md"}};
  j["groups"] = {{"selection_held_out_rms_tables_16_17", SeaGroupJson(s, s.selection)},
                 {"table15_initial_rms", SeaGroupJson(s, s.table15_rms)},
                 {"table15_initial_rms_held_out", SeaGroupJson(s, s.table15_rms_held_out)},
                 {"table16_initial_rms_held_out", SeaGroupJson(s, s.table16_rms_held_out)},
                 {"table17_initial_rms_held_out", SeaGroupJson(s, s.table17_rms_held_out)},
                 {"initial_rms_fitted", SeaGroupJson(s, s.rms_fitted)},
                 {"initial_rms_held_out", SeaGroupJson(s, s.rms_held_out)},
                 {"initial_mean_depth_fitted", SeaGroupJson(s, s.mean_fitted)},
                 {"initial_mean_depth_held_out", SeaGroupJson(s, s.mean_held_out)}};
  j["cells"] = nlohmann::json::array();
  for (const SeaCell& c : s.cells) j["cells"].push_back(SeaCellJson(c));
  for (const auto& [name, c] : s.calibrations)
    j["calibrations"][name] = {{"first_order_scale", c.scales.first_order},
                               {"suction_scale", c.scales.suction},
                               {"status", periscope::ToString(c.status)},
                               {"message", c.message}};
  for (const auto& [name, c] : s.folds)
    j["cross_validation_folds"][name] = {{"first_order_scale", c.scales.first_order},
                                         {"suction_scale", c.scales.suction},
                                         {"message", c.message}};
  return j;
}

std::string SeaGroupText(const SeaScore& s, const SeaGroup& g) {
  std::ostringstream o;
  if (g.cells == 0) return "no cells";
  const bool rms = std::isfinite(g.geomean_factor) ||
                   (g.worst >= 0 && s.cells[static_cast<std::size_t>(g.worst)].rms());
  if (rms) o << "geometric-mean factor " << Fixed(g.geomean_factor, 2);
  else o << "mean |difference| " << Fixed(g.mean_abs_difference, 2) << " ft";
  o << " over " << g.cells << " cell" << (g.cells == 1 ? "" : "s") << " (" << g.failed
    << " failed run" << (g.failed == 1 ? "" : "s");
  if (g.worst >= 0) o << "; worst: " << periscope::DescribeCell(s.cells[static_cast<std::size_t>(g.worst)]);
  o << "), " << g.inside_spread << " of " << g.cells - g.failed
    << " with the printed value inside one realisation's spread (10th-90th percentile)";
  return o.str();
}

std::string HeldControlIntegratorWords(double control_hold_s) {
  std::ostringstream o;
  o << "classical Runge-Kutta 4 over fixed steps of " << control_hold_s
    << " s with the plane command held over each (waves.structure control_hold_s)";
  return o.str();
}

std::string SeaScoreMarkdown(const SeaScore& s, bool cells) {
  std::ostringstream o;
  o << "## The sea and its held-out score (docs/sea_study.md)\n\n";
  o << "Sea: calibration `" << periscope::ToString(s.mode) << "`, structure `" << s.structure
    << "`, chosen by the rule of docs/sea_study.md (held-out prediction; the study is "
       "reports/studies/sea_study/). Every number here is computed from this sea's runs of the "
       "printed initial designs of Tables 15-17 and of Figure 35's approach; the printed values "
       "come from the reference file. \"Fitted\" cells are those the calibration was fitted to; "
       "the others are held out.\n\n";
  o << "- **Held-out initial RMS of Tables 16-17** (the score that ranks seas): "
    << SeaGroupText(s, s.selection) << ".\n";
  o << "- Table 15 initial RMS, this sea's own prediction: " << SeaGroupText(s, s.table15_rms) << ".\n";
  if (s.table15_rms_held_out.cells > 0)
    o << "- Table 15 initial RMS predicted without it (held out): "
      << SeaGroupText(s, s.table15_rms_held_out) << ".\n";
  o << "- Initial RMS, fitted: " << SeaGroupText(s, s.rms_fitted) << "; held out: "
    << SeaGroupText(s, s.rms_held_out) << ".\n";
  o << "- Initial mean depth, fitted: " << SeaGroupText(s, s.mean_fitted) << "; held out: "
    << SeaGroupText(s, s.mean_held_out) << ".\n";
  for (const SeaCell& c : s.cells)
    if (c.item == "figure35")
      o << "- Figure 35 (held out), " << CellName(c) << ": "
        << (c.failed ? "failed (" + c.status + ")"
                     : Fixed(c.reproduced, 2) + QuantityUnit(c) + " (printed " + Num(c.printed, 4) +
                           QuantityUnit(c) + ", difference " + OffText(c) + "; over the realisations " +
                           Fixed(c.spread.p10, 2) + " to " + Fixed(c.spread.p90, 2) + ")")
        << ".\n";
  o << "- Scales per case:";
  const char* sep = " ";
  for (const auto& [name, c] : s.calibrations) {
    o << sep << name << " " << ScalesText(c.scales);
    sep = "; ";
  }
  o << ".\n";
  if (!s.folds.empty()) {
    o << "- Cross-validation folds (leave one table out):";
    sep = " ";
    for (const auto& [name, c] : s.folds) {
      o << sep << name << " " << ScalesText(c.scales);
      sep = "; ";
    }
    o << ".\n";
  }
  if (!cells) return o.str() + "\n";
  o << "\n| cell | printed | reproduced | off | fitted | predicted by | realisations: 10th-90th percentile | printed inside |\n"
       "|---|---|---|---|---|---|---|---|\n";
  for (const SeaCell& c : s.cells) {
    o << "| " << CellName(c) << " | " << Num(c.printed, 4) << " | "
      << (c.failed ? "failed" : Num(c.reproduced, 4)) << " | " << OffText(c) << " | "
      << (c.fitted ? "fitted" : "held out") << " | " << c.predicted_by << " (" << ScalesText(c.scales)
      << ") | " << (c.spread.n ? Fixed(c.spread.p10, 3) + " to " + Fixed(c.spread.p90, 3) : "n/a")
      << " | " << (c.failed ? "n/a" : c.inside_spread ? "yes" : "no") << " |\n";
  }
  return o.str() + "\n";
}

std::string SeaStudyMarkdown(const periscope::SeaStudy& study) {
  std::ostringstream o;
  o << study.tried << " candidate seas tried: " << study.hypotheses
    << " structural hypotheses and the baseline, each under every calibration, all listed below, "
       "those that lost too. Ranked by the held-out geometric-mean factor over the initial RMS of "
       "Tables 16-17 (joint: from its leave-one-table-out folds; a failed run counts as a factor "
    << Fixed(periscope::kFailedRunFactor, 0)
    << "), ties within 2 % by fewer misses, then fewer scales (docs/sea_study.md).\n\n";
  o << "| rank | hypothesis | calibration | declared | score: held-out RMS T16-17 | T16 | T17 | worst held-out RMS cell | failed | outside band | T15 initial RMS (own) | T15 held out | all RMS held out | all RMS fitted (in sample) | mean depth held out, mean abs diff ft | Fig. 35 mean depth ft (50.75) | rank by T16 alone | rank by T17 alone |\n"
       "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const periscope::RankedSea& r : study.seas) {
    const SeaScore& s = r.score;
    std::string fig35 = "n/a";
    for (const SeaCell& c : s.cells)
      if (c.item == "figure35" && c.quantity == "mean_depth_ft")
        fig35 = c.failed ? "failed" : Fixed(c.reproduced, 2);
    auto f = [](double v) { return std::isfinite(v) ? Fixed(v, 2) : std::string("n/a"); };
    o << "| " << r.rank << " | " << r.candidate.hypothesis << " | " << periscope::ToString(r.candidate.mode)
      << " | " << (r.candidate.declared_before_scoring ? "before scoring" : "**added after the held-out scores were seen**")
      << " | **" << f(r.ranking_factor) << "** | " << f(periscope::RankingFactor(s.cells, {"table16"}))
      << " | " << f(periscope::RankingFactor(s.cells, {"table17"})) << " | "
      << (s.selection.worst >= 0 ? periscope::DescribeCell(s.cells[std::size_t(s.selection.worst)]) : "n/a")
      << " | " << s.rms_held_out.failed + s.rms_fitted.failed << " | " << s.selection.misses << " of "
      << s.selection.cells - s.selection.failed << " | " << f(s.table15_rms.geomean_factor)
      << (s.mode == periscope::CalibrationMode::kNone ? " (held out)" : " (fitted)") << " | "
      << f(s.table15_rms_held_out.geomean_factor) << " | " << f(s.rms_held_out.geomean_factor) << " | "
      << f(s.rms_fitted.geomean_factor) << " | " << f(s.mean_held_out.mean_abs_difference) << " | "
      << fig35 << " | " << r.rank_by_table16 << " | " << r.rank_by_table17 << " |\n";
  }
  return o.str();
}

nlohmann::json SeaStudyJson(const periscope::SeaStudy& study) {
  nlohmann::json j = {{"tried", study.tried}, {"hypotheses", study.hypotheses}};
  j["seas"] = nlohmann::json::array();
  for (const periscope::RankedSea& r : study.seas)
    j["seas"].push_back({{"rank", r.rank},
                         {"hypothesis", r.candidate.hypothesis},
                         {"structure", r.candidate.structure.Describe()},
                         {"calibration_mode", periscope::ToString(r.candidate.mode)},
                         {"declared_before_scoring", r.candidate.declared_before_scoring},
                         {"ranking_factor", JsonNumber(r.ranking_factor)},
                         {"rank_by_table16", r.rank_by_table16},
                         {"rank_by_table17", r.rank_by_table17},
                         {"score", SeaScoreJson(r.score)}});
  return j;
}

std::string SeaStudyCsv(const periscope::SeaStudy& study) {
  std::ostringstream o;
  o << "rank,hypothesis,calibration,item,case,quantity,printed,reproduced,factor,difference,fitted,"
       "predicted_by,failed,p10,p90,inside\n";
  for (const periscope::RankedSea& r : study.seas)
    for (const SeaCell& c : r.score.cells)
      o << r.rank << "," << r.candidate.hypothesis << "," << periscope::ToString(r.candidate.mode) << ","
        << c.item << "," << c.case_name << "," << c.quantity << "," << Num(c.printed, 10) << ","
        << Num(c.reproduced, 10) << "," << Num(c.factor, 10) << "," << Num(c.difference, 10) << ","
        << (c.fitted ? "yes" : "no") << ",\"" << c.predicted_by << "\"," << (c.failed ? "yes" : "no")
        << "," << Num(c.spread.p10, 10) << "," << Num(c.spread.p90, 10) << ","
        << (c.inside_spread ? "yes" : "no") << "\n";
  return o.str();
}

}  // namespace smc::studies
