#pragma once
// FreeType text for the renderer (internal): measures and rasterises UTF-8 strings
// into 8-bit coverage bitmaps, and blends them into an RGBA image.
#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "pipeline/render/figure.h"

namespace smc::render::internal {

// Coverage bitmap of one line of text. The box spans the font's ascender to its
// descender, so strings of one size share a baseline whatever their glyphs.
struct TextBitmap {
  int width = 0, height = 0;
  std::vector<uint8_t> alpha;  // width * height, top row first
};

enum class HAlign { kLeft, kCentre, kRight };
enum class VAlign { kTop, kCentre, kBottom };

class Font {
 public:
  // Throws RenderError naming path (and the Debian package) when it cannot load.
  explicit Font(const std::string& path);
  ~Font();
  Font(const Font&) = delete;
  Font& operator=(const Font&) = delete;

  // Width in pixels of utf8 at size_px, and the line height (ascender - descender).
  int Width(const std::string& utf8, int size_px);
  int LineHeight(int size_px);
  TextBitmap Rasterize(const std::string& utf8, int size_px);

 private:
  struct Glyph {
    int left = 0, top = 0, width = 0, rows = 0;
    long advance_26_6 = 0;
    unsigned index = 0;
    std::vector<uint8_t> coverage;
  };
  void SetSize(int size_px);
  const Glyph& GetGlyph(char32_t codepoint);

  std::string path_;
  struct FreeTypeHandles;
  std::unique_ptr<FreeTypeHandles> ft_;
  int size_px_ = 0;
  std::map<std::pair<int, char32_t>, Glyph> glyphs_;
};

// Blends text into image with its anchor box aligned at (x, y) in pixel
// coordinates. rotated = turned 90 degrees counter-clockwise (reads bottom to top);
// the alignment then refers to the rotated box.
void DrawText(const TextBitmap& text, double x, double y, HAlign h, VAlign v, bool rotated,
              Rgb colour, Image& image);

}  // namespace smc::render::internal
