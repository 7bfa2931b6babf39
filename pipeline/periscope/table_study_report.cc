// The report forms of Tables 15-17 and Figures 37-39 (table_study_report.h).
#include "pipeline/periscope/table_study_report.h"

#include <cmath>
#include <sstream>

#include "pipeline/compare/cells.h"
#include "pipeline/report/json_number.h"
#include "pipeline/studies/spread_report.h"

namespace smc::periscope {

using compare::FormatNumber;
using report::JsonNumber;
using studies::SpreadJson;
using studies::SpreadText;

namespace {

std::string RowText(const Eigen::MatrixXd& m, int row, int decimals) {
  if (row >= m.rows()) return "n/a";
  std::string s;
  for (int j = 0; j < m.cols(); ++j) s += (j ? ", " : "") + FormatNumber(m(row, j), decimals);
  return s;
}

std::string EigText(const std::vector<Complex>& ev) {
  std::string s;
  for (const auto& e : ev) {
    s += (s.empty() ? "" : ", ") + FormatNumber(e.real(), 4);
    if (std::abs(e.imag()) > 1e-9)
      s += (e.imag() > 0 ? "+" : "-") + FormatNumber(std::abs(e.imag()), 4) + "i";
  }
  return s.empty() ? "n/a" : s;
}

std::string Percent(double v, double ref) {
  if (!std::isfinite(v) || !std::isfinite(ref) || ref == 0) return "";
  return " (" + FormatNumber(100.0 * v / ref, 0) + " %)";
}

// The printed optimum of a case, or a default one (empty design, unevaluated) when the scenario
// declares none: the table's printed-optimum column then reads as it always has.
const PrintedOptimum& PrintedOf(const TableCaseResult& r) {
  static const PrintedOptimum kNone;
  return r.printed ? *r.printed : kNone;
}

// The design rows of a case's table: S, K^T, eta, H / F and (feedforward) w_co, published
// beside reproduced for the initial and optimised designs and the printed optimum.
void AddDesignRows(report::Table& t, Scheme scheme, const TableCaseResult& r, const PublishedCells& pi,
                   const PublishedCells& po) {
  static const char* const kStateNames[] = {"w", "q", "theta", "z", "zI"};
  const OptimisedDesign& od = *r.optimum.optimum;
  const bool integral = HasIntegral(scheme);
  const Design &d0 = od.initial, &d1 = od.optimised, &dp = PrintedOf(r).design;
  static const char* const kSRows[] = {"S, theta row", "S, z row", "S, zI row"};
  for (int k = 0; k < (integral ? 3 : 2); ++k)
    t.Row({kSRows[k], pi.Row("S_lower", k), RowText(d0.S_lower, k, 4), po.Row("S_lower", k),
           RowText(d1.S_lower, k, 4), RowText(dp.S_lower, k, 4), "input / design"});
  const Eigen::MatrixXd K0 = od.initial_report.K.transpose(), K1 = od.optimised_report.K.transpose(),
                        Kp = PrintedOf(r).evaluation.K.transpose();
  for (int k = 0; k < (integral ? 5 : 4); ++k)
    t.Row({std::string("K^T, ") + kStateNames[k] + " row", pi.Row("K_T", k), RowText(K0, k, 3),
           po.Row("K_T", k), RowText(K1, k, 3), RowText(Kp, k, 3), "from S (Eq. 129)"});
  auto pair = [](double a, double b, int d) { return FormatNumber(a, d) + " / " + FormatNumber(b, d); };
  t.Row({"eta1 / eta2", pi.List("eta"), pair(d0.eta(0), d0.eta(1), 4), po.List("eta"),
         pair(d1.eta(0), d1.eta(1), 4), pair(dp.eta(0), dp.eta(1), 4), "design"});
  t.Row({"H / F (klb)", pi.List("H_F_klb"), pair(d0.trim.heavy_klb, d0.trim.shift_aft_klb, 1),
         po.List("H_F_klb"), pair(d1.trim.heavy_klb, d1.trim.shift_aft_klb, 2),
         pair(dp.trim.heavy_klb, dp.trim.shift_aft_klb, 1), "design"});
  if (HasFeedforward(scheme))
    t.Row({"w_co (rad/s)", pi.Num("w_co_rad_s"), FormatNumber(d0.w_co_rad_s, 3), po.Num("w_co_rad_s"),
           FormatNumber(d1.w_co_rad_s, 3), FormatNumber(dp.w_co_rad_s, 3), "design"});
}

std::string SaturationText(const Evaluation& e) {
  return std::isfinite(e.plane_saturation_fraction)
             ? FormatNumber(100.0 * e.plane_saturation_fraction, 0) + " %"
             : std::string("n/a");
}

// The performance rows of a case's table: mean depth, RMS and max error (with their share of
// the initial), planes at their limit, and the sliding-surface eigenvalues.
void AddPerformanceRows(report::Table& t, const TableCaseResult& r, const PublishedCells& pi,
                        const PublishedCells& po) {
  const OptimisedDesign& od = *r.optimum.optimum;
  const Evaluation& ep = PrintedOf(r).evaluation;
  const ErrorMetrics &m0 = od.initial_metrics, &m1 = od.optimised_metrics, &mp = PrintedOf(r).metrics;
  const std::string calib_or_pred = !r.calibrated_on_initial ? "prediction"
                                    : r.calibrated()            ? "calibrated"
                                                                : "calibration target (not met)";
  t.Row({"mean depth (ft)", pi.Num("mean_depth_ft"), FormatNumber(m0.mean_depth_ft, 2),
         po.Num("mean_depth_ft"), FormatNumber(m1.mean_depth_ft, 2), FormatNumber(mp.mean_depth_ft, 2),
         calib_or_pred + " (initial), prediction (others)"});
  t.Row({"RMS error (ft, % of initial)", pi.Num("rms_error_ft"), FormatNumber(m0.rms_error_ft, 3),
         po.Num("rms_error_ft") + " (" + po.Num("rms_percent_of_initial") + " %)",
         FormatNumber(m1.rms_error_ft, 3) + Percent(m1.rms_error_ft, m0.rms_error_ft),
         FormatNumber(mp.rms_error_ft, 3) + Percent(mp.rms_error_ft, m0.rms_error_ft),
         calib_or_pred + " (initial), prediction (others)"});
  t.Row({"max error (ft, % of initial)", pi.Num("max_error_ft"), FormatNumber(m0.max_error_ft, 2),
         po.Num("max_error_ft") + " (" + po.Num("max_percent_of_initial") + " %)",
         FormatNumber(m1.max_error_ft, 2) + Percent(m1.max_error_ft, m0.max_error_ft),
         FormatNumber(mp.max_error_ft, 2) + Percent(mp.max_error_ft, m0.max_error_ft), "prediction"});
  t.Row({"planes at their limit (% of window)", "not printed", SaturationText(od.initial_report),
         "not printed", SaturationText(od.optimised_report), SaturationText(ep), "diagnostic"});
  t.Row({"sliding-surface eigenvalues", pi.Eig(), EigText(od.initial_report.eigenvalues), po.Eig(),
         EigText(od.optimised_report.eigenvalues), EigText(ep.eigenvalues), "from S"});
}

nlohmann::json DesignSpreadJson(const DesignSpread& d) {
  nlohmann::json members = nlohmann::json::array();
  for (std::size_t j = 0; j < d.members.size(); ++j) {
    nlohmann::json m = MetricsJson(d.members[j]);
    m["status"] = d.status[j];
    members.push_back(m);
  }
  return {{"failed", d.failed}, {"mean_depth_ft", SpreadJson(d.mean_depth_ft)},
          {"rms_error_ft", SpreadJson(d.rms_error_ft)}, {"max_error_ft", SpreadJson(d.max_error_ft)},
          {"members", members}};
}



// "lies <where>" of a published number in a spread (realisation_spread.h Locate).
std::string Lies(Placement p) {
  return p == Placement::kNotComparable
             ? std::string("cannot be placed (no realisation of that design ran)")
             : std::string("lies ") + ToString(p);
}

// " (10th-90th percentiles a to b)" of a spread, empty when nothing ran.
std::string Band(const Spread& s, int decimals) {
  return s.n ? " (10th-90th percentiles " + FormatNumber(s.p10, decimals) + " to " +
                   FormatNumber(s.p90, decimals) + ")"
             : std::string();
}

// The spread's opening sentence and its table (mean +- sd [min, max] per design).
std::string SpreadTableMarkdown(const CaseSpreads& sp) {
  const std::size_t m = sp.seeds.size();
  std::ostringstream md;
  md << "\n**Realisation spread.** The designs again in " << m
     << " realisations of this case's sea (seeds " << sp.seeds.front() << ", " << sp.seeds[1] << ", ..., "
     << sp.seeds.back()
     << "; the same N, band, calibrated scales and reporting protocol). Member 0 is the realisation "
        "of the table above (calibrated on and optimised in); the others are out of sample. Each cell "
        "is mean +- sd [min, max] over the realisations that ran.\n\n";
  report::Table t({"design", "mean depth (ft)", "RMS error (ft)", "max error (ft)", "failed runs"});
  auto row = [&](const std::string& name, const DesignSpread& d) {
    t.Row({name, SpreadText(d.mean_depth_ft, 2), SpreadText(d.rms_error_ft, 3),
           SpreadText(d.max_error_ft, 2), std::to_string(d.failed) + " of " + std::to_string(m)});
  };
  row("printed initial", sp.initial);
  row("pipeline optimised", sp.optimised);
  if (sp.printed) row("printed optimised", *sp.printed);
  md << t.Markdown() << "\n";
  return md.str();
}

// Where the published initial mean depth and RMS lie over the realisations.
std::string PublishedInitialLine(const CaseSpreads& sp, const PublishedCells& pi, nlohmann::json& j) {
  const double pub_rms0 = pi.Value("rms_error_ft"), pub_mean0 = pi.Value("mean_depth_ft");
  const DesignSpread& d = sp.initial;
  std::ostringstream md;
  md << "- Against the printed initial design over the realisations: the published mean depth "
     << FormatNumber(pub_mean0, 2) << " ft " << Lies(sp.published_initial_mean_depth) << Band(d.mean_depth_ft, 2)
     << "; the published RMS error " << FormatNumber(pub_rms0, 3) << " ft " << Lies(sp.published_initial_rms)
     << Band(d.rms_error_ft, 3) << ".\n";
  j["published_initial_rms_lies"] = ToString(sp.published_initial_rms);
  j["published_initial_mean_depth_lies"] = ToString(sp.published_initial_mean_depth);
  return md.str();
}

// The printed optimised design over the realisations, and the paired ratio against the
// printed initial design beside the published one.
std::string PrintedOptimisedLines(const TableCaseResult& r, const PublishedCells& po, nlohmann::json& j) {
  const CaseSpreads& sp = *r.spreads;
  const double pub_rms1 = po.Value("rms_error_ft"), pub_ratio = r.published_ratio;
  const Spread& ratio = sp.printed_ratio;
  std::ostringstream md;
  md << "- Against the printed optimised design over the realisations: the published RMS error "
     << FormatNumber(pub_rms1, 3) << " ft " << Lies(sp.published_optimised_rms) << Band(sp.printed->rms_error_ft, 3)
     << ".\n";
  md << "- Paired, realisation by realisation: RMS of the printed optimised design / RMS of the printed "
        "initial design = "
     << SpreadText(ratio, 3) << " (n = " << ratio.n << "); the thesis printed " << FormatNumber(pub_ratio, 3)
     << ", which " << Lies(sp.published_ratio) << ".";
  if (sp.published_reduction_beyond_design())
    md << " The published reduction is larger than the printed design change gives in any of the " << ratio.n
       << " realisations of the rebuilt sea: here it cannot come from the change of design alone.";
  md << "\n";
  j["printed_optimised"] = DesignSpreadJson(*sp.printed);
  j["paired_rms_ratio_printed_optimised_over_initial"] = SpreadJson(ratio);
  j["published_rms_ratio"] = JsonNumber(pub_ratio);
  j["published_ratio_lies"] = ToString(sp.published_ratio);
  return md.str();
}

// The pipeline's optimum paired with the initial design: in sample (member 0) and out of
// sample (members 1 ..).
std::string PipelineOptimumLine(const CaseSpreads& sp, nlohmann::json& j) {
  const double in_sample = sp.pipeline_ratio_in_sample;
  const Spread& oos = sp.pipeline_ratio_out_of_sample;
  j["pipeline_optimum_rms_ratio_in_sample"] = JsonNumber(in_sample);
  j["pipeline_optimum_rms_ratio_out_of_sample"] = SpreadJson(oos);
  j["pipeline_optimum_better_out_of_sample"] = sp.pipeline_lower_out_of_sample;
  if (!std::isfinite(in_sample) && oos.n == 0)
    return "- The pipeline's optimum cannot be paired with the printed initial design: the two never ran in "
           "the same realisation.\n";
  std::ostringstream md;
  md << "- The pipeline's optimum, paired: RMS optimised / initial = "
     << (std::isfinite(in_sample) ? FormatNumber(in_sample, 3) : std::string("n/a (a run failed)"))
     << " in the realisation it was optimised in, " << SpreadText(oos, 3) << " in the " << oos.n
     << " others where both ran (lower in " << sp.pipeline_lower_out_of_sample << " of them).\n";
  return md.str();
}

}  // namespace

nlohmann::json MetricsJson(const ErrorMetrics& m) {
  return {{"mean_depth_ft", JsonNumber(m.mean_depth_ft)},
          {"rms_error_ft", JsonNumber(m.rms_error_ft)},
          {"max_error_ft", JsonNumber(m.max_error_ft)}};
}

// The realisation-spread paragraph of one case (realisation_spread.h) and its JSON.
std::string SpreadMarkdown(const TableCaseResult& r, const PublishedCells& pi, const PublishedCells& po, nlohmann::json* json) {
  const CaseSpreads& sp = *r.spreads;
  nlohmann::json j = {{"realisations", sp.seeds.size()}, {"seeds", sp.seeds},
                      {"printed_initial", DesignSpreadJson(sp.initial)},
                      {"pipeline_optimised", DesignSpreadJson(sp.optimised)}};
  std::string md = SpreadTableMarkdown(sp) + PublishedInitialLine(sp, pi, j);
  if (sp.printed) md += PrintedOptimisedLines(r, po, j);
  md += PipelineOptimumLine(sp, j);
  *json = j;
  return md;
}

report::Table CaseTable(Scheme scheme, const TableCaseResult& r, const PublishedCells& pi,
                        const PublishedCells& po) {
  report::Table t({"quantity", "published initial", "reproduced initial", "published optimised",
                   "reproduced optimised", "printed optimised in rebuilt sea", "label"});
  AddDesignRows(t, scheme, r, pi, po);
  AddPerformanceRows(t, r, pi, po);
  return t;
}

std::string SearchLines(double max_real_eigenvalue, CalibrationMode mode, const Case& sea,
                        const TableCaseResult& r) {
  const OptimisedDesign& od = *r.optimum.optimum;
  const CalibrationResult& cal = *r.optimum.calibration;
  std::ostringstream md;
  md << "- Optimiser: " << od.optimiser.nlopt_status << ", " << od.optimiser.evaluations << " evaluations ("
     << od.optimiser.failed_evaluations << " failed, penalised), chosen " << od.optimiser.chosen
     << "; constraint max Re(eig) < " << max_real_eigenvalue << ": "
     << (!od.optimiser.feasible ? "no feasible point was found"
                                : (od.constraint_met ? "met" : "NOT MET"))
     << (od.flag.empty() ? "" : " — " + od.flag) << "\n";
  md << "- Sea: N = " << sea.realisation.components << ", seed " << sea.realisation.seed
     << "; calibration mode " << ToString(mode) << ", scales a = "
     << FormatNumber(cal.scales.first_order, 4) << ", b = " << FormatNumber(cal.scales.suction, 4)
     << " (" << cal.BriefReport() << ")\n";
  return md.str();
}

std::string PrintedVerdictLine(const TableCaseResult& r) {
  if (!r.printed) return "";
  const PrintedOptimum& p = *r.printed;
  const OptimisedDesign& od = *r.optimum.optimum;
  std::ostringstream md;
  switch (p.verdict) {
    case PrintedVerdict::kBeatsInitial: return "";
    case PrintedVerdict::kPrintedFails:
      md << "- The printed optimised design FAILS in the rebuilt sea (" << ToString(p.evaluation.status)
         << ": " << p.evaluation.message
         << "): the rebuilt sea differs from the thesis's in a way that matters for the optimum.\n";
      break;
    case PrintedVerdict::kInitialFails:
      md << "- The printed initial design fails in the rebuilt sea (" << ToString(od.initial_report.status)
         << "), so the printed optimum (RMS " << FormatNumber(p.metrics.rms_error_ft, 3)
         << " ft) cannot be compared with it.\n";
      break;
    case PrintedVerdict::kDoesNotBeat:
      md << "- The printed optimised design does NOT beat the printed initial design in the rebuilt sea (RMS "
         << FormatNumber(p.metrics.rms_error_ft, 3) << " ft vs " << FormatNumber(od.initial_metrics.rms_error_ft, 3)
         << " ft): the rebuilt sea differs from the thesis's in a way that matters for the optimum.\n";
      break;
  }
  return md.str();
}

std::string CalibrationLabelsLine(CalibrationMode mode) {
  switch (mode) {
    case CalibrationMode::kNone:
      return "- Labels: calibration `none`: the wave scales are 1, fitted to nothing, so every reproduced "
             "number is a PREDICTION.\n";
    case CalibrationMode::kJoint:
      return "- Labels: calibration `joint`: per case one pair of wave scales fitted to the initial designs of "
             "Tables 15, 16 and 17 together, so their initial mean depth and RMS error are CALIBRATED (their "
             "held-out values, from the leave-one-table-out fits, are in the section on the sea below); "
             "every other reproduced number is a PREDICTION.\n";
    case CalibrationMode::kShared:
      return "- Labels: calibration `shared`: one pair of wave scales for all cases fitted to the Table 15 "
             "initial designs, so the initial Table 15 mean depth and RMS error are CALIBRATED; every other "
             "reproduced number is a PREDICTION.\n";
    case CalibrationMode::kPerCase: break;
  }
  return "- Labels: the initial Table 15 mean depth and RMS error are CALIBRATED (the wave scales are "
         "fitted to them); every other reproduced number is a PREDICTION.\n";
}

std::string ObjectiveWords(ObjectiveKind k) {
  return k == ObjectiveKind::kRmsAboutMean
             ? "RMS of depth about its own mean over the window (Eq. 220)"
             : "RMS of depth about the commanded depth over the window (Eq. 228, 233)";
}

std::string SchemeWords(Scheme scheme) {
  return scheme == Scheme::kSmcBasic       ? "basic sliding mode"
         : scheme == Scheme::kSmcFeedforward ? "sliding mode with disturbance feedforward"
                                             : "sliding mode with integral control";
}

std::string CaseSummary(const TableCaseResult& r, const PublishedCells& pi, const PublishedCells& po) {
  const OptimisedDesign& od = *r.optimum.optimum;
  return r.case_name + " RMS " + FormatNumber(od.initial_metrics.rms_error_ft, 2) + " -> " +
         FormatNumber(od.optimised_metrics.rms_error_ft, 3) + " ft (published " +
         pi.Num("rms_error_ft") + " -> " + po.Num("rms_error_ft") + ")";
}

std::string FigureSeaWords(CalibrationMode mode) {
  switch (mode) {
    case CalibrationMode::kNone: return "unit wave scales, fitted to nothing (calibration `none`)";
    case CalibrationMode::kShared: return "one pair of wave scales for all cases, calibrated on the Table 15 initial designs";
    case CalibrationMode::kJoint: return "wave scales calibrated per case on the Tables 15-17 initial designs together";
    case CalibrationMode::kPerCase: break;
  }
  return "wave scales calibrated per case on the Table 15 initial design";
}

std::string PublishedCells::Num(const std::string& key, int decimals) const {
  const std::string k = base + key + "." + c;
  if (!ref->Has(k)) return "n/a";
  const compare::Printed p = ref->Number(k);
  if (!p.present) return "n/a (unreadable)";
  return decimals < 0 ? p.text : FormatNumber(p.value, decimals);
}

double PublishedCells::Value(const std::string& key) const { return ref->Value(base + key + "." + c); }

std::string PublishedCells::Row(const std::string& key, int row) const {
  const std::string k = base + key + "." + c;
  if (!ref->Has(k)) return "n/a";
  const auto m = ref->Matrix(k);
  if (row >= int(m.size())) return "n/a";
  std::string s;
  for (const auto& p : m[row]) s += (s.empty() ? "" : ", ") + (p.present ? p.text : "?");
  return s;
}

std::string PublishedCells::Eig() const {
  const std::string k = base + "eigenvalues." + c;
  if (!ref->Has(k)) return "n/a";
  std::string s;
  for (const auto& item : ref->At(k)) s += (s.empty() ? "" : ", ") + item.Scalar();
  return s;
}

std::string PublishedCells::List(const std::string& key) const {
  const std::string k = base + key + "." + c;
  if (!ref->Has(k)) return "n/a";
  std::string s;
  for (const auto& item : ref->At(k)) s += (s.empty() ? "" : " / ") + item.Scalar();
  return s;
}

}  // namespace smc::periscope
