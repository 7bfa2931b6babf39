#include "pipeline/render/text.h"

#include <ft2build.h>
#include FT_FREETYPE_H

#include <algorithm>
#include <cmath>

namespace smc::render::internal {
namespace {

// Decodes UTF-8; a malformed sequence becomes U+FFFD rather than an error, since
// a label with a stray byte should still render.
std::u32string DecodeUtf8(const std::string& s) {
  std::u32string out;
  for (std::size_t i = 0; i < s.size();) {
    const auto b = static_cast<unsigned char>(s[i]);
    int extra = b < 0x80           ? 0
                : (b >> 5) == 0x6  ? 1
                : (b >> 4) == 0xE  ? 2
                : (b >> 3) == 0x1E ? 3
                                   : -1;
    if (extra < 0 || i + extra >= s.size()) {
      out.push_back(U'\uFFFD');
      ++i;
      continue;
    }
    char32_t cp = extra == 0 ? b : (b & (0x3F >> extra));
    bool ok = true;
    for (int k = 1; k <= extra; ++k) {
      const auto c = static_cast<unsigned char>(s[i + k]);
      if ((c >> 6) != 0x2) ok = false;
      cp = (cp << 6) | (c & 0x3F);
    }
    out.push_back(ok ? cp : U'\uFFFD');
    i += ok ? extra + 1 : 1;
  }
  return out;
}

}  // namespace

struct Font::FreeTypeHandles {
  FT_Library library = nullptr;
  FT_Face face = nullptr;
  ~FreeTypeHandles() {
    if (face) FT_Done_Face(face);
    if (library) FT_Done_FreeType(library);
  }
};

Font::Font(const std::string& path) : path_(path), ft_(std::make_unique<FreeTypeHandles>()) {
  if (FT_Init_FreeType(&ft_->library) != 0) {
    throw RenderError("FreeType could not be initialised while loading font '" + path + "'.");
  }
  if (FT_New_Face(ft_->library, path.c_str(), 0, &ft_->face) != 0) {
    throw RenderError("Font file '" + path +
                      "' is missing or not a font; install the Debian package fonts-dejavu-core "
                      "(it provides " +
                      kDefaultFontPath + ") or point SMC_FONT at a TrueType file.");
  }
}

Font::~Font() = default;

void Font::SetSize(int size_px) {
  if (size_px == size_px_) return;
  if (FT_Set_Pixel_Sizes(ft_->face, 0, static_cast<FT_UInt>(size_px)) != 0) {
    throw RenderError("Font '" + path_ + "' cannot be scaled to " + std::to_string(size_px) +
                      " px.");
  }
  size_px_ = size_px;
}

const Font::Glyph& Font::GetGlyph(char32_t codepoint) {
  const auto key = std::make_pair(size_px_, codepoint);
  if (auto it = glyphs_.find(key); it != glyphs_.end()) return it->second;
  Glyph g;
  g.index = FT_Get_Char_Index(ft_->face, codepoint);
  if (FT_Load_Glyph(ft_->face, g.index, FT_LOAD_RENDER | FT_LOAD_TARGET_LIGHT) == 0) {
    const FT_GlyphSlot slot = ft_->face->glyph;
    const FT_Bitmap& bm = slot->bitmap;
    g.left = slot->bitmap_left;
    g.top = slot->bitmap_top;
    g.width = static_cast<int>(bm.width);
    g.rows = static_cast<int>(bm.rows);
    g.advance_26_6 = slot->advance.x;
    g.coverage.resize(static_cast<std::size_t>(g.width) * g.rows);
    for (int r = 0; r < g.rows; ++r) {
      std::copy_n(bm.buffer + static_cast<std::ptrdiff_t>(r) * bm.pitch, g.width,
                  g.coverage.begin() + static_cast<std::ptrdiff_t>(r) * g.width);
    }
  }
  return glyphs_.emplace(key, std::move(g)).first->second;
}

int Font::LineHeight(int size_px) {
  SetSize(size_px);
  const auto& m = ft_->face->size->metrics;
  return static_cast<int>((m.ascender - m.descender + 63) / 64);
}

int Font::Width(const std::string& utf8, int size_px) {
  SetSize(size_px);
  long pen = 0;
  unsigned previous = 0;
  for (char32_t cp : DecodeUtf8(utf8)) {
    const Glyph& g = GetGlyph(cp);
    if (previous != 0 && FT_HAS_KERNING(ft_->face)) {
      FT_Vector k;
      FT_Get_Kerning(ft_->face, previous, g.index, FT_KERNING_DEFAULT, &k);
      pen += k.x;
    }
    pen += g.advance_26_6;
    previous = g.index;
  }
  return static_cast<int>((pen + 63) / 64);
}

TextBitmap Font::Rasterize(const std::string& utf8, int size_px) {
  TextBitmap out;
  out.width = Width(utf8, size_px) + 2;  // room for glyphs overhanging their advance
  out.height = LineHeight(size_px);
  out.alpha.assign(static_cast<std::size_t>(out.width) * out.height, 0);
  const int baseline = static_cast<int>((ft_->face->size->metrics.ascender + 63) / 64);
  long pen = 64;  // one pixel of left padding, matching the +2 above
  unsigned previous = 0;
  for (char32_t cp : DecodeUtf8(utf8)) {
    const Glyph& g = GetGlyph(cp);
    if (previous != 0 && FT_HAS_KERNING(ft_->face)) {
      FT_Vector k;
      FT_Get_Kerning(ft_->face, previous, g.index, FT_KERNING_DEFAULT, &k);
      pen += k.x;
    }
    const int x0 = static_cast<int>((pen + 32) / 64) + g.left;
    const int y0 = baseline - g.top;
    for (int r = 0; r < g.rows; ++r) {
      const int y = y0 + r;
      if (y < 0 || y >= out.height) continue;
      for (int c = 0; c < g.width; ++c) {
        const int x = x0 + c;
        if (x < 0 || x >= out.width) continue;
        uint8_t& a = out.alpha[static_cast<std::size_t>(y) * out.width + x];
        a = std::max(a, g.coverage[static_cast<std::size_t>(r) * g.width + c]);
      }
    }
    pen += g.advance_26_6;
    previous = g.index;
  }
  return out;
}

void DrawText(const TextBitmap& text, double x, double y, HAlign h, VAlign v, bool rotated,
              Rgb colour, Image& image) {
  const int box_w = rotated ? text.height : text.width;
  const int box_h = rotated ? text.width : text.height;
  const double fx = h == HAlign::kLeft ? 0.0 : h == HAlign::kCentre ? 0.5 : 1.0;
  const double fy = v == VAlign::kTop ? 0.0 : v == VAlign::kCentre ? 0.5 : 1.0;
  const int left = static_cast<int>(std::lround(x - fx * box_w));
  const int top = static_cast<int>(std::lround(y - fy * box_h));
  for (int r = 0; r < box_h; ++r) {
    const int py = top + r;
    if (py < 0 || py >= image.height) continue;
    for (int c = 0; c < box_w; ++c) {
      const int px = left + c;
      if (px < 0 || px >= image.width) continue;
      // Counter-clockwise turn: box pixel (c, r) shows text pixel (width-1-r, c).
      const int tc = rotated ? text.width - 1 - r : c;
      const int tr = rotated ? c : r;
      const unsigned a = text.alpha[static_cast<std::size_t>(tr) * text.width + tc];
      if (a == 0) continue;
      uint8_t* p = &image.rgba[(static_cast<std::size_t>(py) * image.width + px) * 4];
      const uint8_t src[3] = {colour.r, colour.g, colour.b};
      for (int k = 0; k < 3; ++k)
        p[k] = static_cast<uint8_t>((src[k] * a + p[k] * (255 - a) + 127) / 255);
    }
  }
}

}  // namespace smc::render::internal
