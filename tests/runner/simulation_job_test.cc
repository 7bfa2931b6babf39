// Figures 28-33 through the simulation job: the report holds every run, the CSV and the
// figure, the figure has every curve, and a missing font is a reported error. The runs and
// their forms are tested in tests/response/figure_runs_test.cc.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>

#include "pipeline/render/figure.h"
#include "pipeline/runner/simulation_job.h"
#include "tests/support/figure_runs.h"
#include "tests/support/scratch_dir.h"

namespace smc::runner {
namespace {
namespace fs = std::filesystem;

using test_support::Figure;
using test_support::Simulated;
using test_support::SimulateScenario;

TEST(SimulationJob, ReportHoldsEveryRunTheCsvAndTheFigure) {
  const scenario::Scenario s = Figure(28);
  const JobOutput out = RunJob(s);
  EXPECT_FALSE(out.solver_failures) << out.summary;
  ASSERT_EQ(out.figures, std::vector<std::string>{"figure28.png"});
  std::map<std::string, std::string> files(out.files.files().begin(), out.files.files().end());
  ASSERT_TRUE(files.count("figure28.png"));
  ASSERT_TRUE(files.count("figure28.csv"));
  ASSERT_TRUE(files.count("result.json"));
  EXPECT_EQ(files["figure28.csv"].rfind("run,t,x_e,w,q,theta_deg,z,delta\n", 0), 0u);
  EXPECT_NE(files["table.md"].find("![](figure28.png)"), std::string::npos);
  const nlohmann::json result = nlohmann::json::parse(files["result.json"]);
  ASSERT_TRUE(result.contains("scenario"));
  ASSERT_TRUE(result.contains("provenance"));
  ASSERT_EQ(result["simulations"].size(), 6u);
  for (const auto& r : result["simulations"]) {
    for (const char* key : {"label", "eta", "eta_over_eta_crit", "final", "rhs_evaluations",
                            "steps", "crosscheck"})
      EXPECT_TRUE(r.contains(key)) << key;
    for (const char* key : {"t", "x_e", "w", "q", "theta_deg", "z", "delta"})
      EXPECT_TRUE(r["final"].contains(key)) << key;
    EXPECT_EQ(r["crosscheck"]["status"], "pass");
    EXPECT_TRUE(r["crosscheck"].contains("max_relative_deviation"));
    EXPECT_GT(r["rhs_evaluations"].get<long>(), 0);
  }
}

TEST(SimulationJob, FigureHasEveryCurveInsideThePlot) {
  const Simulated sim = SimulateScenario(29);
  const JobOutput out = AssembleFigureReport(sim.s, sim.figure, sim.runs);
  std::string png;
  for (const auto& [name, bytes] : out.files.files())
    if (name == "figure29.png") png = bytes;
  ASSERT_FALSE(png.empty());
  const fs::path path = test_support::TempPath("simulation_job_test_figure29.png");
  std::ofstream(path, std::ios::binary) << png;
  const render::Image image = render::ReadPng(path.string());
  fs::remove(path);
  ASSERT_EQ(image.width, 1600);
  ASSERT_EQ(image.height, 1000);
  const render::FigureSpec spec = PathFigure(sim.figure, sim.runs);
  const render::FigureLayout layout = render::LayoutFigure(spec);
  const render::PixelRect plot = layout.panels.at(0).plot;
  const render::PixelRect legend = layout.panels.at(0).legend.value_or(render::PixelRect{});
  for (std::size_t i = 0; i < spec.panels[0].series.size(); ++i) {
    const render::Rgb c = render::PaletteColour(i);
    int inside = 0;
    for (int y = static_cast<int>(plot.top); y < static_cast<int>(plot.bottom); ++y)
      for (int x = static_cast<int>(plot.left); x < static_cast<int>(plot.right); ++x) {
        if (legend.Contains(x + 0.5, y + 0.5)) continue;
        const uint8_t* p = &image.rgba[4 * (static_cast<std::size_t>(y) * image.width + x)];
        if (std::abs(p[0] - c.r) + std::abs(p[1] - c.g) + std::abs(p[2] - c.b) < 30) ++inside;
      }
    EXPECT_GT(inside, 100) << "series " << spec.panels[0].series[i].label;
  }
}

TEST(SimulationJob, MissingFontIsAReportedErrorNotACrash) {
  const Simulated sim = SimulateScenario(28);
  render::RenderOptions options;
  options.font_path = "/nonexistent/NoSuchFont.ttf";
  const JobOutput out = AssembleFigureReport(sim.s, sim.figure, sim.runs, options);
  EXPECT_TRUE(out.figures.empty());
  EXPECT_TRUE(out.solver_failures);
  ASSERT_TRUE(out.result.contains("figure_error"));
  EXPECT_NE(out.result["figure_error"].get<std::string>().find("NoSuchFont.ttf"), std::string::npos);
  EXPECT_NE(out.markdown.find("Figure not rendered"), std::string::npos);
  bool csv = false;
  for (const auto& [name, bytes] : out.files.files()) csv |= name == "figure28.csv";
  EXPECT_TRUE(csv);
}

}  // namespace
}  // namespace smc::runner
