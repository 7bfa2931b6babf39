// smc_bench (make bench): process time of each stage against the targets of the
// issues, timed through the stages' own entry points (the runner, which turns their results
// into reports, is not linked; whole reports are timed as processes, whole_process.h).
// Timing lives here, never in tests. Each item is repeated and the mean
// process time (CPU of all threads, getrusage) and wall time per repetition are printed.
// An item is judged on its CPU time (what the machine's load distorts least), except
// those whose work is spread over threads for the user's wait (drawing, PNG encoding):
// they are judged on their wall time.
#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <cstdio>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "pipeline/bench/wave_ensemble.h"
#include "pipeline/bench/whole_process.h"
#include "pipeline/design/law_builder.h"
#include "pipeline/ensemble/ensemble.h"
#include "pipeline/ensemble/aggregate.h"
#include "pipeline/periscope/comparison_study.h"
#include "pipeline/periscope/replicates.h"
#include "pipeline/periscope/table_study.h"
#include "pipeline/render/figure.h"
#include "pipeline/report/provenance.h"
#include "pipeline/response/response.h"
#include "pipeline/scenario/control_laws_spec.h"
#include "pipeline/scenario/ensemble_spec.h"
#include "pipeline/scenario/optimisation_spec.h"
#include "pipeline/scenario/steady_state_spec.h"
#include "pipeline/scenario/study_spec.h"
#include "pipeline/steady_state/rounding.h"
#include "pipeline/steady_state/steady_state.h"

using namespace smc;

namespace {

double ProcessSeconds() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_utime.tv_sec + u.ru_stime.tv_sec + 1e-6 * (u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

struct Item {
  std::string name;
  double target_ms;
  int repetitions;
  std::function<std::string()> run;  // returns a detail for the line
  bool judged_on_wall = false;        // the target is a wall time (work spread over threads)
};

scenario::Scenario Load(const std::string& name) {
  return scenario::LoadScenario(std::string(SMC_SOURCE_ROOT) + "/scenarios/" + name + ".yaml");
}

steady::Request SteadyRequest(const scenario::Scenario& s) {
  const scenario::SteadyStateSpec& ss = s.Spec<scenario::SteadyStateSpec>();
  design::LawRequest lr = ss.controller.law;
  lr.eta.assign(1, 1.0);
  const design::BuiltLaw b = design::BuildLaw(s.model, lr);
  return steady::Request{s.model, b.law, ss.disturbance.F_d_ft_s2, ss.disturbance.M_d_rad_s2,
                         ss.eta_over_eta_crit, ss.as_printed_sign_sigma};
}

std::string SteadyStateOnly(const scenario::Scenario& s) {
  const steady::Result r = steady::SolveAll(SteadyRequest(s));
  return std::to_string(r.rows.size()) + " rows (as printed, consistent, linear)";
}

// The rounding intervals of the as-printed cells (Tables 13-14), on two threads as the report.
std::string RoundingOnly(const scenario::Scenario& s) {
  const steady::Request rq = SteadyRequest(s);
  const steady::PrintedText text = steady::ReadPrintedText(s.model_file, s.file);
  const steady::RoundingResult r = steady::RoundingIntervals(
      rq, steady::Mode::kAsPrinted, steady::RoundedCoefficients(text, rq.law.planes.at(0)), 2);
  return std::to_string(r.coefficients) + " coefficients moved" + (r.ok ? "" : ": " + r.status);
}

// Every law of the control-laws scenario designed by Utkin's method (design/law_builder.h).
std::string LawsOnly(const scenario::Scenario& s) {
  int built = 0;
  const scenario::ControlLawsSpec& spec = s.Spec<scenario::ControlLawsSpec>();
  for (const scenario::DesignCase& d : spec.designs) built += design::BuildLaw(s.model, d.law).ok;
  return std::to_string(built) + " of " + std::to_string(spec.designs.size()) + " laws built";
}

// " case:STATUS/evaluations" for every optimisation of a study.
std::string OptimiserDetail(const periscope::OptimisedDesign& od, const std::string& name) {
  return " " + name + ":" + od.optimiser.nlopt_status.substr(6) + "/" + std::to_string(od.optimiser.evaluations);
}

// A table's study (periscope/table_study.h) without its replicate searches (timed below).
std::string TableStudyOnly(const scenario::Scenario& sc, periscope::Session& session) {
  scenario::OptimisationScenario o = sc.Spec<scenario::OptimisationScenario>();
  o.replicates.replicates = 0;
  const periscope::TableStudy study =
      periscope::RunTableStudy(sc.model, scenario::TableStudyOf(o, &sc.reference()), session);
  std::string d;
  for (const periscope::TableCaseResult& c : study.cases) d += OptimiserDetail(*c.optimum.optimum, c.case_name);
  return d;
}

// Table 18's study (periscope/comparison_study.h) without the protocol verdicts; the detail
// lists the full-state optimisations (the sliding mode ones are the tables').
std::string ComparisonStudyOnly(const scenario::Scenario& sc, periscope::Session& session) {
  scenario::SummaryScenario m = sc.Spec<scenario::SummaryScenario>();
  m.protocol_verdict = false;
  const std::vector<scenario::Table18Row> rows = scenario::Table18Rows(sc, m);
  const periscope::ComparisonStudy study =
      periscope::RunComparisonStudy(sc.model, scenario::ComparisonStudyOf(m, sc.reference(), rows), session);
  std::string d;
  for (int k = 0; k < scenario::kTable18Variants; ++k)
    for (std::size_t c = 0; c < m.sea.cases.size(); ++c)
      d += OptimiserDetail(*study.at(scenario::Table18FullStateRow(k), c).optimum.optimum,
                           rows[scenario::Table18FullStateRow(k)].key + "." + m.sea.cases[c].name);
  return d;
}

// What the items read, loaded once outside the timings and alive while they run.
struct BenchInputs {
  scenario::Scenario t13 = Load("table13"), t14 = Load("table14"), laws = Load("control_laws");
  std::vector<scenario::Scenario> figures;
  response::PreparedFigure f28;
  sim::IntegratorOptions opts1000;
  const sim::Problem* p1000 = nullptr;
  render::FigureSpec f28_figure;
  render::Image f28_image;
  // One session for the whole bench, as for one `smc_repro reproduce` (periscope/session.h).
  periscope::Session session;
  scenario::Scenario stern = Load("robustness_stern");
  scenario::EnsembleSpec stern_spec;
  std::optional<ensemble::PreparedEnsemble> stern_e;
  std::vector<ensemble::MemberResult> stern_members;
  std::vector<double> stern_walls;
};

void LoadFigureInputs(BenchInputs& in) {
  for (const char* f : {"figure28", "figure29", "figure30", "figure31", "figure32", "figure33"})
    in.figures.push_back(Load(f));
  // One 1000-s stern-plane run at rtol 1e-6: Figure 28's eta/eta_crit = 2 run, lengthened.
  in.f28 = response::PrepareFigure(in.figures[0]);
  in.opts1000.t_end_s = 1000.0;
  in.opts1000.rtol = 1e-6;
  in.opts1000.atol = 1e-8;
  in.opts1000.sample_dt_s = 1000.0;
  for (const auto& r : in.f28.runs)
    if (r.spec.eta_over_eta_crit == 2.0) in.p1000 = &r.problem;
  in.f28_figure = response::PathFigure(in.f28, response::SimulateFigure(in.f28));
  in.f28_image = render::RenderFigure(in.f28_figure);  // loads OSMesa, outside the timings
}

void AddStageItems(BenchInputs& in, std::vector<Item>& items) {
  items.push_back({"table13 steady states (stage)", 20, 50, [&in] { return SteadyStateOnly(in.t13); }});
  items.push_back({"table14 steady states (stage)", 20, 50, [&in] { return SteadyStateOnly(in.t14); }});
  items.push_back({"table13 rounding intervals (stage)", 20, 20, [&in] { return RoundingOnly(in.t13); }});
  items.push_back({"table14 rounding intervals (stage)", 20, 20, [&in] { return RoundingOnly(in.t14); }});
  items.push_back({"control laws (stage)", 20, 20, [&in] { return LawsOnly(in.laws); }});
  items.push_back({"one 1000-s stern-plane run, rtol 1e-6", 1, 200, [&in] {
                     const sim::SimulationResult r = sim::Simulate(*in.p1000, in.opts1000);
                     return std::string(sim::ToString(r.status)) + ", " + std::to_string(r.rhs_evaluations) +
                            " rhs evaluations, " + std::to_string(r.steps) + " steps";
                   }});
}

void AddFigureItems(BenchInputs& in, std::vector<Item>& items) {
  // The per-figure cost of drawing (OSMesa context warm: the first figure
  // of a process also pays for loading OSMesa) and of PNG encoding, at most about 10 ms together.
  items.push_back({"figure28 drawing (1600 x 1000, context warm)", 10, 20, [&in] {
                     return std::to_string(render::RenderFigure(in.f28_figure).rgba.size()) + " bytes of RGBA";
                   }, true});
  items.push_back({"figure28 PNG encoding", 10, 20, [&in] {
                     return std::to_string(render::EncodePng(in.f28_image).size()) + " bytes of PNG";
                   }, true});
  for (const auto& fig : in.figures) {
    items.push_back({fig.name + " runs (no rendering)", 300, 10, [&fig] {
                       const response::PreparedFigure p = response::PrepareFigure(fig);
                       std::string d = "rhs evaluations per run:";
                       for (const auto& r : response::SimulateFigure(p)) d += " " + std::to_string(r.result.rhs_evaluations);
                       return d;
                     }});
    items.push_back({fig.name + " runs + drawing + PNG", 300, 3, [&fig] {
                       const response::PreparedFigure p = response::PrepareFigure(fig);
                       const render::FigureSpec f = response::PathFigure(p, response::SimulateFigure(p));
                       return std::to_string(render::EncodePng(render::RenderFigure(f)).size()) + " bytes of PNG";
                     }});
  }
}

void AddTableItems(BenchInputs& in, std::vector<Item>& items) {
  // Tables 15-18: one repetition each (a second would hit the session's optimisations); the
  // detail lists the NLopt status and evaluations of every optimisation.
  for (const char* t : {"table15", "table16", "table17"})
    items.push_back({std::string(t) + " study (first run, no replicates)", 15000, 1,
                     [t, &in] { return TableStudyOnly(Load(t), in.session); }});
  items.push_back({"table18 study (first run, no protocol verdicts)", 15000, 1,
                   [&in] { return ComparisonStudyOnly(Load("table18"), in.session); }});
}

void AddEnsembleItems(BenchInputs& in, std::vector<Item>& items) {
  // Robustness (docs/robustness.md): 10^4 stern-plane members of robustness_stern's first case and design (1000 s
  // each) on 2 threads; the target is 2 s wall on 2 cores, i.e. 4 s of process time. Five
  // runs: the median and the least wall time, the CPU per run and the load average (the
  // machine is shared: wall time above CPU / 2 is other processes' load).
  scenario::EnsembleSpec& stern_spec = in.stern_spec = in.stern.Spec<scenario::EnsembleSpec>();
  stern_spec.plan.cases.resize(1);
  stern_spec.plan.designs.resize(1);
  stern_spec.plan.members = 10000;
  stern_spec.plan.member_critical_gain = false;
  in.stern_e = ensemble::PrepareEnsemble(stern_spec.plan);
  items.push_back({"1e4 stern-plane ensemble members, 2 threads", 4000, 5, [&in] {
                     std::vector<double>& walls = in.stern_walls;
                     const double c0 = ProcessSeconds();
                     const auto w0 = std::chrono::steady_clock::now();
                     in.stern_members = ensemble::RunMembers(*in.stern_e, 0, in.stern_spec.plan.members, 2);
                     walls.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - w0).count());
                     const double cpu = ProcessSeconds() - c0;
                     std::vector<double> w = walls;
                     std::sort(w.begin(), w.end());
                     double load[1] = {0.0};
                     getloadavg(load, 1);
                     char d[256];
                     std::snprintf(d, sizeof d,
                                   "wall median %.3f s, least %.3f s of %zu runs (target 2 s); CPU %.3f s "
                                   "(%.0f members/s/core); load average %.1f; %zu members",
                                   w[w.size() / 2], w.front(), w.size(), cpu, 1e4 / cpu, load[0],
                                   in.stern_members.size());
                     return std::string(d);
                   }});
  // The aggregates of those 10^4 members (bootstrap intervals, quantiles, running means): the
  // ensemble stage's part of what `smc_repro ensemble` adds to the members' own time.
  items.push_back({"1e4 stern-plane members: aggregates (stage)", 1000, 1, [&in] {
                     if (in.stern_members.empty())
                       in.stern_members = ensemble::RunMembers(*in.stern_e, 0, in.stern_spec.plan.members, 2);
                     const auto agg = ensemble::Aggregate(*in.stern_e, in.stern_members, in.stern_spec.within_required_fraction);
                     return std::to_string(agg.size()) + " case aggregates";
                   }});
}

void AddWaveItems(BenchInputs& in, std::vector<Item>& items) {
  // Robustness (docs/robustness.md): periscope-depth members in waves, each in its own sea, Table 15's optimised
  // ss3_head design over the 400-s reporting protocol, on 2 threads: the libm loads of the
  // committed reports, then the declared speed choices of ensemble::PeriscopeSetup
  // (wave_loads: vectorised; sea_redraw: phases, one shared table). 200 members are run and
  // 10^4 projected: the target is 60 s wall for 10^4 on 2 cores, i.e. 2.4 s of process time
  // for these 200.
  struct WaveChoice {
    const char* name;
    bool vectorised, phases_only;
  };
  for (const WaveChoice c : {WaveChoice{"libm loads", false, false}, WaveChoice{"vectorised loads", true, false},
                             WaveChoice{"vectorised, phases only", true, true}})
    items.push_back({std::string("2e2 periscope wave members, ") + c.name + ", 2 threads", 2400, 1, [c, &in] {
                       const scenario::Scenario sc = Load("table15");
                       const scenario::OptimisationScenario& o = sc.Spec<scenario::OptimisationScenario>();
                       const periscope::CaseOptimum opt = in.session.CalibrateAndOptimise(
                           sc.model, o.sea.cases[0], scenario::CaseCalibrationOf(o.sea, o.sea.cases[0].name),
                           o.initial[0], o.setup);
                       const bench::WaveEnsembleTiming t =
                           bench::TimeWaveMembers(sc.model, opt.sea, opt.optimum->optimised, o.setup.reporting,
                                                  200, 2, 20261215, c.vectorised, c.phases_only);
                       double load[1] = {0.0};
                       getloadavg(load, 1);
                       char d[320];
                       std::snprintf(d, sizeof d,
                                     "wall %.2f s, CPU %.2f s; 1e4 projected %.1f s wall on 2 free cores "
                                     "(CPU / 2; target 60 s), %.1f s at this wall; %.1f members/s/core; "
                                     "%.0f rhs calls per member; max |theta| %.1f deg; %d not ok; load %.1f",
                                     t.wall_s, t.process_s, t.process_s * 1e4 / t.members / 2.0,
                                     t.ProjectedWallS(10000), t.members / t.process_s, t.rhs_per_member,
                                     t.max_pitch_deg, t.failed, load[0]);
                       return std::string(d);
                     }});
}

void AddReplicateItems(BenchInputs& in, std::vector<Item>& items) {
  // Replicate searches (docs/periscope_depth.md): the cost of one replicate search of the full-size studies (replicates.h), Table 15
  // ss3_head in its calibrated sea, per protocol and per optimiser: COBYLA as
  // scenarios/table15.yaml, SQP as the SQP study's scenario. The calibration is the session's,
  // made by the items above in a full run (with a filter, the first item here pays for it).
  struct SearchKind {
    const char* optimiser;
    const char* scenario;
  };
  for (const SearchKind k : {SearchKind{"cobyla", "table15"}, SearchKind{"sqp", "variants/replicates_sqp/table15"}})
    for (const auto protocol : {periscope::SeaPerEvaluation::kFixed, periscope::SeaPerEvaluation::kRedraw})
      items.push_back({std::string("one ") + k.optimiser + " " + periscope::ToString(protocol) +
                           " replicate search (t15 ss3_head)",
                       protocol == periscope::SeaPerEvaluation::kFixed ? 2000.0 : 5000.0, 1, [k, protocol, &in] {
                         const scenario::Scenario sc = Load(k.scenario);
                         const scenario::OptimisationScenario& o = sc.Spec<scenario::OptimisationScenario>();
                         periscope::SeaCase sea = in.session.Sea(sc.model, o.sea.cases[0]);
                         sea.spec.scales =
                             in.session.CalibrationOf(sc.model, sea, scenario::CaseCalibrationOf(o.sea, o.sea.cases[0].name))
                                 .scales;
                         const periscope::ReplicateSearch r =
                             periscope::RunReplicate(sc.model, sea, o.initial[0], o.setup, protocol, 1, in.session);
                         return std::to_string(r.evaluations) + " evaluations, ratio " + std::to_string(r.ratio);
                       }});
}

// Runs the items whose name contains `filter`; the number that missed their target.
int RunItems(const std::vector<Item>& items, const std::string& filter) {
  std::printf("%-44s %12s %12s %-18s %s\n", "item", "cpu ms/run", "wall ms/run", " target", "detail");
  int missed = 0;
  for (const Item& item : items) {
    if (item.name.find(filter) == std::string::npos) continue;
    std::string detail;
    const double t0 = ProcessSeconds();
    const auto w0 = std::chrono::steady_clock::now();
    for (int i = 0; i < item.repetitions; ++i) detail = item.run();
    const double wall_ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - w0).count() /
        item.repetitions;
    const double cpu_ms = 1e3 * (ProcessSeconds() - t0) / item.repetitions;
    const bool ok = (item.judged_on_wall ? wall_ms : cpu_ms) <= item.target_ms;
    missed += !ok;
    std::printf("%-44s %12.3f %12.3f %5.0f ms %-4s %s %s\n", item.name.c_str(), cpu_ms, wall_ms,
                item.target_ms, item.judged_on_wall ? "wall" : "cpu", ok ? "ok  " : "SLOW",
                detail.c_str());
  }
  return missed;
}

}  // namespace

int main(int argc, char** argv) {
  // smc_bench [FILTER]: only the items whose name contains FILTER (no whole-process timings);
  // smc_bench whole-process: only the whole-process timings (make bench-process).
  const std::string filter = argc > 1 ? argv[1] : "";
  if (filter == "whole-process") return bench::RunWholeProcessBench() == 0 ? 0 : 1;
  const int whole_process_missed = filter.empty() ? bench::RunWholeProcessBench() : 0;
  report::CollectProvenance();  // read once, outside the timings
  BenchInputs in;
  LoadFigureInputs(in);
  std::vector<Item> items;
  AddStageItems(in, items);
  AddFigureItems(in, items);
  AddTableItems(in, items);
  AddEnsembleItems(in, items);
  AddWaveItems(in, items);
  AddReplicateItems(in, items);
  return RunItems(items, filter) + whole_process_missed == 0 ? 0 : 1;
}
