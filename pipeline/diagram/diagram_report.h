#pragma once
// The report forms of the block diagrams (Figures 27, 34 and the diagram.svg of every
// simulation report): the result.json form of a loop, the table mapping each block to the
// chapter's equation and SIMULINK block, and the sentences around them. The job
// (runner/diagram_job.cc) builds the loop, renders it and stores the report.
#include <nlohmann/json.hpp>
#include <string>

#include "pipeline/diagram/loop_diagram.h"

namespace smc::diagram {

// result.json "diagram": name, blocks (id, title, math, equations, simulink) and signals.
nlohmann::json DiagramJson(const LoopDiagram& d);

// The blocks table: block, what it computes, chapter equation, SIMULINK block it stands for.
std::string CaptionTable(const LoopDiagram& d);

// The caption and blocks section of Figure `fig` ("figure34") drawn as `drawn_from` says,
// from the loop of the scenario `of_file`.
std::string BlockDiagramProse(const LoopDiagram& d, const std::string& title,
                              const std::string& drawn_from, const std::string& fig,
                              const std::string& of_file);

// The sentence that links a report's <stem>.svg and <stem>.dot of loop `name`.
std::string LoopDiagramLink(const std::string& name, const std::string& stem);

}  // namespace smc::diagram
