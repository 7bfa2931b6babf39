#pragma once
// DOT source of a LoopDiagram (Graphviz's language, laid out by the dot engine): left-to-right
// signal flow, the feedback paths from the plant's output routed below the forward path, every
// block labelled with its title, its relation and the chapter's equation numbers, every signal
// with its symbol and unit. Deterministic: the text depends only on the diagram (no addresses,
// times or locale), so the same composition gives the same bytes.
#include <string>

#include "pipeline/diagram/loop_diagram.h"

namespace smc::diagram {

// `title` becomes the graph's caption (above the drawing); it may be empty.
std::string ToDot(const LoopDiagram& diagram, const std::string& title);

}  // namespace smc::diagram
