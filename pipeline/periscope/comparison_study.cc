// Table 18 as one experiment (comparison_study.h).
#include "pipeline/periscope/comparison_study.h"

#include <cmath>
#include <stdexcept>
#include <utility>

#include "pipeline/common/parallel_map.h"

namespace smc::periscope {
namespace {

void CheckSpec(const ComparisonSpec& spec) {
  if (spec.calibrations.size() != spec.cases.size())
    throw std::invalid_argument("RunComparisonStudy: " + std::to_string(spec.calibrations.size()) +
                                " calibrations for " + std::to_string(spec.cases.size()) + " cases");
  for (const ComparisonRowSpec& row : spec.rows)
    if (row.initial.size() != spec.cases.size())
      throw std::invalid_argument("RunComparisonStudy: a row of " + std::string(ToString(row.scheme)) +
                                  " has " + std::to_string(row.initial.size()) + " initial designs for " +
                                  std::to_string(spec.cases.size()) + " cases");
}

// The cell's designs over the realisation spread of its case.
void SpreadCell(const SuboffModel& model, const ComparisonSpec& spec, const ComparisonRowSpec& row,
                const OptimisationSetup& setup, ComparisonCell& cell, Session& session) {
  const std::vector<SeaCase> members = session.SpreadMembers(model, cell.optimum.sea, spec.spread);
  // The initial design's spread serves the claim "optimisation lowers the RMS error", a claim of
  // the sliding mode tables (and computed there already); the full-state rows print no initial
  // RMS, so their self-check stays on the one realisation.
  if (IsSlidingMode(row.scheme))
    cell.initial_spread =
        &session.Spread(model, members, cell.optimum.optimum->initial, setup.reporting, setup.objective);
  cell.optimised_spread =
      &session.Spread(model, members, cell.optimum.optimum->optimised, setup.reporting, setup.objective);
  if (cell.initial_spread) {
    const Spread q = PairedRmsRatio(*cell.initial_spread, *cell.optimised_spread);
    if (q.n) cell.paired_ratio_mean = q.mean;
  }
}

ComparisonCell RunCell(const SuboffModel& model, const ComparisonSpec& spec, std::size_t r, std::size_t c,
                       Session& session) {
  const ComparisonRowSpec& row = spec.rows[r];
  OptimisationSetup setup = row.setup;
  setup.label = spec.label + " " + spec.cases[c].name + " " + ToString(row.scheme);
  ComparisonCell cell;
  cell.optimum = session.CalibrateAndOptimise(model, spec.cases[c], spec.calibrations[c], row.initial[c], setup);
  if (spec.spread.realisations > 0) SpreadCell(model, spec, row, setup, cell, session);
  if (row.replicates.replicates > 0) {
    cell.replicates = &session.Replicates(model, cell.optimum.sea, row.initial[c], row.setup, row.replicates);
    const double published = c < row.published_ratio.size() ? row.published_ratio[c] : NAN;
    cell.replicate_verdict = BestPlacing(published, *cell.replicates);
  }
  return cell;
}

}  // namespace

bool ClaimsMeanDepthRemoved(Scheme scheme) { return HasFeedforward(scheme) || HasIntegral(scheme); }

double ComparisonCell::optimised_rms_ft() const {
  const OptimisedDesign& od = *optimum.optimum;
  return od.optimised_report.ok() ? od.optimised_metrics.rms_error_ft : NAN;
}

ComparisonStudy RunComparisonStudy(const SuboffModel& model, const ComparisonSpec& spec, Session& session) {
  CheckSpec(spec);
  std::vector<std::pair<std::size_t, std::size_t>> jobs;  // (row, case)
  for (std::size_t r = 0; r < spec.rows.size(); ++r)
    for (std::size_t c = 0; c < spec.cases.size(); ++c) jobs.push_back({r, c});
  ComparisonStudy study;
  study.case_count = spec.cases.size();
  study.cells = ParallelMap(jobs, spec.threads, [&](const std::pair<std::size_t, std::size_t>& j) {
    return RunCell(model, spec, j.first, j.second, session);
  });
  if (!spec.calibrations.empty()) study.calibration.mode = spec.calibrations.front().mode;
  if (spec.rows.empty()) return study;
  for (std::size_t c = 0; c < spec.cases.size(); ++c) {
    ++study.calibration.cases;
    study.calibration.met += study.at(0, c).optimum.calibration->ok();
  }
  return study;
}

}  // namespace smc::periscope
