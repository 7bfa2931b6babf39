// The renderer's pixels stay those of the reference rendering: a figure exercising
// every drawing path (solid, dashed, gaps, isolated points, sharp turns, a reversed
// axis, fixed and automatic ranges, legends, Greek text, the title) is hashed and
// compared with the hash recorded from the renderer before its speed work (docs/building.md).
// The hash belongs to this toolchain (Mesa 22.3 llvmpipe, FreeType 2.12, DejaVu 2.37).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>

#include "pipeline/render/figure.h"
#include "tests/support/scratch_dir.h"

namespace smc::render {
namespace {

uint64_t Fnv1a(const PixelBytes& bytes) {
  uint64_t h = 1469598103934665603ull;
  for (uint8_t b : bytes) h = (h ^ b) * 1099511628211ull;
  return h;
}

FigureSpec EveryDrawingPath() {
  FigureSpec spec;
  spec.title = "Figure 28. Vertical-plane path under a pure moment disturbance (η/η_crit, δs°)";
  spec.rows = 2;
  spec.cols = 2;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (int p = 0; p < 4; ++p) {
    Panel panel;
    panel.title = "Panel " + std::to_string(p) + ": depth z and δs";
    panel.x = {"Time (s)", p == 1 ? std::optional(0.0) : std::nullopt,
               p == 1 ? std::optional(250.0) : std::nullopt, false};
    panel.y = {"Depth (ft)", std::nullopt, p == 2 ? std::optional(5.0) : std::nullopt, p == 0};
    for (int k = 0; k < 3; ++k) {
      Series s{"η = " + std::to_string(0.5 * (k + 1)).substr(0, 3), {}, {}, k == 2};
      for (int i = 0; i < 1500; ++i) {
        const double t = 0.2 * i;
        s.x.push_back(t);
        double y = 10 * (1 - std::exp(-t / (10.0 * (k + 1)))) * std::cos(t / (5.0 + k));
        if (p == 3 && k == 0) y += (i % 2 ? 0.8 : -0.8);  // chattering: a turn at each sample
        if (p == 2 && i % 300 == 150) y = nan;            // gaps
        s.y.push_back(y);
      }
      panel.series.push_back(s);
    }
    panel.series.push_back({"point", {120.0}, {2.0}, false});  // an isolated point
    spec.panels.push_back(panel);
  }
  return spec;
}

TEST(RenderPixelsTest, EveryDrawingPathRendersTheReferencePixels) {
  const Image image = RenderFigure(EveryDrawingPath());
  EXPECT_EQ(Fnv1a(image.rgba), 0x45fbbeb9cfcf98d6ull) << std::hex << Fnv1a(image.rgba);
}

// PrepareRenderer's thread draws a small figure first, in the context the figure then reuses
// (each test runs in a process of its own, so here the warm-up is the process's first drawing).
TEST(RenderPixelsTest, AfterPrepareRendererAFigureHasTheReferencePixels) {
  const RendererWarmUp first = PrepareRenderer();
  const RendererWarmUp second = PrepareRenderer();  // starts nothing
  const Image image = RenderFigure(EveryDrawingPath());
  EXPECT_EQ(Fnv1a(image.rgba), 0x45fbbeb9cfcf98d6ull) << std::hex << Fnv1a(image.rgba);
}

TEST(RenderPixelsTest, ASecondRenderingInTheSameProcessGivesTheSamePixels) {
  const FigureSpec spec = EveryDrawingPath();
  const Image first = RenderFigure(spec);
  const Image second = RenderFigure(spec);
  EXPECT_TRUE(first.rgba == second.rgba);
}

TEST(RenderPixelsTest, PngRoundTripKeepsEveryPixel) {
  const Image image = RenderFigure(EveryDrawingPath());
  const std::string bytes = EncodePng(image);
  const std::string path = test_support::TempPath("render_pixels_roundtrip.png").string();
  WritePng(image, path);
  const Image back = ReadPng(path);
  EXPECT_EQ(back.width, image.width);
  EXPECT_TRUE(back.rgba == image.rgba);
  std::remove(path.c_str());
  EXPECT_GT(bytes.size(), 8u);
}

}  // namespace
}  // namespace smc::render
