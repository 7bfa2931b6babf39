// Tables 15-17 and Figures 37-39 as one experiment (table_study.h).
#include "pipeline/periscope/table_study.h"

#include <cmath>
#include <stdexcept>

#include "pipeline/common/parallel_map.h"

namespace smc::periscope {
namespace {

// The searches' progress label: "table15 ss3_head smc_basic".
OptimisationSetup LabelledSetup(const TableStudySpec& spec, const std::string& case_name) {
  OptimisationSetup setup = spec.setup;
  setup.label = spec.label + " " + case_name + " " + ToString(spec.scheme);
  return setup;
}

PrintedVerdict JudgePrinted(const Evaluation& printed, const ErrorMetrics& printed_metrics,
                            const OptimisedDesign& od) {
  if (!printed.ok()) return PrintedVerdict::kPrintedFails;
  if (!od.initial_report.ok()) return PrintedVerdict::kInitialFails;
  return printed_metrics.rms_error_ft < od.initial_metrics.rms_error_ft ? PrintedVerdict::kBeatsInitial
                                                                         : PrintedVerdict::kDoesNotBeat;
}

PrintedOptimum EvaluatePrinted(const SuboffModel& model, const TableStudySpec& spec, const Design& design,
                               const CaseOptimum& optimum) {
  PrintedOptimum p;
  p.design = design;
  p.evaluation = Evaluate(model, optimum.sea, design, spec.setup.reporting);
  p.metrics = Score(p.evaluation, spec.setup.objective);
  p.verdict = JudgePrinted(p.evaluation, p.metrics, *optimum.optimum);
  return p;
}

// The pipeline's optimum paired with the printed initial design: member 0, and the others.
void PairPipelineOptimum(CaseSpreads& s) {
  const std::vector<double> ratios = PairedRmsRatios(s.initial, s.optimised);
  s.pipeline_ratio_in_sample = ratios.front();
  const std::vector<double> out_of_sample(ratios.begin() + 1, ratios.end());
  s.pipeline_ratio_out_of_sample = Summarise(out_of_sample);
  for (double x : out_of_sample) s.pipeline_lower_out_of_sample += x < 1.0;  // NaN: not lower
}

CaseSpreads SpreadsOf(const SuboffModel& model, const TableStudySpec& spec, const TableCaseSpec& c,
                      const TableCaseResult& r, Session& session) {
  const std::vector<SeaCase> members = session.SpreadMembers(model, r.optimum.sea, spec.spread);
  auto spread = [&](const Design& d) {
    return session.Spread(model, members, d, spec.setup.reporting, spec.setup.objective);
  };
  CaseSpreads s;
  for (const SeaCase& m : members) s.seeds.push_back(m.spec.realisation.seed);
  s.initial = spread(r.optimum.optimum->initial);
  s.optimised = spread(r.optimum.optimum->optimised);
  PairPipelineOptimum(s);
  s.published_initial_rms = Place(c.published.initial_rms_ft, s.initial.rms_error_ft);
  s.published_initial_mean_depth = Place(c.published.initial_mean_depth_ft, s.initial.mean_depth_ft);
  if (r.printed) {
    s.printed = spread(r.printed->design);
    s.printed_ratio = PairedRmsRatio(s.initial, *s.printed);
    s.published_optimised_rms = Place(c.published.optimised_rms_ft, s.printed->rms_error_ft);
    s.published_ratio = Place(c.published.rms_ratio, s.printed_ratio);
  }
  return s;
}

// The best-seen design of the first redraw search with a search, redrawn over the spread and
// paired with the initial design there (nullopt when that search saw no feasible design).
std::optional<OutOfSample> RedrawOutOfSample(const SuboffModel& model, const TableStudySpec& spec,
                                             const TableCaseSpec& c, const TableCaseResult& r,
                                             Session& session) {
  for (const ProtocolDistribution& d : r.replicates->protocols) {
    if (d.protocol != SeaPerEvaluation::kRedraw || d.searches.empty()) continue;
    const std::optional<Design> best = BestSeenDesign(d.searches[0], c.initial);
    if (!best) return std::nullopt;
    const std::vector<SeaCase> members = session.SpreadMembers(model, r.optimum.sea, spec.spread);
    const DesignSpread& spread =
        session.Spread(model, members, *best, spec.setup.reporting, spec.setup.objective);
    return BestSeenOutOfSample(d.searches[0], r.spreads->initial, spread);
  }
  return std::nullopt;
}

// Whether the case's calibration was fitted to its initial design (issue 20): none fits nothing,
// per_case and shared the Table 15 design, joint each design of its targets (Tables 15-17).
bool InitialIsFitted(const CaseCalibration& cal, const Design& initial) {
  if (cal.mode == CalibrationMode::kNone) return false;
  if (cal.mode == CalibrationMode::kJoint) {
    for (const JointTarget& t : cal.joint_targets)
      if (DesignKey(t.design) == DesignKey(initial)) return true;
    return false;
  }
  return DesignKey(cal.design) == DesignKey(initial);
}

TableCaseResult RunTableCase(const SuboffModel& model, const TableStudySpec& spec, const TableCaseSpec& c,
                             Session& session) {
  TableCaseResult r;
  r.case_name = c.sea.name;
  r.published_ratio = c.published.rms_ratio;
  r.calibrated_on_initial = InitialIsFitted(c.calibration, c.initial);
  r.optimum = session.CalibrateAndOptimise(model, c.sea, c.calibration, c.initial,
                                           LabelledSetup(spec, c.sea.name));
  if (c.printed_optimised) r.printed = EvaluatePrinted(model, spec, *c.printed_optimised, r.optimum);
  if (spec.spread.realisations > 0) r.spreads = SpreadsOf(model, spec, c, r, session);
  if (spec.replicates.replicates > 0) {
    r.replicates = &session.Replicates(model, r.optimum.sea, c.initial, spec.setup, spec.replicates);
    r.replicate_verdict = BestPlacing(r.published_ratio, *r.replicates);
  }
  if (r.replicates && r.spreads) r.out_of_sample = RedrawOutOfSample(model, spec, c, r, session);
  return r;
}

const TableCaseSpec& CaseNamed(const TableStudySpec& spec, const std::string& name) {
  for (const TableCaseSpec& c : spec.cases)
    if (c.sea.name == name) return c;
  throw std::invalid_argument("RunOptimisedResponse: no case " + name + " in " + spec.label);
}

}  // namespace

std::string CasesOfWords(int k, int n) {
  static const char* const kWords[] = {"no", "one", "two", "three", "four", "five", "six", "seven", "eight"};
  auto word = [](int v) { return v >= 0 && v <= 8 ? std::string(kWords[v]) : std::to_string(v); };
  if (n > 1 && k == n) return "all " + word(n) + " cases";
  return word(k) + (k < 2 ? " case of " : " cases of ") + (n == 0 ? std::string("zero") : word(n));
}

std::string CalibrationCountWords(const CalibrationCount& count) {
  const std::string cases = CasesOfWords(count.met, count.cases);
  if (count.mode == CalibrationMode::kNone)
    return "the uncalibrated sea meets the calibration targets in " + cases;
  return "the calibration meets its targets in " + cases;
}

std::optional<CalibrationMode> CalibrationModeNamed(const std::string& name) {
  for (CalibrationMode m : {CalibrationMode::kPerCase, CalibrationMode::kShared, CalibrationMode::kNone,
                            CalibrationMode::kJoint})
    if (name == ToString(m)) return m;
  return std::nullopt;
}

TableStudy RunTableStudy(const SuboffModel& model, const TableStudySpec& spec, Session& session) {
  TableStudy study;
  study.cases = ParallelMap(spec.cases, spec.threads,
                            [&](const TableCaseSpec& c) { return RunTableCase(model, spec, c, session); });
  if (!spec.cases.empty()) study.calibration.mode = spec.cases.front().calibration.mode;
  for (const TableCaseResult& r : study.cases) {
    ++study.calibration.cases;
    study.calibration.met += r.calibrated();
    if (r.printed && !r.printed->beats_initial()) study.printed_beats_initial_everywhere = false;
  }
  return study;
}

OptimisedResponse RunOptimisedResponse(const SuboffModel& model, const TableStudySpec& spec,
                                       const std::string& case_name, Session& session) {
  const TableCaseSpec& c = CaseNamed(spec, case_name);
  OptimisedResponse r;
  r.optimum = session.CalibrateAndOptimise(model, c.sea, c.calibration, c.initial,
                                           LabelledSetup(spec, c.sea.name));
  const OptimisedDesign& od = *r.optimum.optimum;
  r.evaluation = Evaluate(model, r.optimum.sea, od.optimised, spec.setup.reporting, true);
  r.metrics = Score(r.evaluation, spec.setup.objective);
  r.scheme = BuildScheme(model, r.optimum.sea, od.optimised, spec.setup.reporting);
  return r;
}

}  // namespace smc::periscope
