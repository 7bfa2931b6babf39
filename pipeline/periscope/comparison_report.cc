// The report forms of Table 18 (comparison_report.h).
#include "pipeline/periscope/comparison_report.h"

#include <cmath>
#include <sstream>

#include "pipeline/compare/cells.h"
#include "pipeline/report/json_number.h"
#include "pipeline/studies/calibration_study.h"

namespace smc::periscope {

using compare::FormatNumber;
using report::JsonNumber;

namespace {

std::string MeanSd(const Spread& s, int d) {
  if (s.n == 0) return "failed";
  return FormatNumber(s.mean, d) + (std::isfinite(s.sd) ? " +- " + FormatNumber(s.sd, d) : "");
}

// Issue 11, item 6: what the mode means for the claims that compare cases.
std::string CalibrationModeWords(CalibrationMode m) {
  if (m == CalibrationMode::kShared)
    return ": one pair of wave-force scales for every case, so a claim across cases compares the seas";
  if (m == CalibrationMode::kNone)
    return ": unit scales, the rebuilt wave physics alone, so a claim across cases compares the seas";
  if (m == CalibrationMode::kJoint)
    return ": each case its own scales, fitted to its Table 15, 16 and 17 initial designs together, so a claim "
           "across cases compares calibrations as much as seas";
  return ": each case its own scales, so a claim across cases (e.g. sea state 4 harder than 3) compares "
         "calibrations as much as seas; scenarios/variants/calibration_shared/ and calibration_none/ check them "
         "under one shared pair and under none";
}

// Columns: scheme, objective, then per case published / `what` / factor.
std::vector<std::string> Header(const std::vector<Case>& cases, const std::string& what) {
  std::vector<std::string> h = {"scheme", "objective"};
  for (const auto& c : cases)
    for (const std::string& col : {std::string("published"), what, std::string("factor")})
      h.push_back(c.name + " " + col);
  return h;
}

nlohmann::json Metrics(const ErrorMetrics& m) {
  return {{"mean_depth_ft", m.mean_depth_ft}, {"rms_error_ft", m.rms_error_ft},
          {"max_error_ft", m.max_error_ft}};
}

nlohmann::json CellJson(const ComparisonCell& cell, const compare::Printed& p, double factor) {
  const OptimisedDesign& od = *cell.optimum.optimum;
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

nlohmann::json SpreadJson(const DesignSpread& d, int m, double factor) {
  return {{"realisations", m},
          {"failed", d.failed},
          {"rms_error_ft_mean", JsonNumber(d.rms_error_ft.mean)},
          {"rms_error_ft_sd", JsonNumber(d.rms_error_ft.sd)},
          {"rms_error_ft_min", JsonNumber(d.rms_error_ft.min)},
          {"rms_error_ft_max", JsonNumber(d.rms_error_ft.max)},
          {"mean_depth_ft_mean", JsonNumber(d.mean_depth_ft.mean)},
          {"factor_mean_over_published", JsonNumber(factor)}};
}

std::string YesNo(std::optional<bool> v, const char* none) {
  return v ? std::string(*v ? "yes" : "no") : std::string(none);
}

std::optional<double> PrintedValue(const compare::Printed& p) {
  return p.present ? std::optional<double>(p.value) : std::nullopt;
}

// One row in one case as the claims read it (compare/table18_claims.h).
compare::SchemeResult SchemeInCase(const ComparisonView& t, std::size_t r, std::size_t c) {
  const OptimisedDesign& od = t.at(r, c);
  const ComparisonCell& cell = t.cell(r, c);
  compare::SchemeResult s;
  const compare::Printed p = t.published(r, c);
  s.published_rms_ft = p.present ? p.value : NAN;
  s.rms_ft = t.reproduced(r, c);
  s.initial_rms_ft = od.initial_report.ok() ? od.initial_metrics.rms_error_ft : NAN;
  if (od.optimised_report.ok()) s.mean_depth_ft = od.optimised_metrics.mean_depth_ft;
  if (!t.spread()) return s;
  const DesignSpread& d = *cell.optimised_spread;
  if (d.rms_error_ft.n) s.realisations_rms_ft = d.rms_error_ft.mean;
  if (d.mean_depth_ft.n) s.realisations_mean_depth_ft = d.mean_depth_ft.mean;
  s.realisations_paired_ratio = cell.paired_ratio_mean;  // the mean of RMS(optimised) / RMS(initial)
  return s;
}

}  // namespace

compare::Table18Results ComparisonClaimInputs(const ComparisonView& t, const std::vector<ClaimVariant>& variants,
                                              double mean_depth_tolerance_ft) {
  compare::Table18Results in;
  for (const Case& c : t.cases) in.cases.push_back(studies::ClaimSeaCase(c));
  in.mean_depth_tolerance_ft = mean_depth_tolerance_ft;
  for (const ClaimVariant& k : variants) {
    const std::size_t f = k.full_state_row, m = k.sliding_mode_row;
    compare::VariantRows v;
    v.name = k.name;
    v.full_state_label = t.rows[f].label;
    v.sliding_mode_label = t.rows[m].label;
    v.claims_mean_depth = ClaimsMeanDepthRemoved(t.rows[m].scheme);
    v.z_cmd_ft = k.z_cmd_ft;
    const std::string table = "table" + std::to_string(k.table) + ".";
    for (std::size_t c = 0; c < t.cases.size(); ++c) {
      const std::string& name = t.cases[c].name;
      v.full_state.push_back(SchemeInCase(t, f, c));
      compare::SchemeResult s = SchemeInCase(t, m, c);
      s.published_initial_rms_ft = PrintedValue(t.ref->Number(table + "initial.rms_error_ft." + name));
      s.published_optimised_rms_ft = PrintedValue(t.ref->Number(table + "optimized.rms_error_ft." + name));
      const std::string mean_key = table + "optimized.mean_depth_ft." + name;
      if (v.claims_mean_depth && t.ref->Has(mean_key))
        s.published_mean_depth_ft = PrintedValue(t.ref->Number(mean_key));
      v.sliding_mode.push_back(s);
    }
    in.variants.push_back(v);
  }
  return in;
}

compare::Printed ComparisonView::published(std::size_t r, std::size_t c) const {
  const std::string k = "table18.rows." + rows[r].key + "." + cases[c].name;
  return ref->Has(k) ? ref->Number(k) : compare::Printed{};
}

report::Table ReproducedTable(const ComparisonView& t, nlohmann::json& jrows, bool* solver_failed) {
  report::Table table(Header(t.cases, "reproduced"));
  for (std::size_t r = 0; r < t.rows.size(); ++r) {
    const ComparisonRowName& row = t.rows[r];
    std::vector<std::string> cells = {row.label, ToString(row.objective)};
    nlohmann::json jr = {{"row", row.key}, {"scheme", ToString(row.scheme)},
                         {"objective", ToString(row.objective)}};
    for (std::size_t c = 0; c < t.cases.size(); ++c) {
      const OptimisedDesign& od = t.at(r, c);
      const compare::Printed p = t.published(r, c);
      const double v = od.optimised_metrics.rms_error_ft;
      const double factor = p.present && p.value != 0 ? v / p.value : NAN;
      cells.push_back(p.present ? p.text : "n/a");
      cells.push_back(FormatNumber(v, 3) + (od.constraint_met ? "" : " (constraint NOT met)"));
      cells.push_back(std::isfinite(factor) ? FormatNumber(factor, 2) : "n/a");
      jr["cases"][t.cases[c].name] = CellJson(t.cell(r, c), p, factor);
      if (!od.optimised_report.ok()) *solver_failed = true;
    }
    table.Row(cells);
    jrows.push_back(jr);
  }
  return table;
}

report::Table SpreadTable(const ComparisonView& t, nlohmann::json& jrows) {
  report::Table table(Header(t.cases, "mean +- sd"));
  if (!t.spread()) return table;
  const int m = t.realisations;
  for (std::size_t r = 0; r < t.rows.size(); ++r) {
    std::vector<std::string> cells = {t.rows[r].label, ToString(t.rows[r].objective)};
    for (std::size_t c = 0; c < t.cases.size(); ++c) {
      const DesignSpread& d = *t.cell(r, c).optimised_spread;
      const compare::Printed p = t.published(r, c);
      const double factor = p.present && p.value != 0 && d.rms_error_ft.n ? d.rms_error_ft.mean / p.value : NAN;
      cells.push_back(p.present ? p.text : "n/a");
      cells.push_back(MeanSd(d.rms_error_ft, 3) +
                      (d.failed ? " (" + std::to_string(d.failed) + " of " + std::to_string(m) + " failed)" : ""));
      cells.push_back(std::isfinite(factor) ? FormatNumber(factor, 2) : "n/a");
      jrows[r]["cases"][t.cases[c].name]["realisation_spread"] = SpreadJson(d, m, factor);
    }
    table.Row(cells);
  }
  return table;
}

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

std::string TableProse(const OptimisationSetup& setup, const report::Table& table) {
  std::ostringstream md;
  md << "Optimised RMS depth error (ft); factor = reproduced / published. Each row is optimised with its "
        "own objective: basic schemes the RMS about their own mean (Table 15), feedforward and integral "
        "schemes the RMS about the commanded depth (Tables 16-17); the full-state rows use the objective "
        "of their sliding mode partner. Sliding mode rows: the optima of Tables 15-17 (the same "
        "computations, cached). Full-state rows: LQR u = K e on the same model (Chapter IV is not in the "
        "seed: rebuilt), design variables log10 of the Q diagonal, H, F (and w_co), constraint the "
        "closed-loop eigenvalues max Re(eig(A + B K)) < E = "
     << setup.max_real_eigenvalue << ", at most " << setup.options.max_evaluations
     << " evaluations each.\n\n"
     << "Every reproduced number is a PREDICTION of the rebuilt model (waves: Chapter III rebuilt, "
        "calibrated on the Table 15 initial design only; trim lever arm of F an assumption; full-state "
        "controllers rebuilt).\n\n"
     << table.Markdown() << "\n";
  return md.str();
}

std::string SpreadProse(int realisations, std::uint64_t seed_stride, const report::Table& table) {
  const int m = realisations;
  std::ostringstream md;
  md << "## Over " << m << " realisations of each case's sea\n\n"
     << "The same optimised designs again in " << m << " realisations of their case's sea (seeds s + "
     << seed_stride << " j, member 0 the realisation they were optimised in; realisation_spread.h), "
        "reporting protocol: mean +- sd of the RMS error over the realisations that ran; factor = mean / "
        "published. One 300-s realisation is a sample; these means are the reproduction's expectation.\n\n"
     << table.Markdown() << "\n";
  return md.str();
}

std::string ClaimsProse(const ClaimsSection& s, const report::Table& table) {
  const compare::ClaimCount& one = s.one;
  const std::optional<compare::ClaimCount>& over_realisations = s.over_realisations;
  std::ostringstream md;
  md << "## The chapter's claims, case by case\n\n"
     << "Calibration mode of the sea (calibration.h): `" << ToString(s.mode)
     << "`" << CalibrationModeWords(s.mode) << ".\n\n"
     << "A claim holds in the thesis when the published numbers satisfy it, in the reproduction when the "
        "reproduced ones do. \"Mean depth error removed\" is |mean - command| <= "
     << s.mean_depth_tolerance_ft << " ft for the sliding mode feedforward and integral rows (Tables 16-17).\n\n"
     << table.Markdown() << "\n" << one.agree << " of " << one.total << " checks agree; " << one.not_checked
     << " not checked (a published cell unreadable in the OCR, or a failed solve); " << s.self_checks
     << " self-checks of the rebuilt full-state rows are listed but not counted.\n";
  if (over_realisations)
    md << "\nOver the " << s.realisations << " realisations (the means of the RMS and of the mean "
          "depth; \"optimisation lowers\" from the mean of the paired ratio optimised / initial): "
       << over_realisations->agree << " of " << over_realisations->total << " checks agree; "
       << over_realisations->not_checked << " not checked.\n";
  return md.str();
}

std::string ComparisonSummaryLine(const ComparisonView& t, std::size_t sliding_mode, std::size_t full_state,
                                  const compare::ClaimCount& one, const std::optional<compare::ClaimCount>& ens) {
  const std::size_t c = 0, m = sliding_mode, f = full_state;
  return std::to_string(one.agree) + "/" + std::to_string(one.total) + " claim checks agree" +
         (ens ? " (" + std::to_string(ens->agree) + "/" + std::to_string(ens->total) + " over " +
                    std::to_string(t.realisations) + " realisations)"
              : std::string()) +
         "; " + t.cases[c].name + " RMS " + "basic SMC " + FormatNumber(t.reproduced(m, c), 3) +
         " (published " + t.published(m, c).text + "), full state " +
         FormatNumber(t.reproduced(f, c), 3) + " (" + t.published(f, c).text + ")";
}

}  // namespace smc::periscope
