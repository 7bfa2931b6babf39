// Table 18: optimised RMS depth error of the six schemes (three sliding mode, Tables 15-17; three
// full-state, Chapter IV rebuilt) in the four sea cases, published beside reproduced, and the
// chapter's claims checked case by case. Each optimisation is the one the tables compute (the
// process-wide cache of optimise_design.h): Table 18 adds only the full-state rows.
#include <cmath>
#include <optional>
#include <sstream>

#include "pipeline/common/input_error.h"
#include "pipeline/common/parallel_map.h"
#include "pipeline/compare/cells.h"
#include "pipeline/compare/reference.h"
#include "pipeline/periscope/optimise_design.h"
#include "pipeline/periscope/realisation_spread.h"
#include "pipeline/report/markdown.h"
#include "pipeline/runner/job.h"
#include "pipeline/runner/replicate_report.h"
#include "pipeline/runner/spread_report.h"
#include "pipeline/scenario/optimisation_spec.h"

namespace smc::runner {
namespace {

using compare::FormatNumber;
using periscope::Scheme;

struct Row {
  std::string key;    // table18.rows key
  std::string label;  // as printed
  Scheme scheme;
  periscope::OptimisationSetup setup;
  std::vector<periscope::Design> initial;  // per case
  int threads;
};

// The rows of Table 18 in printed order: for each law variant k (0 basic, 1 feedforward,
// 2 integral; its sliding mode optimum is that of Table 15 + k) the full-state row, then the
// sliding mode row. Rows are named through these two, never by position.
constexpr int kVariants = 3;
std::size_t FullStateRow(int k) { return 2 * static_cast<std::size_t>(k); }
std::size_t SlidingModeRow(int k) { return 2 * static_cast<std::size_t>(k) + 1; }

struct Cell {
  periscope::CaseOptimum opt;
  // Over the realisation spread (scenario `realisation_spread`), at the reporting protocol.
  const periscope::DesignSpread* initial_spread = nullptr;
  const periscope::DesignSpread* optimised_spread = nullptr;
};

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
  return ": each case its own scales, so a claim across cases (e.g. sea state 4 harder than 3) compares "
         "calibrations as much as seas; scenarios/variants/calibration_shared/ and calibration_none/ check them "
         "under one shared pair and under none";
}

// Issue 11, item 7: the printed ratios of Tables 15-17 placed in their replicate studies (the
// tables' own, through the process-wide cache of replicates.h). "" when no table runs replicates.
std::string ProtocolVerdicts(const scenario::Scenario& s, const scenario::SummaryScenario& sc,
                             const compare::Reference& ref, const std::vector<Row>& rows,
                             const std::vector<Cell>& cells, periscope::Session& session,
                             nlohmann::json* json) {
  const std::size_t nc = sc.sea.cases.size();
  std::vector<PlacedRatio> placed;
  if (!sc.protocol_verdict) return "";
  for (int k = 0; k < kVariants; ++k) {
    const scenario::OptimisationScenario& t = sc.sources[k];
    if (t.replicates.replicates == 0) continue;
    const std::size_t r = SlidingModeRow(k);
    for (std::size_t c = 0; c < nc; ++c) {
      const std::string name = sc.sea.cases[c].name, table = "table" + std::to_string(15 + k);
      const std::string ki = table + ".initial.rms_error_ft." + name, ko = table + ".optimized.rms_error_ft." + name;
      const double printed = ref.Has(ki) && ref.Has(ko) && ref.Number(ki).present && ref.Number(ko).present
                                 ? ref.Number(ko).value / ref.Number(ki).value
                                 : NAN;
      placed.push_back({15 + k, name, printed,
                        &session.Replicates(s.model, cells[r * nc + c].opt.sea, rows[r].initial[c],
                                            t.setup, t.replicates),
                        t.full_study});  // the committed full-size study, when named (full_study.h)
    }
  }
  if (placed.empty()) return "";
  return ProtocolVerdictSection(placed, json);
}

}  // namespace

JobOutput RunComparisonSummary(const scenario::Scenario& s, const scenario::SummaryScenario& sc,
                               periscope::Session& session) {
  JobOutput out;
  const compare::Reference& ref = s.reference();  // parsed once, at load
  const std::vector<periscope::Case>& cases = sc.sea.cases;
  const std::size_t nc = cases.size();

  const char* smc_keys[] = {"basic_sliding_mode", "sliding_mode_disturbance_feedforward",
                            "sliding_mode_integral"};
  const char* fs_keys[] = {"full_state", "full_state_feedforward", "full_state_integral"};
  std::vector<Row> rows;  // order of the printed table: rows[FullStateRow(k)], rows[SlidingModeRow(k)]
  for (int k = 0; k < kVariants; ++k) {
    Row f{fs_keys[k], fs_keys[k], sc.full_state[k].scheme, sc.setup, {}, sc.threads};
    f.setup.objective = sc.full_state[k].objective;
    f.initial.assign(nc, sc.full_state[k].initial);
    const scenario::OptimisationScenario& t = sc.sources[k];
    Row m{smc_keys[k], smc_keys[k], t.scheme, t.setup, {}, t.threads};
    for (const auto& c : cases)
      for (std::size_t j = 0; j < t.sea.cases.size(); ++j)
        if (t.sea.cases[j].name == c.name) m.initial.push_back(t.initial[j]);
    if (m.initial.size() != nc)
      throw InputError(s.file, "sources", 0, "table scenarios that optimise every case of " + sc.sea.file);
    rows.push_back(f);  // FullStateRow(k)
    rows.push_back(m);  // SlidingModeRow(k)
  }
  std::vector<std::pair<std::size_t, std::size_t>> jobs;  // (row, case)
  for (std::size_t r = 0; r < rows.size(); ++r)
    for (std::size_t c = 0; c < nc; ++c) jobs.push_back({r, c});
  const std::vector<Cell> cells = ParallelMap(jobs, sc.threads, [&](const std::pair<std::size_t, std::size_t>& j) {
    const Row& row = rows[j.first];
    const periscope::Case& c = cases[j.second];
    periscope::OptimisationSetup setup = row.setup;
    setup.label = "table18 " + c.name + " " + periscope::ToString(row.scheme);
    Cell cell{session.CalibrateAndOptimise(
        s.model, c, scenario::CaseCalibrationOf(sc.sea, c.name), row.initial[j.second], setup)};
    if (sc.spread.realisations > 0) {
      const auto members = session.SpreadMembers(s.model, cell.opt.sea, sc.spread);
      // The initial design's spread serves the claim "optimisation lowers the RMS error", a claim
      // of the sliding mode tables (and computed there already); the full-state rows print no
      // initial RMS, so their self-check stays on the one realisation.
      if (periscope::IsSlidingMode(row.scheme))
        cell.initial_spread = &session.Spread(s.model, members, cell.opt.optimum->initial,
                                              setup.reporting, setup.objective);
      cell.optimised_spread = &session.Spread(s.model, members, cell.opt.optimum->optimised,
                                              setup.reporting, setup.objective);
    }
    return cell;
  });
  const bool spread = sc.spread.realisations > 0;
  const int m = sc.spread.realisations;
  auto at = [&](std::size_t r, std::size_t c) -> const periscope::OptimisedDesign& {
    return *cells[r * nc + c].opt.optimum;
  };
  auto published = [&](std::size_t r, std::size_t c) {
    const std::string k = "table18.rows." + rows[r].key + "." + cases[c].name;
    return ref.Has(k) ? ref.Number(k) : compare::Printed{};
  };

  // Columns: scheme, objective, then per case published / `what` / factor.
  auto header = [&](const std::string& what) {
    std::vector<std::string> h = {"scheme", "objective"};
    for (const auto& c : cases)
      for (const std::string& col : {std::string("published"), what, std::string("factor")})
        h.push_back(c.name + " " + col);
    return h;
  };

  // ---- the table
  report::Table t(header("reproduced"));
  nlohmann::json jrows = nlohmann::json::array();
  for (std::size_t r = 0; r < rows.size(); ++r) {
    std::vector<std::string> cellsx = {rows[r].label, periscope::ToString(rows[r].setup.objective)};
    nlohmann::json jr = {{"row", rows[r].key}, {"scheme", periscope::ToString(rows[r].scheme)},
                         {"objective", periscope::ToString(rows[r].setup.objective)}};
    for (std::size_t c = 0; c < nc; ++c) {
      const periscope::OptimisedDesign& od = at(r, c);
      const compare::Printed p = published(r, c);
      const double v = od.optimised_metrics.rms_error_ft;
      const double factor = p.present && p.value != 0 ? v / p.value : NAN;
      cellsx.push_back(p.present ? p.text : "n/a");
      cellsx.push_back(FormatNumber(v, 3) + (od.constraint_met ? "" : " (constraint NOT met)"));
      cellsx.push_back(std::isfinite(factor) ? FormatNumber(factor, 2) : "n/a");
      jr["cases"][cases[c].name] = {
          {"published_rms_error_ft", p.present ? nlohmann::json(p.value) : nlohmann::json(nullptr)},
          {"initial", {{"mean_depth_ft", od.initial_metrics.mean_depth_ft},
                       {"rms_error_ft", od.initial_metrics.rms_error_ft},
                       {"max_error_ft", od.initial_metrics.max_error_ft}}},
          {"optimised", {{"mean_depth_ft", od.optimised_metrics.mean_depth_ft},
                         {"rms_error_ft", od.optimised_metrics.rms_error_ft},
                         {"max_error_ft", od.optimised_metrics.max_error_ft}}},
          {"factor_reproduced_over_published", JsonNumber(factor)},
          {"optimiser_status", od.optimiser.status},
          {"evaluations", od.optimiser.evaluations},
          {"constraint_met", od.constraint_met},
          {"flag", od.flag},
          {"calibration_converged", cells[r * nc + c].opt.calibration->converged}};
      if (!od.optimised_report.ok()) out.solver_failures = true;
    }
    t.Row(cellsx);
    jrows.push_back(jr);
  }

  // ---- the same over the realisation spread
  report::Table st(header("mean +- sd"));
  if (spread) {
    for (std::size_t r = 0; r < rows.size(); ++r) {
      std::vector<std::string> cellsx = {rows[r].label, periscope::ToString(rows[r].setup.objective)};
      for (std::size_t c = 0; c < nc; ++c) {
        const periscope::DesignSpread& d = *cells[r * nc + c].optimised_spread;
        const compare::Printed p = published(r, c);
        const double factor = p.present && p.value != 0 && d.rms_error_ft.n ? d.rms_error_ft.mean / p.value : NAN;
        cellsx.push_back(p.present ? p.text : "n/a");
        cellsx.push_back(MeanSd(d.rms_error_ft, 3) +
                         (d.failed ? " (" + std::to_string(d.failed) + " of " + std::to_string(m) + " failed)" : ""));
        cellsx.push_back(std::isfinite(factor) ? FormatNumber(factor, 2) : "n/a");
        jrows[r]["cases"][cases[c].name]["realisation_spread"] = {
            {"realisations", m},
            {"failed", d.failed},
            {"rms_error_ft_mean", JsonNumber(d.rms_error_ft.mean)},
            {"rms_error_ft_sd", JsonNumber(d.rms_error_ft.sd)},
            {"rms_error_ft_min", JsonNumber(d.rms_error_ft.min)},
            {"rms_error_ft_max", JsonNumber(d.rms_error_ft.max)},
            {"mean_depth_ft_mean", JsonNumber(d.mean_depth_ft.mean)},
            {"factor_mean_over_published", JsonNumber(factor)}};
      }
      st.Row(cellsx);
    }
  }

  // ---- the claims, case by case
  std::vector<std::string> claim_header = {"claim", "case", "thesis", "reproduced", "verdict"};
  if (spread) {
    claim_header.push_back("reproduced, mean of " + std::to_string(m) + " realisations");
    claim_header.push_back("verdict (realisations)");
  }
  report::Table claims(claim_header);
  int self_checks = 0;
  // A claim is checked only where both sides exist: a published cell that the OCR lost, or a
  // reproduced value from a failed solve, makes the row "not checked" and keeps it out of the count.
  auto text = [](std::optional<bool> v, const char* none) {
    return v ? std::string(*v ? "yes" : "no") : std::string(none);
  };
  struct Count {
    int agree = 0, total = 0, not_checked = 0;
  };
  Count one, ens_count;
  // The verdict of one reproduced side against the thesis, counted in `n`.
  auto verdict = [](std::optional<bool> thesis, std::optional<bool> repro, Count& n) {
    if (!thesis || !repro) {
      ++n.not_checked;
      return std::string("not checked");
    }
    ++n.total;
    n.agree += *thesis == *repro;
    return std::string(*thesis == *repro ? "agrees" : "DIFFERS");
  };
  auto claim = [&](const std::string& what, const std::string& c, std::optional<bool> thesis,
                   std::optional<bool> repro, std::optional<bool> repro_ens = std::nullopt) {
    std::vector<std::string> row = {what, c, text(thesis, "not printed"), text(repro, "failed"),
                                    verdict(thesis, repro, one)};
    if (spread) {
      row.push_back(text(repro_ens, "failed"));
      row.push_back(verdict(thesis, repro_ens, ens_count));
    }
    claims.Row(row);
  };
  auto self_check = [&](const std::string& what, const std::string& c, std::optional<bool> repro,
                        std::optional<bool> repro_ens = std::nullopt) {
    std::vector<std::string> row = {what, c, "(not a claim of the chapter)", text(repro, "failed"),
                                    "self-check, not counted"};
    if (spread) {
      row.push_back(text(repro_ens, "not computed"));
      row.push_back("self-check, not counted");
    }
    claims.Row(row);
    ++self_checks;
  };
  auto known = [](double v) { return std::isfinite(v); };
  auto less = [&](double a, double b) -> std::optional<bool> {
    if (!known(a) || !known(b)) return std::nullopt;
    return a < b;
  };
  auto pub = [&](std::size_t r, std::size_t c) {
    const compare::Printed p = published(r, c);
    return p.present ? p.value : NAN;
  };
  auto rep = [&](std::size_t r, std::size_t c) {
    const periscope::OptimisedDesign& od = at(r, c);
    return od.optimised_report.ok() ? od.optimised_metrics.rms_error_ft : NAN;
  };
  // Over the realisations: the mean RMS of the optimised design (NaN when no realisation ran).
  auto ens = [&](std::size_t r, std::size_t c) {
    if (!spread) return double(NAN);
    const periscope::Spread& x = cells[r * nc + c].optimised_spread->rms_error_ft;
    return x.n ? x.mean : double(NAN);
  };
  const char* pair_names[] = {"basic", "feedforward", "integral"};
  for (std::size_t c = 0; c < nc; ++c)
    for (int k = 0; k < kVariants; ++k)
      claim(std::string("full state below sliding mode (") + pair_names[k] + ")", cases[c].name,
            less(pub(FullStateRow(k), c), pub(SlidingModeRow(k), c)),
            less(rep(FullStateRow(k), c), rep(SlidingModeRow(k), c)),
            less(ens(FullStateRow(k), c), ens(SlidingModeRow(k), c)));
  auto index_of = [&](const std::string& name) -> int {
    for (std::size_t c = 0; c < nc; ++c)
      if (cases[c].name == name) return int(c);
    return -1;
  };
  for (std::size_t r = 0; r < rows.size(); ++r) {
    for (const char* ss : {"ss3", "ss4"}) {
      const int h = index_of(std::string(ss) + "_head"), b = index_of(std::string(ss) + "_beam");
      if (h >= 0 && b >= 0)
        claim("beam seas harder than head (" + rows[r].label + ")", std::string(ss),
              less(pub(r, h), pub(r, b)), less(rep(r, h), rep(r, b)), less(ens(r, h), ens(r, b)));
    }
    for (const char* hd : {"head", "beam"}) {
      const int a = index_of(std::string("ss3_") + hd), b = index_of(std::string("ss4_") + hd);
      if (a >= 0 && b >= 0)
        claim("sea state 4 harder than 3 (" + rows[r].label + ")", hd, less(pub(r, a), pub(r, b)),
              less(rep(r, a), rep(r, b)), less(ens(r, a), ens(r, b)));
    }
  }
  // Optimisation lowers the RMS: the thesis's Tables 15-17 print initial and optimised RMS.
  auto lowers = [&](const periscope::OptimisedDesign& od) -> std::optional<bool> {
    if (!od.optimised_report.ok() || !od.initial_report.ok()) return std::nullopt;
    return less(od.optimised_metrics.rms_error_ft, od.initial_metrics.rms_error_ft);
  };
  // Over the realisations, paired: the mean of RMS(optimised) / RMS(initial) below 1.
  auto lowers_ens = [&](std::size_t r, std::size_t c) -> std::optional<bool> {
    if (!spread || !cells[r * nc + c].initial_spread) return std::nullopt;
    const periscope::Spread q = periscope::PairedRmsRatio(*cells[r * nc + c].initial_spread,
                                                          *cells[r * nc + c].optimised_spread);
    if (q.n == 0) return std::nullopt;
    return q.mean < 1.0;
  };
  const char* tables[] = {"table15", "table16", "table17"};
  for (int k = 0; k < kVariants; ++k)
    for (std::size_t c = 0; c < nc; ++c) {
      const std::string base = std::string(tables[k]) + ".";
      const compare::Printed p0 = ref.Number(base + "initial.rms_error_ft." + cases[c].name);
      const compare::Printed p1 = ref.Number(base + "optimized.rms_error_ft." + cases[c].name);
      claim(std::string("optimisation lowers the RMS error (") + rows[SlidingModeRow(k)].label + ")",
            cases[c].name,
            p0.present && p1.present ? std::optional<bool>(p1.value < p0.value) : std::nullopt,
            lowers(at(SlidingModeRow(k), c)), lowers_ens(SlidingModeRow(k), c));
    }
  // The full-state rows print no initial RMS: whether their optimisation helped is only a check
  // of the pipeline itself.
  for (int k = 0; k < kVariants; ++k)
    for (std::size_t c = 0; c < nc; ++c)
      self_check("optimisation lowers the RMS error (" + rows[FullStateRow(k)].label + ", rebuilt)",
                 cases[c].name, lowers(at(FullStateRow(k), c)));
  const double mean_tol_ft = sc.mean_depth_tolerance_ft;
  for (int k = 1; k < kVariants; ++k)
    for (std::size_t c = 0; c < nc; ++c) {
      const std::string key = std::string(tables[k]) + ".optimized.mean_depth_ft." + cases[c].name;
      const compare::Printed p = ref.Has(key) ? ref.Number(key) : compare::Printed{};
      const periscope::OptimisedDesign& od = at(SlidingModeRow(k), c);
      const double z_cmd = sc.sources[k].setup.reporting.z_cmd_ft;
      std::optional<bool> repro;
      if (od.optimised_report.ok())
        repro = std::abs(od.optimised_metrics.mean_depth_ft - z_cmd) <= mean_tol_ft;
      std::optional<bool> repro_ens;
      if (spread && cells[SlidingModeRow(k) * nc + c].optimised_spread->mean_depth_ft.n)
        repro_ens = std::abs(cells[SlidingModeRow(k) * nc + c].optimised_spread->mean_depth_ft.mean - z_cmd) <=
                    mean_tol_ft;
      claim("mean depth error removed, abs(mean - command) <= " + FormatNumber(mean_tol_ft, 2) +
                " ft (" + rows[SlidingModeRow(k)].label + ")",
            cases[c].name,
            p.present ? std::optional<bool>(std::abs(p.value - z_cmd) <= mean_tol_ft) : std::nullopt,
            repro, repro_ens);
    }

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
     << t.Markdown() << "\n";
  if (spread)
    md << "## Over " << m << " realisations of each case's sea\n\n"
       << "The same optimised designs again in " << m << " realisations of their case's sea (seeds s + "
       << sc.spread.seed_stride << " j, member 0 the realisation they were optimised in; realisation_spread.h), "
          "reporting protocol: mean +- sd of the RMS error over the realisations that ran; factor = mean / "
          "published. One 300-s realisation is a sample; these means are the reproduction's expectation.\n\n"
       << st.Markdown() << "\n";
  md << "## The chapter's claims, case by case\n\n"
     << "Calibration mode of the sea (calibration.h): `" << periscope::ToString(sc.sea.calibration_mode)
     << "`" << CalibrationModeWords(sc.sea.calibration_mode) << ".\n\n"
     << "A claim holds in the thesis when the published numbers satisfy it, in the reproduction when the "
        "reproduced ones do. \"Mean depth error removed\" is |mean - command| <= "
     << mean_tol_ft << " ft for the sliding mode feedforward and integral rows (Tables 16-17).\n\n"
     << claims.Markdown() << "\n" << one.agree << " of " << one.total << " checks agree; " << one.not_checked
     << " not checked (a published cell unreadable in the OCR, or a failed solve); " << self_checks
     << " self-checks of the rebuilt full-state rows are listed but not counted.\n";
  if (spread)
    md << "\nOver the " << m << " realisations (the means of the RMS and of the mean depth; \"optimisation "
          "lowers\" from the mean of the paired ratio optimised / initial): "
       << ens_count.agree << " of " << ens_count.total << " checks agree; " << ens_count.not_checked << " not checked.\n";
  nlohmann::json verdict_json;
  md << "\n" << ProtocolVerdicts(s, sc, ref, rows, cells, session, &verdict_json);
  if (!verdict_json.is_null()) out.result["protocol_verdict"] = verdict_json;
  out.title = s.name + ": Table 18, optimised RMS depth error, sliding mode vs full-state feedback";
  out.markdown = md.str();
  out.result["comparison"] = {{"rows", jrows}, {"claims_agree", one.agree}, {"claims_checked", one.total},
                              {"calibration_mode", periscope::ToString(sc.sea.calibration_mode)}};
  if (spread)
    out.result["comparison"]["over_realisations"] = {{"realisations", m},
                                                     {"seed_stride", sc.spread.seed_stride},
                                                     {"claims_agree", ens_count.agree},
                                                     {"claims_checked", ens_count.total}};
  out.cells_compared = one.total;
  out.cells_exceeding = one.total - one.agree;
  out.summary = std::to_string(one.agree) + "/" + std::to_string(one.total) + " claim checks agree" +
                (spread ? " (" + std::to_string(ens_count.agree) + "/" + std::to_string(ens_count.total) + " over " +
                              std::to_string(m) + " realisations)"
                        : std::string()) +
                "; ss3_head RMS " +
                "basic SMC " + FormatNumber(rep(1, 0), 3) + " (published " + published(1, 0).text +
                "), full state " + FormatNumber(rep(0, 0), 3) + " (" + published(0, 0).text + ")";
  return out;
}

}  // namespace smc::runner
