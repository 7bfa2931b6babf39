#pragma once
// Figures 28-33: the report of the stern-plane law's responses to a constant disturbance. The
// experiment (the law, the critical gains, the runs and their cross-checks) is the response
// stage's (pipeline/response/response.h) and so are its forms (response/figure_report.h); this
// job renders and stores what they return:
//   AssembleFigureReport  the PNG, the CSV, and the forms' markdown and result.json numbers.
// RunSimulation (job.h) is PrepareFigure, SimulateFigure and AssembleFigureReport in a row.
#include <vector>

#include "pipeline/render/figure.h"
#include "pipeline/response/response.h"
#include "pipeline/runner/job.h"

namespace smc::runner {

using response::CrossCheckDetail;
using response::PathFigure;
using response::PreparedFigure;
using response::PreparedRun;
using response::PrepareFigure;
using response::RunOutcome;
using response::RunTarget;
using response::SimulateFigure;
using sim::CrossCheck;
using sim::CrossCheckStatus;

// table.md body, result.json "simulations", figureNN.csv and figureNN.png. A render
// failure (missing font, OSMesa) is reported in the markdown and summary, never thrown.
JobOutput AssembleFigureReport(const scenario::Scenario& s, const PreparedFigure& figure,
                               const std::vector<RunOutcome>& runs,
                               const render::RenderOptions& render_options = {});

// Starts the renderer warm-up (render::PrepareRenderer) as soon as a scenario is loaded,
// when it is a simulation whose runs are small enough to share the memory with OSMesa and
// LLVM (RunSimulation computes larger runs before it loads them); `smc_repro run` calls it
// before collecting the provenance, so that OSMesa loads while the rest of the job starts.
// The handle waits for the warm-up thread when the caller's scope ends.
[[nodiscard]] render::RendererWarmUp PrepareRendererFor(const scenario::Scenario& s);

}  // namespace smc::runner
