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
#include "pipeline/scenario/sea_study_spec.h"
#include "pipeline/periscope/comparison_report.h"
#include "pipeline/periscope/comparison_study.h"
#include "pipeline/periscope/optimise_design.h"
#include "pipeline/periscope/realisation_spread.h"
#include "pipeline/report/markdown.h"
#include "pipeline/studies/calibration_study_report.h"
#include "pipeline/runner/job.h"
#include "pipeline/studies/replicate_report.h"
#include "pipeline/studies/spread_report.h"
#include "pipeline/scenario/optimisation_spec.h"
#include "pipeline/scenario/study_spec.h"

namespace smc::runner {
using studies::CalibrationStudiesSection;
using studies::CalibrationStudy;
using studies::ClaimSeaCase;
using studies::PlacedRatio;
using studies::ProtocolVerdictSection;
using studies::ReadCalibrationStudy;
namespace {

using Row = scenario::Table18Row;
std::size_t FullStateRow(int k) { return scenario::Table18FullStateRow(k); }
std::size_t SlidingModeRow(int k) { return scenario::Table18SlidingModeRow(k); }
constexpr int kVariants = scenario::kTable18Variants;

using Cell = periscope::ComparisonCell;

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

// The law variants as the claims pair them (rows named through Table18FullStateRow /
// Table18SlidingModeRow, never by position).
std::vector<periscope::ClaimVariant> ClaimVariants(const scenario::SummaryScenario& sc) {
  const char* names[] = {"basic", "feedforward", "integral"};
  std::vector<periscope::ClaimVariant> v;
  for (int k = 0; k < kVariants; ++k)
    v.push_back({names[k], FullStateRow(k), SlidingModeRow(k), sc.sources[k].setup.reporting.z_cmd_ft,
                 sc.sources[k].table});
  return v;
}

// The study with its rows named and its published cells read by name.
periscope::ComparisonView ViewOf(const scenario::SummaryScenario& sc, const compare::Reference& ref,
                                 const std::vector<Row>& rows, const periscope::ComparisonStudy& study) {
  periscope::ComparisonView v;
  v.ref = &ref;
  for (const Row& r : rows) v.rows.push_back({r.key, r.label, r.scheme, r.setup.objective});
  v.cases = sc.sea.cases;
  v.study = &study;
  v.realisations = sc.spread.realisations;
  return v;
}

}  // namespace

JobOutput RunComparisonSummary(const scenario::Scenario& s, const scenario::SummaryScenario& sc,
                               periscope::Session& session) {
  JobOutput out;
  const compare::Reference& ref = s.reference();  // parsed once, at load
  const std::vector<Row> rows = scenario::Table18Rows(s, sc);
  const periscope::ComparisonSpec spec = scenario::ComparisonStudyOf(sc, ref, rows);
  const periscope::ComparisonStudy study = periscope::RunComparisonStudy(s.model, spec, session);
  const periscope::ComparisonView view = ViewOf(sc, ref, rows, study);
  nlohmann::json jrows = nlohmann::json::array();
  const report::Table reproduced = periscope::ReproducedTable(view, jrows, &out.solver_failures);
  const report::Table spread = periscope::SpreadTable(view, jrows);
  const std::vector<compare::Claim> claims =
      compare::Table18Claims(periscope::ComparisonClaimInputs(view, ClaimVariants(sc), sc.mean_depth_tolerance_ft));
  const compare::ClaimCount one = compare::CountClaims(claims, false);
  std::optional<compare::ClaimCount> ens;
  if (view.spread()) ens = compare::CountClaims(claims, true);
  const report::Table claims_table = periscope::ClaimsTable(claims, view.spread(), sc.spread.realisations);

  std::string md = SeaScoreSection(s, sc.sea, sc.threads, true, session, out);  // docs/sea_study.md
  md += periscope::TableProse(sc.setup, reproduced);
  if (view.spread()) md += periscope::SpreadProse(sc.spread.realisations, sc.spread.seed_stride, spread);
  md += periscope::ClaimsProse({sc.sea.calibration_mode, sc.mean_depth_tolerance_ft, sc.spread.realisations, one,
                                periscope::SelfChecks(claims), ens},
                               claims_table);
  std::vector<CalibrationStudy> calibration_studies;  // docs/periscope_depth.md (studies/calibration_study.h)
  for (const std::string& f : sc.calibration_studies) calibration_studies.push_back(ReadCalibrationStudy(f));
  nlohmann::json calibration_json;
  md += CalibrationStudiesSection(claims, study.calibration, calibration_studies, &calibration_json,
                                  sc.sea.score.present ? one.agree : 0, sc.sea.score.present ? one.total : 0);
  nlohmann::json verdict_json;
  md += "\n" + ProtocolVerdicts(sc, study, spec.rows, &verdict_json);
  if (!verdict_json.is_null()) out.result["protocol_verdict"] = verdict_json;
  out.title = s.name + ": Table 18, optimised RMS depth error, sliding mode vs full-state feedback";
  out.markdown = md;
  out.result["comparison"] = {{"rows", jrows}, {"claims_agree", one.agree}, {"claims_checked", one.total},
                              {"calibration_mode", periscope::ToString(sc.sea.calibration_mode)}};
  if (sc.sea.score.present)  // the structure of a scored sea (docs/sea_study.md) (read back by calibration_study.h)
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
  out.summary = periscope::ComparisonSummaryLine(view, SlidingModeRow(0), FullStateRow(0), one, ens);
  return out;
}

}  // namespace smc::runner
