// Table 18: optimised RMS depth error of the six schemes (three sliding mode, Tables 15-17; three
// full-state, Chapter IV rebuilt) in the four sea cases, published beside reproduced, and the
// chapter's claims checked case by case. The study is the periscope stage's (comparison_study.h):
// each sliding mode optimisation is the one the tables compute, shared through the Session, so
// Table 18 adds only the full-state rows.
#include <cmath>
#include <optional>
#include <sstream>

#include "pipeline/common/input_error.h"
#include "pipeline/common/parallel_map.h"
#include "pipeline/compare/cells.h"
#include "pipeline/compare/reference.h"
#include "pipeline/compare/table18_claims.h"
#include "pipeline/runner/sea_score_report.h"
#include "pipeline/scenario/sea_study_spec.h"
#include "pipeline/periscope/comparison_study.h"
#include "pipeline/periscope/optimise_design.h"
#include "pipeline/periscope/realisation_spread.h"
#include "pipeline/report/markdown.h"
#include "pipeline/runner/calibration_study.h"
#include "pipeline/runner/job.h"
#include "pipeline/runner/replicate_report.h"
#include "pipeline/runner/spread_report.h"
#include "pipeline/scenario/optimisation_spec.h"
#include "pipeline/scenario/study_spec.h"

namespace smc::runner {
namespace {

using compare::FormatNumber;
using periscope::Scheme;

using Row = scenario::Table18Row;
std::size_t FullStateRow(int k) { return scenario::Table18FullStateRow(k); }
std::size_t SlidingModeRow(int k) { return scenario::Table18SlidingModeRow(k); }
constexpr int kVariants = scenario::kTable18Variants;

using Cell = periscope::ComparisonCell;

std::string MeanSd(const periscope::Spread& s, int d) {
  if (s.n == 0) return "failed";
  return FormatNumber(s.mean, d) + (std::isfinite(s.sd) ? " +- " + FormatNumber(s.sd, d) : "");
}

// Issue 11, item 6: what the mode means for the claims that compare cases.
std::string CalibrationModeWords(periscope::CalibrationMode m) {
  if (m == periscope::CalibrationMode::kShared)
    return ": one pair of wave-force scales for every case, so a claim across cases compares the seas";
  if (m == periscope::CalibrationMode::kNone)
    return ": unit scales, the rebuilt wave physics alone, so a claim across cases compares the seas";
  if (m == periscope::CalibrationMode::kJoint)
    return ": each case its own scales, fitted to its Table 15, 16 and 17 initial designs together, so a claim "
           "across cases compares calibrations as much as seas";
  return ": each case its own scales, so a claim across cases (e.g. sea state 4 harder than 3) compares "
         "calibrations as much as seas; scenarios/variants/calibration_shared/ and calibration_none/ check them "
         "under one shared pair and under none";
}

// Issue 11, item 7: the printed ratios of Tables 15-17 placed in their replicate studies (the
// tables' own, shared through the Session). "" when no table runs replicates.
std::string ProtocolVerdicts(const scenario::SummaryScenario& sc, const periscope::ComparisonStudy& study,
                             const std::vector<periscope::ComparisonRowSpec>& rows, nlohmann::json* json) {
  std::vector<PlacedRatio> placed;
  if (!sc.protocol_verdict) return "";
  for (int k = 0; k < kVariants; ++k) {
    const scenario::OptimisationScenario& t = sc.sources[k];
    const std::size_t r = SlidingModeRow(k);
    for (std::size_t c = 0; c < sc.sea.cases.size(); ++c) {
      const Cell& cell = study.at(r, c);
      if (!cell.replicates) continue;
      placed.push_back({t.table, sc.sea.cases[c].name, rows[r].published_ratio[c], cell.replicates,
                        t.full_study,  // the committed full-size study, when named (full_study.h)
                        periscope::ToString(t.sea.calibration_mode), t.full_study_sqp, *cell.replicate_verdict});
    }
  }
  if (placed.empty()) return "";
  return ProtocolVerdictSection(placed, study.calibration, json);
}

// The optimised rows and cells with their published values, read by name.
struct Table18 {
  const scenario::SummaryScenario& sc;
  const compare::Reference& ref;
  std::vector<Row> rows;
  periscope::ComparisonStudy study;  // rows x cases
  const std::vector<periscope::Case>& cases() const { return sc.sea.cases; }
  bool spread() const { return sc.spread.realisations > 0; }
  const Cell& cell(std::size_t r, std::size_t c) const { return study.at(r, c); }
  const periscope::OptimisedDesign& at(std::size_t r, std::size_t c) const { return *cell(r, c).optimum.optimum; }
  compare::Printed published(std::size_t r, std::size_t c) const {
    const std::string k = "table18.rows." + rows[r].key + "." + cases()[c].name;
    return ref.Has(k) ? ref.Number(k) : compare::Printed{};
  }
  // The reproduced RMS of the optimised design, NaN when its run failed.
  double reproduced(std::size_t r, std::size_t c) const { return cell(r, c).optimised_rms_ft(); }
};

// Columns: scheme, objective, then per case published / `what` / factor.
std::vector<std::string> Header(const std::vector<periscope::Case>& cases, const std::string& what) {
  std::vector<std::string> h = {"scheme", "objective"};
  for (const auto& c : cases)
    for (const std::string& col : {std::string("published"), what, std::string("factor")})
      h.push_back(c.name + " " + col);
  return h;
}

nlohmann::json Metrics(const periscope::ErrorMetrics& m) {
  return {{"mean_depth_ft", m.mean_depth_ft}, {"rms_error_ft", m.rms_error_ft},
          {"max_error_ft", m.max_error_ft}};
}

nlohmann::json CellJson(const Cell& cell, const compare::Printed& p, double factor) {
  const periscope::OptimisedDesign& od = *cell.optimum.optimum;
  return {{"published_rms_error_ft", p.present ? nlohmann::json(p.value) : nlohmann::json(nullptr)},
          {"initial", Metrics(od.initial_metrics)},
          {"optimised", Metrics(od.optimised_metrics)},
          {"factor_reproduced_over_published", JsonNumber(factor)},
          {"optimiser_status", od.optimiser.nlopt_status},
          {"evaluations", od.optimiser.evaluations},
          {"constraint_met", od.constraint_met},
          {"flag", od.flag},
          {"calibration_converged", cell.optimum.calibration->ok()}};
}

// The table of optimised RMS, published beside reproduced; its rows in result.json.
report::Table ReproducedTable(const Table18& t, nlohmann::json& jrows, JobOutput& out) {
  report::Table table(Header(t.cases(), "reproduced"));
  for (std::size_t r = 0; r < t.rows.size(); ++r) {
    const Row& row = t.rows[r];
    std::vector<std::string> cells = {row.label, periscope::ToString(row.setup.objective)};
    nlohmann::json jr = {{"row", row.key}, {"scheme", periscope::ToString(row.scheme)},
                         {"objective", periscope::ToString(row.setup.objective)}};
    for (std::size_t c = 0; c < t.cases().size(); ++c) {
      const periscope::OptimisedDesign& od = t.at(r, c);
      const compare::Printed p = t.published(r, c);
      const double v = od.optimised_metrics.rms_error_ft;
      const double factor = p.present && p.value != 0 ? v / p.value : NAN;
      cells.push_back(p.present ? p.text : "n/a");
      cells.push_back(FormatNumber(v, 3) + (od.constraint_met ? "" : " (constraint NOT met)"));
      cells.push_back(std::isfinite(factor) ? FormatNumber(factor, 2) : "n/a");
      jr["cases"][t.cases()[c].name] = CellJson(t.cell(r, c), p, factor);
      if (!od.optimised_report.ok()) out.solver_failures = true;
    }
    table.Row(cells);
    jrows.push_back(jr);
  }
  return table;
}

nlohmann::json SpreadJson(const periscope::DesignSpread& d, int m, double factor) {
  return {{"realisations", m},
          {"failed", d.failed},
          {"rms_error_ft_mean", JsonNumber(d.rms_error_ft.mean)},
          {"rms_error_ft_sd", JsonNumber(d.rms_error_ft.sd)},
          {"rms_error_ft_min", JsonNumber(d.rms_error_ft.min)},
          {"rms_error_ft_max", JsonNumber(d.rms_error_ft.max)},
          {"mean_depth_ft_mean", JsonNumber(d.mean_depth_ft.mean)},
          {"factor_mean_over_published", JsonNumber(factor)}};
}

// The same optimised designs over the realisation spread (empty table without one).
report::Table SpreadTable(const Table18& t, nlohmann::json& jrows) {
  report::Table table(Header(t.cases(), "mean +- sd"));
  if (!t.spread()) return table;
  const int m = t.sc.spread.realisations;
  for (std::size_t r = 0; r < t.rows.size(); ++r) {
    std::vector<std::string> cells = {t.rows[r].label, periscope::ToString(t.rows[r].setup.objective)};
    for (std::size_t c = 0; c < t.cases().size(); ++c) {
      const periscope::DesignSpread& d = *t.cell(r, c).optimised_spread;
      const compare::Printed p = t.published(r, c);
      const double factor = p.present && p.value != 0 && d.rms_error_ft.n ? d.rms_error_ft.mean / p.value : NAN;
      cells.push_back(p.present ? p.text : "n/a");
      cells.push_back(MeanSd(d.rms_error_ft, 3) +
                      (d.failed ? " (" + std::to_string(d.failed) + " of " + std::to_string(m) + " failed)" : ""));
      cells.push_back(std::isfinite(factor) ? FormatNumber(factor, 2) : "n/a");
      jrows[r]["cases"][t.cases()[c].name]["realisation_spread"] = SpreadJson(d, m, factor);
    }
    table.Row(cells);
  }
  return table;
}

std::optional<double> PrintedValue(const compare::Printed& p) {
  return p.present ? std::optional<double>(p.value) : std::nullopt;
}

// One row in one case as the claims read it (compare/table18_claims.h).
compare::SchemeResult SchemeInCase(const Table18& t, std::size_t r, std::size_t c) {
  const periscope::OptimisedDesign& od = t.at(r, c);
  const Cell& cell = t.cell(r, c);
  compare::SchemeResult s;
  const compare::Printed p = t.published(r, c);
  s.published_rms_ft = p.present ? p.value : NAN;
  s.rms_ft = t.reproduced(r, c);
  s.initial_rms_ft = od.initial_report.ok() ? od.initial_metrics.rms_error_ft : NAN;
  if (od.optimised_report.ok()) s.mean_depth_ft = od.optimised_metrics.mean_depth_ft;
  if (!t.spread()) return s;
  const periscope::DesignSpread& d = *cell.optimised_spread;
  if (d.rms_error_ft.n) s.realisations_rms_ft = d.rms_error_ft.mean;
  if (d.mean_depth_ft.n) s.realisations_mean_depth_ft = d.mean_depth_ft.mean;
  s.realisations_paired_ratio = cell.paired_ratio_mean;  // the mean of RMS(optimised) / RMS(initial)
  return s;
}

// What the claims are checked on: every row in every case, and Tables 15-17's printed cells.
compare::Table18Results ClaimInputs(const Table18& t) {
  const char* pair_names[] = {"basic", "feedforward", "integral"};
  compare::Table18Results in;
  for (const periscope::Case& c : t.cases()) in.cases.push_back(ClaimSeaCase(c));
  in.mean_depth_tolerance_ft = t.sc.mean_depth_tolerance_ft;
  for (int k = 0; k < kVariants; ++k) {
    const std::size_t f = FullStateRow(k), m = SlidingModeRow(k);
    compare::VariantRows v;
    v.name = pair_names[k];
    v.full_state_label = t.rows[f].label;
    v.sliding_mode_label = t.rows[m].label;
    v.claims_mean_depth = periscope::ClaimsMeanDepthRemoved(t.rows[m].scheme);
    v.z_cmd_ft = t.sc.sources[k].setup.reporting.z_cmd_ft;
    const std::string table = "table" + std::to_string(t.sc.sources[k].table) + ".";
    for (std::size_t c = 0; c < t.cases().size(); ++c) {
      const std::string& name = t.cases()[c].name;
      v.full_state.push_back(SchemeInCase(t, f, c));
      compare::SchemeResult s = SchemeInCase(t, m, c);
      s.published_initial_rms_ft = PrintedValue(t.ref.Number(table + "initial.rms_error_ft." + name));
      s.published_optimised_rms_ft = PrintedValue(t.ref.Number(table + "optimized.rms_error_ft." + name));
      const std::string mean_key = table + "optimized.mean_depth_ft." + name;
      if (v.claims_mean_depth && t.ref.Has(mean_key))
        s.published_mean_depth_ft = PrintedValue(t.ref.Number(mean_key));
      v.sliding_mode.push_back(s);
    }
    in.variants.push_back(v);
  }
  return in;
}

std::string YesNo(std::optional<bool> v, const char* none) {
  return v ? std::string(*v ? "yes" : "no") : std::string(none);
}

// The claims table: thesis, reproduced, verdict (and the same over the realisations).
report::Table ClaimsTable(const std::vector<compare::Claim>& claims, bool spread, int m) {
  std::vector<std::string> header = {"claim", "case", "thesis", "reproduced", "verdict"};
  if (spread) {
    header.push_back("reproduced, mean of " + std::to_string(m) + " realisations");
    header.push_back("verdict (realisations)");
  }
  report::Table table(header);
  for (const compare::Claim& c : claims) {
    const char* self = "self-check, not counted";
    std::vector<std::string> row = {
        c.what, c.where, c.counted ? YesNo(c.thesis, "not printed") : "(not a claim of the chapter)",
        YesNo(c.reproduced, "failed"),
        c.counted ? compare::ToString(compare::JudgeClaim(c.thesis, c.reproduced)) : self};
    if (spread) {
      row.push_back(YesNo(c.over_realisations, c.counted ? "failed" : "not computed"));
      row.push_back(c.counted ? compare::ToString(compare::JudgeClaim(c.thesis, c.over_realisations)) : self);
    }
    table.Row(row);
  }
  return table;
}

int SelfChecks(const std::vector<compare::Claim>& claims) {
  int n = 0;
  for (const compare::Claim& c : claims) n += !c.counted;
  return n;
}

std::string TableProse(const scenario::SummaryScenario& sc, const report::Table& table) {
  std::ostringstream md;
  md << "Optimised RMS depth error (ft); factor = reproduced / published. Each row is optimised with its "
        "own objective: basic schemes the RMS about their own mean (Table 15), feedforward and integral "
        "schemes the RMS about the commanded depth (Tables 16-17); the full-state rows use the objective "
        "of their sliding mode partner. Sliding mode rows: the optima of Tables 15-17 (the same "
        "computations, cached). Full-state rows: LQR u = K e on the same model (Chapter IV is not in the "
        "seed: rebuilt), design variables log10 of the Q diagonal, H, F (and w_co), constraint the "
        "closed-loop eigenvalues max Re(eig(A + B K)) < E = "
     << sc.setup.max_real_eigenvalue << ", at most " << sc.setup.options.max_evaluations
     << " evaluations each.\n\n"
     << "Every reproduced number is a PREDICTION of the rebuilt model (waves: Chapter III rebuilt, "
        "calibrated on the Table 15 initial design only; trim lever arm of F an assumption; full-state "
        "controllers rebuilt).\n\n"
     << table.Markdown() << "\n";
  return md.str();
}

std::string SpreadProse(const scenario::SummaryScenario& sc, const report::Table& table) {
  const int m = sc.spread.realisations;
  std::ostringstream md;
  md << "## Over " << m << " realisations of each case's sea\n\n"
     << "The same optimised designs again in " << m << " realisations of their case's sea (seeds s + "
     << sc.spread.seed_stride << " j, member 0 the realisation they were optimised in; realisation_spread.h), "
        "reporting protocol: mean +- sd of the RMS error over the realisations that ran; factor = mean / "
        "published. One 300-s realisation is a sample; these means are the reproduction's expectation.\n\n"
     << table.Markdown() << "\n";
  return md.str();
}

std::string ClaimsProse(const scenario::SummaryScenario& sc, const report::Table& table,
                        const compare::ClaimCount& one, int self_checks,
                        const std::optional<compare::ClaimCount>& over_realisations) {
  std::ostringstream md;
  md << "## The chapter's claims, case by case\n\n"
     << "Calibration mode of the sea (calibration.h): `" << periscope::ToString(sc.sea.calibration_mode)
     << "`" << CalibrationModeWords(sc.sea.calibration_mode) << ".\n\n"
     << "A claim holds in the thesis when the published numbers satisfy it, in the reproduction when the "
        "reproduced ones do. \"Mean depth error removed\" is |mean - command| <= "
     << sc.mean_depth_tolerance_ft << " ft for the sliding mode feedforward and integral rows (Tables 16-17).\n\n"
     << table.Markdown() << "\n" << one.agree << " of " << one.total << " checks agree; " << one.not_checked
     << " not checked (a published cell unreadable in the OCR, or a failed solve); " << self_checks
     << " self-checks of the rebuilt full-state rows are listed but not counted.\n";
  if (over_realisations)
    md << "\nOver the " << sc.spread.realisations << " realisations (the means of the RMS and of the mean "
          "depth; \"optimisation lowers\" from the mean of the paired ratio optimised / initial): "
       << over_realisations->agree << " of " << over_realisations->total << " checks agree; "
       << over_realisations->not_checked << " not checked.\n";
  return md.str();
}

// One line: the claim counts and the first case's basic pair, the case named from the data.
std::string SummaryLine(const Table18& t, const compare::ClaimCount& one,
                        const std::optional<compare::ClaimCount>& ens) {
  const std::size_t c = 0, m = SlidingModeRow(0), f = FullStateRow(0);
  return std::to_string(one.agree) + "/" + std::to_string(one.total) + " claim checks agree" +
         (ens ? " (" + std::to_string(ens->agree) + "/" + std::to_string(ens->total) + " over " +
                    std::to_string(t.sc.spread.realisations) + " realisations)"
              : std::string()) +
         "; " + t.cases()[c].name + " RMS " + "basic SMC " + FormatNumber(t.reproduced(m, c), 3) +
         " (published " + t.published(m, c).text + "), full state " +
         FormatNumber(t.reproduced(f, c), 3) + " (" + t.published(f, c).text + ")";
}

}  // namespace

JobOutput RunComparisonSummary(const scenario::Scenario& s, const scenario::SummaryScenario& sc,
                               periscope::Session& session) {
  JobOutput out;
  const compare::Reference& ref = s.reference();  // parsed once, at load
  Table18 t{sc, ref, scenario::Table18Rows(s, sc), {}};
  const periscope::ComparisonSpec spec = scenario::ComparisonStudyOf(sc, ref, t.rows);
  t.study = periscope::RunComparisonStudy(s.model, spec, session);
  nlohmann::json jrows = nlohmann::json::array();
  const report::Table reproduced = ReproducedTable(t, jrows, out);
  const report::Table spread = SpreadTable(t, jrows);
  const std::vector<compare::Claim> claims = compare::Table18Claims(ClaimInputs(t));
  const compare::ClaimCount one = compare::CountClaims(claims, false);
  std::optional<compare::ClaimCount> ens;
  if (t.spread()) ens = compare::CountClaims(claims, true);
  const report::Table claims_table = ClaimsTable(claims, t.spread(), sc.spread.realisations);

  std::string md;
  if (sc.sea.score.present && !sc.sea.joint_targets.empty()) {  // issue 20: the sea's held-out score
    std::vector<std::string> names;
    for (const periscope::Case& c : sc.sea.cases) names.push_back(c.name);
    const periscope::SeaScore& score =
        session.Score(s.model, scenario::SeaScoreSetupOf(sc.sea, sc.threads),
                      periscope::PrintedScoreValuesFrom(ref, names));
    out.result["sea_score"] = SeaScoreJson(score);
    md += SeaScoreMarkdown(score, true);
  }
  md += TableProse(sc, reproduced);
  if (t.spread()) md += SpreadProse(sc, spread);
  md += ClaimsProse(sc, claims_table, one, SelfChecks(claims), ens);
  std::vector<CalibrationStudy> calibration_studies;  // issue 11, items 6-7 (calibration_study.h)
  for (const std::string& f : sc.calibration_studies) calibration_studies.push_back(ReadCalibrationStudy(f));
  nlohmann::json calibration_json;
  md += CalibrationStudiesSection(claims, t.study.calibration, calibration_studies, &calibration_json,
                                  sc.sea.score.present ? one.agree : 0, sc.sea.score.present ? one.total : 0);
  nlohmann::json verdict_json;
  md += "\n" + ProtocolVerdicts(sc, t.study, spec.rows, &verdict_json);
  if (!verdict_json.is_null()) out.result["protocol_verdict"] = verdict_json;
  out.title = s.name + ": Table 18, optimised RMS depth error, sliding mode vs full-state feedback";
  out.markdown = md;
  out.result["comparison"] = {{"rows", jrows}, {"claims_agree", one.agree}, {"claims_checked", one.total},
                              {"calibration_mode", periscope::ToString(sc.sea.calibration_mode)}};
  if (sc.sea.score.present)  // issue 20: the structure of a scored sea (read back by calibration_study.h)
    out.result["comparison"]["sea_structure"] =
        sc.sea.cases.empty() ? std::string("baseline") : sc.sea.cases.front().structure.Describe();
  if (!calibration_json.is_null()) out.result["comparison"]["calibration_studies"] = calibration_json;
  if (ens)
    out.result["comparison"]["over_realisations"] = {{"realisations", sc.spread.realisations},
                                                     {"seed_stride", sc.spread.seed_stride},
                                                     {"claims_agree", ens->agree},
                                                     {"claims_checked", ens->total}};
  out.cells_compared = one.total;
  out.cells_exceeding = one.total - one.agree;
  out.summary = SummaryLine(t, one, ens);
  return out;
}

}  // namespace smc::runner
