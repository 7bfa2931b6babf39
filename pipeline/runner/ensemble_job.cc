// kind: ensemble: runs every member on local threads and reports (ensemble_job.h).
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

const MetricAggregate& Metric(const DesignAggregate& d, const std::string& name) {
  for (const MetricAggregate& m : d.metrics)
    if (m.name == name) return m;
  throw std::logic_error("no metric " + name);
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
  const ensemble::QuantileEstimate& q = m.quantiles[1];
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

void CheckMembers(const std::vector<ensemble::MemberResult>& members, std::uint64_t n) {
  if (members.size() != n)
    throw std::invalid_argument("ensemble: " + std::to_string(members.size()) + " members given, " +
                                std::to_string(n) + " expected");
  for (std::uint64_t i = 0; i < n; ++i)
    if (members[i].member != i)
      throw std::invalid_argument("ensemble: member " + std::to_string(i) + " missing (found " +
                                  std::to_string(members[i].member) + " in its place)");
}

std::string CaseMarkdown(const ensemble::PreparedEnsemble& e, std::size_t c, const CaseAggregate& a,
                         double required, double band_ft) {
  const auto& plan = e.plan;
  std::string md = "## " + plan.cases[c].label + "\n\nSteady load F_d = " +
                   FormatNumber(plan.cases[c].F_d_ft_s2, 4) + " ft/s^2, M_d = " +
                   FormatNumber(plan.cases[c].M_d_rad_s2, 5) + " rad/s^2; spread: " +
                   SpreadText(plan.cases[c].spread) + ".\n\n";
  const bool step = Metric(a.designs[0], "overshoot_ft").summary.n > 0;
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
  for (std::size_t d = 0; d < plan.designs.size(); ++d) {
    const DesignAggregate& x = a.designs[d];
    std::vector<std::string> row = {
        plan.designs[d].label, StatText(e.designs[c][d].nominal_eta_crit, 5), ProbText(x.diverged),
        ProbText(x.settled), ProbText(x.within), MeanText(Metric(x, "rms_about_command_ft"), 3),
        MedianText(Metric(x, "rms_about_command_ft"), 3),
        BootstrapText(Metric(x, "rms_about_command_ft").summary.mean,
                      Metric(x, "rms_about_command_ft").bootstrap.mean,
                      Metric(x, "rms_about_command_ft").bootstrap.resamples, 3),
        BootstrapText(Metric(x, "rms_about_command_ft").summary.sd,
                      Metric(x, "rms_about_command_ft").bootstrap.sd,
                      Metric(x, "rms_about_command_ft").bootstrap.resamples, 3),
        StatText(Metric(x, "rms_about_command_ft").quantiles[2].value, 3),
        MeanText(Metric(x, "steady_error_ft"), 3), MeanText(Metric(x, "saturation_fraction"), 3),
        MeanText(Metric(x, "rms_plane_rate_rad_s"), 4), MeanText(Metric(x, "eta_crit"), 5)};
    if (broach) row.push_back(ProbText(x.broached));
    if (step) {
      row.push_back(MeanText(Metric(x, "overshoot_ft"), 2));
      row.push_back(MeanText(Metric(x, "time_to_reach_s"), 1));
      MetricAggregate pitch = Metric(x, "max_abs_pitch_rad");
      const double k = units::kRadToDeg;
      pitch.summary.mean *= k, pitch.summary.mean_ci.low *= k, pitch.summary.mean_ci.high *= k;
      row.push_back(MeanText(pitch, 2));
    }
    t.Row(row);
  }
  md += t.Markdown() + "\n";
  if (!a.pairs.empty()) {
    report::Table p({"A", "B", "P(A has the lower RMS on the same plant) [Wilson 95 %]", "members compared"});
    for (const auto& pc : a.pairs)
      p.Row({plan.designs[pc.design_a].label, plan.designs[pc.design_b].label,
             ProbText(pc.a_beats_b), std::to_string(pc.a_beats_b.n)});
    md += "Paired comparison (the same member plants for both designs; a diverged run loses):\n\n" +
          p.Markdown() + "\n";
  }
  return md;
}

// "q05 / q50 / q95" of a metric (times `scale`).
std::string QuantileText(const MetricAggregate& m, int decimals, double scale = 1.0) {
  if (m.summary.n == 0) return "n/a";
  return StatText(scale * m.quantiles[0].value, decimals) + " / " + StatText(scale * m.quantiles[1].value, decimals) +
         " / " + StatText(scale * m.quantiles[2].value, decimals);
}

MetricAggregate Scaled(MetricAggregate m, double k) {
  m.summary.mean *= k, m.summary.mean_ci.low *= k, m.summary.mean_ci.high *= k;
  return m;
}

// The case table of a periscope ensemble (periscope_members.h): depth keeping in waves, or the
// approach with the chapter's overshoot and trim.
std::string PeriscopeCaseMarkdown(const ensemble::PreparedEnsemble& e, std::size_t c,
                                  const CaseAggregate& a, double required, double band_ft) {
  const auto& plan = e.plan;
  const bool approach = plan.periscope->approach;
  std::string md = "## " + plan.cases[c].label + "\n\nSpread: " + SpreadText(plan.cases[c].spread) + ".\n\n";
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
  report::Table t(head);
  constexpr double kDeg = units::kRadToDeg;
  for (std::size_t d = 0; d < plan.designs.size(); ++d) {
    const DesignAggregate& x = a.designs[d];
    std::vector<std::string> row = {plan.designs[d].label, ProbText(x.diverged)};
    if (approach) {
      row.insert(row.end(), {ProbText(x.settled), MeanText(Metric(x, "overshoot_ft"), 2),
                             QuantileText(Metric(x, "overshoot_ft"), 2),
                             MeanText(Scaled(Metric(x, "max_abs_pitch_rad"), kDeg), 2),
                             QuantileText(Metric(x, "max_abs_pitch_rad"), 2, kDeg),
                             MeanText(Metric(x, "time_to_reach_s"), 1), MeanText(Metric(x, "steady_error_ft"), 2),
                             MeanText(Metric(x, "rms_about_mean_ft"), 3)});
    } else {
      row.insert(row.end(), {ProbText(x.within), MeanText(Metric(x, "within_fraction"), 3),
                             MeanText(Metric(x, "rms_about_command_ft"), 3),
                             MedianText(Metric(x, "rms_about_command_ft"), 3),
                             MeanText(Metric(x, "rms_about_mean_ft"), 3),
                             MeanText(Metric(x, "max_abs_error_ft"), 2)});
    }
    row.insert(row.end(), {ProbText(x.broached), MeanText(Metric(x, "saturation_fraction"), 3),
                           MeanText(Metric(x, "rms_plane_rate_rad_s"), 4)});
    t.Row(row);
  }
  md += t.Markdown() + "\n";
  return md;
}

// The designs of a periscope ensemble and where each comes from.
std::string PeriscopeDesignsMarkdown(const ensemble::EnsemblePlan& plan) {
  const ensemble::PeriscopeSetup& p = *plan.periscope;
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
  // The declared speed choices (periscope_members.h), stated only when taken.
  if (p.sea_per_member && p.phases_only)
    md += "Members redraw only the phases: every member keeps the frequencies of the case's "
          "realisation (seed " + std::to_string(sea.realisation.seed) + ") and takes the phases of "
          "its own (`sea_redraw: phases`; one table of station integrals for all). ";
  if (p.vectorised_loads)
    md += "Wave loads by the vectorised kernels (`wave_loads: vectorised`; within 1e-13 of each "
          "load's scale of the libm sum, a different sample of the same runs, docs/rebuilt.md). ";
  if (p.approach) {
    const periscope::ApproachSpec& a = p.approach_spec;
    md += "Approach (Figures 35-36): commanded depth " + FormatNumber(a.start_depth_ft, 0) + " ft to " +
          FormatNumber(a.target_depth_ft, 0) + " ft at t = " + FormatNumber(a.step_time_s, 0) +
          " s, trimmed " + FormatNumber(a.trim.heavy_klb, 0) + " klb heavy and " +
          FormatNumber(a.trim.shift_aft_klb, 0) + " klb aft at the start depth, runs of " +
          FormatNumber(a.t_end_s, 0) + " s; mean periscope depth and wave band over " +
          FormatNumber(a.mean_from_s, 0) + "-" + FormatNumber(a.t_end_s, 0) +
          " s. Overshoot: the rise above that mean before the window (no overshoot: within the "
          "wave band); max trim: the largest bow-up pitch from the step until the depth enters the "
          "band (periscope/approach.h).\n\n";
  } else {
    md += "Depth keeping at z_cmd = " + FormatNumber(p.protocol.z_cmd_ft, 0) + " ft from the trimmed start, " +
          "numbers over " + FormatNumber(p.protocol.settle_s, 0) + "-" + FormatNumber(p.protocol.t_end_s, 0) +
          " s.\n\n";
  }
  md += "Each design is designed on the nominal model and integrated on the member's plant; "
        "a run whose pitch reaches " + FormatNumber(p.protocol.envelope_pitch_deg, 0) +
        " deg left the model's range and counts as diverged.\n\n";
  report::Table t({"design", "scheme", "source"});
  for (const auto& d : plan.designs) t.Row({d.label, periscope::ToString(d.mimo.scheme), d.source});
  return md + t.Markdown() + "\n";
}

struct ComparisonsOut {
  std::string markdown;
  json result = json::array();
  int holds = 0, fails = 0, undecided = 0;
};

std::size_t DesignIndex(const ensemble::EnsemblePlan& plan, const std::string& label) {
  for (std::size_t d = 0; d < plan.designs.size(); ++d)
    if (plan.designs[d].label == label) return d;
  throw std::logic_error("no design " + label);
}

// P(A's quantity < B's on the same member) over the members, a diverged run losing.
Proportion PairedLower(const std::vector<ensemble::MemberResult>& members, std::size_t c,
                       std::size_t a, std::size_t b, const std::string& quantity) {
  std::size_t k = 0, n = 0;
  for (const auto& m : members) {
    const double va = ensemble::MetricValue(m.records[c][a], quantity);
    const double vb = ensemble::MetricValue(m.records[c][b], quantity);
    if (std::isnan(va) && std::isnan(vb)) continue;
    ++n;
    if (!std::isnan(va) && (std::isnan(vb) || va < vb)) ++k;
  }
  return ensemble::Wilson(k, n);
}

ComparisonsOut Comparisons(const scenario::EnsembleSpec& spec,
                           const std::vector<ensemble::MemberResult>& members) {
  ComparisonsOut out;
  const auto& plan = spec.plan;
  if (spec.comparisons.empty()) return out;
  out.markdown = "## The chapter's comparisons (paired: the same plant and sea for both designs)\n\n";
  for (const scenario::ComparisonSpec& cmp : spec.comparisons) {
    out.markdown += "> " + cmp.text + "\n\nChecked as P(" + cmp.design + " has the lower " + cmp.quantity +
                    " on the same member) > " + FormatNumber(cmp.at_least, 2) +
                    " in every case (a diverged run loses).\n\n";
    report::Table t({"case", "against", "P(lower) [Wilson 95 %]", "members compared", "verdict"});
    json rows = json::array();
    const std::size_t a = DesignIndex(plan, cmp.design);
    for (std::size_t c = 0; c < plan.cases.size(); ++c)
      for (const std::string& against : cmp.against) {
        const Proportion p = PairedLower(members, c, a, DesignIndex(plan, against), cmp.quantity);
        const std::string v = p.n == 0 ? "undecided" : p.ci.low > cmp.at_least ? "holds"
                              : p.ci.high < cmp.at_least ? "fails" : "undecided";
        (v == "holds" ? out.holds : v == "fails" ? out.fails : out.undecided) += 1;
        const std::string ci = "[" + FormatNumber(p.ci.low, 3) + ", " + FormatNumber(p.ci.high, 3) + "]";
        const std::string words =
            v == "holds" ? "holds: the 95 % interval " + ci + " lies above " + FormatNumber(cmp.at_least, 2)
            : v == "fails" ? "fails: the 95 % interval " + ci + " lies below " + FormatNumber(cmp.at_least, 2)
                           : "undecided at " + std::to_string(plan.members) + " members: the 95 % interval " +
                                 ci + " contains " + FormatNumber(cmp.at_least, 2) + " (run the full size)";
        t.Row({plan.cases[c].label, against, ProbText(p), std::to_string(p.n), words});
        rows.push_back({{"case", plan.cases[c].label}, {"against", against},
                        {"probability", ProbJson(p)}, {"verdict", v}});
      }
    out.markdown += t.Markdown() + "\n";
    out.result.push_back({{"text", cmp.text}, {"quantity", cmp.quantity}, {"design", cmp.design},
                          {"at_least", cmp.at_least}, {"rows", rows}});
  }
  return out;
}

// P(quantity) of a claim (claims are worded positively: not diverged, not broached).
Proportion ClaimProbability(const DesignAggregate& a, const std::string& quantity) {
  if (quantity == "settled" || quantity == "no_overshoot") return a.settled;
  if (quantity == "within") return a.within;
  const Proportion& bad = quantity == "not_diverged" ? a.diverged : a.broached;
  return {bad.n - bad.k, bad.n, 1.0 - bad.estimate, {1.0 - bad.ci.high, 1.0 - bad.ci.low}};
}

// holds | fails | undecided, from where the Wilson interval lies against the threshold.
std::string Verdict(const Proportion& p, double at_least) {
  if (p.n == 0) return "undecided";
  if (p.ci.low >= at_least) return "holds";
  if (p.ci.high < at_least) return "fails";
  return "undecided";
}

std::string VerdictWords(const std::string& verdict, const Proportion& p, double at_least,
                         std::uint64_t members) {
  const std::string ci = "[" + FormatNumber(p.ci.low, 3) + ", " + FormatNumber(p.ci.high, 3) + "]";
  if (verdict == "holds") return "holds: the 95 % interval " + ci + " lies at or above " + FormatNumber(at_least, 2);
  if (verdict == "fails") return "fails: the 95 % interval " + ci + " lies below " + FormatNumber(at_least, 2);
  return "undecided at " + std::to_string(members) + " members: the 95 % interval " + ci +
         " contains " + FormatNumber(at_least, 2) + " (run the full size)";
}

struct ClaimsOut {
  std::string markdown;
  json result = json::array();
  int holds = 0, fails = 0, undecided = 0;
};

ClaimsOut Claims(const scenario::EnsembleSpec& spec, const std::vector<CaseAggregate>& agg) {
  ClaimsOut out;
  const auto& plan = spec.plan;
  if (spec.claims.empty()) return out;
  out.markdown = "## The chapter's claims\n\n";
  for (const scenario::ClaimSpec& claim : spec.claims) {
    out.markdown += "> " + claim.text + "\n\nChecked as P(" + claim.quantity + ") >= " +
                    FormatNumber(claim.at_least, 2) + " in every case, for each design named.\n\n";
    report::Table t({"case", "design", "P(" + claim.quantity + ") [Wilson 95 %]", "verdict"});
    json rows = json::array();
    for (std::size_t c = 0; c < plan.cases.size(); ++c)
      for (std::size_t d = 0; d < plan.designs.size(); ++d) {
        if (std::find(claim.designs.begin(), claim.designs.end(), plan.designs[d].label) ==
            claim.designs.end())
          continue;
        const Proportion p = ClaimProbability(agg[c].designs[d], claim.quantity);
        const std::string v = Verdict(p, claim.at_least);
        (v == "holds" ? out.holds : v == "fails" ? out.fails : out.undecided) += 1;
        t.Row({plan.cases[c].label, plan.designs[d].label, ProbText(p),
               VerdictWords(v, p, claim.at_least, plan.members)});
        rows.push_back({{"case", plan.cases[c].label}, {"design", plan.designs[d].label},
                        {"probability", ProbJson(p)}, {"verdict", v}});
      }
    out.markdown += t.Markdown() + "\n";
    out.result.push_back({{"text", claim.text}, {"quantity", claim.quantity},
                          {"at_least", claim.at_least}, {"rows", rows}});
  }
  return out;
}

json EtaJson(const ControlLaw& law) {
  json a = json::array();
  for (int i = 0; i < law.eta.size(); ++i) a.push_back(law.eta(i));
  return a;
}

// diagram_<label>.svg (and .dot) of each design's loop on the first case's nominal plant, drawn
// from the same sim::Problem the members run (ensemble::MemberProblem; issue 13).
void AddDesignDiagrams(JobOutput& out, const ensemble::PreparedEnsemble& e,
                       const std::string& report_name) {
  if (e.plan.cases.empty()) return;
  const ensemble::MemberPlant nominal = ensemble::NominalPlant(e.plan, e.plan.cases[0]);
  for (std::size_t d = 0; d < e.plan.designs.size(); ++d) {
    if (!e.designs[0][d].ok) continue;
    std::string stem = "diagram_" + e.plan.designs[d].label;
    for (char& ch : stem)
      if (!std::isalnum(static_cast<unsigned char>(ch)) && ch != '_' && ch != '-') ch = '_';
    AddLoopDiagram(out, ensemble::MemberProblem(e.plan, e.designs[0][d], nominal), report_name, stem);
  }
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
  CheckMembers(members, plan.members);
  JobOutput out;
  out.title = s.name + ": ensemble of " + std::to_string(plan.members) + " members";
  const std::vector<CaseAggregate> agg =
      ensemble::Aggregate(e, members, spec.within_required_fraction);
  std::string md =
      std::to_string(plan.members) + " members (the study's full size: " +
      std::to_string(spec.full_size_members) + "), seed " + std::to_string(plan.seed) +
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
  if (plan.periscope) md += PeriscopeDesignsMarkdown(plan);
  const ClaimsOut claims = Claims(spec, agg);
  md += claims.markdown;
  const ComparisonsOut comparisons = Comparisons(spec, members);
  md += comparisons.markdown;
  report::Table csv({"case", "design", "quantity", "n", "mean", "sd", "mean_low95", "mean_high95",
                     "q05", "q50", "q50_low95", "q50_high95", "q95", "k", "p", "p_low95", "p_high95",
                     "mean_boot_low95", "mean_boot_high95", "sd_boot_low95", "sd_boot_high95"});
  json cases = json::array();
  for (std::size_t c = 0; c < plan.cases.size(); ++c) {
    md += plan.periscope
              ? PeriscopeCaseMarkdown(e, c, agg[c], spec.within_required_fraction, plan.metrics.within_band_ft)
              : CaseMarkdown(e, c, agg[c], spec.within_required_fraction, plan.metrics.within_band_ft);
    json designs = json::array();
    for (std::size_t d = 0; d < plan.designs.size(); ++d) {
      const DesignAggregate& x = agg[c].designs[d];
      json metrics = json::object();
      for (const MetricAggregate& m : x.metrics) {
        metrics[m.name] = MetricJson(m);
        csv.Row({plan.cases[c].label, plan.designs[d].label, m.name, std::to_string(m.summary.n),
                 StatText(m.summary.mean, 6), StatText(m.summary.sd, 6), StatText(m.summary.mean_ci.low, 6),
                 StatText(m.summary.mean_ci.high, 6), StatText(m.quantiles[0].value, 6),
                 StatText(m.quantiles[1].value, 6), StatText(m.quantiles[1].ci.low, 6),
                 StatText(m.quantiles[1].ci.high, 6), StatText(m.quantiles[2].value, 6), "", "", "", "",
                 StatText(m.bootstrap.mean.low, 6), StatText(m.bootstrap.mean.high, 6),
                 StatText(m.bootstrap.sd.low, 6), StatText(m.bootstrap.sd.high, 6)});
      }
      json probs = json::object();
      for (const auto& [name, p] : {std::pair{"diverged", x.diverged}, {"settled", x.settled},
                                    {"within", x.within}, {"broached", x.broached}}) {
        probs[name] = ProbJson(p);
        csv.Row({plan.cases[c].label, plan.designs[d].label, std::string("P(") + name + ")", "",
                 "", "", "", "", "", "", "", "", "", std::to_string(p.k), StatText(p.estimate, 6),
                 StatText(p.ci.low, 6), StatText(p.ci.high, 6), "", "", "", ""});
      }
      json running = json::array();
      for (const auto& r : x.running_rms)
        running.push_back({{"members", r.members}, {"mean", JsonNumber(r.mean)},
                           {"mean95", {JsonNumber(r.ci.low), JsonNumber(r.ci.high)}}});
      designs.push_back({{"label", plan.designs[d].label},
                         {"variant", ToString(plan.designs[d].variant)},
                         {"nominal_eta_crit", JsonNumber(e.designs[c][d].nominal_eta_crit)},
                         {"eta", EtaJson(e.designs[c][d].law)},
                         {"probabilities", probs}, {"metrics", metrics},
                         {"running_rms_about_command_ft", running}});
      if (plan.periscope)
        designs.back().update({{"scheme", periscope::ToString(plan.designs[d].mimo.scheme)},
                               {"source", plan.designs[d].source},
                               {"design_variables", periscope::ToVector(plan.designs[d].mimo)}});
    }
    json pairs = json::array();
    for (const auto& pc : agg[c].pairs)
      pairs.push_back({{"a", plan.designs[pc.design_a].label}, {"b", plan.designs[pc.design_b].label},
                       {"a_lower_rms", ProbJson(pc.a_beats_b)}});
    cases.push_back({{"label", plan.cases[c].label}, {"F_d_ft_s2", plan.cases[c].F_d_ft_s2},
                     {"M_d_rad_s2", plan.cases[c].M_d_rad_s2},
                     {"spread", SpreadJson(plan.cases[c].spread)}, {"designs", designs},
                     {"pairs", pairs}});
  }
  for (const EnsembleFigure& f : EnsembleFigures(s.name, plan, agg)) {
    out.files.Add(f.stem + ".png", render::EncodePng(render::RenderFigure(f.spec)));
    out.files.Add(f.stem + ".csv", f.csv);
    out.figures.push_back(f.stem + ".png");
    md += "![" + f.stem + "](" + f.stem + ".png)\n\n";
  }
  std::string lines;
  long rhs = 0;
  for (const auto& m : members) {
    lines += ensemble::ToJson(m).dump() + "\n";
    for (const auto& row : m.records)
      for (const auto& r : row) rhs += r.rhs_evaluations;
  }
  out.result["ensemble"] = {{"members", plan.members}, {"seed", plan.seed},
                            {"full_size_members", spec.full_size_members},
                            {"rhs_evaluations", rhs}, {"cases", cases}, {"claims", claims.result}};
  if (!spec.comparisons.empty()) out.result["ensemble"]["comparisons"] = comparisons.result;
  out.markdown = md;
  // The declared speed choices (also in the resolved scenario), as phrases that table.md never
  // contains: smc_repro diff masks provenance strings where they occur in table.md.
  if (plan.periscope) {
    out.provenance["wave_loads"] = plan.periscope->vectorised_loads
                                       ? "members' wave loads by the vectorised kernels"
                                       : "members' wave loads by libm";
    out.provenance["sea_redraw"] = plan.periscope->sea_per_member && plan.periscope->phases_only
                                       ? "members' seas: phases redrawn, the case's frequencies"
                                       : "members' seas: every draw of the realisation";
  }
  AddDesignDiagrams(out, e, s.name);
  out.files.Add("table.csv", csv.Csv());
  out.files.Add("members.jsonl", lines);
  out.summary = std::to_string(plan.members) + " members x " + std::to_string(plan.cases.size()) +
                " cases x " + std::to_string(plan.designs.size()) + " designs";
  if (!spec.claims.empty())
    out.summary += "; claims: " + std::to_string(claims.holds) + " hold, " +
                   std::to_string(claims.fails) + " fail, " + std::to_string(claims.undecided) +
                   " undecided";
  if (!spec.comparisons.empty())
    out.summary += "; comparisons: " + std::to_string(comparisons.holds) + " hold, " +
                   std::to_string(comparisons.fails) + " fail, " +
                   std::to_string(comparisons.undecided) + " undecided";
  return out;
}

std::uint64_t RunsPerMember(const ensemble::PreparedEnsemble& e) {
  return static_cast<std::uint64_t>(e.plan.cases.size() * e.plan.designs.size());
}

void AddEnsembleSpeed(JobOutput& out, std::uint64_t members_run, std::uint64_t runs_per_member,
                      double cpu_s, int threads) {
  if (members_run == 0 || !(cpu_s > 0.0)) {
    out.provenance["members_per_second_per_core"] = nullptr;
    out.provenance["member_runs_per_second_per_core"] = nullptr;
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
