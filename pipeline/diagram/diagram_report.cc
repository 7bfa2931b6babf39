// The report forms of the block diagrams (diagram_report.h).
#include "pipeline/diagram/diagram_report.h"

#include "pipeline/report/markdown.h"

namespace smc::diagram {
namespace {

// A table cell: one line, no column separator.
std::string OneLineCell(const std::string& s) {
  std::string out;
  for (char c : s) out += c == '\n' ? std::string("; ") : c == '|' ? std::string("\\|") : std::string(1, c);
  return out;
}

}  // namespace

nlohmann::json DiagramJson(const LoopDiagram& d) {
  nlohmann::json blocks = nlohmann::json::array(), signals = nlohmann::json::array();
  for (const auto& b : d.blocks)
    blocks.push_back({{"id", b.id}, {"title", b.title}, {"math", b.math},
                      {"equations", b.equations}, {"simulink", b.simulink}});
  for (const auto& s : d.signals)
    signals.push_back({{"from", s.from}, {"to", s.to}, {"label", s.label}, {"feedback", s.feedback}});
  return {{"name", d.name}, {"blocks", blocks}, {"signals", signals}};
}

std::string CaptionTable(const LoopDiagram& d) {
  report::Table t({"block", "computes", "chapter", "SIMULINK block it stands for"});
  for (const auto& b : d.blocks)
    if (b.shape != BlockShape::kBranch)
      t.Row({b.title, OneLineCell(b.math), b.equations.empty() ? "-" : b.equations,
             b.simulink.empty() ? "- (not in the figure)" : b.simulink});
  return t.Markdown();
}

std::string BlockDiagramProse(const LoopDiagram& d, const std::string& title,
                              const std::string& drawn_from, const std::string& fig,
                              const std::string& of_file) {
  return "*" + title + ".* Redrawn from what runs: " + drawn_from +
         ". Every block is there because the problem makes it run (pipeline/diagram/loop_diagram.h); "
         "signals carry their symbols and units, blocks the chapter's equation numbers. The same "
         "drawing as " + fig + ".svg; its Graphviz source is " + fig + ".dot.\n\n" +
         "## Blocks and the chapter's SIMULINK blocks\n\n" + CaptionTable(d) +
         "\nThe SIMULINK block names are those legible in the OCR of Figure 34 (Wave Forces, Sum, "
         "Integrator, sub dynamics, delta, trim control, To Workspace, Sliding mode Control Law, "
         "Commanded State); the inside of the Sliding mode Control Law is Figure 27, whose block "
         "names the OCR does not keep, so those blocks are mapped by the equation they implement "
         "(Eq. 149). To Workspace (the logging of the states) has no block here: the samples go to "
         "the report of `" + of_file + "`.\n";
}

std::string LoopDiagramLink(const std::string& name, const std::string& stem) {
  return "\nBlock diagram of the loop as run (" + name + "): [" + stem + ".svg](" + stem +
         ".svg), DOT source " + stem + ".dot; drawn from the simulator's own problem.\n";
}

}  // namespace smc::diagram
