#pragma once
// Block diagrams of the loops as run (pipeline/diagram/, docs/README.md):
//   - RunBlockDiagram (job.h), kind block_diagram: Figures 27 and 34, the loop of another
//     scenario's run drawn from the sim::Problem that scenario's stage builds: figureNN.png,
//     figureNN.svg, figureNN.dot, and table.md mapping each block to the chapter's equation and
//     SIMULINK block;
//   - AddLoopDiagram / AddLoopDiagrams: the diagram.svg (and diagram.dot) that every
//     simulation-kind report carries, one call in each job.
#include <string>

#include "pipeline/runner/job.h"
#include "pipeline/runner/simulation_job.h"
#include "pipeline/simulate/simulate.h"

namespace smc::runner {

// Adds <stem>.dot and <stem>.svg of the loop of `problem` to out.files and one sentence linking
// them to out.markdown. A problem that ValidateProblem rejects (its design failed) or a render
// failure adds the sentence saying so instead, and nothing else.
void AddLoopDiagram(JobOutput& out, const sim::Problem& problem, const std::string& report_name,
                    const std::string& stem = "diagram");

// Every distinct loop among a simulation figure's runs: diagram.svg for the first run's, then
// diagram_<variant>.svg for a run whose loop differs (a per-run variant), each with its .dot.
void AddLoopDiagrams(JobOutput& out, const PreparedFigure& figure, const std::string& report_name);

}  // namespace smc::runner
