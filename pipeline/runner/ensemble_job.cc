// kind: ensemble: runs every member on local threads and reports (ensemble_job.h).
#include "pipeline/common/input_error.h"
#include "pipeline/runner/ensemble_job.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <stdexcept>
#include <thread>

#include "pipeline/common/progress.h"
#include "pipeline/common/units.h"
#include "pipeline/compare/cells.h"
#include "pipeline/ensemble/aggregate.h"
#include "pipeline/ensemble/claims.h"
#include "pipeline/ensemble/member_json.h"
#include "pipeline/ensemble/worker_cpu.h"
#include "pipeline/report/markdown.h"
#include "pipeline/runner/diagram_job.h"
#include "pipeline/runner/ensemble_figures.h"
#include "pipeline/runner/periscope_ensemble_job.h"
#include "pipeline/runner/spread_report.h"

namespace smc::runner {
namespace {

using compare::FormatNumber;
using ensemble::CaseAggregate;
using ensemble::DesignAggregate;
using ensemble::MetricAggregate;
using ensemble::Proportion;
using nlohmann::json;

// A table cell of an ensemble statistic: NaN (no member ran, no interval) is "n/a".
std::string StatText(double v, int decimals) { return FormatNumber(v, decimals, "n/a"); }

std::string ProbText(const Proportion& p) {
  if (p.n == 0) return "n/a";
  return FormatNumber(p.estimate, 3) + " [" + FormatNumber(p.ci.low, 3) + ", " +
         FormatNumber(p.ci.high, 3) + "]";
}

json ProbJson(const Proportion& p) {
  return {{"k", p.k}, {"n", p.n}, {"estimate", JsonNumber(p.estimate)},
          {"wilson95", {p.ci.low, p.ci.high}}};
}

// The aggregate of one metric of a design.
const MetricAggregate& Metric(const DesignAggregate& d, ensemble::Metric metric) {
  return ensemble::AggregateOf(d, metric);
}

// The quantile estimate at probability p (aggregate.h: p = 0.05, 0.5, 0.95).
const ensemble::QuantileEstimate& QuantileAt(const MetricAggregate& m, double p) {
  for (const ensemble::QuantileEstimate& q : m.quantiles)
    if (q.p == p) return q;
  throw std::logic_error("no quantile " + std::to_string(p) + " of " + m.name);
}

// "mean [low, high]" of the mean's 95 % interval.
std::string MeanText(const MetricAggregate& m, int decimals) {
  if (m.summary.n == 0) return "n/a";
  std::string t = StatText(m.summary.mean, decimals);
  if (m.summary.n >= 2)
    t += " [" + StatText(m.summary.mean_ci.low, decimals) + ", " + StatText(m.summary.mean_ci.high, decimals) + "]";
  return t;
}

// "median [low, high]" with the exact order-statistic interval.
std::string MedianText(const MetricAggregate& m, int decimals) {
  const ensemble::QuantileEstimate& q = QuantileAt(m, 0.5);
  if (m.summary.n == 0) return "n/a";
  std::string t = StatText(q.value, decimals);
  if (std::isfinite(q.ci.low)) t += " [" + StatText(q.ci.low, decimals) + ", " + StatText(q.ci.high, decimals) + "]";
  return t;
}

// "value [low, high]": a statistic and its bootstrap 95 % interval (n/a without one).
std::string BootstrapText(double value, const ensemble::Interval& ci, std::size_t resamples,
                          int decimals) {
  if (resamples == 0 || !std::isfinite(value)) return "n/a";
  return StatText(value, decimals) + " [" + StatText(ci.low, decimals) + ", " + StatText(ci.high, decimals) + "]";
}

json MetricJson(const MetricAggregate& m) {
  json q = json::array();
  for (const auto& e : m.quantiles)
    q.push_back({{"p", e.p}, {"value", JsonNumber(e.value)},
                 {"exact95", {JsonNumber(e.ci.low), JsonNumber(e.ci.high)}},
                 {"coverage", e.coverage}});
  return {{"n", m.summary.n}, {"mean", JsonNumber(m.summary.mean)}, {"sd", JsonNumber(m.summary.sd)},
          {"mean95", {JsonNumber(m.summary.mean_ci.low), JsonNumber(m.summary.mean_ci.high)}},
          {"min", JsonNumber(m.summary.min)}, {"max", JsonNumber(m.summary.max)}, {"quantiles", q},
          {"bootstrap95", {{"resamples", m.bootstrap.resamples},
                           {"mean", {JsonNumber(m.bootstrap.mean.low), JsonNumber(m.bootstrap.mean.high)}},
                           {"sd", {JsonNumber(m.bootstrap.sd.low), JsonNumber(m.bootstrap.sd.high)}}}}};
}

std::string SpreadText(const ensemble::SpreadSpec& s) {
  if (s.IsZero()) return "none (nominal plant)";
  const bool blanket = s.A.minCoeff() == s.A.maxCoeff() && s.B.minCoeff() == s.B.maxCoeff() &&
                       s.A(0, 0) == s.B(0, 0);
  std::string t = std::string(ToString(s.distribution)) + ", ";
  t += blanket ? FormatNumber(100 * s.A(0, 0), 1) + " % on every hydrodynamic entry of A and B"
               : "per entry, widest " + FormatNumber(100 * std::max(s.A.maxCoeff(), s.B.maxCoeff()), 1) + " %";
  t += ", trim " + FormatNumber(100 * s.trim, 1) + " %";
  return t;
}

json SpreadJson(const ensemble::SpreadSpec& s) {
  json a = json::array(), b = json::array();
  for (int r = 0; r < 2; ++r) {
    a.push_back({s.A(r, 0), s.A(r, 1), s.A(r, 2), s.A(r, 3)});
    b.push_back({s.B(r, 0), s.B(r, 1)});
  }
  return {{"distribution", ToString(s.distribution)}, {"A_rows_w_q", a}, {"B_rows_w_q", b},
          {"trim", s.trim}};
}

// The members a report is assembled from (run here, merged from shards, read from a
// checkpoint) are input: a missing or misplaced one is bad input (exit 2), not a failure.
void CheckMembers(const std::vector<ensemble::MemberResult>& members, std::uint64_t n,
                  const std::string& scenario_file) {
  if (members.size() != n)
    throw InputError(scenario_file, "ensemble.members", 0,
                     std::to_string(n) + " members, " + std::to_string(members.size()) + " given");
  for (std::uint64_t i = 0; i < n; ++i)
    if (members[i].member != i)
      throw InputError(scenario_file, "ensemble.members", 0,
                       "member " + std::to_string(i) + " at position " + std::to_string(i) + ", found " +
                           std::to_string(members[i].member) + " in its place");
}

// The mean of a metric (and its interval) times k, e.g. radians to degrees.
MetricAggregate Scaled(MetricAggregate m, double k) {
  m.summary.mean *= k, m.summary.mean_ci.low *= k, m.summary.mean_ci.high *= k;
  return m;
}

// One design's row of a (non-periscope) case table; `broach` and `step` add their columns.
std::vector<std::string> CaseRow(const ensemble::PreparedEnsemble& e, std::size_t c, std::size_t d,
                                 const DesignAggregate& x, bool broach, bool step) {
  using M = ensemble::Metric;
  const MetricAggregate& rms = Metric(x, M::kRmsAboutCommandFt);
  std::vector<std::string> row = {
      e.plan.designs[d].label, StatText(e.designs[c][d].nominal_eta_crit, 5), ProbText(x.diverged),
      ProbText(x.settled), ProbText(x.within), MeanText(rms, 3), MedianText(rms, 3),
      BootstrapText(rms.summary.mean, rms.bootstrap.mean, rms.bootstrap.resamples, 3),
      BootstrapText(rms.summary.sd, rms.bootstrap.sd, rms.bootstrap.resamples, 3),
      StatText(QuantileAt(rms, 0.95).value, 3), MeanText(Metric(x, M::kSteadyErrorFt), 3),
      MeanText(Metric(x, M::kSaturationFraction), 3), MeanText(Metric(x, M::kRmsPlaneRateRadS), 4),
      MeanText(Metric(x, M::kEtaCrit), 5)};
  if (broach) row.push_back(ProbText(x.broached));
  if (step) {
    row.push_back(MeanText(Metric(x, M::kOvershootFt), 2));
    row.push_back(MeanText(Metric(x, M::kTimeToReachS), 1));
    row.push_back(MeanText(Scaled(Metric(x, M::kMaxAbsPitchRad), units::kRadToDeg), 2));
  }
  return row;
}

// The paired comparisons of a case's designs (empty without pairs).
std::string PairsMarkdown(const ensemble::EnsemblePlan& plan, const CaseAggregate& a) {
  if (a.pairs.empty()) return "";
  report::Table p({"A", "B", "P(A has the lower RMS on the same plant) [Wilson 95 %]", "members compared"});
  for (const auto& pc : a.pairs)
    p.Row({plan.designs[pc.design_a].label, plan.designs[pc.design_b].label, ProbText(pc.a_beats_b),
           std::to_string(pc.a_beats_b.n)});
  return "Paired comparison (the same member plants for both designs; a diverged run loses):\n\n" +
         p.Markdown() + "\n";
}

std::string CaseMarkdown(const ensemble::PreparedEnsemble& e, std::size_t c, const CaseAggregate& a,
                         double required, double band_ft) {
  const auto& plan = e.plan;
  std::string md = "## " + plan.cases[c].label + "\n\nSteady load F_d = " +
                   FormatNumber(plan.cases[c].F_d_ft_s2, 4) + " ft/s^2, M_d = " +
                   FormatNumber(plan.cases[c].M_d_rad_s2, 5) + " rad/s^2; spread: " +
                   SpreadText(plan.cases[c].spread) + ".\n\n";
  // A depth step: some design has overshoot numbers (member_metrics.h: NaN without a step).
  const bool step = std::any_of(a.designs.begin(), a.designs.end(), [](const DesignAggregate& x) {
    return Metric(x, ensemble::Metric::kOvershootFt).summary.n > 0;
  });
  const bool broach = plan.metrics.broach_depth_ft > -1e299;
  std::vector<std::string> head = {
      "design", "nominal eta_crit", "P(diverged)", "P(settled)",
      "P(within ±" + FormatNumber(band_ft, 1) + " ft for >= " + FormatNumber(100 * required, 0) + " % of time)",
      "RMS about command, ft: mean [95 %]", "median [exact 95 %]", "mean [bootstrap 95 %]",
      "sd [bootstrap 95 %]", "95th percentile",
      "steady error, ft: mean [95 %]", "saturation fraction", "RMS plane rate, rad/s",
      "member eta_crit: mean [95 %]"};
  if (broach) head.push_back("P(broach)");
  if (step) head.insert(head.end(), {"overshoot, ft: mean [95 %]", "time to reach, s: mean [95 %]",
                                     "max pitch, deg: mean [95 %]"});
  report::Table t(head);
  for (std::size_t d = 0; d < plan.designs.size(); ++d) t.Row(CaseRow(e, c, d, a.designs[d], broach, step));
  return md + t.Markdown() + "\n" + PairsMarkdown(plan, a);
}

// "q05 / q50 / q95" of a metric (times `scale`).
std::string QuantileText(const MetricAggregate& m, int decimals, double scale = 1.0) {
  if (m.summary.n == 0) return "n/a";
  return StatText(scale * QuantileAt(m, 0.05).value, decimals) + " / " +
         StatText(scale * QuantileAt(m, 0.5).value, decimals) + " / " +
         StatText(scale * QuantileAt(m, 0.95).value, decimals);
}

// The columns of a periscope ensemble's case table: the approach with the chapter's
// overshoot and trim, or depth keeping in waves.
std::vector<std::string> PeriscopeCaseHead(bool approach, double required, double band_ft) {
  std::vector<std::string> head = {"design", "P(diverged or left the model's range)"};
  if (approach) {
    head.insert(head.end(), {"P(no overshoot)", "overshoot, ft: mean [95 %]", "overshoot q05 / q50 / q95",
                             "max trim, deg: mean [95 %]", "max trim q05 / q50 / q95",
                             "time to the wave band, s: mean [95 %]", "mean depth - target, ft: mean [95 %]",
                             "RMS about mean at periscope depth, ft: mean [95 %]"});
  } else {
    head.insert(head.end(), {"P(within ±" + FormatNumber(band_ft, 1) + " ft for >= " + FormatNumber(100 * required, 0) + " % of time)",
                             "time within ±" + FormatNumber(band_ft, 1) + " ft: mean [95 %]",
                             "RMS about command, ft: mean [95 %]", "median [exact 95 %]",
                             "RMS about mean, ft: mean [95 %]", "max error, ft: mean [95 %]"});
  }
  head.insert(head.end(), {"P(broach)", "saturation fraction", "RMS plane rate, rad/s: mean [95 %]"});
  return head;
}

// One design's row of that table.
std::vector<std::string> PeriscopeCaseRow(const std::string& label, const DesignAggregate& x, bool approach) {
  using M = ensemble::Metric;
  constexpr double kDeg = units::kRadToDeg;
  std::vector<std::string> row = {label, ProbText(x.diverged)};
  if (approach) {
    row.insert(row.end(), {ProbText(x.settled), MeanText(Metric(x, M::kOvershootFt), 2),
                           QuantileText(Metric(x, M::kOvershootFt), 2),
                           MeanText(Scaled(Metric(x, M::kMaxAbsPitchRad), kDeg), 2),
                           QuantileText(Metric(x, M::kMaxAbsPitchRad), 2, kDeg),
                           MeanText(Metric(x, M::kTimeToReachS), 1), MeanText(Metric(x, M::kSteadyErrorFt), 2),
                           MeanText(Metric(x, M::kRmsAboutMeanFt), 3)});
  } else {
    row.insert(row.end(), {ProbText(x.within), MeanText(Metric(x, M::kWithinFraction), 3),
                           MeanText(Metric(x, M::kRmsAboutCommandFt), 3),
                           MedianText(Metric(x, M::kRmsAboutCommandFt), 3),
                           MeanText(Metric(x, M::kRmsAboutMeanFt), 3),
                           MeanText(Metric(x, M::kMaxAbsErrorFt), 2)});
  }
  row.insert(row.end(), {ProbText(x.broached), MeanText(Metric(x, M::kSaturationFraction), 3),
                         MeanText(Metric(x, M::kRmsPlaneRateRadS), 4)});
  return row;
}

// The case table of a periscope ensemble (periscope_members.h).
std::string PeriscopeCaseMarkdown(const ensemble::PreparedEnsemble& e, std::size_t c,
                                  const CaseAggregate& a, double required, double band_ft) {
  const auto& plan = e.plan;
  const bool approach = plan.periscope->approach;
  report::Table t(PeriscopeCaseHead(approach, required, band_ft));
  for (std::size_t d = 0; d < plan.designs.size(); ++d)
    t.Row(PeriscopeCaseRow(plan.designs[d].label, a.designs[d], approach));
  return "## " + plan.cases[c].label + "\n\nSpread: " + SpreadText(plan.cases[c].spread) + ".\n\n" +
         t.Markdown() + "\n";
}

// The sea of a periscope ensemble's members, and the speed choices declared (stated only
// when taken; periscope_members.h).
std::string PeriscopeSeaSentences(const ensemble::PeriscopeSetup& p) {
  const periscope::Case& sea = p.sea;
  std::string md = "Periscope-depth members (pipeline/ensemble/periscope_members.h): sea state " +
                   std::to_string(sea.sea_state) + ", heading " + FormatNumber(sea.heading_deg, 0) +
                   " deg (" + sea.name + "), " + std::to_string(sea.realisation.components) +
                   " components, wave scales a = " + FormatNumber(sea.scales.first_order, 4) +
                   ", b = " + FormatNumber(sea.scales.suction, 4) +
                   " (the calibration of Tables 15-18); " +
                   (p.sea_per_member ? "each member in its own realisation of the sea (seed from (seed, member), "
                                       "`sea_seed` in members.jsonl), the same for every design and case"
                                     : "every member in the case's own realisation (seed " +
                                           std::to_string(sea.realisation.seed) + ")") + ". ";
  if (p.sea_per_member && p.phases_only)
    md += "Members redraw only the phases: every member keeps the frequencies of the case's "
          "realisation (seed " + std::to_string(sea.realisation.seed) + ") and takes the phases of "
          "its own (`sea_redraw: phases`; one table of station integrals for all). ";
  if (p.vectorised_loads)
    md += "Wave loads by the vectorised kernels (`wave_loads: vectorised`; within 1e-13 of each "
          "load's scale of the libm sum, a different sample of the same runs, docs/rebuilt.md). ";
  return md;
}

// What the members run: the approach of Figures 35-36, or depth keeping.
std::string PeriscopeProtocolSentences(const ensemble::PeriscopeSetup& p) {
  if (!p.approach)
    return "Depth keeping at z_cmd = " + FormatNumber(p.protocol.z_cmd_ft, 0) + " ft from the trimmed start, " +
           "numbers over " + FormatNumber(p.protocol.settle_s, 0) + "-" + FormatNumber(p.protocol.t_end_s, 0) +
           " s.\n\n";
  const periscope::ApproachSpec& a = p.approach_spec;
  return "Approach (Figures 35-36): commanded depth " + FormatNumber(a.start_depth_ft, 0) + " ft to " +
         FormatNumber(a.target_depth_ft, 0) + " ft at t = " + FormatNumber(a.step_time_s, 0) +
         " s, trimmed " + FormatNumber(a.trim.heavy_klb, 0) + " klb heavy and " +
         FormatNumber(a.trim.shift_aft_klb, 0) + " klb aft at the start depth, runs of " +
         FormatNumber(a.t_end_s, 0) + " s; mean periscope depth and wave band over " +
         FormatNumber(a.mean_from_s, 0) + "-" + FormatNumber(a.t_end_s, 0) +
         " s. Overshoot: the rise above that mean before the window (no overshoot: within the "
         "wave band); max trim: the largest bow-up pitch from the step until the depth enters the "
         "band (periscope/approach.h).\n\n";
}

// The designs of a periscope ensemble and where each comes from.
std::string PeriscopeDesignsMarkdown(const ensemble::EnsemblePlan& plan) {
  const ensemble::PeriscopeSetup& p = *plan.periscope;
  std::string md = PeriscopeSeaSentences(p) + PeriscopeProtocolSentences(p);
  md += "Each design is designed on the nominal model and integrated on the member's plant; "
        "a run whose pitch reaches " + FormatNumber(p.protocol.envelope_pitch_deg, 0) +
        " deg left the model's range and counts as diverged.\n\n";
  report::Table t({"design", "scheme", "source"});
  for (const auto& d : plan.designs) t.Row({d.label, periscope::ToString(d.mimo.scheme), d.source});
  return md + t.Markdown() + "\n";
}

// "[low, high]" of a Wilson interval, for the verdict words.
std::string IntervalText(const Proportion& p) {
  return "[" + FormatNumber(p.ci.low, 3) + ", " + FormatNumber(p.ci.high, 3) + "]";
}

// The verdict of a claim row in words (claims.h: holds when the interval lies at or above).
std::string ClaimWords(ensemble::Verdict v, const Proportion& p, double at_least,
                       std::uint64_t members) {
  const std::string ci = IntervalText(p);
  if (v == ensemble::Verdict::kHolds)
    return "holds: the 95 % interval " + ci + " lies at or above " + FormatNumber(at_least, 2);
  if (v == ensemble::Verdict::kFails)
    return "fails: the 95 % interval " + ci + " lies below " + FormatNumber(at_least, 2);
  return "undecided at " + std::to_string(members) + " members: the 95 % interval " + ci +
         " contains " + FormatNumber(at_least, 2) + " (run the full size)";
}

// The verdict of a comparison row in words (claims.h: holds when the interval lies above).
std::string ComparisonWords(ensemble::Verdict v, const Proportion& p, double at_least,
                            std::uint64_t members) {
  const std::string ci = IntervalText(p);
  if (v == ensemble::Verdict::kHolds)
    return "holds: the 95 % interval " + ci + " lies above " + FormatNumber(at_least, 2);
  if (v == ensemble::Verdict::kFails)
    return "fails: the 95 % interval " + ci + " lies below " + FormatNumber(at_least, 2);
  return "undecided at " + std::to_string(members) + " members: the 95 % interval " + ci +
         " contains " + FormatNumber(at_least, 2) + " (run the full size)";
}

// The stage's verdicts (ensemble/claims.h) on every claim and comparison of the scenario.
struct Verdicts {
  std::vector<std::vector<ensemble::ClaimRow>> claims;            // one per spec.claims
  std::vector<std::vector<ensemble::ComparisonRow>> comparisons;  // one per spec.comparisons
  ensemble::VerdictCount claim_count, comparison_count;
};

Verdicts JudgeAll(const scenario::EnsembleSpec& spec, const std::vector<CaseAggregate>& agg,
                  const std::vector<ensemble::MemberResult>& members) {
  Verdicts v;
  for (const scenario::ClaimSpec& c : spec.claims) {
    v.claims.push_back(ensemble::JudgeClaim(spec.plan, c.quantity, c.at_least, c.designs, agg));
    for (const auto& row : v.claims.back()) v.claim_count.Add(row.verdict);
  }
  for (const scenario::ComparisonSpec& c : spec.comparisons) {
    v.comparisons.push_back(
        ensemble::JudgeComparison(spec.plan, c.quantity, c.design, c.against, c.at_least, members));
    for (const auto& row : v.comparisons.back()) v.comparison_count.Add(row.verdict);
  }
  return v;
}

// "## The chapter's claims": one table per claim (empty without claims).
std::string ClaimsMarkdown(const scenario::EnsembleSpec& spec, const Verdicts& r) {
  if (spec.claims.empty()) return "";
  std::string md = "## The chapter's claims\n\n";
  for (std::size_t i = 0; i < spec.claims.size(); ++i) {
    const scenario::ClaimSpec& claim = spec.claims[i];
    md += "> " + claim.text + "\n\nChecked as P(" + ToString(claim.quantity) + ") >= " +
          FormatNumber(claim.at_least, 2) + " in every case, for each design named.\n\n";
    report::Table t({"case", "design", "P(" + std::string(ToString(claim.quantity)) + ") [Wilson 95 %]", "verdict"});
    for (const ensemble::ClaimRow& row : r.claims[i])
      t.Row({row.case_label, row.design_label, ProbText(row.probability),
             ClaimWords(row.verdict, row.probability, claim.at_least, spec.plan.members)});
    md += t.Markdown() + "\n";
  }
  return md;
}

json ClaimsJson(const scenario::EnsembleSpec& spec, const Verdicts& r) {
  json out = json::array();
  for (std::size_t i = 0; i < spec.claims.size(); ++i) {
    const scenario::ClaimSpec& claim = spec.claims[i];
    json rows = json::array();
    for (const ensemble::ClaimRow& row : r.claims[i])
      rows.push_back({{"case", row.case_label}, {"design", row.design_label},
                      {"probability", ProbJson(row.probability)}, {"verdict", ToString(row.verdict)}});
    out.push_back({{"text", claim.text}, {"quantity", ToString(claim.quantity)},
                   {"at_least", claim.at_least}, {"rows", rows}});
  }
  return out;
}

// "## The chapter's comparisons": one table per comparison (empty without comparisons).
std::string ComparisonsMarkdown(const scenario::EnsembleSpec& spec,
                                const Verdicts& r) {
  if (spec.comparisons.empty()) return "";
  std::string md = "## The chapter's comparisons (paired: the same plant and sea for both designs)\n\n";
  for (std::size_t i = 0; i < spec.comparisons.size(); ++i) {
    const scenario::ComparisonSpec& cmp = spec.comparisons[i];
    md += "> " + cmp.text + "\n\nChecked as P(" + cmp.design + " has the lower " + ToString(cmp.quantity) +
          " on the same member) > " + FormatNumber(cmp.at_least, 2) +
          " in every case (a diverged run loses).\n\n";
    report::Table t({"case", "against", "P(lower) [Wilson 95 %]", "members compared", "verdict"});
    for (const ensemble::ComparisonRow& row : r.comparisons[i])
      t.Row({row.case_label, row.against, ProbText(row.probability), std::to_string(row.probability.n),
             ComparisonWords(row.verdict, row.probability, cmp.at_least, spec.plan.members)});
    md += t.Markdown() + "\n";
  }
  return md;
}

json ComparisonsJson(const scenario::EnsembleSpec& spec, const Verdicts& r) {
  json out = json::array();
  for (std::size_t i = 0; i < spec.comparisons.size(); ++i) {
    const scenario::ComparisonSpec& cmp = spec.comparisons[i];
    json rows = json::array();
    for (const ensemble::ComparisonRow& row : r.comparisons[i])
      rows.push_back({{"case", row.case_label}, {"against", row.against},
                      {"probability", ProbJson(row.probability)}, {"verdict", ToString(row.verdict)}});
    out.push_back({{"text", cmp.text}, {"quantity", ToString(cmp.quantity)}, {"design", cmp.design},
                   {"at_least", cmp.at_least}, {"rows", rows}});
  }
  return out;
}

json EtaJson(const ControlLaw& law) {
  json a = json::array();
  for (int i = 0; i < law.eta.size(); ++i) a.push_back(law.eta(i));
  return a;
}

// diagram_<label>.svg (and .dot) of each design's loop on the nominal plant of the case
// labelled `case_label` (the scenario's diagram_case), drawn from the same sim::Problem the
// members run (ensemble::MemberProblem; pipeline/diagram/).
void AddDesignDiagrams(JobOutput& out, const ensemble::PreparedEnsemble& e, const std::string& case_label,
                       const std::string& report_name) {
  const std::size_t c = ensemble::CaseIndex(e.plan, case_label);
  const ensemble::MemberPlant nominal = ensemble::NominalPlant(e.plan, e.plan.cases[c]);
  for (std::size_t d = 0; d < e.plan.designs.size(); ++d) {
    if (!e.designs[c][d].ok) continue;
    const std::string stem = scenario::DesignFileStem(e.plan.designs[d].label);
    AddLoopDiagram(out, ensemble::MemberProblem(e.plan, e.designs[c][d], nominal), report_name, stem);
  }
}

// The report's opening paragraph: size, seed, windows, intervals, how to run the full size.
std::string IntroMarkdown(const scenario::Scenario& s, const scenario::EnsembleSpec& spec) {
  const ensemble::EnsemblePlan& plan = spec.plan;
  const std::string size =
      plan.members < spec.full_size_members
          ? std::to_string(plan.members) +
                " members, a count reduced to keep `make reproduce` within its 60-s budget (the "
                "study's full size: " + std::to_string(spec.full_size_members) + ")"
          : std::to_string(plan.members) + " members (the study's full size: " +
                std::to_string(spec.full_size_members) + ")";
  return size + ", seed " + std::to_string(plan.seed) +
         ". Member i's plant depends only on (seed, i) (pipeline/ensemble/member_stream.h); every "
         "design is designed on the nominal model and runs on the same member plants. Runs of " +
         FormatNumber(plan.integrator.t_end_s, 0) + " s, numbers over t >= " +
         FormatNumber(plan.metrics.window_from_s, 0) + " s; settled: |z - z_end| <= " +
         FormatNumber(plan.metrics.settle_band_ft, 2) + " ft over the last " +
         FormatNumber(plan.metrics.settle_window_s, 0) + " s. Intervals: the mean's normal 95 %, "
         "exact order-statistic 95 % for the median, Poisson bootstrap 95 % (1000 resamples, member i's "
         "weights keyed on (seed, i); pipeline/ensemble/bootstrap.h) for the mean and the sd, Wilson "
         "95 % for probabilities. Every member's "
         "draws and numbers are in members.jsonl. The full size runs with `scripts/mpi_ensemble.sh " +
         s.file + " " + std::to_string(spec.full_size_members) + " RANKS` (or `smc_repro ensemble --scenario " +
         s.file + " --members " + std::to_string(spec.full_size_members) +
         "`, or a Slurm array of shards, scenarios/README_ensemble.md).\n\n";
}

// The four probabilities of a design, by name, in table.csv's order.
std::vector<std::pair<const char*, Proportion>> Probabilities(const DesignAggregate& x) {
  return {{"diverged", x.diverged}, {"settled", x.settled}, {"within", x.within}, {"broached", x.broached}};
}

// table.csv rows of one design in one case: every metric, then the probabilities.
void AddCsvRows(report::Table& csv, const std::string& kase, const std::string& design,
                const DesignAggregate& x) {
  for (const MetricAggregate& m : x.metrics) {
    const ensemble::QuantileEstimate &q05 = QuantileAt(m, 0.05), &q50 = QuantileAt(m, 0.5),
                                     &q95 = QuantileAt(m, 0.95);
    csv.Row({kase, design, m.name, std::to_string(m.summary.n), StatText(m.summary.mean, 6),
             StatText(m.summary.sd, 6), StatText(m.summary.mean_ci.low, 6),
             StatText(m.summary.mean_ci.high, 6), StatText(q05.value, 6), StatText(q50.value, 6),
             StatText(q50.ci.low, 6), StatText(q50.ci.high, 6), StatText(q95.value, 6), "", "", "", "",
             StatText(m.bootstrap.mean.low, 6), StatText(m.bootstrap.mean.high, 6),
             StatText(m.bootstrap.sd.low, 6), StatText(m.bootstrap.sd.high, 6)});
  }
  for (const auto& [name, p] : Probabilities(x))
    csv.Row({kase, design, std::string("P(") + name + ")", "", "", "", "", "", "", "", "", "", "",
             std::to_string(p.k), StatText(p.estimate, 6), StatText(p.ci.low, 6),
             StatText(p.ci.high, 6), "", "", "", ""});
}

// result.json's entry of design d in case c.
json DesignJson(const ensemble::PreparedEnsemble& e, std::size_t c, std::size_t d,
                const DesignAggregate& x) {
  const ensemble::DesignSpec& spec = e.plan.designs[d];
  json metrics = json::object(), probs = json::object(), running = json::array();
  for (const MetricAggregate& m : x.metrics) metrics[m.name] = MetricJson(m);
  for (const auto& [name, p] : Probabilities(x)) probs[name] = ProbJson(p);
  for (const auto& r : x.running_rms)
    running.push_back({{"members", r.members}, {"mean", JsonNumber(r.mean)},
                       {"mean95", {JsonNumber(r.ci.low), JsonNumber(r.ci.high)}}});
  json j = {{"label", spec.label}, {"variant", ToString(spec.variant)},
            {"nominal_eta_crit", JsonNumber(e.designs[c][d].nominal_eta_crit)},
            {"eta", EtaJson(e.designs[c][d].law)}, {"probabilities", probs}, {"metrics", metrics},
            {"running_rms_about_command_ft", running}};
  if (e.plan.periscope)
    j.update({{"scheme", periscope::ToString(spec.mimo.scheme)}, {"source", spec.source},
              {"design_variables", periscope::ToVector(spec.mimo)}});
  return j;
}

// result.json's entry of case c (and its table.csv rows).
json CaseJson(const ensemble::PreparedEnsemble& e, std::size_t c, const CaseAggregate& a,
              report::Table& csv) {
  const ensemble::EnsemblePlan& plan = e.plan;
  json designs = json::array(), pairs = json::array();
  for (std::size_t d = 0; d < plan.designs.size(); ++d) {
    AddCsvRows(csv, plan.cases[c].label, plan.designs[d].label, a.designs[d]);
    designs.push_back(DesignJson(e, c, d, a.designs[d]));
  }
  for (const auto& pc : a.pairs)
    pairs.push_back({{"a", plan.designs[pc.design_a].label}, {"b", plan.designs[pc.design_b].label},
                     {"a_lower_rms", ProbJson(pc.a_beats_b)}});
  return {{"label", plan.cases[c].label}, {"F_d_ft_s2", plan.cases[c].F_d_ft_s2},
          {"M_d_rad_s2", plan.cases[c].M_d_rad_s2}, {"spread", SpreadJson(plan.cases[c].spread)},
          {"designs", designs}, {"pairs", pairs}};
}

// The ensemble figures (ensemble_figures.h) as files, and their markdown.
std::string AddFigures(JobOutput& out, const scenario::Scenario& s, const ensemble::EnsemblePlan& plan,
                       const std::vector<CaseAggregate>& agg) {
  std::string md;
  for (const EnsembleFigure& f : EnsembleFigures(s.name, plan, agg)) {
    out.files.Add(f.stem + ".png", render::EncodePng(render::RenderFigure(f.spec)));
    out.files.Add(f.stem + ".csv", f.csv);
    out.figures.push_back(f.stem + ".png");
    md += "![" + f.stem + "](" + f.stem + ".png)\n\n";
  }
  return md;
}

// The declared speed choices (also in the resolved scenario), as phrases that table.md never
// contains: smc_repro diff masks provenance strings where they occur in table.md.
void AddSpeedChoices(JobOutput& out, const ensemble::EnsemblePlan& plan) {
  if (!plan.periscope) return;
  out.provenance["wave_loads"] = plan.periscope->vectorised_loads
                                     ? "members' wave loads by the vectorised kernels"
                                     : "members' wave loads by libm";
  out.provenance["sea_redraw"] = plan.periscope->sea_per_member && plan.periscope->phases_only
                                     ? "members' seas: phases redrawn, the case's frequencies"
                                     : "members' seas: every draw of the realisation";
}

long RhsEvaluations(const std::vector<ensemble::MemberResult>& members) {
  long rhs = 0;
  for (const auto& m : members)
    for (const auto& row : m.records)
      for (const auto& r : row) rhs += r.rhs_evaluations;
  return rhs;
}

std::string MembersJsonl(const std::vector<ensemble::MemberResult>& members) {
  std::string lines;
  for (const auto& m : members) lines += ensemble::ToJson(m).dump() + "\n";
  return lines;
}

std::string CountText(const char* what, const ensemble::VerdictCount& n) {
  return std::string("; ") + what + ": " + std::to_string(n.holds) + " hold, " +
         std::to_string(n.fails) + " fail, " + std::to_string(n.undecided) + " undecided";
}

}  // namespace

int DefaultEnsembleThreads() {
  const unsigned hw = std::thread::hardware_concurrency();
  return static_cast<int>(std::clamp(hw, 1u, 2u));
}

JobOutput AssembleEnsembleReport(const scenario::Scenario& s, const scenario::EnsembleSpec& spec,
                                 const ensemble::PreparedEnsemble& e,
                                 const std::vector<ensemble::MemberResult>& members) {
  const auto& plan = e.plan;
  CheckMembers(members, plan.members, s.file);
  JobOutput out;
  out.title = s.name + ": ensemble of " + std::to_string(plan.members) + " members";
  const std::vector<CaseAggregate> agg = ensemble::Aggregate(e, members, spec.within_required_fraction);
  const Verdicts verdicts = JudgeAll(spec, agg, members);
  std::string md = IntroMarkdown(s, spec);
  if (plan.periscope) md += PeriscopeDesignsMarkdown(plan);
  md += ClaimsMarkdown(spec, verdicts) + ComparisonsMarkdown(spec, verdicts);
  report::Table csv({"case", "design", "quantity", "n", "mean", "sd", "mean_low95", "mean_high95",
                     "q05", "q50", "q50_low95", "q50_high95", "q95", "k", "p", "p_low95", "p_high95",
                     "mean_boot_low95", "mean_boot_high95", "sd_boot_low95", "sd_boot_high95"});
  json cases = json::array();
  for (std::size_t c = 0; c < plan.cases.size(); ++c) {
    md += plan.periscope
              ? PeriscopeCaseMarkdown(e, c, agg[c], spec.within_required_fraction, plan.metrics.within_band_ft)
              : CaseMarkdown(e, c, agg[c], spec.within_required_fraction, plan.metrics.within_band_ft);
    cases.push_back(CaseJson(e, c, agg[c], csv));
  }
  md += AddFigures(out, s, plan, agg);
  out.result["ensemble"] = {{"members", plan.members}, {"seed", plan.seed},
                            {"full_size_members", spec.full_size_members},
                            {"rhs_evaluations", RhsEvaluations(members)}, {"cases", cases},
                            {"claims", ClaimsJson(spec, verdicts)}};
  if (!spec.comparisons.empty()) out.result["ensemble"]["comparisons"] = ComparisonsJson(spec, verdicts);
  out.markdown = md;
  AddSpeedChoices(out, plan);
  AddDesignDiagrams(out, e, spec.diagram_case, s.name);
  out.files.Add("table.csv", csv.Csv());
  out.files.Add("members.jsonl", MembersJsonl(members));
  out.summary = std::to_string(plan.members) + " members x " + std::to_string(plan.cases.size()) +
                " cases x " + std::to_string(plan.designs.size()) + " designs";
  if (!spec.claims.empty()) out.summary += CountText("claims", verdicts.claim_count);
  if (!spec.comparisons.empty()) out.summary += CountText("comparisons", verdicts.comparison_count);
  return out;
}

std::uint64_t RunsPerMember(const ensemble::PreparedEnsemble& e) {
  return static_cast<std::uint64_t>(e.plan.cases.size() * e.plan.designs.size());
}

void AddEnsembleSpeed(JobOutput& out, std::uint64_t members_run, std::uint64_t runs_per_member,
                      double cpu_s, int threads, const std::string& none_computed_because) {
  if (members_run == 0 || !(cpu_s > 0.0)) {
    out.provenance["members_per_second_per_core"] = nullptr;
    out.provenance["member_runs_per_second_per_core"] = nullptr;
    // The same line as a measured speed (a timing: the diff masks it), so that a report merged
    // from shards reads like one computed here.
    const std::string sentence =
        "Speed (a timing, not a result): not measured in this process (" +
        (members_run == 0 ? "no member was computed here: " + none_computed_because
                          : std::string("no CPU time was measured")) + ").";
    out.provenance["ensemble_speed"] = sentence;
    out.markdown += "\n" + sentence + "\n";
    return;
  }
  const double rate = static_cast<double>(members_run) / cpu_s;
  const double runs = rate * static_cast<double>(runs_per_member);
  out.provenance["members_per_second_per_core"] = rate;
  out.provenance["member_runs_per_second_per_core"] = runs;
  const std::string sentence =
      "Speed (a timing, not a result): " + FormatNumber(rate, 1) + " members per second per core, " +
      FormatNumber(runs, 1) + " simulations per second per core (" + std::to_string(members_run) +
      " members x " + std::to_string(runs_per_member) + " runs in " + FormatNumber(cpu_s, 3) +
      " s of CPU time on " + std::to_string(threads) + " threads).";
  out.provenance["ensemble_speed"] = sentence;
  out.markdown += "\n" + sentence + "\n";
}

JobOutput RunEnsemble(const scenario::Scenario& s, const scenario::EnsembleSpec& parsed,
                      periscope::Session& session) {
  scenario::EnsembleSpec spec = parsed;
  ResolvePeriscopeEnsemble(s, spec, session);
  const ensemble::PreparedEnsemble e = ensemble::PrepareEnsemble(spec.plan);
  if (!e.ok()) {
    JobOutput out;
    out.title = s.name + ": ensemble not run";
    out.markdown = "A design could not be prepared on the nominal model: " + e.Failures() + "\n";
    out.summary = "not run: " + e.Failures();
    out.solver_failures = true;
    return out;
  }
  ensemble::WorkerCpu cpu;  // the members' own CPU time (reproduce runs two reports at once)
  // Members done and the time left on stderr (a live line on a terminal, else the quarters).
  TaskProgress progress(ProgressBoard::For(stderr), s.name, spec.plan.members, "members", 1.0, true);
  std::size_t done = 0;
  const auto members = ensemble::RunMembers(e, 0, spec.plan.members, DefaultEnsembleThreads(),
                                            [&](const ensemble::MemberResult&) {
                                              cpu.Mark();
                                              progress.Step(++done);
                                            });
  progress.Finish(std::to_string(done) + " members run");
  JobOutput out = AssembleEnsembleReport(s, spec, e, members);
  AddEnsembleSpeed(out, spec.plan.members, RunsPerMember(e), cpu.TotalSeconds(), cpu.Threads());
  return out;
}

}  // namespace smc::runner
