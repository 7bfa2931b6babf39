// Tables 15-17 (one scheme optimised in each of the four sea cases, Eq. 220-221, 228-229,
// 233-234) and Figures 37-39 (the optimised responses in sea state 3 head seas). The sea of
// each case is the rebuilt wave model (Chapter III not in the seed) with the scales calibrated
// on the Table 15 initial design; each calibration and each optimisation is computed once per
// command in its periscope::Session (session.h), so the tables, Table 18 and the figures share them.
#include <cmath>
#include <numbers>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "pipeline/common/parallel_map.h"
#include "pipeline/common/units.h"
#include "pipeline/compare/cells.h"
#include "pipeline/compare/reference.h"
#include "pipeline/periscope/optimise_design.h"
#include "pipeline/periscope/realisation_spread.h"
#include "pipeline/periscope/table_study.h"
#include "pipeline/periscope/table_study_report.h"
#include "pipeline/render/figure.h"
#include "pipeline/report/markdown.h"
#include "pipeline/runner/cli_outcome.h"
#include "pipeline/runner/diagram_job.h"
#include "pipeline/studies/full_study_report.h"
#include "pipeline/runner/job.h"
#include "pipeline/report/samples_csv.h"
#include "pipeline/report/matrix_json.h"
#include "pipeline/studies/replicate_report.h"
#include "pipeline/studies/search_report.h"
#include "pipeline/studies/sea_score_report.h"
#include "pipeline/scenario/sea_study_spec.h"
#include "pipeline/studies/spread_report.h"
#include "pipeline/scenario/optimisation_spec.h"
#include "pipeline/scenario/periscope_spec.h"
#include "pipeline/scenario/study_spec.h"

namespace smc::runner {
using report::Eigen;
using report::JsonNumber;
using report::Rows;
using report::PeriscopeSamplesCsv;
using report::Scaled;
using studies::FullStudy;
using studies::FullStudyCase;
using studies::FullStudyCaseMarkdown;
using studies::HeldControlIntegratorWords;
using studies::OptimiserWords;
using studies::OptionalFullStudy;
using studies::OutOfSampleMarkdown;
using studies::ReplicateMarkdown;
using studies::ReplicatesCsvHeader;
using studies::ReplicatesCsvRows;
using studies::SearchProtocolJson;
using studies::SpreadJson;
using studies::SpreadText;
using studies::SqpStudyCaseMarkdown;
using studies::TraceCsvHeader;
using studies::TraceCsvRows;
namespace {

using compare::FormatNumber;
using periscope::Scheme;
using periscope::ObjectiveWords;
using periscope::PublishedCells;
using periscope::SchemeWords;
using periscope::MetricsJson;
using periscope::SpreadMarkdown;
using CaseRun = periscope::TableCaseResult;
constexpr double kDeg = units::kRadToDeg;

nlohmann::json DesignJson(const periscope::Design& d) {
  nlohmann::json j = {{"scheme", periscope::ToString(d.scheme)},
                      {"H_F_klb", {d.trim.heavy_klb, d.trim.shift_aft_klb}}};
  if (periscope::IsSlidingMode(d.scheme)) {
    j["S_lower"] = Rows(d.S_lower);
    j["eta"] = {d.eta(0), d.eta(1)};
    j["phi"] = {d.phi(0), d.phi(1)};
  } else {
    j["log10_Q"] = d.log10_Q;
    j["R_diag"] = {d.R_diag(0), d.R_diag(1)};
  }
  if (periscope::HasFeedforward(d.scheme)) j["w_co_rad_s"] = d.w_co_rad_s;
  const auto names = periscope::VariableNames(d.scheme);
  const auto x = periscope::ToVector(d);
  for (std::size_t i = 0; i < names.size(); ++i) j["variables"][names[i]] = x[i];
  return j;
}

nlohmann::json EvaluatedJson(const periscope::Design& d, const periscope::Evaluation& e,
                             const periscope::ErrorMetrics& m) {
  nlohmann::json j = {{"design", DesignJson(d)},
                      {"status", periscope::ToString(e.status)},
                      {"message", e.message},
                      {"metrics", MetricsJson(m)},
                      {"eigenvalues", Eigen(e.eigenvalues)},
                      {"max_real_eigenvalue", e.max_real_eigenvalue},
                      {"K_T", Rows(e.K.transpose())},
                      {"max_abs_theta_deg", e.max_abs_theta_deg},
                      {"max_abs_plane_rad", e.max_abs_plane_rad},
                      {"plane_saturation_fraction", JsonNumber(e.plane_saturation_fraction)}};
  if (e.S.size()) j["S"] = Rows(e.S);
  if (e.Ks.size()) j["Ks"] = Rows(e.Ks);
  if (e.feedforward_gain.size()) j["feedforward_gain"] = Rows(e.feedforward_gain);
  return j;
}

nlohmann::json CalibrationJson(const periscope::CalibrationResult& c,
                               const periscope::Protocol& p) {
  return {{"converged", c.ok()},
          {"status", periscope::ToString(c.status)},
          {"message", c.message},
          {"case", c.case_name},
          {"inputs",
           {{"design", DesignJson(c.design)},
            {"target", {{"mean_depth_ft", c.target.mean_depth_ft},
                        {"rms_about_mean_ft", c.target.rms_about_mean_ft}}},
            {"tolerance_ft", {{"mean", c.options.mean_tolerance_ft}, {"rms", c.options.rms_tolerance_ft}}},
            {"protocol", {{"z_cmd_ft", p.z_cmd_ft}, {"settle_s", p.settle_s}, {"t_end_s", p.t_end_s},
                          {"rtol", p.rtol}, {"sample_dt_s", p.sample_dt_s}}}}},
          {"first_order_scale", c.scales.first_order},
          {"suction_scale", c.scales.suction},
          {"achieved", {{"mean_depth_ft", c.achieved_mean_depth_ft},
                        {"rms_about_mean_ft", c.achieved_rms_about_mean_ft}}},
          {"evaluations", c.evaluations}};
}

nlohmann::json OptimiserJson(const periscope::OptimisedDesign& od, double E) {
  const opt::Result& r = od.optimiser;
  nlohmann::json vars = nlohmann::json::array();
  for (const auto& v : od.variables)
    vars.push_back({{"name", v.name}, {"initial", v.initial}, {"scale", v.scale},
                    {"lower", v.lower ? nlohmann::json(*v.lower) : nlohmann::json(nullptr)},
                    {"upper", v.upper ? nlohmann::json(*v.upper) : nlohmann::json(nullptr)}});
  return {{"status", r.nlopt_status},
          {"converged", r.ok()},
          {"message", r.message},
          {"evaluations", r.evaluations},
          {"failed_evaluations", r.failed_evaluations},
          {"chosen", r.chosen},
          {"feasible", r.feasible},
          {"objective_initial_search", r.initial_value},
          {"objective_best_search", r.value},
          {"variables", vars},
          {"constraint", {{"max_real_eigenvalue_below", E}, {"met", od.constraint_met},
                          {"flag", od.flag}}}};
}

// The integrator the runs of `sea` use: the sea structure's control hold (H4, sea_structure.h)
// replaces the adaptive Dormand-Prince and its rtol by fixed Runge-Kutta 4 steps.
std::string IntegratorWords(const periscope::Protocol& p, const scenario::SeaSpec& sea) {
  const double hold_s = sea.cases.empty() ? 0.0 : sea.cases.front().structure.control_hold_s;
  std::ostringstream o;
  if (hold_s > 0.0) {
    o << HeldControlIntegratorWords(hold_s);
  } else {
    o << "Dormand-Prince rtol " << p.rtol << ", max step " << p.max_step_s << " s";
  }
  return o.str();
}

std::string ProtocolWords(const periscope::Protocol& p, const scenario::SeaSpec& sea) {
  std::ostringstream o;
  o << "command " << p.z_cmd_ft << " ft, start "
    << (p.start == periscope::StartCondition::kTrimmed ? "trimmed (linear closed-loop steady state)"
                                                       : "at rest at the command")
    << ", transient 0-" << p.settle_s << " s not counted, window " << p.settle_s << "-" << p.t_end_s
    << " s sampled every " << p.sample_dt_s << " s, " << IntegratorWords(p, sea);
  return o.str();
}

// What the case's studies add: the realisation spread, the replicate searches and the
// committed full-size studies (their JSON into `spread_json` and `replicate_json`).
std::string StudyMarkdown(const scenario::OptimisationScenario& o, const CaseRun& r,
                          const periscope::CalibrationCount& calibration, const PublishedCells& pi, const PublishedCells& po,
                          const std::optional<FullStudy>& full_study,
                          const std::optional<FullStudy>& full_study_sqp, nlohmann::json& spread_json,
                          nlohmann::json& replicate_json) {
  std::ostringstream md;
  if (r.spreads) md << SpreadMarkdown(r, pi, po, &spread_json);
  const double printed_ratio = r.published_ratio;
  if (r.replicates) {
    md << ReplicateMarkdown(*r.replicates, printed_ratio, *r.replicate_verdict, calibration, &replicate_json);
    if (r.out_of_sample)
      md << OutOfSampleMarkdown(*r.out_of_sample, printed_ratio, &replicate_json["out_of_sample_best_seen"]);
  }
  if (const FullStudyCase* fc = full_study ? full_study->Find(r.case_name) : nullptr)  // studies/full_study.h
    md << FullStudyCaseMarkdown(*full_study, *fc, &replicate_json["full_study"]);
  else if (!o.full_study.empty() && !full_study)
    md << "\n- The full-size study named by `replicates.full_study` (`" << o.full_study
       << "`) is not in this checkout: no verdict from it here.\n";
  md << SqpStudyCaseMarkdown(full_study, full_study_sqp, o.full_study_sqp, r.case_name, &replicate_json);
  md << "\n";
  return md.str();
}

nlohmann::json CaseJson(const scenario::OptimisationScenario& o, const periscope::Case& sea,
                        const CaseRun& r, nlohmann::json spread_json, nlohmann::json replicate_json) {
  const periscope::OptimisedDesign& od = *r.optimum.optimum;
  return {{"case", r.case_name},
          {"sea", {{"components", sea.realisation.components}, {"seed", sea.realisation.seed},
                   {"sea_state", sea.sea_state}, {"heading_deg", sea.heading_deg}}},
          {"calibration", CalibrationJson(*r.optimum.calibration, o.sea.calibration_protocol)},
          {"calibration_mode", periscope::ToString(o.sea.calibration_mode)},
          {"initial", EvaluatedJson(od.initial, od.initial_report, od.initial_metrics)},
          {"optimised", EvaluatedJson(od.optimised, od.optimised_report, od.optimised_metrics)},
          {"optimiser", OptimiserJson(od, o.setup.max_real_eigenvalue)},
          {"search_protocol", SearchProtocolJson(od, o.setup)},
          {"printed_optimised_in_rebuilt_sea",
           r.printed ? EvaluatedJson(r.printed->design, r.printed->evaluation, r.printed->metrics)
                     : nlohmann::json(nullptr)},
          {"printed_optimised_beats_initial", r.printed && r.printed->beats_initial()},
          {"realisation_spread", std::move(spread_json)},
          {"replicates", std::move(replicate_json)},
          {"labels", {{"initial_mean_and_rms", r.calibrated_on_initial ? "calibrated" : "prediction"},
                      {"everything_else", "prediction"}}}};
}

// The search: scheme, objective, constraint, optimiser, scaled variables.
std::string SearchParagraph(const scenario::OptimisationScenario& o) {
  std::ostringstream p;
  p << "Scheme `" << periscope::ToString(o.scheme) << "`; objective: " << ObjectiveWords(o.setup.objective)
    << "; constraint max Re(eig(A22 - A21 S2^T)) < E = " << o.setup.max_real_eigenvalue
    << "; " << OptimiserWords(o.setup) << ", at most " << o.setup.options.max_evaluations
    << " evaluations, initial trust radius " << o.setup.options.initial_step_scaled
    << " in scaled variables, xtol " << o.setup.options.xtol_rel_scaled
    << ". Scaled variables (optimise_design.h): S theta row 0.25 max(|x0|, 0.05), z row 0.25 max(|x0|, 0.01), "
       "zI row 0.25 max(|x0|, 0.001), eta 0.01, H and F 1 klb, w_co 0.05 rad/s.\n\n";
  return p.str();
}

// The table's opening prose: the search, then protocols, labels, rebuilt parts.
std::string HeadMarkdown(const scenario::Scenario& s, const scenario::OptimisationScenario& o,
                         bool all_better) {
  std::ostringstream head;
  head << SearchParagraph(o)
       << "- Search protocol: " << ProtocolWords(o.setup.search, o.sea) << ".\n"
       << "- Every evaluation of each search (index, seed of its realisation, design, RMS, mean depth, "
          "feasibility, status; the best feasible one seen marked) is in `evaluations.csv`.\n"
       << "- Reporting protocol (all numbers below): " << ProtocolWords(o.setup.reporting, o.sea) << ".\n"
       << "- Initial designs: the printed initial values of Table " << o.table
       << ", declared in the scenario file. Published columns from the reference file.\n"
       << periscope::CalibrationLabelsLine(o.sea.calibration_mode)
       << "- Rebuilt parts (not in the seed): the wave model (Chapter III, docs/rebuilt.md), the "
          "trim model and the lever arm of F (" << s.model.trim_shift_lever_ft
       << " ft, models file), and the full-state controllers of Table 18 (Chapter IV).\n"
       << "- Row \"planes at their limit\": the share of the evaluation window with a plane at |delta| = delta_max "
          "(a diagnostic, not printed in the thesis). Near 100 % the law is bang-bang: the equivalent control "
          "K = -(S^T B)^-1 S^T A of the printed surfaces is stiff (the printed K^T w row, about 40 / -25, turns "
          "0.01 ft/s of heave velocity into 0.4 rad of bow plane), so the RMS comes from the saturated, "
          "nonlinear motion rather than from the linear wave response.\n"
       << (o.spread.realisations > 0
               ? "- Realisation spread (after each case): the printed initial, the pipeline's optimised and "
                 "the printed optimised designs again in " + std::to_string(o.spread.realisations) +
                     " realisations of the case's sea (seeds s + " + std::to_string(o.spread.seed_stride) +
                     " j), compared realisation by realisation; one 300-s realisation is a sample, and this "
                     "shows how far a published number can sit from its expectation.\n"
               : std::string())
       << "- The column \"printed optimised in rebuilt sea\" evaluates the thesis's optimised design in "
          "the rebuilt sea. "
       << (all_better ? "In every case it beats the printed initial design there.\n"
                      : "Where it does not beat the printed initial design (noted per case), the rebuilt "
                        "sea differs from the thesis's in a way that matters for the optimum.\n")
       << "\n";
  return head.str();
}

nlohmann::json OptimisationJson(const scenario::OptimisationScenario& o, nlohmann::json cases) {
  return {{"table", o.table}, {"scheme", periscope::ToString(o.scheme)},
          {"objective", periscope::ToString(o.setup.objective)},
          {"max_real_eigenvalue_below", o.setup.max_real_eigenvalue},
          {"cases", std::move(cases)}};
}

JobOutput TableJob(const scenario::Scenario& s, const scenario::OptimisationScenario& o,
                   periscope::Session& session) {
  JobOutput out;
  const std::string table = "table" + std::to_string(o.table);
  const compare::Reference& ref = s.reference();  // parsed once, at load
  // The committed full-size replicate studies the scenario names (studies/full_study.h; docs/periscope_depth.md).
  const std::optional<FullStudy> full_study = OptionalFullStudy(o.full_study, s.name);
  const std::optional<FullStudy> full_study_sqp = OptionalFullStudy(o.full_study_sqp, s.name);  // items 5, 7
  const periscope::TableStudy study = periscope::RunTableStudy(s.model, scenario::TableStudyOf(o, &ref), session);
  std::ostringstream md;
  nlohmann::json cases = nlohmann::json::array();
  std::string summary, trace_csv = TraceCsvHeader(periscope::VariableNames(o.scheme));
  std::string replicates_csv = ReplicatesCsvHeader();
  for (std::size_t i = 0; i < study.cases.size(); ++i) {
    const CaseRun& r = study.cases[i];
    const periscope::OptimisedDesign& od = *r.optimum.optimum;
    const std::string& c = r.case_name;
    const PublishedCells pi{&ref, table + ".initial.", c}, po{&ref, table + ".optimized.", c};
    NoteCalibration(out, *r.optimum.calibration);
    if (!od.optimised_report.ok()) out.solver_failures = true;
    nlohmann::json spread_json = nullptr, replicate_json = nullptr;
    md << "## " << c << "\n\n" << periscope::CaseTable(o.scheme, r, pi, po).Markdown() << "\n"
       << periscope::SearchLines(o.setup.max_real_eigenvalue, o.sea.calibration_mode, o.sea.cases[i], r)
       << periscope::PrintedVerdictLine(r)
       << StudyMarkdown(o, r, study.calibration, pi, po, full_study, full_study_sqp, spread_json, replicate_json);
    if (r.replicates) replicates_csv += ReplicatesCsvRows(o.table, *r.replicates);
    cases.push_back(CaseJson(o, o.sea.cases[i], r, spread_json, replicate_json));
    trace_csv += TraceCsvRows(c, 0, od, opt::ToString(o.setup.options.algorithm));
    summary += (summary.empty() ? "" : "; ") + periscope::CaseSummary(r, pi, po);
  }
  out.title = s.name + ": Table " + std::to_string(o.table) + ", optimised " + SchemeWords(o.scheme);
  out.markdown = HeadMarkdown(s, o, study.printed_beats_initial_everywhere) + SeaScoreSection(s, o.sea, o.threads, false, session, out) + md.str();
  out.files.Add("evaluations.csv", trace_csv);
  if (o.replicates.replicates > 0) out.files.Add("replicates.csv", replicates_csv);
  out.result["optimisation"] = OptimisationJson(o, std::move(cases));
  out.summary = summary;
  return out;
}

// Figures 37-39: depth with its command, and the two planes (deg), against time.
render::FigureSpec OptimisedResponseFigure(const scenario::OptimisationScenario& o,
                                           const std::string& what, const sim::Samples& smp) {
  render::FigureSpec f;
  f.title = "Figure " + std::to_string(o.figure) + ". Optimised " + what +
            ", sea state 3 head seas (rebuilt waves)";
  f.rows = 2;
  f.cols = 1;
  render::Panel depth;
  depth.title = "Depth (commanded dashed)";
  depth.x.title = "Time (s)";
  depth.y.title = "Depth z (ft)";
  depth.y.reversed = true;
  depth.series.push_back({"depth z", smp.t_s, smp.z_ft, false});
  depth.series.push_back({"commanded depth", smp.t_s, smp.z_cmd_ft, true});
  render::Panel planes;
  planes.title = "Planes";
  planes.x.title = "Time (s)";
  planes.y.title = "Plane angle (deg)";
  planes.series.push_back({"bow", smp.t_s, Scaled(smp.delta_bow_rad, kDeg), false});
  planes.series.push_back({"stern", smp.t_s, Scaled(smp.delta_stern_rad, kDeg), true});
  f.panels = {depth, planes};
  return f;
}

// The figure's prose: which design, at which protocol, and its numbers over the window.
std::string OptimisedFigureMarkdown(const scenario::OptimisationScenario& o, const std::string& fig,
                                    const periscope::ErrorMetrics& m, const periscope::OptimisedDesign& od,
                                    const periscope::Evaluation& e) {
  std::ostringstream md;
  md << "![](" << fig << ".png)\n\n"
     << "The optimised design of `" << o.source_file << "` in case " << o.figure_case
     << " (computed once per command and shared with that table), run at the reporting protocol: "
     << ProtocolWords(o.setup.reporting, o.sea) << ". Over the window: mean depth " << FormatNumber(m.mean_depth_ft, 2)
     << " ft, RMS error " << FormatNumber(m.rms_error_ft, 3) << " ft, max error "
     << FormatNumber(m.max_error_ft, 2) << " ft (" << ObjectiveWords(o.setup.objective)
     << "; predictions). A plane is at its limit in " << FormatNumber(100 * e.plane_saturation_fraction, 3)
     << " % of the window's samples. Optimiser "
     << od.optimiser.nlopt_status << ", " << od.optimiser.evaluations << " evaluations. Data in " << fig
     << ".csv (theta in deg, q rad/s, planes rad). Waves: the rebuilt model (Chapter III not in the seed), "
     << periscope::FigureSeaWords(o.sea.calibration_mode) << ".\n";
  return md.str();
}

JobOutput FigureJob(const scenario::Scenario& s, const scenario::OptimisationScenario& o,
                    periscope::Session& session) {
  JobOutput out;
  const std::string fig = "figure" + std::to_string(o.figure);
  const periscope::OptimisedResponse run =
      periscope::RunOptimisedResponse(s.model, scenario::TableStudyOf(o, nullptr), o.figure_case, session);
  const periscope::OptimisedDesign& od = *run.optimum.optimum;
  const periscope::Evaluation& e = run.evaluation;
  const std::string what = SchemeWords(o.scheme);
  out.title = s.name + ": Figure " + std::to_string(o.figure) + ", optimised " + what + ", " + o.figure_case;
  out.result["figure"] = {{"figure", o.figure}, {"case", o.figure_case},
                          {"scheme", periscope::ToString(o.scheme)},
                          {"optimised", EvaluatedJson(od.optimised, e, run.metrics)},
                          {"optimiser", OptimiserJson(od, o.setup.max_real_eigenvalue)},
                          {"calibration", CalibrationJson(*run.optimum.calibration, o.sea.calibration_protocol)}};
  if (!e.samples || !e.ok()) {
    out.solver_failures = true;
    out.summary = fig + ": the optimised design failed at the reporting protocol: " + e.message;
    out.markdown = out.summary + "\n";
    return out;
  }
  const sim::Samples& smp = *e.samples;
  const render::FigureSpec f = OptimisedResponseFigure(o, what, smp);
  out.files.Add(fig + ".png", render::EncodePng(render::RenderFigure(f)));
  out.files.Add(fig + ".csv", PeriscopeSamplesCsv(smp, false));
  out.figures = {fig + ".png"};
  const periscope::ErrorMetrics& m = run.metrics;
  out.markdown = OptimisedFigureMarkdown(o, fig, m, od, e);
  if (o.full_sea) {  // the figure's table's whole sea (docs/sea_study.md)
    const std::string score_md = SeaScoreSection(s, *o.full_sea, o.threads, false, session, out);
    if (!score_md.empty()) out.markdown += "\n" + score_md;
  }
  AddLoopDiagram(out, run.scheme.problem, s.name);
  out.summary = fig + ": " + o.figure_case + " RMS " + FormatNumber(m.rms_error_ft, 3) + " ft, mean " +
                FormatNumber(m.mean_depth_ft, 2) + " ft (" + od.optimiser.nlopt_status + ")";
  return out;
}

}  // namespace

JobOutput RunOptimisation(const scenario::Scenario& s, const scenario::OptimisationScenario& o,
                          periscope::Session& session) {
  return o.figure ? FigureJob(s, o, session) : TableJob(s, o, session);
}

}  // namespace smc::runner
