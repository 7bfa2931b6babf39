#include "pipeline/diagram/dot.h"

#include <sstream>

namespace smc::diagram {
namespace {

// Text inside a Graphviz HTML-like label.
std::string Html(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\n': out += "<br/>"; break;
      default: out += c;
    }
  }
  return out;
}

const char* ShapeAttributes(BlockShape shape) {
  switch (shape) {
    case BlockShape::kJunction: return "shape=circle, width=0.35, fixedsize=false, style=filled, fillcolor=\"#ffffff\"";
    case BlockShape::kSource: return "shape=box, style=\"rounded,filled\", fillcolor=\"#eef4fb\"";
    case BlockShape::kLimit: return "shape=box, style=filled, fillcolor=\"#fdf3e1\"";
    case BlockShape::kPlant: return "shape=box, style=\"filled,bold\", fillcolor=\"#e8f5e9\"";
    case BlockShape::kBranch: return "shape=point, width=0.09";
    case BlockShape::kBox: break;
  }
  return "shape=box, style=filled, fillcolor=\"#ffffff\"";
}

std::string NodeLabel(const Block& b) {
  if (b.shape == BlockShape::kBranch) return "\"\"";
  if (b.shape == BlockShape::kJunction) return "<<b>Σ</b>>";  // the title is for the caption
  std::string l = "<<b>" + Html(b.title) + "</b><br/>" + Html(b.math);
  if (!b.equations.empty()) l += "<br/><i>" + Html(b.equations) + "</i>";
  return l + ">";
}

void Node(std::ostringstream& o, const Block& b) {
  o << "  " << b.id << " [" << ShapeAttributes(b.shape) << ", label=" << NodeLabel(b);
  // A junction's relation goes outside the circle, as on a whiteboard.
  if (b.shape == BlockShape::kJunction) o << ", xlabel=<" << Html(b.math) << ">";
  o << "];\n";
}

void Edge(std::ostringstream& o, const Signal& s) {
  // Feedback: written as a forward edge from its target to its source, drawn with the arrow
  // reversed (dir=back), so that dot ranks it with the forward flow and routes it as one long
  // orthogonal line beside the forward path instead of a loop. Labels are xlabels (orthogonal
  // routing places those, not edge labels); the main path is weighted to stay straight.
  if (s.feedback)
    o << "  " << s.to << " -> " << s.from << " [xlabel=<" << Html(s.label)
      << ">, dir=back, color=\"#1f4e9c\", fontcolor=\"#1f4e9c\"];\n";
  else
    o << "  " << s.from << " -> " << s.to << " [xlabel=<" << Html(s.label) << ">"
      << (s.main_path ? ", weight=10" : "") << "];\n";
}

}  // namespace

std::string ToDot(const LoopDiagram& d, const std::string& title) {
  std::ostringstream o;
  o << "digraph loop {\n"
    << "  graph [rankdir=LR, splines=ortho, ordering=out, nodesep=0.6, ranksep=1.2, fontname=\"DejaVu Sans\", "
       "fontsize=16, labelloc=t, forcelabels=true, pad=0.3, bgcolor=\"white\"";
  if (!title.empty()) o << ", label=<<b>" << Html(title) << "</b><br/>" << Html(d.name) << ">";
  o << "];\n"
    << "  node [fontname=\"DejaVu Sans\", fontsize=11, margin=\"0.12,0.06\"];\n"
    << "  edge [fontname=\"DejaVu Sans\", fontsize=10, arrowsize=0.7];\n";
  for (const Block& b : d.blocks) Node(o, b);
  for (const auto& column : d.columns) {
    o << "  { rank=same;";
    for (const std::string& id : column) o << " " << id << ";";
    o << " }\n";
  }
  for (const Signal& s : d.signals) Edge(o, s);
  o << "}\n";
  return o.str();
}

}  // namespace smc::diagram
