// Renders the loop of the chapter's periscope-depth feedforward design (the largest diagram) and
// reports the cost of each step (a benchmark, not a test): diagram_demo [out_prefix] [repeats]
// writes out_prefix.dot, .svg and .png (default: diagram_demo.* in the working folder).
#include <chrono>
#include <cstdio>
#include <fstream>
#include <string>

#include "models/model_loader.h"
#include "pipeline/diagram/dot.h"
#include "pipeline/diagram/graphviz.h"
#include "pipeline/diagram/loop_diagram.h"
#include "pipeline/periscope/evaluate.h"
#include "tests/periscope/printed_designs.h"

using namespace smc;

namespace {
double MsSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}
}  // namespace

int main(int argc, char** argv) {
  const std::string prefix = argc > 1 ? argv[1] : "diagram_demo";
  const int repeats = argc > 2 ? std::stoi(argv[2]) : 20;
  const SuboffModel model = LoadModel(std::string(SMC_SOURCE_ROOT) + "/models/suboff_6kt.yaml");
  waves::RealisationOptions ro;
  ro.components = 8;
  const periscope::SeaCase sea = periscope::MakeSeaCase(model, periscope::ChapterCases(ro, 1)[0]);
  const periscope::BuiltScheme b = periscope::BuildScheme(
      model, sea, periscope::PrintedInitialDesign(periscope::Scheme::kSmcFeedforward), {});
  if (!b.ok()) return std::fprintf(stderr, "%s\n", b.message.c_str()), 1;
  auto t0 = std::chrono::steady_clock::now();
  const std::string dot = diagram::ToDot(diagram::DescribeLoop(b.problem), "diagram_demo");
  const double describe_ms = MsSince(t0);
  t0 = std::chrono::steady_clock::now();
  const diagram::RenderedImage first = diagram::RenderDot(dot, diagram::ImageFormat::kSvg);
  const double first_ms = MsSince(t0);
  double svg_ms = 0, png_ms = 0;
  diagram::RenderedImage svg, png;
  for (int i = 0; i < repeats; ++i) {
    t0 = std::chrono::steady_clock::now();
    svg = diagram::RenderDot(dot, diagram::ImageFormat::kSvg);
    svg_ms += MsSince(t0);
    t0 = std::chrono::steady_clock::now();
    png = diagram::RenderDot(dot, diagram::ImageFormat::kPng);
    png_ms += MsSince(t0);
  }
  if (!first.ok || !svg.ok || !png.ok) return std::fprintf(stderr, "%s\n", png.message.c_str()), 1;
  std::ofstream(prefix + ".dot") << dot;
  std::ofstream(prefix + ".svg", std::ios::binary) << svg.bytes;
  std::ofstream(prefix + ".png", std::ios::binary) << png.bytes;
  std::printf("describe + DOT %.2f ms; first render (Graphviz context, plugins, fonts) %.1f ms; "
              "then per diagram: layout + SVG %.1f ms, layout + PNG %.1f ms (mean of %d)\n",
              describe_ms, first_ms, svg_ms / repeats, png_ms / repeats, repeats);
  return 0;
}
