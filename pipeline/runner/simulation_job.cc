// Figures 28-33: nonlinear simulations under a constant disturbance, cross-checked
// against the steady states (simulation_job.h).
#include "pipeline/runner/simulation_job.h"

#include <sys/resource.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <future>
#include <limits>
#include <memory>
#include <numbers>

#include "pipeline/common/address_space.h"
#include "pipeline/common/units.h"
#include "pipeline/response/figure_report.h"
#include "pipeline/runner/diagram_job.h"
#include "pipeline/report/samples_csv.h"

namespace smc::runner {
using report::CsvNumber;
namespace {

using units::kRadToDeg;

// The run's samples in figureNN.csv, up to the plotted x_e.
std::string CsvLines(const PreparedRun& pr, const sim::Samples& smp, double x_max_ft) {
  std::string csv;
  for (std::size_t k = 0; k < smp.size(); ++k) {
    csv += pr.spec.label + "," + CsvNumber(smp.t_s[k], 6);
    for (double v : {smp.x_e_ft[k], smp.w_ft_s[k], smp.q_rad_s[k], smp.theta_rad[k] * kRadToDeg,
                     smp.z_ft[k], smp.delta_stern_rad[k]})
      csv += "," + CsvNumber(v, 7);
    csv += "\n";
    if (smp.x_e_ft[k] > x_max_ft) break;
  }
  return csv;
}

// figureNN.csv: every run's samples up to the plotted x_e.
std::string FigureCsv(const PreparedFigure& f, const std::vector<RunOutcome>& runs) {
  std::string csv = "run,t,x_e,w,q,theta_deg,z,delta\n";
  for (std::size_t i = 0; i < runs.size(); ++i)
    csv += CsvLines(f.runs[i], runs[i].result.samples, f.spec.figure.x_max_ft);
  return csv;
}

// figureNN.png (or the reason it is missing) and the markdown line that shows it.
std::string FigureSection(const PreparedFigure& f, const std::vector<RunOutcome>& runs,
                          const std::string& stem, const render::RenderOptions& render_options,
                          JobOutput& out) {
  try {
    const render::Image image = render::RenderFigure(PathFigure(f, runs), render_options);
    out.files.Add(stem + ".png", render::EncodePng(image));
    out.figures.push_back(stem + ".png");
    return "![](" + stem + ".png)\n\n";
  } catch (const render::RenderError& e) {
    out.solver_failures = true;
    out.result["figure_error"] = e.what();
    return "**Figure not rendered**: " + std::string(e.what()) + " The plotted data are in " +
           stem + ".csv.\n\n";
  }
}

}  // namespace

JobOutput AssembleFigureReport(const scenario::Scenario& s, const PreparedFigure& f,
                               const std::vector<RunOutcome>& runs,
                               const render::RenderOptions& render_options) {
  JobOutput out;
  const std::string stem = response::FigureStem(f.spec);
  out.title = f.spec.figure.title;
  if (!f.ok) {
    out.solver_failures = true;
    out.summary = f.message;
    out.markdown = "Nothing was simulated: " + f.message + ".\n";
    out.result["simulation"] = {{"status", f.message}};
    return out;
  }
  const response::FigureReport report = response::FormatFigure(s, f, runs, stem);
  out.cells_compared = report.cells_compared;
  out.cells_exceeding = report.cells_exceeding;
  out.solver_failures = report.runs_failed > 0;
  out.result["simulations"] = report.simulations;
  out.result["simulation_setup"] = report.setup;
  const std::string figure_md = FigureSection(f, runs, stem, render_options, out);
  out.files.Add(stem + ".csv", FigureCsv(f, runs));
  out.markdown = figure_md + report.markdown;
  out.summary = report.summary;
  if (out.result.contains("figure_error")) out.summary += "; FIGURE NOT RENDERED";
  return out;
}

namespace {

// Runs whose samples take at most this much memory (resource_bounds.h's estimate) are
// computed while OSMesa/LLVM and Graphviz load on the other core. Larger runs are computed
// first: LLVM and glib abort, rather than throw, when an allocation fails, so a run that may
// fill the memory (and end in "out of memory", exit 3) must not share it with them.
constexpr double kOverlappedRunBytes = 256.0 * 1024 * 1024;

// The Graphviz layout has slack (it is needed only when the report is assembled, after the
// warm-up, the drawing and the PNG), so its thread yields the cores to them: on two cores
// the main thread, the warm-up and this thread would otherwise share them evenly.
void LowerThisThreadsPriority() {
  setpriority(PRIO_PROCESS, static_cast<id_t>(gettid()), 10);  // best effort: a failure changes nothing
}

bool RunsOverlapLoading(const scenario::SimulationSpec& spec) {
  const sim::IntegratorOptions& o = spec.integrator;
  const int runs = static_cast<int>(spec.runs.size());
  return EstimateRun(o.t_end_s, o.sample_dt_s, o.max_step_s, runs).bytes <= kOverlappedRunBytes;
}

}  // namespace

render::RendererWarmUp PrepareRendererFor(const scenario::Scenario& s) {
  const auto* spec = std::get_if<scenario::SimulationSpec>(&s.spec);
  if (spec != nullptr && RunsOverlapLoading(*spec)) return render::PrepareRenderer();
  return {};
}

JobOutput RunSimulation(const scenario::Scenario& s, const scenario::SimulationSpec& spec) {
  const bool overlap = RunsOverlapLoading(spec);
  std::vector<RunOutcome> runs;
  const PreparedFigure figure = PrepareFigure(s, spec);
  if (!overlap) runs = SimulateFigure(figure);  // a run that fails here starts no thread
  // OSMesa loads on another core while the runs and the report's tables are computed, and
  // diagram.svg of the loops as run (diagram_job.h) is laid out by Graphviz meanwhile; its
  // files and markdown are appended after the figure's, as before. Both threads end before
  // the job does, also when it throws (the handle's and the future's destructors wait).
  // Under an address-space limit the diagram is laid out alone, after the figure: the runs,
  // the drawing and the PNG's threads, mapped beside Graphviz while it used its headroom
  // (common/address_space.h), made pango's thread creation abort (exit status 133 at ulimit -v
  // 300 MiB, 1 run in about 10 under load).
  const bool alone = AddressSpaceLimited();
  const render::RendererWarmUp warm_up = render::PrepareRenderer();
  JobOutput diagrams;
  std::future<void> laid_out;
  if (!alone) {
    laid_out = std::async(std::launch::async, [&] {
      LowerThisThreadsPriority();
      AddLoopDiagrams(diagrams, figure, s.name);
    });
  }
  if (overlap) runs = SimulateFigure(figure);
  JobOutput out = AssembleFigureReport(s, figure, runs);
  if (alone) {
    AddLoopDiagrams(diagrams, figure, s.name);
  } else {
    laid_out.get();
  }
  for (const auto& [name, content] : diagrams.files.files()) out.files.Add(name, content);
  out.markdown += diagrams.markdown;
  return out;
}

}  // namespace smc::runner
