#pragma once
// OSMesa and the OpenGL 1.x calls the renderer makes, resolved at run time from
// libOSMesa with dlopen (internal). Linking OSMesa would load it, and LLVM behind
// llvmpipe, into every process, including the runs that draw nothing; this way only
// the first figure of a process pays for loading it.
#include <GL/gl.h>
#include <GL/osmesa.h>

namespace smc::render::internal {

struct OsMesaApi {
  decltype(&::OSMesaCreateContextExt) CreateContextExt;
  decltype(&::OSMesaMakeCurrent) MakeCurrent;
  decltype(&::OSMesaDestroyContext) DestroyContext;
  decltype(&::OSMesaPixelStore) PixelStore;
  decltype(&::glBegin) Begin;
  decltype(&::glBlendFunc) BlendFunc;
  decltype(&::glClear) Clear;
  decltype(&::glClearColor) ClearColor;
  decltype(&::glColor4ub) Color4ub;
  decltype(&::glColorMask) ColorMask;
  decltype(&::glDisable) Disable;
  decltype(&::glEnable) Enable;
  decltype(&::glEnd) End;
  decltype(&::glFinish) Finish;
  decltype(&::glGetError) GetError;
  decltype(&::glLoadIdentity) LoadIdentity;
  decltype(&::glMatrixMode) MatrixMode;
  decltype(&::glOrtho) Ortho;
  decltype(&::glPointSize) PointSize;
  decltype(&::glScissor) Scissor;
  decltype(&::glVertex2d) Vertex2d;
  decltype(&::glViewport) Viewport;
};

// The API, loaded on first use (thread-safe) and kept for the process. Throws
// RenderError naming the library and the Debian package when it cannot be loaded.
const OsMesaApi& OsMesa();

}  // namespace smc::render::internal
