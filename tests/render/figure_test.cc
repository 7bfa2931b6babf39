#include "pipeline/render/figure.h"
#include "tests/support/scratch_dir.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <limits>

namespace smc::render {
namespace {

Rgb PixelAt(const Image& image, double px, double py) {
  const int x = static_cast<int>(std::floor(px)), y = static_cast<int>(std::floor(py));
  const uint8_t* p = &image.rgba[(static_cast<std::size_t>(y) * image.width + x) * 4];
  return {p[0], p[1], p[2]};
}

bool IsWhite(Rgb c) { return c == Rgb{255, 255, 255}; }

int NonWhiteIn(const Image& image, const PixelRect& r) {
  int count = 0;
  for (int y = static_cast<int>(r.top); y < static_cast<int>(r.bottom); ++y) {
    for (int x = static_cast<int>(r.left); x < static_cast<int>(r.right); ++x) {
      if (!IsWhite(PixelAt(image, x, y))) ++count;
    }
  }
  return count;
}

Series Horizontal(const std::string& label, double y_value) {
  return {label, {0.0, 10.0}, {y_value, y_value}};
}

// One panel, x in [0, 10], y in [0, 10], no legend unless asked.
FigureSpec OnePanel(std::vector<Series> series, bool legend = false) {
  FigureSpec spec;
  spec.title = "Figure 1. Test";
  Panel panel;
  panel.title = "Panel";
  panel.x = {"Time (s)", 0.0, 10.0, false};
  panel.y = {"Depth (ft)", 0.0, 10.0, false};
  panel.series = std::move(series);
  panel.legend = legend;
  spec.panels = {panel};
  return spec;
}

std::string ErrorOf(const FigureSpec& spec, const RenderOptions& options = {}) {
  try {
    RenderFigure(spec, options);
  } catch (const RenderError& e) {
    return e.what();
  }
  return "(no RenderError)";
}

TEST(RenderTest, ImageHasTheRequestedSizeAndWhiteBackgroundInsidePlot) {
  const FigureSpec spec = OnePanel({Horizontal("a", 5)});
  const Image image = RenderFigure(spec);
  ASSERT_EQ(image.width, 1600);
  ASSERT_EQ(image.height, 1000);
  ASSERT_EQ(image.rgba.size(), 1600u * 1000u * 4u);
  const PanelLayout panel = LayoutFigure(spec).panels[0];
  const PixelRect& p = panel.plot;
  EXPECT_TRUE(IsWhite(PixelAt(image, p.left + 20, p.top + 4)));
  EXPECT_TRUE(IsWhite(PixelAt(image, p.right - 20, p.top + 4)));
  EXPECT_TRUE(IsWhite(PixelAt(image, p.right - 4, p.bottom - 20)));
  EXPECT_TRUE(IsWhite(PixelAt(image, 2, 2)));  // figure corner
  for (std::size_t i = 3; i < image.rgba.size(); i += 4)
    ASSERT_EQ(image.rgba[i], 255) << "pixel " << i / 4;
}

TEST(RenderTest, HorizontalSeriesLandsOnItsPixelRowInThePaletteColour) {
  const FigureSpec spec = OnePanel({Horizontal("a", 3), Horizontal("b", 7)});
  const Image image = RenderFigure(spec);
  const PanelLayout panel = LayoutFigure(spec).panels[0];
  for (int i = 0; i < 2; ++i) {
    const double value = i == 0 ? 3 : 7;
    const auto [px, py] = DataToPixel(panel, 5.0, value);
    EXPECT_EQ(PixelAt(image, px, py), PaletteColour(i)) << "series " << i;
    EXPECT_TRUE(IsWhite(PixelAt(image, px, py - 8))) << "series " << i << " is thicker than ~3 px";
    EXPECT_TRUE(IsWhite(PixelAt(image, px, py + 8))) << "series " << i << " is thicker than ~3 px";
  }
  EXPECT_NE(PaletteColour(0), PaletteColour(1));
}

TEST(RenderTest, DataToPixelMapsTheAxisRangeOntoThePlotFrame) {
  const PanelLayout panel = LayoutFigure(OnePanel({Horizontal("a", 3)})).panels[0];
  const auto low = DataToPixel(panel, 0, 0), high = DataToPixel(panel, 10, 10);
  EXPECT_DOUBLE_EQ(low[0], panel.plot.left);
  EXPECT_DOUBLE_EQ(low[1], panel.plot.bottom);
  EXPECT_DOUBLE_EQ(high[0], panel.plot.right);
  EXPECT_DOUBLE_EQ(high[1], panel.plot.top);
}

TEST(RenderTest, TitleBandHoldsTextAndEmptyAreasStayWhite) {
  const FigureSpec spec = OnePanel({Horizontal("a", 5)});
  const Image image = RenderFigure(spec);
  const FigureLayout layout = LayoutFigure(spec);
  const PixelRect band = layout.title_band;
  ASSERT_GT(band.bottom, band.top);
  EXPECT_GT(NonWhiteIn(image, band), 200);
  // The short title is centred: the band's left fifth is empty.
  EXPECT_EQ(NonWhiteIn(image, {band.left, band.top, band.right / 5, band.bottom}), 0);
  // Inside the plot, between gridlines and away from the curve at y = 5.
  const PanelLayout& panel = layout.panels[0];
  const auto a = DataToPixel(panel, 0.5, 9.7), b = DataToPixel(panel, 1.5, 8.3);
  EXPECT_EQ(NonWhiteIn(image, {a[0], a[1], b[0], b[1]}), 0);
}

TEST(RenderTest, LegendShowsEachSeriesColourBesideItsLabel) {
  const FigureSpec spec =
      OnePanel({Horizontal("commanded", 2), Horizontal("actual", 3)}, /*legend=*/true);
  const Image image = RenderFigure(spec);
  const PanelLayout panel = LayoutFigure(spec).panels[0];
  ASSERT_TRUE(panel.legend.has_value());
  EXPECT_TRUE(panel.plot.Contains(panel.legend->left, panel.legend->top));
  EXPECT_TRUE(panel.plot.Contains(panel.legend->right - 1, panel.legend->bottom - 1));
  ASSERT_EQ(panel.legend_samples.size(), 2u);
  for (int i = 0; i < 2; ++i) {
    const auto [sx, sy] = panel.legend_samples[i];
    EXPECT_TRUE(panel.legend->Contains(sx, sy));
    EXPECT_EQ(PixelAt(image, sx, sy), PaletteColour(i)) << "legend entry " << i;
  }
  // Label text to the right of the samples.
  const auto [sx, sy] = panel.legend_samples[0];
  EXPECT_GT(NonWhiteIn(image, {sx + 40, sy - 8, panel.legend->right, sy + 8}), 30);
  // The curves sit low, so the legend goes to the top of the plot.
  EXPECT_LT(panel.legend->bottom, DataToPixel(panel, 0, 5)[1]);
}

TEST(RenderTest, ReversedAxisPutsLargeValuesAtTheBottom) {
  FigureSpec spec = OnePanel({Horizontal("depth", 90)});
  spec.panels[0].y.min = 0.0;
  spec.panels[0].y.max = 100.0;
  spec.panels[0].y.reversed = true;
  const Image image = RenderFigure(spec);
  const PanelLayout panel = LayoutFigure(spec).panels[0];
  const auto deep = DataToPixel(panel, 5, 90), shallow = DataToPixel(panel, 5, 10);
  EXPECT_GT(deep[1], shallow[1]);
  EXPECT_NEAR(DataToPixel(panel, 5, 100)[1], panel.plot.bottom, 1e-9);
  EXPECT_GT(deep[1], 0.5 * (panel.plot.top + panel.plot.bottom));
  EXPECT_EQ(PixelAt(image, deep[0], deep[1]), PaletteColour(0));
  EXPECT_TRUE(IsWhite(PixelAt(image, shallow[0], shallow[1])));
}

TEST(RenderTest, AutomaticRangeUsesNiceTicksThatCoverTheData) {
  FigureSpec spec = OnePanel({{"a", {0.13, 4.0, 9.71}, {-3.3, 17.2, 41.9}}});
  spec.panels[0].x = {"Time (s)", std::nullopt, std::nullopt, false};
  spec.panels[0].y = {"Pitch (deg)", std::nullopt, std::nullopt, false};
  const PanelLayout panel = LayoutFigure(spec).panels[0];
  for (const AxisLayout* axis : {&panel.x, &panel.y}) {
    const double mantissa =
        axis->tick_step / std::pow(10.0, std::floor(std::log10(axis->tick_step)));
    EXPECT_TRUE(std::abs(mantissa - 1) < 1e-9 || std::abs(mantissa - 2) < 1e-9 ||
                std::abs(mantissa - 5) < 1e-9)
        << "step " << axis->tick_step;
    ASSERT_GE(axis->ticks.size(), 3u);
    EXPECT_DOUBLE_EQ(axis->ticks.front(), axis->min);
    EXPECT_DOUBLE_EQ(axis->ticks.back(), axis->max);
  }
  EXPECT_LE(panel.x.min, 0.13);
  EXPECT_GE(panel.x.max, 9.71);
  EXPECT_LT(panel.y.min, -3.3);
  EXPECT_GT(panel.y.max, 41.9);
}

TEST(RenderTest, CategoryTicksAreTheCategoriesLabelledByTheirNames) {
  FigureSpec spec = OnePanel({Horizontal("a", 3)});
  spec.panels[0].x = {"case", 0.0, 5.0, false,
                      {{1.0, "moment, 10 %"}, {2.0, "moment, 20 %"}, {3.0, "force, 10 %"}, {4.0, "force, 20 %"}}};
  const FigureLayout layout = LayoutFigure(spec);
  const PanelLayout& panel = layout.panels[0];
  EXPECT_EQ(panel.x.ticks, (std::vector<double>{1, 2, 3, 4}));
  EXPECT_EQ(panel.x.labels,
            (std::vector<std::string>{"moment, 10 %", "moment, 20 %", "force, 10 %", "force, 20 %"}));
  ASSERT_EQ(panel.y.labels.size(), panel.y.ticks.size());  // numbers as before
  EXPECT_EQ(panel.y.labels.front(), "0");
  EXPECT_EQ(panel.y.labels.back(), "10");
  // Each name is drawn under its tick.
  const Image image = RenderFigure(spec);
  for (double t : panel.x.ticks) {
    const double px = DataToPixel(panel, t, panel.y.min)[0];
    const PixelRect under{px - 10, panel.plot.bottom + 4, px + 10, panel.plot.bottom + 40};
    EXPECT_GT(NonWhiteIn(image, under), 0) << "no label under x = " << t;
  }
  // Names too wide for the room between their ticks are drawn smaller, down to 10 px.
  FigureSpec crowded = spec;
  crowded.panels[0].x.max = 13.0;
  crowded.panels[0].x.categories.clear();
  for (int k = 1; k <= 12; ++k)
    crowded.panels[0].x.categories.push_back({double(k), "sea case number " + std::to_string(k)});
  const PanelLayout crowded_panel = LayoutFigure(crowded).panels[0];
  EXPECT_GT(panel.x.label_px, 0);
  EXPECT_LT(crowded_panel.x.label_px, panel.x.label_px);
  EXPECT_GE(crowded_panel.x.label_px, 10);
}

TEST(RenderTest, PanelsInAColumnShareTheirFrameEdges) {
  FigureSpec spec = OnePanel({Horizontal("a", 5)});
  spec.rows = 2;
  spec.panels.push_back(spec.panels[0]);
  spec.panels[1].y = {"Stern plane (deg)", -12345.0, 12345.0, false};  // wider tick labels
  const FigureLayout layout = LayoutFigure(spec);
  ASSERT_EQ(layout.panels.size(), 2u);
  EXPECT_DOUBLE_EQ(layout.panels[0].plot.left, layout.panels[1].plot.left);
  EXPECT_DOUBLE_EQ(layout.panels[0].plot.right, layout.panels[1].plot.right);
  EXPECT_LE(layout.panels[0].cell.bottom, layout.panels[1].cell.top);
}

TEST(RenderTest, NonFinitePointsAreSkippedAndBreakTheLine) {
  Series s{"gappy", {}, {}};
  for (int i = 0; i <= 100; ++i) {
    const double x = 0.1 * i;
    s.x.push_back(x);
    s.y.push_back(x > 4 && x < 6 ? std::numeric_limits<double>::quiet_NaN() : 5.0);
  }
  s.x[90] = std::numeric_limits<double>::infinity();
  const FigureSpec spec = OnePanel({s});
  const Image image = RenderFigure(spec);
  const PanelLayout panel = LayoutFigure(spec).panels[0];
  const auto on = DataToPixel(panel, 2, 5), gap = DataToPixel(panel, 5, 5);
  EXPECT_EQ(PixelAt(image, on[0], on[1]), PaletteColour(0));
  EXPECT_TRUE(IsWhite(PixelAt(image, gap[0], gap[1])));
}

TEST(RenderTest, MissingFontIsAnErrorNamingTheFileAndPackage) {
  const std::string message =
      ErrorOf(OnePanel({Horizontal("a", 5)}), {"/nonexistent/NoSuchFont.ttf"});
  EXPECT_NE(message.find("/nonexistent/NoSuchFont.ttf"), std::string::npos) << message;
  EXPECT_NE(message.find("fonts-dejavu-core"), std::string::npos) << message;
}

TEST(RenderTest, SmcFontEnvironmentVariableOverridesTheDefaultFont) {
  ASSERT_EQ(setenv("SMC_FONT", "/nonexistent/FromEnv.ttf", 1), 0);
  const std::string message = ErrorOf(OnePanel({Horizontal("a", 5)}));
  unsetenv("SMC_FONT");
  EXPECT_NE(message.find("/nonexistent/FromEnv.ttf"), std::string::npos) << message;
}

TEST(RenderTest, MismatchedSeriesSizesAreAnError) {
  const std::string message = ErrorOf(OnePanel({{"pitch", {0, 1, 2}, {0, 1}}}));
  EXPECT_NE(message.find("series 0 (\"pitch\") has 3 x values but 2 y values"), std::string::npos)
      << message;
}

TEST(RenderTest, BadSpecsAreErrors) {
  FigureSpec empty;
  EXPECT_NE(ErrorOf(empty).find("no panels"), std::string::npos) << ErrorOf(empty);
  FigureSpec grid = OnePanel({Horizontal("a", 5)});
  grid.cols = 2;
  EXPECT_NE(ErrorOf(grid).find("has 1 panels but a 1 x 2 grid"), std::string::npos)
      << ErrorOf(grid);
  FigureSpec range = OnePanel({Horizontal("a", 5)});
  range.panels[0].y.min = 3.0;
  range.panels[0].y.max = 3.0;
  EXPECT_NE(ErrorOf(range).find("y-axis range [3, 3] is empty"), std::string::npos)
      << ErrorOf(range);
  FigureSpec tiny = OnePanel({Horizontal("a", 5)});
  tiny.width = 10;
  EXPECT_NE(ErrorOf(tiny).find("out of range"), std::string::npos) << ErrorOf(tiny);
}

TEST(RenderTest, WritePngWritesAFileThatLibpngReadsBack) {
  const Image image = RenderFigure(OnePanel({Horizontal("a", 5)}));
  const std::string path = test_support::TempPath("render_test_roundtrip.png").string();
  WritePng(image, path);
  std::ifstream file(path, std::ios::binary);
  char signature[8] = {};
  file.read(signature, 8);
  const unsigned char expected[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};
  for (int i = 0; i < 8; ++i)
    EXPECT_EQ(static_cast<unsigned char>(signature[i]), expected[i]) << "byte " << i;
  const Image back = ReadPng(path);
  EXPECT_EQ(back.width, image.width);
  EXPECT_EQ(back.height, image.height);
  EXPECT_TRUE(back.rgba == image.rgba);
  std::remove(path.c_str());
}

// A figure is opaque and is written as RGB; an image with transparent pixels keeps its alpha
// (RGBA), every byte of it, rows of odd width included.
TEST(RenderTest, EncodePngKeepsTheAlphaOfAnImageThatIsNotOpaque) {
  Image image{7, 5, PixelBytes(7 * 5 * 4)};
  for (std::size_t i = 0; i < image.rgba.size(); ++i) image.rgba[i] = static_cast<uint8_t>(37 * i + 11);
  const std::string path = test_support::TempPath("render_test_alpha.png").string();
  WritePng(image, path);
  const Image back = ReadPng(path);
  std::remove(path.c_str());
  EXPECT_EQ(back.width, 7);
  EXPECT_EQ(back.height, 5);
  EXPECT_TRUE(back.rgba == image.rgba);
  Image opaque = image;
  for (std::size_t i = 3; i < opaque.rgba.size(); i += 4) opaque.rgba[i] = 255;
  const std::string rgb = EncodePng(opaque), rgba = EncodePng(image);
  EXPECT_EQ(static_cast<int>(rgb[25]), 2) << "colour type RGB";
  EXPECT_EQ(static_cast<int>(rgba[25]), 6) << "colour type RGBA";
}

// The rows are compressed in fixed bands (png_io.cc): images with fewer rows than bands, as
// many, and a few more, opaque and not, all decode to every byte they were made of, by
// libpng, which checks the Adler-32 of the whole stream.
TEST(RenderTest, EncodePngRoundTripsImagesOfAnyHeightThroughItsBands) {
  for (int height : {1, 2, 3, 4, 5, 7, 9, 250}) {
    for (bool opaque : {true, false}) {
      Image image{13, height, PixelBytes(13 * static_cast<std::size_t>(height) * 4)};
      for (std::size_t i = 0; i < image.rgba.size(); ++i)
        image.rgba[i] = static_cast<uint8_t>((i % 4 == 3 && opaque) ? 255 : (i * i + 7 * i) % 251);
      const std::string path = test_support::TempPath("render_test_bands.png").string();
      WritePng(image, path);
      const Image back = ReadPng(path);
      std::remove(path.c_str());
      EXPECT_EQ(back.height, height);
      EXPECT_TRUE(back.rgba == image.rgba) << height << " rows, opaque " << opaque;
      EXPECT_EQ(EncodePng(image), EncodePng(image)) << "the same bytes every time";
    }
  }
}

TEST(RenderTest, WritePngNamesThePathItCannotWrite) {
  const Image image{4, 4, PixelBytes(64, 255)};
  try {
    WritePng(image, "/nonexistent-dir/out.png");
    FAIL() << "no RenderError";
  } catch (const RenderError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent-dir/out.png"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace smc::render
