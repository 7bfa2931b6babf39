// Figures 27 and 34 (kind block_diagram) and the diagram.svg of every simulation-kind report.
#include "pipeline/runner/diagram_job.h"

#include <map>

#include "pipeline/diagram/diagram_report.h"
#include "pipeline/diagram/dot.h"
#include "pipeline/diagram/graphviz.h"
#include "pipeline/diagram/loop_diagram.h"
#include "pipeline/periscope/approach.h"
#include "pipeline/periscope/calibration.h"
#include "pipeline/scenario/diagram_spec.h"
#include "pipeline/scenario/periscope_spec.h"

namespace smc::runner {
namespace {

struct DrawnLoop {
  bool ok = false;
  std::string message;     // why not, when !ok
  sim::Problem problem;
  std::string drawn_from;  // one sentence: which scenario, which run, how it was built
};

DrawnLoop FromSimulation(const scenario::DiagramSpec& d) {
  DrawnLoop out;
  const PreparedFigure f = PrepareFigure(*d.of, d.of->Spec<scenario::SimulationSpec>());
  if (!f.ok) {
    out.message = f.message;
    return out;
  }
  const PreparedRun& r = f.runs[d.run];
  out.problem = r.problem;
  out.ok = true;
  out.drawn_from = "the sim::Problem of run " + std::to_string(d.run) + " (`" + r.spec.label +
                   "`, variant " + scenario::ToString(r.spec.variant) + ") of `" + d.of_file +
                   "`, as PrepareFigure builds it for the simulator";
  return out;
}

DrawnLoop FromApproach(const scenario::DiagramSpec& d, periscope::Session& session) {
  DrawnLoop out;
  const scenario::Scenario& of = *d.of;
  const scenario::ApproachScenario& a = of.Spec<scenario::ApproachScenario>();
  periscope::SeaCase sea = periscope::MakeSeaCase(of.model, a.sea_case);
  const periscope::CalibrationResult& cal =
      a.sea_calibration  // sea_from: that sea's calibration, in its mode (docs/sea_study.md)
          ? session.CalibrationOf(of.model, sea, *a.sea_calibration)
          : session.Calibration(of.model, sea, a.calibration.design, a.calibration.protocol,
                                a.calibration.target, a.calibration.options);
  sea.spec.scales = cal.scales;
  const periscope::BuiltScheme b = periscope::BuildApproach(of.model, sea, a.design, a.approach);
  if (!b.ok()) {
    out.message = std::string(periscope::ToString(b.status)) + ": " + b.message;
    return out;
  }
  out.problem = b.problem;
  out.ok = true;
  out.drawn_from = "the sim::Problem of `" + d.of_file +
                   "` as periscope::BuildApproach builds it for the simulator (sea case " +
                   sea.spec.name + ", wave-force scales calibrated as in that report)";
  return out;
}

}  // namespace

void AddLoopDiagram(JobOutput& out, const sim::Problem& problem, const std::string& report_name,
                    const std::string& stem) {
  const std::string invalid = sim::ValidateProblem(problem);
  if (!invalid.empty()) {
    out.markdown += "\nNo block diagram: the loop was not built (" + invalid + ").\n";
    return;
  }
  const diagram::LoopDiagram d = diagram::DescribeLoop(problem);
  const std::string dot = diagram::ToDot(d, "Closed loop as run in " + report_name);
  const diagram::RenderedImage svg = diagram::RenderDot(dot, diagram::ImageFormat::kSvg);
  if (!svg.ok) {
    out.markdown += "\nBlock diagram not rendered: " + svg.message + ".\n";
    return;
  }
  out.files.Add(stem + ".dot", dot);
  out.files.Add(stem + ".svg", svg.bytes);
  out.markdown += diagram::LoopDiagramLink(d.name, stem);
}

void AddLoopDiagrams(JobOutput& out, const PreparedFigure& figure, const std::string& report_name) {
  std::map<std::string, std::string> stem_of_dot;  // loops already drawn
  for (const PreparedRun& r : figure.runs) {
    const std::string dot = diagram::ToDot(diagram::DescribeLoop(r.problem), "");
    if (stem_of_dot.count(dot)) continue;
    const std::string stem = stem_of_dot.empty() ? "diagram" : "diagram_" + scenario::ToString(r.spec.variant);
    stem_of_dot[dot] = stem;
    AddLoopDiagram(out, r.problem, report_name + " (" + scenario::ToString(r.spec.variant) + ")", stem);
  }
}

JobOutput RunBlockDiagram(const scenario::Scenario& s, const scenario::DiagramSpec& spec,
                          periscope::Session& session) {
  JobOutput out;
  const std::string fig = "figure" + std::to_string(spec.figure);
  out.title = s.name + ": " + spec.title;
  const DrawnLoop loop = spec.of->kind() == scenario::Kind::kSimulation ? FromSimulation(spec) : FromApproach(spec, session);
  if (!loop.ok) {
    out.solver_failures = true;
    out.summary = fig + ": the loop of " + spec.of_file + " was not built: " + loop.message;
    out.markdown = out.summary + "\n";
    return out;
  }
  const diagram::LoopDiagram d = diagram::DescribeLoop(loop.problem);
  const std::string dot = diagram::ToDot(d, spec.title);
  out.files.Add(fig + ".dot", dot);
  out.result["diagram"] = diagram::DiagramJson(d);
  out.result["diagram"]["drawn_from"] = {{"scenario", spec.of_file}, {"run", spec.run}};
  std::string md;
  for (const auto format : {diagram::ImageFormat::kPng, diagram::ImageFormat::kSvg}) {
    const diagram::RenderedImage img = diagram::RenderDot(dot, format);
    const std::string name = fig + (format == diagram::ImageFormat::kPng ? ".png" : ".svg");
    if (!img.ok) {
      out.solver_failures = true;
      md += "**" + name + " not rendered**: " + img.message + "\n\n";
      continue;
    }
    out.files.Add(name, img.bytes);
    if (format == diagram::ImageFormat::kPng) {
      out.figures.push_back(name);
      md += "![](" + name + ")\n\n";
    }
  }
  md += diagram::BlockDiagramProse(d, spec.title, loop.drawn_from, fig, spec.of_file);
  out.markdown = md;
  out.summary = fig + ": " + d.name + ", " + std::to_string(d.blocks.size()) + " blocks, " +
                std::to_string(d.signals.size()) + " signals, drawn from " + spec.of_file;
  return out;
}

}  // namespace smc::runner
