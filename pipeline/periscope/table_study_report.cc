// The report forms of Tables 15-17 and Figures 37-39 (table_study_report.h).
#include "pipeline/periscope/table_study_report.h"

#include <cmath>
#include <sstream>

#include "pipeline/compare/cells.h"

namespace smc::periscope {

using compare::FormatNumber;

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

}  // namespace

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
