#include "pipeline/diagram/graphviz.h"

#include <dlfcn.h>
#include <graphviz/gvc.h>

#include <mutex>
#include <string>

#include "pipeline/common/address_space.h"

namespace smc::diagram {
namespace {

// The calls made here, resolved from libgvc (and libcgraph, which it links) with dlopen on
// the first diagram: linked, Graphviz and its 5 dependencies would be loaded by every process,
// including the runs and commands that draw no diagram. A loaded library stays for the process.
struct GraphvizApi {
  decltype(&::gvContext) Context = nullptr;
  decltype(&::gvLayout) Layout = nullptr;
  decltype(&::gvRenderData) RenderData = nullptr;
  decltype(&::gvFreeRenderData) FreeRenderData = nullptr;
  decltype(&::gvFreeLayout) FreeLayout = nullptr;
  decltype(&::agmemread) MemRead = nullptr;
  decltype(&::agclose) Close = nullptr;
  decltype(&::agseterrf) SetErrorFunction = nullptr;
  std::string failure;  // why the API is unavailable; empty when every call resolved
};

template <typename Fn>
void Resolve(void* library, const char* name, Fn& fn, std::string& failure) {
  fn = reinterpret_cast<Fn>(dlsym(library, name));
  if (fn == nullptr && failure.empty())
    failure = std::string("Graphviz: libgvc has no function ") + name + " (is libgvc6 of Graphviz 2.42 installed?)";
}

GraphvizApi LoadGraphviz() {
  GraphvizApi api;
  void* library = nullptr;
  std::string why;
  for (const char* name : {"libgvc.so.6", SMC_GVC_LIBRARY}) {
    if ((library = dlopen(name, RTLD_NOW | RTLD_LOCAL)) != nullptr) break;
    if (const char* e = dlerror()) why = e;
  }
  if (library == nullptr && (why.find("failed to map segment") != std::string::npos ||
                             why.find("Cannot allocate memory") != std::string::npos))
    throw ResourceError("cannot load Graphviz: " + why);  // exit status 3, not a missing package
  if (library == nullptr) {
    api.failure = "Graphviz: cannot load libgvc.so.6 (install the Debian package libgvc6)";
    return api;
  }
  Resolve(library, "gvContext", api.Context, api.failure);
  Resolve(library, "gvLayout", api.Layout, api.failure);
  Resolve(library, "gvRenderData", api.RenderData, api.failure);
  Resolve(library, "gvFreeRenderData", api.FreeRenderData, api.failure);
  Resolve(library, "gvFreeLayout", api.FreeLayout, api.failure);
  Resolve(library, "agmemread", api.MemRead, api.failure);
  Resolve(library, "agclose", api.Close, api.failure);
  Resolve(library, "agseterrf", api.SetErrorFunction, api.failure);
  return api;
}

// Loaded under GraphvizMutex() on first use.
const GraphvizApi& Gv() {
  static const GraphvizApi api = LoadGraphviz();
  return api;
}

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
  static GVC_t* gvc = Gv().Context();
  return gvc;
}

}  // namespace

RenderedImage RenderDot(const std::string& dot, ImageFormat format) {
  RenderedImage out;
  const std::lock_guard<std::mutex> lock(GraphvizMutex());
  // Under an address-space limit, the headroom of Graphviz, pango and fontconfig (which
  // segfault or abort when an allocation or a thread fails inside them) is checked first.
  const AddressSpaceGate gate(kGraphvizAddressSpace, "Graphviz (pango, cairo, fontconfig) for a diagram");
  const GraphvizApi& gv = Gv();
  if (!gv.failure.empty()) {
    out.message = gv.failure;
    return out;
  }
  std::string errors;
  g_errors = &errors;
  gv.SetErrorFunction(CollectError);
  struct Reset {
    ~Reset() { g_errors = nullptr; }
  } reset;
  GVC_t* gvc = Context();
  if (!gvc) {
    out.message = "Graphviz: gvContext() failed";
    return out;
  }
  Agraph_t* g = gv.MemRead(dot.c_str());
  if (!g) {
    out.message = "Graphviz: the DOT source does not parse: " + errors;
    while (!out.message.empty() && out.message.back() == '\n') out.message.pop_back();
    return out;
  }
  if (gv.Layout(gvc, g, "dot") != 0) {
    gv.Close(g);
    out.message = "Graphviz: the dot layout failed (is libgvplugin_dot_layout installed?)";
    return out;
  }
  const char* name = format == ImageFormat::kPng ? "png" : "svg";
  char* data = nullptr;
  unsigned int length = 0;
  if (gv.RenderData(gvc, g, name, &data, &length) == 0 && data && length > 0) {
    out.bytes.assign(data, length);
    out.ok = true;
  } else {
    out.message = std::string("Graphviz: no '") + name + "' renderer (is libgvplugin_pango installed?)";
  }
  if (data) gv.FreeRenderData(data);
  gv.FreeLayout(gvc, g);
  gv.Close(g);
  return out;
}

}  // namespace smc::diagram
