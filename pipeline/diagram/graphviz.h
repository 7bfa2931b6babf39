#pragma once
// Graphviz's C library (libgvc, Debian libgraphviz-dev; loaded with dlopen by the first call, so
// that processes drawing no diagram do not load it) in-process: DOT source -> layout by the
// dot engine -> PNG (cairo) or SVG bytes, with no display and no child process.
//
// libgvc and libcgraph keep global state and are not thread-safe: every call here holds one
// process-wide lock, so report jobs running in parallel take turns (a layout of a loop diagram
// takes milliseconds). The Graphviz context (its loaded plugins) is created on first use and
// lives for the process: it is a handle to the library, like an open font, not a cached result.
#include <string>

namespace smc::diagram {

enum class ImageFormat { kPng, kSvg };

struct RenderedImage {
  bool ok = false;
  std::string message;  // why not, when !ok (parse error, missing plugin)
  std::string bytes;    // the PNG or SVG file content
};

RenderedImage RenderDot(const std::string& dot, ImageFormat format);

}  // namespace smc::diagram
