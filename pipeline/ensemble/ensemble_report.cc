// The forms of an ensemble report (ensemble_report.h): the case tables, table.csv and
// result.json's cases.
#include "pipeline/ensemble/ensemble_report.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "pipeline/common/units.h"
#include "pipeline/compare/cells.h"
#include "pipeline/ensemble/member_json.h"
#include "pipeline/report/json_number.h"
#include "pipeline/report/markdown.h"

namespace smc::ensemble {

using compare::FormatNumber;
using nlohmann::json;
using report::JsonNumber;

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

namespace {
namespace case_forms {  // (a unity batch shares one anonymous namespace)

// The aggregate of one metric of a design.
const MetricAggregate& MetricOf(const DesignAggregate& d, Metric metric) {
  return AggregateOf(d, metric);
}

// The quantile estimate at probability p (aggregate.h: p = 0.05, 0.5, 0.95).
const QuantileEstimate& QuantileAt(const MetricAggregate& m, double p) {
  for (const QuantileEstimate& q : m.quantiles)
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
  const QuantileEstimate& q = QuantileAt(m, 0.5);
  if (m.summary.n == 0) return "n/a";
  std::string t = StatText(q.value, decimals);
  if (std::isfinite(q.ci.low)) t += " [" + StatText(q.ci.low, decimals) + ", " + StatText(q.ci.high, decimals) + "]";
  return t;
}

// "value [low, high]": a statistic and its bootstrap 95 % interval (n/a without one).
std::string BootstrapText(double value, const Interval& ci, std::size_t resamples,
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

std::string SpreadText(const SpreadSpec& s) {
  if (s.IsZero()) return "none (nominal plant)";
  const bool blanket = s.A.minCoeff() == s.A.maxCoeff() && s.B.minCoeff() == s.B.maxCoeff() &&
                       s.A(0, 0) == s.B(0, 0);
  std::string t = std::string(ToString(s.distribution)) + ", ";
  t += blanket ? FormatNumber(100 * s.A(0, 0), 1) + " % on every hydrodynamic entry of A and B"
               : "per entry, widest " + FormatNumber(100 * std::max(s.A.maxCoeff(), s.B.maxCoeff()), 1) + " %";
  t += ", trim " + FormatNumber(100 * s.trim, 1) + " %";
  return t;
}

json SpreadJson(const SpreadSpec& s) {
  json a = json::array(), b = json::array();
  for (int r = 0; r < 2; ++r) {
    a.push_back({s.A(r, 0), s.A(r, 1), s.A(r, 2), s.A(r, 3)});
    b.push_back({s.B(r, 0), s.B(r, 1)});
  }
  return {{"distribution", ToString(s.distribution)}, {"A_rows_w_q", a}, {"B_rows_w_q", b},
          {"trim", s.trim}};
}

// The members a report is assembled from (run here, merged from shards, read from a

// The mean of a metric (and its interval) times k, e.g. radians to degrees.
MetricAggregate Scaled(MetricAggregate m, double k) {
  m.summary.mean *= k, m.summary.mean_ci.low *= k, m.summary.mean_ci.high *= k;
  return m;
}

// One design's row of a (non-periscope) case table; `broach` and `step` add their columns.
std::vector<std::string> CaseRow(const PreparedEnsemble& e, std::size_t c, std::size_t d,
                                 const DesignAggregate& x, bool broach, bool step) {
  using M = Metric;
  const MetricAggregate& rms = MetricOf(x, M::kRmsAboutCommandFt);
  std::vector<std::string> row = {
      e.plan.designs[d].label, StatText(e.designs[c][d].nominal_eta_crit, 5), ProbText(x.diverged),
      ProbText(x.settled), ProbText(x.within), MeanText(rms, 3), MedianText(rms, 3),
      BootstrapText(rms.summary.mean, rms.bootstrap.mean, rms.bootstrap.resamples, 3),
      BootstrapText(rms.summary.sd, rms.bootstrap.sd, rms.bootstrap.resamples, 3),
      StatText(QuantileAt(rms, 0.95).value, 3), MeanText(MetricOf(x, M::kSteadyErrorFt), 3),
      MeanText(MetricOf(x, M::kSaturationFraction), 3), MeanText(MetricOf(x, M::kRmsPlaneRateRadS), 4),
      MeanText(MetricOf(x, M::kEtaCrit), 5)};
  if (broach) row.push_back(ProbText(x.broached));
  if (step) {
    row.push_back(MeanText(MetricOf(x, M::kOvershootFt), 2));
    row.push_back(MeanText(MetricOf(x, M::kTimeToReachS), 1));
    row.push_back(MeanText(Scaled(MetricOf(x, M::kMaxAbsPitchRad), units::kRadToDeg), 2));
  }
  return row;
}

// The paired comparisons of a case's designs (empty without pairs).
std::string PairsMarkdown(const EnsemblePlan& plan, const CaseAggregate& a) {
  if (a.pairs.empty()) return "";
  report::Table p({"A", "B", "P(A has the lower RMS on the same plant) [Wilson 95 %]", "members compared"});
  for (const auto& pc : a.pairs)
    p.Row({plan.designs[pc.design_a].label, plan.designs[pc.design_b].label, ProbText(pc.a_beats_b),
           std::to_string(pc.a_beats_b.n)});
  return "Paired comparison (the same member plants for both designs; a diverged run loses):\n\n" +
         p.Markdown() + "\n";
}

std::string CaseMarkdown(const PreparedEnsemble& e, std::size_t c, const CaseAggregate& a,
                         double required, double band_ft) {
  const auto& plan = e.plan;
  std::string md = "## " + plan.cases[c].label + "\n\nSteady load F_d = " +
                   FormatNumber(plan.cases[c].F_d_ft_s2, 4) + " ft/s^2, M_d = " +
                   FormatNumber(plan.cases[c].M_d_rad_s2, 5) + " rad/s^2; spread: " +
                   SpreadText(plan.cases[c].spread) + ".\n\n";
  // A depth step: some design has overshoot numbers (member_metrics.h: NaN without a step).
  const bool step = std::any_of(a.designs.begin(), a.designs.end(), [](const DesignAggregate& x) {
    return MetricOf(x, Metric::kOvershootFt).summary.n > 0;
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
  using M = Metric;
  constexpr double kDeg = units::kRadToDeg;
  std::vector<std::string> row = {label, ProbText(x.diverged)};
  if (approach) {
    row.insert(row.end(), {ProbText(x.settled), MeanText(MetricOf(x, M::kOvershootFt), 2),
                           QuantileText(MetricOf(x, M::kOvershootFt), 2),
                           MeanText(Scaled(MetricOf(x, M::kMaxAbsPitchRad), kDeg), 2),
                           QuantileText(MetricOf(x, M::kMaxAbsPitchRad), 2, kDeg),
                           MeanText(MetricOf(x, M::kTimeToReachS), 1), MeanText(MetricOf(x, M::kSteadyErrorFt), 2),
                           MeanText(MetricOf(x, M::kRmsAboutMeanFt), 3)});
  } else {
    row.insert(row.end(), {ProbText(x.within), MeanText(MetricOf(x, M::kWithinFraction), 3),
                           MeanText(MetricOf(x, M::kRmsAboutCommandFt), 3),
                           MedianText(MetricOf(x, M::kRmsAboutCommandFt), 3),
                           MeanText(MetricOf(x, M::kRmsAboutMeanFt), 3),
                           MeanText(MetricOf(x, M::kMaxAbsErrorFt), 2)});
  }
  row.insert(row.end(), {ProbText(x.broached), MeanText(MetricOf(x, M::kSaturationFraction), 3),
                         MeanText(MetricOf(x, M::kRmsPlaneRateRadS), 4)});
  return row;
}

// The case table of a periscope ensemble (periscope_members.h).
std::string PeriscopeCaseMarkdown(const PreparedEnsemble& e, std::size_t c,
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
std::string PeriscopeSeaSentences(const PeriscopeSetup& p) {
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
std::string PeriscopeProtocolSentences(const PeriscopeSetup& p) {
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
std::string PeriscopeDesignsMarkdown(const EnsemblePlan& plan) {
  const PeriscopeSetup& p = *plan.periscope;
  std::string md = PeriscopeSeaSentences(p) + PeriscopeProtocolSentences(p);
  md += "Each design is designed on the nominal model and integrated on the member's plant; "
        "a run whose pitch reaches " + FormatNumber(p.protocol.envelope_pitch_deg, 0) +
        " deg left the model's range and counts as diverged.\n\n";
  report::Table t({"design", "scheme", "source"});
  for (const auto& d : plan.designs) t.Row({d.label, periscope::ToString(d.mimo.scheme), d.source});
  return md + t.Markdown() + "\n";
}


json EtaJson(const ControlLaw& law) {
  json a = json::array();
  for (int i = 0; i < law.eta.size(); ++i) a.push_back(law.eta(i));
  return a;
}

// diagram_<label>.svg (and .dot) of each design's loop on the nominal plant of the case

// The report's opening paragraph: size, seed, windows, intervals, how to run the full size.
std::string IntroMarkdown(const EnsemblePlan& plan, const ReportContext& spec) {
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
         spec.scenario_file + " " + std::to_string(spec.full_size_members) + " RANKS` (or `smc_repro ensemble --scenario " +
         spec.scenario_file + " --members " + std::to_string(spec.full_size_members) +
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
    const QuantileEstimate &q05 = QuantileAt(m, 0.05), &q50 = QuantileAt(m, 0.5),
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
json DesignJson(const PreparedEnsemble& e, std::size_t c, std::size_t d,
                const DesignAggregate& x) {
  const DesignSpec& spec = e.plan.designs[d];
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
json CaseJson(const PreparedEnsemble& e, std::size_t c, const CaseAggregate& a,
              report::Table& csv) {
  const EnsemblePlan& plan = e.plan;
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



long RhsEvaluations(const std::vector<MemberResult>& members) {
  long rhs = 0;
  for (const auto& m : members)
    for (const auto& row : m.records)
      for (const auto& r : row) rhs += r.rhs_evaluations;
  return rhs;
}

std::string MembersJsonl(const std::vector<MemberResult>& members) {
  std::string lines;
  for (const auto& m : members) lines += ToJson(m).dump() + "\n";
  return lines;
}

std::string CountText(const char* what, const VerdictCount& n) {
  return std::string("; ") + what + ": " + std::to_string(n.holds) + " hold, " +
         std::to_string(n.fails) + " fail, " + std::to_string(n.undecided) + " undecided";
}

// The summary line: the ensemble's size and the counts of the verdicts.
std::string SummaryLine(const EnsemblePlan& plan, const EnsembleVerdicts& v) {
  std::string t = std::to_string(plan.members) + " members x " + std::to_string(plan.cases.size()) +
                  " cases x " + std::to_string(plan.designs.size()) + " designs";
  if (!v.claims.empty()) t += CountText("claims", v.claim_count);
  if (!v.comparisons.empty()) t += CountText("comparisons", v.comparison_count);
  return t;
}

const char* const kCsvHead[] = {"case", "design", "quantity", "n", "mean", "sd", "mean_low95",
                                "mean_high95", "q05", "q50", "q50_low95", "q50_high95", "q95", "k",
                                "p", "p_low95", "p_high95", "mean_boot_low95", "mean_boot_high95",
                                "sd_boot_low95", "sd_boot_high95"};

}  // namespace case_forms
}  // namespace

EnsembleReportForms FormEnsembleReport(const PreparedEnsemble& e, const ReportContext& context,
                                       const std::vector<CaseAggregate>& agg,
                                       const EnsembleVerdicts& verdicts,
                                       const std::vector<MemberResult>& members) {
  using namespace case_forms;
  const EnsemblePlan& plan = e.plan;
  const double required = context.within_required_fraction, band = plan.metrics.within_band_ft;
  std::string md = IntroMarkdown(plan, context);
  if (plan.periscope) md += PeriscopeDesignsMarkdown(plan);
  md += ClaimsMarkdown(verdicts, plan.members) + ComparisonsMarkdown(verdicts, plan.members);
  report::Table csv(std::vector<std::string>(std::begin(kCsvHead), std::end(kCsvHead)));
  json cases = json::array();
  for (std::size_t c = 0; c < plan.cases.size(); ++c) {
    md += plan.periscope ? PeriscopeCaseMarkdown(e, c, agg[c], required, band)
                         : CaseMarkdown(e, c, agg[c], required, band);
    cases.push_back(CaseJson(e, c, agg[c], csv));
  }
  EnsembleReportForms f;
  f.markdown = md;
  f.csv = csv.Csv();
  f.ensemble = {{"members", plan.members}, {"seed", plan.seed},
                {"full_size_members", context.full_size_members},
                {"rhs_evaluations", RhsEvaluations(members)}, {"cases", cases},
                {"claims", ClaimsJson(verdicts)}};
  if (!verdicts.comparisons.empty()) f.ensemble["comparisons"] = ComparisonsJson(verdicts);
  f.members_jsonl = MembersJsonl(members);
  f.summary = SummaryLine(plan, verdicts);
  return f;
}

}  // namespace smc::ensemble
