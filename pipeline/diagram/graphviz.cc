#include "pipeline/diagram/graphviz.h"

#include <graphviz/gvc.h>

#include <mutex>

namespace smc::diagram {
namespace {

std::mutex& GraphvizMutex() {
  static std::mutex m;
  return m;
}

// Graphviz's error text of the call in progress (under GraphvizMutex()), instead of stderr.
std::string* g_errors = nullptr;
int CollectError(char* text) {
  if (g_errors) *g_errors += text;
  return 0;
}

// Held under GraphvizMutex(). Never freed: Graphviz's plugins stay loaded for the process.
GVC_t* Context() {
  static GVC_t* gvc = gvContext();
  return gvc;
}

}  // namespace

RenderedImage RenderDot(const std::string& dot, ImageFormat format) {
  RenderedImage out;
  const std::lock_guard<std::mutex> lock(GraphvizMutex());
  std::string errors;
  g_errors = &errors;
  agseterrf(CollectError);
  struct Reset {
    ~Reset() { g_errors = nullptr; }
  } reset;
  GVC_t* gvc = Context();
  if (!gvc) {
    out.message = "Graphviz: gvContext() failed";
    return out;
  }
  Agraph_t* g = agmemread(dot.c_str());
  if (!g) {
    out.message = "Graphviz: the DOT source does not parse: " + errors;
    while (!out.message.empty() && out.message.back() == '\n') out.message.pop_back();
    return out;
  }
  if (gvLayout(gvc, g, "dot") != 0) {
    agclose(g);
    out.message = "Graphviz: the dot layout failed (is libgvplugin_dot_layout installed?)";
    return out;
  }
  const char* name = format == ImageFormat::kPng ? "png" : "svg";
  char* data = nullptr;
  unsigned int length = 0;
  if (gvRenderData(gvc, g, name, &data, &length) == 0 && data && length > 0) {
    out.bytes.assign(data, length);
    out.ok = true;
  } else {
    out.message = std::string("Graphviz: no '") + name + "' renderer (is libgvplugin_pango installed?)";
  }
  if (data) gvFreeRenderData(data);
  gvFreeLayout(gvc, g);
  agclose(g);
  return out;
}

}  // namespace smc::diagram
