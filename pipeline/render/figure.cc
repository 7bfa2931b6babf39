#include "pipeline/render/figure.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <future>
#include <system_error>
#include <unistd.h>
#include <limits>
#include <mutex>

#include "pipeline/common/address_space.h"
#include "pipeline/render/osmesa_api.h"
#include "pipeline/render/text.h"

namespace smc::render {
namespace {

using internal::Font;
using internal::HAlign;
using internal::VAlign;

const internal::OsMesaApi& GL() { return internal::OsMesa(); }

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Every length of the figure, in pixels, scaled from the 1600 x 1000 design size.
struct Sizes {
  explicit Sizes(const FigureSpec& spec)
      : s(std::min(spec.width / 1600.0, spec.height / 1000.0)),
        tick_px(Px(22)),
        label_px(Px(25)),
        panel_title_px(Px(27)),
        title_px(Px(32)),
        legend_px(Px(21)),
        line_w(2.5 * s),
        grid_w(std::max(1.0, std::round(1.0 * s))),
        frame_w(std::max(1.0, std::round(1.5 * s))),
        tick_len(std::round(9 * s)),
        pad(std::round(14 * s)),
        gap(std::round(8 * s)) {}
  int Px(double design) const { return std::max(8, static_cast<int>(std::lround(design * s))); }
  double s;
  int tick_px, label_px, panel_title_px, title_px, legend_px;
  double line_w, grid_w, frame_w, tick_len, pad, gap;
};

const Rgb kText{0, 0, 0};
const Rgb kTickText{38, 38, 38};
const Rgb kFrame{38, 38, 38};
const Rgb kGrid{222, 222, 222};
const Rgb kLegendFrame{170, 170, 170};

std::string Quoted(const std::string& s) { return s.empty() ? std::string() : " (\"" + s + "\")"; }

void CheckBound(const std::optional<double>& v, const std::string& where) {
  if (v && !std::isfinite(*v)) throw RenderError(where + " is not a finite number.");
}

void Validate(const FigureSpec& spec) {
  if (spec.width < 200 || spec.width > 8192 || spec.height < 200 || spec.height > 8192) {
    throw RenderError("Figure size " + std::to_string(spec.width) + " x " +
                      std::to_string(spec.height) +
                      " px is out of range; width and height must each be in [200, 8192].");
  }
  if (spec.rows < 1 || spec.cols < 1) {
    throw RenderError("Figure grid " + std::to_string(spec.rows) + " x " +
                      std::to_string(spec.cols) + " is invalid; rows and cols must be at least 1.");
  }
  if (spec.panels.empty()) throw RenderError("Figure spec has no panels; give at least one.");
  if (spec.panels.size() != static_cast<std::size_t>(spec.rows) * spec.cols) {
    throw RenderError("Figure spec has " + std::to_string(spec.panels.size()) + " panels but a " +
                      std::to_string(spec.rows) + " x " + std::to_string(spec.cols) +
                      " grid; panels must number rows * cols.");
  }
  for (std::size_t p = 0; p < spec.panels.size(); ++p) {
    const Panel& panel = spec.panels[p];
    const std::string where = "Panel " + std::to_string(p) + Quoted(panel.title);
    for (const auto& [axis, name] : {std::pair{&panel.x, "x"}, std::pair{&panel.y, "y"}}) {
      CheckBound(axis->min, where + " " + name + "-axis min");
      CheckBound(axis->max, where + " " + name + "-axis max");
      if (axis->min && axis->max && !(*axis->min < *axis->max)) {
        char buf[160];
        std::snprintf(buf, sizeof buf,
                      " %s-axis range [%g, %g] is empty; min must be less than max.", name,
                      *axis->min, *axis->max);
        throw RenderError(where + buf);
      }
    }
    for (std::size_t i = 0; i < panel.series.size(); ++i) {
      const Series& s = panel.series[i];
      if (s.x.size() != s.y.size()) {
        throw RenderError(where + " series " + std::to_string(i) + Quoted(s.label) + " has " +
                          std::to_string(s.x.size()) + " x values but " +
                          std::to_string(s.y.size()) +
                          " y values; x and y must have the same length.");
      }
    }
  }
}

std::string FontPath(const RenderOptions& options) {
  if (!options.font_path.empty()) return options.font_path;
  if (const char* env = std::getenv("SMC_FONT"); env != nullptr && *env != '\0') return env;
  return kDefaultFontPath;
}

// ---- ticks ---------------------------------------------------------------------------

// Smallest step of the form {1, 2, 5} x 10^k that is >= raw.
double NiceStepAtLeast(double raw) {
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0, 10.0}) {
    if (m * mag >= raw * (1 - 1e-9)) return m * mag;
  }
  return 10 * mag;
}

std::string FormatTick(double v, double step) {
  if (std::abs(v) < step * 1e-6) v = 0;
  char buf[64];
  const double big = std::max(std::abs(v), step);
  if (big >= 1e6 || (v != 0 && big < 1e-4)) {
    std::snprintf(buf, sizeof buf, "%g", v);
  } else {
    const int decimals = std::max(0, -static_cast<int>(std::floor(std::log10(step) + 1e-9)));
    std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  }
  std::string out = buf;
  if (!out.empty() && out[0] == '-') out = "\u2212" + out.substr(1);  // typographic minus
  return out;
}

struct DataRange {
  double min = kNaN, max = kNaN;
  void Add(double v) {
    if (!(v >= min)) min = std::isnan(min) ? v : std::min(min, v);
    if (!(v <= max)) max = std::isnan(max) ? v : std::max(max, v);
  }
  bool Empty() const { return std::isnan(min); }
};

bool Within(const Axis& a, double v) { return (!a.min || v >= *a.min) && (!a.max || v <= *a.max); }

// Data ranges of a panel; a point counts towards one axis only when the other
// coordinate lies inside that axis's fixed bounds (so a zoomed x range zooms y).
std::pair<DataRange, DataRange> PanelData(const Panel& panel) {
  DataRange rx, ry;
  for (const Series& s : panel.series) {
    for (std::size_t i = 0; i < s.x.size(); ++i) {
      if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) continue;
      if (Within(panel.y, s.y[i])) rx.Add(s.x[i]);
      if (Within(panel.x, s.x[i])) ry.Add(s.y[i]);
    }
  }
  return {rx, ry};
}

// Resolves the range and ticks of one axis of length_px pixels. Ticks start about
// preferred_spacing_px apart and the step grows (1-2-5) until adjacent labels are at
// least min_spacing_px(layout) apart. keep_off_frame: an automatic bound that the
// data reach moves out by one step.
template <typename MinSpacing>
AxisLayout ResolveAxis(const Axis& axis, const DataRange& data, double length_px,
                       double preferred_spacing_px, bool keep_off_frame,
                       MinSpacing min_spacing_px) {
  double lo = axis.min.value_or(data.Empty() ? (axis.max ? *axis.max - 1 : 0) : data.min);
  double hi = axis.max.value_or(data.Empty() ? lo + 1 : data.max);
  if (!(lo < hi)) {
    const double half = lo != 0 ? std::abs(lo) * 0.05 : 0.5;
    if (!axis.min && !axis.max) {
      lo -= half, hi += half;
    } else if (axis.min) {
      hi = lo + 2 * half;
    } else {
      lo = hi - 2 * half;
    }
  }
  AxisLayout out;
  out.reversed = axis.reversed;
  if (!axis.categories.empty()) {
    out.min = lo, out.max = hi, out.tick_step = 1.0;
    for (const auto& [at, text] : axis.categories)
      if (at >= lo && at <= hi) out.ticks.push_back(at), out.labels.push_back(text);
    return out;
  }
  const double target = std::clamp(length_px / preferred_spacing_px, 2.0, 10.0);
  double step = NiceStepAtLeast((hi - lo) / target);
  for (int attempt = 0; attempt < 30; ++attempt) {
    out.tick_step = step;
    out.min = axis.min ? *axis.min : std::floor(lo / step + 1e-9) * step;
    out.max = axis.max ? *axis.max : std::ceil(hi / step - 1e-9) * step;
    if (keep_off_frame && !data.Empty()) {
      // A curve lying on the frame would be half hidden by it: give it one more step.
      const double near = 0.01 * (out.max - out.min);
      if (!axis.min && data.min - out.min < near) out.min -= step;
      if (!axis.max && out.max - data.max < near) out.max += step;
    }
    out.ticks.clear();
    for (double k = std::ceil(out.min / step - 1e-9); k * step <= out.max + step * 1e-9; k += 1) {
      out.ticks.push_back(std::abs(k) < 0.5 ? 0.0 : k * step);
    }
    out.labels.clear();
    for (double t : out.ticks) out.labels.push_back(FormatTick(t, step));
    const double spacing = step / (out.max - out.min) * length_px;
    if (out.ticks.size() <= 2 || spacing >= min_spacing_px(out)) break;
    step = NiceStepAtLeast(step * 1.01);
  }
  return out;
}

// ---- layout ---------------------------------------------------------------------------

double Fraction(const AxisLayout& a, double v) {
  const double f = (v - a.min) / (a.max - a.min);
  return a.reversed ? 1 - f : f;
}

int FitSize(Font& font, const std::string& text, int size_px, double max_width) {
  while (size_px > 10 && font.Width(text, size_px) > max_width) --size_px;
  return size_px;
}

int MaxLabelWidth(Font& font, const AxisLayout& a, int size_px) {
  int w = 0;
  for (const std::string& label : a.labels) w = std::max(w, font.Width(label, a.label_px ? a.label_px : size_px));
  return w;
}

// Category labels wider than the room between their ticks (length_px over the range) are
// drawn smaller, down to 10 px.
void FitCategoryLabels(const Axis& axis, double length_px, int tick_px, double gap_px, Font& font,
                       AxisLayout& a) {
  if (axis.categories.empty() || a.ticks.size() < 2) return;
  double room = length_px;
  for (std::size_t k = 1; k < a.ticks.size(); ++k)
    room = std::min(room, std::abs(a.ticks[k] - a.ticks[k - 1]) / (a.max - a.min) * length_px);
  a.label_px = tick_px;
  for (const std::string& label : a.labels)
    a.label_px = std::min(a.label_px, FitSize(font, label, tick_px, room - gap_px));
}

bool SegmentHitsRect(double x0, double y0, double x1, double y1, const PixelRect& r) {
  if (std::max(x0, x1) < r.left || std::min(x0, x1) > r.right || std::max(y0, y1) < r.top ||
      std::min(y0, y1) > r.bottom) {
    return false;
  }
  // Liang-Barsky clip of the parametric segment against the rectangle.
  double t0 = 0, t1 = 1;
  const double dx = x1 - x0, dy = y1 - y0;
  const double p[4] = {-dx, dx, -dy, dy};
  const double q[4] = {x0 - r.left, r.right - x0, y0 - r.top, r.bottom - y0};
  for (int i = 0; i < 4; ++i) {
    if (p[i] == 0) {
      if (q[i] < 0) return false;
    } else {
      const double t = q[i] / p[i];
      if (p[i] < 0)
        t0 = std::max(t0, t);
      else
        t1 = std::min(t1, t);
    }
  }
  return t0 <= t1;
}

// Places the legend in the candidate position that the fewest line segments cross.
void LayoutLegend(const Panel& panel, const Sizes& z, Font& font, PanelLayout& out) {
  std::vector<std::size_t> entries;
  for (std::size_t i = 0; i < panel.series.size(); ++i) {
    if (!panel.series[i].label.empty()) entries.push_back(i);
  }
  out.legend_samples.assign(panel.series.size(), {kNaN, kNaN});
  if (!panel.legend || entries.empty()) return;
  const double row_h = font.LineHeight(z.legend_px) * 1.2;
  const double pad_x = 0.6 * z.legend_px, pad_y = 0.4 * z.legend_px;
  const double sample_len = 2.4 * z.legend_px, inset = 0.7 * z.legend_px;
  int text_w = 0;
  for (std::size_t i : entries)
    text_w = std::max(text_w, font.Width(panel.series[i].label, z.legend_px));
  const double w = pad_x + sample_len + z.gap + text_w + pad_x;
  const double h = 2 * pad_y + row_h * entries.size();
  const PixelRect& p = out.plot;
  const double l = p.left + inset, r = p.right - inset - w, cx = 0.5 * (p.left + p.right - w);
  const double t = p.top + inset, b = p.bottom - inset - h, cy = 0.5 * (p.top + p.bottom - h);
  const double candidates[][2] = {{r, t},  {l, t},  {r, b},  {l, b},
                                  {cx, t}, {cx, b}, {r, cy}, {l, cy}};
  PixelRect best;
  long best_hits = std::numeric_limits<long>::max();
  for (const auto& c : candidates) {
    const PixelRect box{c[0], c[1], c[0] + w, c[1] + h};
    long hits = 0;
    for (const Series& s : panel.series) {
      bool have_previous = false;
      std::array<double, 2> previous{};
      for (std::size_t i = 0; i < s.x.size(); ++i) {
        if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) {
          have_previous = false;
          continue;
        }
        const auto q = DataToPixel(out, s.x[i], s.y[i]);
        if (have_previous ? SegmentHitsRect(previous[0], previous[1], q[0], q[1], box)
                          : box.Contains(q[0], q[1])) {
          ++hits;
        }
        previous = q;
        have_previous = true;
      }
    }
    if (hits < best_hits) best_hits = hits, best = box;
  }
  out.legend = best;
  for (std::size_t k = 0; k < entries.size(); ++k) {
    out.legend_samples[entries[k]] = {best.left + pad_x + 0.5 * sample_len,
                                      best.top + pad_y + row_h * (k + 0.5)};
  }
}

struct Margins {
  double top = 0, bottom = 0, left = 0, right = 0;
};

// Panels in a row share top and bottom margins, panels in a column share left and right ones,
// so that frames line up across the figure.
void ShareMargins(std::vector<Margins>& m, int cols, double Margins::*member, bool by_row) {
  const std::size_t n = m.size(), c = static_cast<std::size_t>(cols);
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < n; ++j) {
      const bool same = by_row ? (i / c == j / c) : (i % c == j % c);
      if (same) m[i].*member = std::max(m[i].*member, m[j].*member);
    }
}

// Each panel's cell and its top and bottom margins (titles, tick labels, axis title).
void PlaceCells(const FigureSpec& spec, const Sizes& z, Font& font, double band_h,
                FigureLayout& out, std::vector<Margins>& m) {
  const double cell_w = (spec.width - 2 * z.pad) / spec.cols;
  const double cell_h = (spec.height - band_h - z.pad) / spec.rows;
  const int tick_line = font.LineHeight(z.tick_px), label_line = font.LineHeight(z.label_px);
  for (std::size_t i = 0; i < spec.panels.size(); ++i) {
    const Panel& p = spec.panels[i];
    const int row = static_cast<int>(i) / spec.cols, col = static_cast<int>(i) % spec.cols;
    out.panels[i].cell = {z.pad + col * cell_w, band_h + row * cell_h, z.pad + (col + 1) * cell_w,
                          band_h + (row + 1) * cell_h};
    m[i].top = p.title.empty()
                   ? z.pad + 0.5 * tick_line
                   : font.LineHeight(z.panel_title_px) + z.gap + z.frame_w + 0.5 * z.pad;
    m[i].bottom =
        z.frame_w + z.gap + tick_line + (p.x.title.empty() ? 0 : z.gap + label_line) + z.pad;
  }
  ShareMargins(m, spec.cols, &Margins::top, true);
  ShareMargins(m, spec.cols, &Margins::bottom, true);
}

// The x axes, twice: the first pass widens the right margins so that the last tick label
// does not overhang the cell, the second resolves the axes in the final widths.
void ResolveXAxes(const FigureSpec& spec, const Sizes& z, Font& font,
                  const std::vector<std::pair<DataRange, DataRange>>& data, FigureLayout& out,
                  std::vector<Margins>& m) {
  for (int pass = 0; pass < 2; ++pass) {
    for (std::size_t i = 0; i < spec.panels.size(); ++i) {
      const Panel& p = spec.panels[i];
      PanelLayout& pl = out.panels[i];
      if (pass == 0) m[i].right = 2 * z.pad;
      const double plot_w = pl.cell.right - pl.cell.left - m[i].left - m[i].right;
      pl.x = ResolveAxis(p.x, data[i].first, plot_w, 150 * z.s, false, [&](const AxisLayout& a) {
        return MaxLabelWidth(font, a, z.tick_px) + 2.0 * z.tick_px;
      });
      FitCategoryLabels(p.x, plot_w, z.tick_px, z.tick_px, font, pl.x);
      if (pass == 0 && !pl.x.ticks.empty()) {
        const std::size_t last = pl.x.reversed ? 0 : pl.x.ticks.size() - 1;
        const double last_frac = Fraction(pl.x, pl.x.ticks[last]);
        const int size = pl.x.label_px ? pl.x.label_px : z.tick_px;
        const double overhang = 0.5 * font.Width(pl.x.labels[last], size) - (1 - last_frac) * plot_w;
        m[i].right = std::max(m[i].right, z.pad + overhang);
      }
    }
    if (pass == 0) ShareMargins(m, spec.cols, &Margins::right, false);
  }
}

// Lays out a validated spec.
FigureLayout Layout(const FigureSpec& spec, const Sizes& z, Font& font) {
  FigureLayout out;
  const double band_h = spec.title.empty() ? z.pad : font.LineHeight(z.title_px) + 2 * z.pad;
  out.title_band = {0, 0, static_cast<double>(spec.width), spec.title.empty() ? 0 : band_h};
  const int tick_line = font.LineHeight(z.tick_px), label_line = font.LineHeight(z.label_px);
  const std::size_t n = spec.panels.size();
  out.panels.resize(n);
  std::vector<Margins> m(n);
  std::vector<std::pair<DataRange, DataRange>> data(n);
  for (std::size_t i = 0; i < n; ++i) data[i] = PanelData(spec.panels[i]);
  PlaceCells(spec, z, font, band_h, out, m);

  const double y_min_gap = 1.6 * tick_line;
  for (std::size_t i = 0; i < n; ++i) {
    const Panel& p = spec.panels[i];
    PanelLayout& pl = out.panels[i];
    const double plot_h = pl.cell.bottom - pl.cell.top - m[i].top - m[i].bottom;
    pl.y = ResolveAxis(p.y, data[i].second, plot_h, 95 * z.s, true,
                       [&](const AxisLayout&) { return y_min_gap; });
    m[i].left = z.pad + (p.y.title.empty() ? 0 : label_line + z.gap) +
                MaxLabelWidth(font, pl.y, z.tick_px) + z.gap + z.frame_w;
  }
  ShareMargins(m, spec.cols, &Margins::left, false);
  ResolveXAxes(spec, z, font, data, out, m);
  for (std::size_t i = 0; i < n; ++i) {
    PanelLayout& pl = out.panels[i];
    pl.plot = {pl.cell.left + m[i].left, pl.cell.top + m[i].top, pl.cell.right - m[i].right,
               pl.cell.bottom - m[i].bottom};
    if (pl.plot.right - pl.plot.left < 20 || pl.plot.bottom - pl.plot.top < 20) {
      throw RenderError(
          "Panel " + std::to_string(i) + Quoted(spec.panels[i].title) +
          " leaves less than 20 px for the plot; enlarge the figure or use fewer panels.");
    }
    LayoutLegend(spec.panels[i], z, font, pl);
  }
  return out;
}

// ---- OpenGL ---------------------------------------------------------------------------

// PrepareRenderer's background thread (waited for by the RendererWarmUp handles).
struct WarmUp {
  std::mutex mutex;
  std::shared_future<void> done;  // invalid until PrepareRenderer starts the thread
};
WarmUp& TheWarmUp() {
  static WarmUp warm_up;
  return warm_up;
}
thread_local bool t_in_warm_up = false;  // true on the warm-up thread

void WaitForWarmUp() {
  WarmUp& w = TheWarmUp();
  std::shared_future<void> done;
  {
    std::lock_guard<std::mutex> lock(w.mutex);
    done = w.done;
  }
  if (done.valid()) done.wait();
}

// OSMesa contexts are kept for the process and handed to one rendering at a time:
// creating one costs more than drawing a figure (llvmpipe compiles its shaders with
// LLVM per context). A lease returns its context to the pool; the contexts of the pool
// are never destroyed (the process's end frees them).
class ContextPool {
 public:
  class Lease {
   public:
    explicit Lease(ContextPool& pool) : pool_(pool), ctx_(pool.Take()) {}
    ~Lease() {
      GL().MakeCurrent(nullptr, nullptr, GL_UNSIGNED_BYTE, 0, 0);
      pool_.Give(ctx_);
    }
    Lease(const Lease&) = delete;
    Lease& operator=(const Lease&) = delete;
    OSMesaContext get() const { return ctx_; }

   private:
    ContextPool& pool_;
    OSMesaContext ctx_;
  };
  static ContextPool& Instance() {
    static ContextPool* pool = new ContextPool;  // never destroyed, like its contexts
    return *pool;
  }

 private:
  OSMesaContext Take() {
    // PrepareRenderer's thread leaves a warm context in the pool: wait for it rather than
    // create a second one (the thread itself takes a context too, and must not wait).
    if (!t_in_warm_up) WaitForWarmUp();
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (!idle_.empty()) {
        OSMesaContext ctx = idle_.back();
        idle_.pop_back();
        return ctx;
      }
    }
    OSMesaContext ctx = GL().CreateContextExt(OSMESA_RGBA, 0, 0, 0, nullptr);
    if (ctx == nullptr) {
      throw RenderError(
          "OSMesa could not create an off-screen RGBA context (is libosmesa6 installed?).");
    }
    return ctx;
  }
  void Give(OSMesaContext ctx) {
    std::lock_guard<std::mutex> lock(mutex_);
    idle_.push_back(ctx);
  }
  std::mutex mutex_;
  std::vector<OSMesaContext> idle_;
};

void Colour(Rgb c) { GL().Color4ub(c.r, c.g, c.b, 255); }

// Axis-aligned rectangle snapped to whole pixels (crisp frames, ticks and gridlines).
void FillRect(double l, double t, double r, double b, Rgb c) {
  Colour(c);
  GL().Begin(GL_QUADS);
  GL().Vertex2d(std::round(l), std::round(t));
  GL().Vertex2d(std::round(r), std::round(t));
  GL().Vertex2d(std::round(r), std::round(b));
  GL().Vertex2d(std::round(l), std::round(b));
  GL().End();
}

void StrokeRect(const PixelRect& r, double w, Rgb c) {
  FillRect(r.left - w, r.top - w, r.right + w, r.top, c);
  FillRect(r.left - w, r.bottom, r.right + w, r.bottom + w, c);
  FillRect(r.left - w, r.top, r.left, r.bottom, c);
  FillRect(r.right, r.top, r.right + w, r.bottom, c);
}

// A line style: colour, width and (for dashed series) the dash and gap lengths.
struct Stroke {
  Rgb colour;
  double width_px;
  double dash_px = 0, gap_px = 0;  // dash_px == 0: solid
};

Stroke SeriesStroke(const Series& s, std::size_t index, const Sizes& z) {
  Stroke st{PaletteColour(index), z.line_w};
  if (s.dashed) st.dash_px = 6 * z.line_w, st.gap_px = 3.5 * z.line_w;
  return st;
}

// Strokes a polyline (x0, y0, x1, y1, ... in pixels) as three triangle strips: an
// opaque core and a one-pixel feather on each side whose alpha falls to zero.
// Vertices sit on mitred normals, so consecutive segments join without the seams
// that GL_LINE_SMOOTH leaves at every segment end. At a turn sharper than 120
// degrees (a chattering signal reverses at every sample) a miter would collapse,
// so the strip ends there and the next one starts square to its own segment.
void StrokeSolid(const std::vector<double>& xy, const Stroke& st) {
  const std::size_t n = xy.size() / 2;
  if (n < 2) return;
  const double inner = std::max(0.0, 0.5 * st.width_px - 0.5), outer = 0.5 * st.width_px + 0.5;
  auto direction = [&](std::size_t i) {  // unit direction of segment i -> i+1
    const double dx = xy[2 * i + 2] - xy[2 * i], dy = xy[2 * i + 3] - xy[2 * i + 1];
    const double len = std::hypot(dx, dy);
    return len > 0 ? std::array<double, 2>{dx / len, dy / len} : std::array<double, 2>{1, 0};
  };
  struct Vertex {
    double x, y, nx, ny;  // position and mitred normal (unit width)
  };
  std::vector<Vertex> strip;
  const Rgb c = st.colour;
  auto emit = [&] {
    const double bands[3][2] = {{outer, inner}, {inner, -inner}, {-inner, -outer}};
    for (const auto& band : bands) {
      GL().Begin(GL_TRIANGLE_STRIP);
      for (const Vertex& v : strip) {
        for (double off : band) {
          GL().Color4ub(c.r, c.g, c.b, std::abs(off) > inner ? 0 : 255);
          GL().Vertex2d(v.x + off * v.nx, v.y + off * v.ny);
        }
      }
      GL().End();
    }
    strip.clear();
  };
  for (std::size_t i = 0; i < n; ++i) {
    const double x = xy[2 * i], y = xy[2 * i + 1];
    const auto d1 = direction(i == n - 1 ? i - 1 : i);
    const auto d0 = i == 0 ? d1 : direction(i - 1);
    const double tx = d0[0] + d1[0], ty = d0[1] + d1[1], tlen = std::hypot(tx, ty);
    const double cos_half = tlen / 2;  // cosine of half the turn between d0 and d1
    if (cos_half < 0.5) {
      strip.push_back({x, y, -d0[1], d0[0]});
      emit();
      strip.push_back({x, y, -d1[1], d1[0]});
      continue;
    }
    // Miter: normal of the mean tangent, lengthened by 1 / cos(half the turn).
    strip.push_back({x, y, -ty / tlen / cos_half, tx / tlen / cos_half});
  }
  emit();
}

// Strokes a polyline, cutting it into dashes by arc length when the stroke is dashed.
void StrokePolyline(const std::vector<double>& xy, const Stroke& st) {
  if (st.dash_px <= 0) {
    StrokeSolid(xy, st);
    return;
  }
  const double period = st.dash_px + st.gap_px;
  double phase = 0;  // arc length into the current period
  std::vector<double> dash;
  for (std::size_t i = 0; i + 3 < xy.size(); i += 2) {
    const double x0 = xy[i], y0 = xy[i + 1], dx = xy[i + 2] - x0, dy = xy[i + 3] - y0;
    const double len = std::hypot(dx, dy);
    double t = 0;  // arc length along this segment
    while (t < len) {
      const bool on = phase < st.dash_px;
      const double step = std::min(len - t, (on ? st.dash_px : period) - phase);
      if (on) {
        if (dash.empty()) dash = {x0 + dx * t / len, y0 + dy * t / len};
        dash.push_back(x0 + dx * (t + step) / len);
        dash.push_back(y0 + dy * (t + step) / len);
      }
      t += step;
      phase += step;
      if (phase >= st.dash_px && !dash.empty()) {
        StrokeSolid(dash, st);
        dash.clear();
      }
      if (phase >= period) phase = 0;
    }
  }
  StrokeSolid(dash, st);
}

void DrawSeries(const Series& s, const PanelLayout& pl, const Stroke& st, std::vector<double>& xy) {
  // Points closer than this to the last kept one are dropped (unless they end a run):
  // invisible at the line width, and they would only multiply triangles.
  constexpr double kMinStepPx = 0.75;
  auto flush = [&] {
    if (xy.size() == 2) {  // an isolated point: a dot of the line's width
      // GL_POINT_SMOOTH only around the point: while it is on, llvmpipe draws every
      // primitive with a fragment shader variant of its own (the same pixels for triangles),
      // which costs a shader compilation per process (about 10 ms) in figures without dots.
      const Rgb c = st.colour;
      GL().Enable(GL_POINT_SMOOTH);
      GL().Color4ub(c.r, c.g, c.b, 255);
      GL().Begin(GL_POINTS);
      GL().Vertex2d(xy[0], xy[1]);
      GL().End();
      GL().Disable(GL_POINT_SMOOTH);
    }
    StrokePolyline(xy, st);
    xy.clear();
  };
  for (std::size_t i = 0; i < s.x.size(); ++i) {
    if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) {
      flush();
      continue;
    }
    const auto q = DataToPixel(pl, s.x[i], s.y[i]);
    // Far-off points are clamped so the rasteriser's float arithmetic stays exact enough.
    const double px = std::clamp(q[0], -1e6, 1e6), py = std::clamp(q[1], -1e6, 1e6);
    const bool run_ends =
        i + 1 == s.x.size() || !std::isfinite(s.x[i + 1]) || !std::isfinite(s.y[i + 1]);
    const std::size_t n = xy.size();
    const double moved =
        n >= 2 ? std::max(std::abs(px - xy[n - 2]), std::abs(py - xy[n - 1])) : 1e9;
    if (moved < kMinStepPx && !(run_ends && moved > 0)) continue;
    xy.push_back(px);
    xy.push_back(py);
  }
  flush();
}

void DrawPanelGl(const Panel& panel, const PanelLayout& pl, const Sizes& z, int image_h) {
  const PixelRect& p = pl.plot;
  for (double t : pl.x.ticks) {
    const double px = DataToPixel(pl, t, pl.y.min)[0];
    if (px - p.left > z.grid_w && p.right - px > z.grid_w) {
      FillRect(px - 0.5 * z.grid_w, p.top, px + 0.5 * z.grid_w, p.bottom, kGrid);
    }
  }
  for (double t : pl.y.ticks) {
    const double py = DataToPixel(pl, pl.x.min, t)[1];
    if (py - p.top > z.grid_w && p.bottom - py > z.grid_w) {
      FillRect(p.left, py - 0.5 * z.grid_w, p.right, py + 0.5 * z.grid_w, kGrid);
    }
  }

  GL().Enable(GL_SCISSOR_TEST);
  const int sl = static_cast<int>(std::round(p.left)), st = static_cast<int>(std::round(p.top));
  const int sr = static_cast<int>(std::round(p.right)), sb = static_cast<int>(std::round(p.bottom));
  GL().Scissor(sl, image_h - sb, sr - sl, sb - st);  // GL's window origin is bottom-left
  GL().PointSize(static_cast<GLfloat>(1.6 * z.line_w));
  std::vector<double> xy;
  for (std::size_t i = 0; i < panel.series.size(); ++i) {
    DrawSeries(panel.series[i], pl, SeriesStroke(panel.series[i], i, z), xy);
  }
  GL().Disable(GL_SCISSOR_TEST);

  for (double t : pl.x.ticks) {
    const double px = DataToPixel(pl, t, pl.y.min)[0];
    FillRect(px - 0.5 * z.frame_w, p.bottom - z.tick_len, px + 0.5 * z.frame_w, p.bottom, kFrame);
  }
  for (double t : pl.y.ticks) {
    const double py = DataToPixel(pl, pl.x.min, t)[1];
    FillRect(p.left, py - 0.5 * z.frame_w, p.left + z.tick_len, py + 0.5 * z.frame_w, kFrame);
  }
  StrokeRect(p, z.frame_w, kFrame);

  if (pl.legend) {
    const PixelRect& box = *pl.legend;
    FillRect(box.left, box.top, box.right, box.bottom, Rgb{255, 255, 255});
    StrokeRect(box, z.grid_w, kLegendFrame);
    const double half = 1.2 * z.legend_px;
    for (std::size_t i = 0; i < panel.series.size(); ++i) {
      const auto& c = pl.legend_samples[i];
      if (std::isnan(c[0])) continue;
      Stroke st = SeriesStroke(panel.series[i], i, z);
      if (st.dash_px > 0) st.dash_px = half - 0.5 * st.gap_px;  // sample = dash, gap, dash
      StrokePolyline({c[0] - half, c[1], c[0] + half, c[1]}, st);
    }
  }
}

// Draws the figure's lines and frames into image.rgba, which OSMesa fills whole
// (top row first, OSMESA_Y_UP = 0) when the drawing finishes. Alpha is masked after
// the opaque clear: blending leaves the figure opaque and the colours are unaffected.
// Set once a figure has been drawn (OSMesa loaded, llvmpipe's threads started).
std::atomic<bool> g_drawn{false};

void DrawGl(const FigureSpec& spec, const FigureLayout& layout, const Sizes& z, Image& image) {
  // Under an address-space limit, the headroom llvmpipe needs is checked first (it crashes
  // or aborts when an allocation or a thread fails inside it; common/address_space.h). The
  // warm-up is waited for before: it takes the same gate.
  if (!t_in_warm_up) WaitForWarmUp();
  const AddressSpaceGate gate(g_drawn ? kOsMesaLaterAddressSpace
                                      : OsMesaFirstFigureAddressSpace(
                                            LlvmpipeThreads(std::getenv("LP_NUM_THREADS"), sysconf(_SC_NPROCESSORS_ONLN))),
                              g_drawn ? "OSMesa for a figure" : "OSMesa and llvmpipe for the first figure");
  struct Drawn {
    ~Drawn() {
      if (!std::uncaught_exceptions()) g_drawn = true;
    }
  } drawn;
  const internal::OsMesaApi& gl = GL();
  const int W = spec.width, H = spec.height;
  ContextPool::Lease context(ContextPool::Instance());
  if (!gl.MakeCurrent(context.get(), image.rgba.data(), GL_UNSIGNED_BYTE, W, H)) {
    throw RenderError("OSMesa could not bind a " + std::to_string(W) + " x " + std::to_string(H) +
                      " px buffer to its context.");
  }
  gl.PixelStore(OSMESA_Y_UP, 0);
  gl.Viewport(0, 0, W, H);
  gl.MatrixMode(GL_PROJECTION);
  gl.LoadIdentity();
  gl.Ortho(0, W, H, 0, -1, 1);  // pixel coordinates, y down
  gl.MatrixMode(GL_MODELVIEW);
  gl.LoadIdentity();
  gl.ColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  gl.ClearColor(1, 1, 1, 1);
  gl.Clear(GL_COLOR_BUFFER_BIT);
  gl.ColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_FALSE);
  gl.Enable(GL_BLEND);
  gl.BlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  for (std::size_t i = 0; i < spec.panels.size(); ++i)
    DrawPanelGl(spec.panels[i], layout.panels[i], z, H);
  gl.Finish();
  const GLenum error = gl.GetError();
  if (error != GL_NO_ERROR) {
    throw RenderError("OpenGL reported error " + std::to_string(error) +
                      " while drawing the figure.");
  }
}

void DrawPanelText(const Panel& panel, const PanelLayout& pl, const Sizes& z, Font& font,
                   Image& image) {
  const PixelRect& p = pl.plot;
  const double below = p.bottom + z.frame_w + z.gap;
  for (std::size_t k = 0; k < pl.x.ticks.size(); ++k) {
    const double px = DataToPixel(pl, pl.x.ticks[k], pl.y.min)[0];
    internal::DrawText(font.Rasterize(pl.x.labels[k], pl.x.label_px ? pl.x.label_px : z.tick_px), px,
                       below, HAlign::kCentre, VAlign::kTop, false, kTickText, image);
  }
  for (std::size_t k = 0; k < pl.y.ticks.size(); ++k) {
    const double py = DataToPixel(pl, pl.x.min, pl.y.ticks[k])[1];
    internal::DrawText(font.Rasterize(pl.y.labels[k], pl.y.label_px ? pl.y.label_px : z.tick_px),
                       p.left - z.frame_w - z.gap, py, HAlign::kRight, VAlign::kCentre, false,
                       kTickText, image);
  }
  const double plot_w = p.right - p.left, plot_h = p.bottom - p.top;
  if (!panel.x.title.empty()) {
    const int size = FitSize(font, panel.x.title, z.label_px, plot_w);
    internal::DrawText(font.Rasterize(panel.x.title, size), 0.5 * (p.left + p.right),
                       below + font.LineHeight(z.tick_px) + z.gap, HAlign::kCentre, VAlign::kTop,
                       false, kText, image);
  }
  if (!panel.y.title.empty()) {
    const int size = FitSize(font, panel.y.title, z.label_px, plot_h);
    internal::DrawText(font.Rasterize(panel.y.title, size), pl.cell.left + z.pad,
                       0.5 * (p.top + p.bottom), HAlign::kLeft, VAlign::kCentre, true, kText,
                       image);
  }
  if (!panel.title.empty()) {
    const int size = FitSize(font, panel.title, z.panel_title_px, pl.cell.right - pl.cell.left);
    const double cx =
        std::clamp(0.5 * (p.left + p.right), pl.cell.left + 0.5 * font.Width(panel.title, size),
                   pl.cell.right - 0.5 * font.Width(panel.title, size));
    internal::DrawText(font.Rasterize(panel.title, size), cx, p.top - z.frame_w - z.gap,
                       HAlign::kCentre, VAlign::kBottom, false, kText, image);
  }
  if (pl.legend) {
    const double text_x = pl.legend->left + 0.6 * z.legend_px + 2.4 * z.legend_px + z.gap;
    for (std::size_t i = 0; i < panel.series.size(); ++i) {
      const auto& c = pl.legend_samples[i];
      if (std::isnan(c[0])) continue;
      internal::DrawText(font.Rasterize(panel.series[i].label, z.legend_px), text_x, c[1],
                         HAlign::kLeft, VAlign::kCentre, false, kText, image);
    }
  }
}

// The smallest figure that draws what a report figure draws (a solid and a dashed series,
// gridlines, frame, legend, text): its shader variants are those of every figure.
FigureSpec WarmUpFigure() {
  FigureSpec spec;
  spec.width = spec.height = 200;
  Panel panel;
  panel.x.title = "x";
  panel.y.title = "y";
  panel.series = {{"a", {0, 1, 2}, {0, 1, 0}, false}, {"b", {0, 1, 2}, {1, 0, 1}, true}};
  spec.panels = {panel};
  return spec;
}

// The warm-up's drawing: WarmUpFigure's lines and frames in a pooled context, which compiles
// the shader variants every figure uses. Its text is not drawn: text is rasterised by
// FreeType into the image, not by OSMesa, so drawing it would only delay the first figure.
void DrawWarmUpFigure() {
  const FigureSpec spec = WarmUpFigure();
  Font font(FontPath(RenderOptions{}));
  const Sizes z(spec);
  const FigureLayout layout = Layout(spec, z, font);
  Image image{spec.width, spec.height, {}};
  image.rgba.resize(static_cast<std::size_t>(spec.width) * spec.height * 4);
  DrawGl(spec, layout, z, image);
}

}  // namespace

Rgb PaletteColour(std::size_t series_index) {
  static constexpr Rgb kTab10[] = {
      {31, 119, 180}, {255, 127, 14},  {44, 160, 44},   {214, 39, 40},  {148, 103, 189},
      {140, 86, 75},  {227, 119, 194}, {127, 127, 127}, {188, 189, 34}, {23, 190, 207}};
  return kTab10[series_index % std::size(kTab10)];
}

std::array<double, 2> DataToPixel(const PanelLayout& panel, double x, double y) {
  const PixelRect& p = panel.plot;
  return {p.left + Fraction(panel.x, x) * (p.right - p.left),
          p.bottom - Fraction(panel.y, y) * (p.bottom - p.top)};
}

FigureLayout LayoutFigure(const FigureSpec& spec, const RenderOptions& options) {
  Validate(spec);
  Font font(FontPath(options));
  return Layout(spec, Sizes(spec), font);
}

Image RenderFigure(const FigureSpec& spec, const RenderOptions& options) {
  Validate(spec);
  Font font(FontPath(options));
  const Sizes z(spec);
  const FigureLayout layout = Layout(spec, z, font);
  Image image{spec.width, spec.height, {}};
  image.rgba.resize(static_cast<std::size_t>(spec.width) * spec.height * 4);
  DrawGl(spec, layout, z, image);
  for (std::size_t i = 0; i < spec.panels.size(); ++i) {
    DrawPanelText(spec.panels[i], layout.panels[i], z, font, image);
  }
  if (!spec.title.empty()) {
    const int size = FitSize(font, spec.title, z.title_px, spec.width - 2 * z.pad);
    internal::DrawText(font.Rasterize(spec.title, size), 0.5 * spec.width,
                       0.5 * (layout.title_band.top + layout.title_band.bottom), HAlign::kCentre,
                       VAlign::kCentre, false, kText, image);
  }
  return image;
}

RendererWarmUp::~RendererWarmUp() { WaitForWarmUp(); }

RendererWarmUp PrepareRenderer() {
  // Under an address-space limit there is no warm-up thread: its stack and malloc arena,
  // mapped while a diagram's Graphviz runs under its headroom (common/address_space.h), could
  // take that headroom (GLib's "Error creating thread", exit status 133, seen at ulimit -v 300
  // MiB). The first figure loads OSMesa itself, under its own headroom check.
  if (AddressSpaceLimited()) return {};
  WarmUp& w = TheWarmUp();
  std::lock_guard<std::mutex> lock(w.mutex);
  if (w.done.valid()) return {};
  try {
    w.done = std::async(std::launch::async, [] {
               t_in_warm_up = true;
               try {
                 DrawWarmUpFigure();
               } catch (const std::exception&) {
                 // RenderFigure meets the failure again, and reports it, when a figure is drawn.
               }
             }).share();
  } catch (const std::system_error&) {
    // No thread (a resource limit): the first figure does the work itself, as without it.
  }
  return {};
}

}  // namespace smc::render
