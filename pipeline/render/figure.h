#pragma once
// Off-screen figure renderer: line plots for the chapter's figures, drawn with
// OpenGL through OSMesa (software llvmpipe; no display, no GPU) and labelled with
// FreeType text composited into the read-back image.
//
// A figure is a declarative FigureSpec: a title band on top, then rows x cols
// panels in row-major order. Each panel has a frame, light-grey gridlines at the
// major ticks, numeric tick labels, axis titles with units (the y title rotated
// 90 degrees, reading bottom to top), a panel title and a legend box with a line
// sample and label for every series. Series colours come from a fixed palette
// (PaletteColour) in series order, the same in every panel.
//
// Pixel coordinates used throughout this header: x grows to the right, y grows
// downward, the origin is the top-left corner of the image, and pixel (i, j)
// covers [i, i+1) x [j, j+1); its centre is (i + 0.5, j + 0.5). These are the
// coordinates of Image::rgba, whose first row is the top of the figure.
//
// Sizes are given for the default 1600 x 1000 figure and scale with
// min(width / 1600, height / 1000): tick labels 22 px, axis titles 25 px, panel
// titles 27 px, the figure title 32 px, data lines 2.5 px wide.
#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace smc::render {

// Bad input to the renderer (a malformed spec, a missing font, an unwritable path)
// or an OSMesa failure. The message is one sentence naming what failed.
class RenderError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// One curve, one legend entry. Points whose x or y is not finite are skipped and
// break the line there (a gap); they are not an error. x and y must have the
// same length. Text is UTF-8 (Greek letters and degree signs render).
struct Series {
  std::string label;
  std::vector<double> x, y;
  bool dashed = false;  // dashed line, e.g. for a reference or command signal
};

// One axis. With min and max absent the range is the data range widened to the
// enclosing "nice" ticks (steps of 1, 2 or 5 times a power of ten); on a y axis,
// an automatic bound that the data reach moves out one more step so no curve hides
// under the frame. Either bound may be fixed alone; then the other is chosen from
// the data (points outside the other axis's fixed bounds are ignored). min < max is
// required once both are known.
struct Axis {
  std::string title;  // with units, e.g. "Depth (ft)"
  std::optional<double> min, max;
  bool reversed = false;  // e.g. depth positive down, plotted growing downward
  // Categories instead of numbers: when not empty, the ticks are exactly these positions
  // (those inside the range), each labelled with its text, e.g. a case's name under its group
  // of points. Labels too wide for their spacing are drawn smaller (down to 10 px).
  std::vector<std::pair<double, std::string>> categories = {};
};

struct Panel {
  std::string title;
  Axis x, y;
  std::vector<Series> series;
  bool legend = true;  // drawn only when some series has a non-empty label
};

struct FigureSpec {
  std::string title;  // e.g. "Figure 28. Vertical-plane path under a pure moment disturbance"
  int width = 1600, height = 1000;  // pixels, each in [200, 8192]
  int rows = 1, cols = 1;
  std::vector<Panel> panels;  // row-major, exactly rows * cols
};

// Allocates like std::allocator, but resize() leaves new bytes uninitialised: a figure's
// pixels are all written by the renderer (or the PNG decoder), so zero-filling its
// 6.4 MB first would only cost time.
template <typename T>
struct UninitialisedAllocator : std::allocator<T> {
  template <typename U>
  struct rebind {
    using other = UninitialisedAllocator<U>;
  };
  UninitialisedAllocator() = default;
  template <typename U>
  UninitialisedAllocator(const UninitialisedAllocator<U>&) noexcept {}
  template <typename U>
  void construct(U* p) noexcept {
    ::new (static_cast<void*>(p)) U;  // default-initialised: no value written
  }
  template <typename U, typename... Args>
  void construct(U* p, Args&&... args) {
    ::new (static_cast<void*>(p)) U(std::forward<Args>(args)...);
  }
};
using PixelBytes = std::vector<uint8_t, UninitialisedAllocator<uint8_t>>;

struct Image {
  int width = 0, height = 0;
  PixelBytes rgba;  // width * height * 4 bytes, top row first
};

// Where text comes from. An empty font_path means: the SMC_FONT environment
// variable if set, else kDefaultFontPath.
inline constexpr const char* kDefaultFontPath = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";
struct RenderOptions {
  std::string font_path;
};

struct Rgb {
  uint8_t r, g, b;
  bool operator==(const Rgb&) const = default;
};

// Colour of the i-th series of a panel; the palette (10 colours, the Tableau /
// matplotlib "tab10" set) repeats after its end.
Rgb PaletteColour(std::size_t series_index);

// Pixel rectangle, half-open: [left, right) x [top, bottom).
struct PixelRect {
  double left = 0, top = 0, right = 0, bottom = 0;
  bool Contains(double px, double py) const {
    return px >= left && px < right && py >= top && py < bottom;
  }
};

// An axis after layout: the resolved range and the major ticks, in data units.
struct AxisLayout {
  double min = 0, max = 1;
  bool reversed = false;
  double tick_step = 0.1;
  std::vector<double> ticks;
  std::vector<std::string> labels;  // one per tick: the number, or the category's text
  int label_px = 0;                 // size of the tick labels (0: the figure's tick size)
};

// Where one panel lands in the image. plot is the frame's inside: data points
// with min <= value <= max map into it and lines are clipped to it.
struct PanelLayout {
  PixelRect cell;  // the panel's share of the figure, titles and labels included
  PixelRect plot;
  AxisLayout x, y;
  std::optional<PixelRect> legend;  // the legend box, frame included
  // Centre of the legend's line sample for series i (pixel coordinates).
  std::vector<std::array<double, 2>> legend_samples;
};

struct FigureLayout {
  PixelRect title_band;  // empty (zero height) when the figure has no title
  std::vector<PanelLayout> panels;
};

// Validates spec and lays it out exactly as RenderFigure draws it. The font is
// loaded to measure tick labels and legend entries.
// Throws RenderError on a bad spec or a missing or unreadable font.
FigureLayout LayoutFigure(const FigureSpec& spec, const RenderOptions& options = {});

// Maps a data point of a laid-out panel to pixel coordinates (see top of file):
//   px = plot.left + (x - x.min) / (x.max - x.min) * (plot.right - plot.left)
//   py = plot.bottom - (y - y.min) / (y.max - y.min) * (plot.bottom - plot.top)
// with (x.max - x) in place of (x - x.min) when x is reversed, and likewise for y
// (a reversed y axis puts y.max at the bottom).
std::array<double, 2> DataToPixel(const PanelLayout& panel, double x, double y);

// Renders the figure. Throws RenderError with a sentence on: a bad spec (no
// panels, panels.size() != rows * cols, x/y size mismatch in a series, a
// non-finite or empty axis range, a size out of range), a missing or unreadable
// font file (naming the file and the Debian package fonts-dejavu-core), or an
// OSMesa context failure.
Image RenderFigure(const FigureSpec& spec, const RenderOptions& options = {});

// Starts, on a background thread, what the first figure of a process would otherwise pay
// for before drawing: loading OSMesa (and LLVM behind it), creating an off-screen context
// and compiling llvmpipe's shaders (by drawing a small figure, then discarded). A job that
// will draw calls it before its computation, so that the two overlap; RenderFigure then
// waits for it to finish instead of doing the same work. Later calls start nothing. Failures
// are not reported here: RenderFigure meets them and reports them as it does without it.
// The returned handle waits for the thread when destroyed: a job keeps it until it ends, so
// that the thread never outlives the job (a job that fails, e.g. out of memory, and the
// process exiting after it would otherwise unload libraries under the thread).
class RendererWarmUp {
 public:
  RendererWarmUp() = default;
  RendererWarmUp(const RendererWarmUp&) = delete;
  RendererWarmUp& operator=(const RendererWarmUp&) = delete;
  ~RendererWarmUp();
};
[[nodiscard]] RendererWarmUp PrepareRenderer();

// Writes image as an 8-bit RGBA PNG with libpng. Throws RenderError naming path
// when the file cannot be opened or written, or when the image is malformed.
void WritePng(const Image& image, const std::string& path);

// The bytes of the PNG file WritePng would write (for reports assembled in memory).
// Throws RenderError when the image is malformed or libpng fails.
std::string EncodePng(const Image& image);

// Reads a PNG written by WritePng (or any 8-bit PNG; converted to RGBA).
// Throws RenderError naming path when the file is missing or not a PNG.
Image ReadPng(const std::string& path);

}  // namespace smc::render
