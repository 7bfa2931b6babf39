#include "pipeline/render/osmesa_api.h"

#include <dlfcn.h>

#include <string>

#include "pipeline/common/address_space.h"
#include "pipeline/render/figure.h"

namespace smc::render::internal {
namespace {

// The runtime library's soname first, then the development link the build found.
constexpr const char* kLibraries[] = {"libOSMesa.so.8", SMC_OSMESA_LIBRARY};

template <typename Fn>
void Resolve(void* library, const char* name, Fn& fn) {
  fn = reinterpret_cast<Fn>(dlsym(library, name));
  if (fn == nullptr)
    throw RenderError(std::string("libOSMesa has no function ") + name +
                      " (is libosmesa6 of Mesa 22 installed?).");
}

OsMesaApi Load() {
  void* library = nullptr;
  std::string tried;
  std::string why;
  for (const char* name : kLibraries) {
    if ((library = dlopen(name, RTLD_NOW | RTLD_LOCAL)) != nullptr) break;
    tried += std::string(tried.empty() ? "" : ", ") + name;
    if (const char* e = dlerror()) why = e;
  }
  // Out of memory or address space is a resource failure (exit status 3), not a missing
  // package: dlopen says "failed to map segment" or "Cannot allocate memory".
  if (library == nullptr && (why.find("failed to map segment") != std::string::npos ||
                             why.find("Cannot allocate memory") != std::string::npos))
    throw ResourceError("cannot load OSMesa: " + why);
  if (library == nullptr)
    throw RenderError("Cannot load OSMesa (tried " + tried + ": " + why +
                      "); install the Debian package libosmesa6.");
  OsMesaApi api{};
  Resolve(library, "OSMesaCreateContextExt", api.CreateContextExt);
  Resolve(library, "OSMesaMakeCurrent", api.MakeCurrent);
  Resolve(library, "OSMesaDestroyContext", api.DestroyContext);
  Resolve(library, "OSMesaPixelStore", api.PixelStore);
  Resolve(library, "glBegin", api.Begin);
  Resolve(library, "glBlendFunc", api.BlendFunc);
  Resolve(library, "glClear", api.Clear);
  Resolve(library, "glClearColor", api.ClearColor);
  Resolve(library, "glColor4ub", api.Color4ub);
  Resolve(library, "glColorMask", api.ColorMask);
  Resolve(library, "glDisable", api.Disable);
  Resolve(library, "glEnable", api.Enable);
  Resolve(library, "glEnd", api.End);
  Resolve(library, "glFinish", api.Finish);
  Resolve(library, "glGetError", api.GetError);
  Resolve(library, "glLoadIdentity", api.LoadIdentity);
  Resolve(library, "glMatrixMode", api.MatrixMode);
  Resolve(library, "glOrtho", api.Ortho);
  Resolve(library, "glPointSize", api.PointSize);
  Resolve(library, "glScissor", api.Scissor);
  Resolve(library, "glVertex2d", api.Vertex2d);
  Resolve(library, "glViewport", api.Viewport);
  return api;  // the library stays loaded for the process
}

}  // namespace

const OsMesaApi& OsMesa() {
  static const OsMesaApi api = Load();  // a throw leaves it unset; the next call retries
  return api;
}

}  // namespace smc::render::internal
