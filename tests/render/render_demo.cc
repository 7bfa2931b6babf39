// Renders a sample two-panel figure to a PNG and reports the process time of
// RenderFigure (a benchmark, not a test): render_demo [out.png] [repeats]
// (default: render_sample.png in the working folder, never a shared /tmp name).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <string>

#include "pipeline/render/figure.h"

using namespace smc::render;

int main(int argc, char** argv) {
  const std::string path = argc > 1 ? argv[1] : "render_sample.png";
  const int repeats = argc > 2 ? std::stoi(argv[2]) : 5;
  constexpr int kPoints = 2000;
  FigureSpec spec;
  spec.title = "Figure 28. Vertical-plane path under a pure moment disturbance";
  spec.rows = 1;
  spec.cols = 2;
  Panel depth{
      "Depth response", {"Time (s)", {}, {}, false}, {"Depth (ft)", {}, {}, true}, {}, true};
  Panel plane{"Stern-plane deflection",
              {"Time (s)", 0.0, 300.0, false},
              {"δs (deg)", {}, {}, false},
              {},
              true};
  const char* labels[] = {"η = 0.5", "η = 1.0", "η = 2.0"};
  for (int k = 0; k < 3; ++k) {
    Series d{labels[k], {}, {}, false}, s{labels[k], {}, {}, false};
    const double eta = 0.5 * std::pow(2.0, k);
    for (int i = 0; i < kPoints; ++i) {
      const double t = 300.0 * i / (kPoints - 1);
      d.x.push_back(t);
      d.y.push_back(100 + 12 * (1 - std::exp(-t / (20 * eta))) * (1 + 0.15 * std::sin(t / 8)));
      s.x.push_back(t);
      s.y.push_back(-25 * std::exp(-t / (15 * eta)) * std::cos(t / (6 + 3 * k)) + 2.0 * k);
    }
    depth.series.push_back(d);
    plane.series.push_back(s);
  }
  Series cmd{"commanded depth", {0, 300}, {112, 112}, true};
  depth.series.push_back(cmd);
  Series limit{"plane limit", {0, 300}, {-25, -25}, true};
  plane.series.push_back(limit);
  spec.panels = {depth, plane};

  // The first call in a process also pays llvmpipe's one-time start-up (LLVM
  // initialisation and shader JIT); later calls show the per-figure cost.
  Image image;
  double first_ms = 0, best_ms = 1e9;
  for (int r = 0; r < repeats; ++r) {
    const std::clock_t start = std::clock();
    image = RenderFigure(spec);
    const double ms = 1000.0 * static_cast<double>(std::clock() - start) / CLOCKS_PER_SEC;
    if (r == 0)
      first_ms = ms;
    else
      best_ms = std::min(best_ms, ms);
  }
  WritePng(image, path);
  std::printf("wrote %s (%d x %d); RenderFigure process time: first call %.1f ms", path.c_str(),
              image.width, image.height, first_ms);
  if (repeats > 1) std::printf(", best of the next %d: %.1f ms", repeats - 1, best_ms);
  std::printf("\n");
}
