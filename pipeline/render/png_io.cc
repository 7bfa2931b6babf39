// PNG files. Writing, tuned for speed over size (issue 12, item 2): the rows unfiltered
// (filter type None: on these figures, mostly flat colour, it compresses better than Up and
// costs nothing), 8-bit RGB when every pixel is opaque (a reader gets alpha 255 back) and
// RGBA otherwise, compressed in one zlib call at level 1, framed by the few lines below
// (IHDR, one IDAT, IEND, each with its CRC-32): without libpng's row-by-row copies, 15 %
// less time than libpng at the same level. (libdeflate's level 1 executes half the
// instructions of zlib's but took 15 % longer here.) Reading uses libpng's simplified API
// (png_image), which converts any 8-bit PNG to RGBA.
#include <png.h>
#include <zlib.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <memory>
#include <vector>

#include "pipeline/render/figure.h"

namespace smc::render {
namespace {

void CheckShape(const Image& image, const std::string& what) {
  if (image.width <= 0 || image.height <= 0 ||
      image.rgba.size() != static_cast<std::size_t>(image.width) * image.height * 4) {
    throw RenderError(what + ": the image is " + std::to_string(image.width) + " x " +
                      std::to_string(image.height) + " px with " +
                      std::to_string(image.rgba.size()) + " bytes, not width * height * 4.");
  }
}

// Every alpha byte 255: the AND of all pixels, read as 32-bit words, has its alpha byte set.
bool Opaque(const Image& image) {
  const uint8_t* p = image.rgba.data();
  uint32_t all = 0xffffffffu;
  for (std::size_t i = 0; i < image.rgba.size(); i += 4) {
    uint32_t pixel;
    std::memcpy(&pixel, p + i, 4);
    all &= pixel;
  }
  uint8_t bytes[4];
  std::memcpy(bytes, &all, 4);
  return bytes[3] == 255;  // byte order of the pixel in memory: R, G, B, A
}

// The scanlines as PNG stores them: per row the filter type byte (0, None), then the pixels,
// RGB (alpha dropped) when `opaque`, else RGBA. `raw` is reused between figures of a thread:
// its pages are mapped once, and never zero-filled (every byte is written here).
void Scanlines(const Image& image, bool opaque, PixelBytes& raw) {
  const std::size_t w = static_cast<std::size_t>(image.width), channels = opaque ? 3 : 4;
  const std::size_t stride = 1 + w * channels;
  raw.resize(stride * static_cast<std::size_t>(image.height));
  for (std::size_t r = 0; r < static_cast<std::size_t>(image.height); ++r) {
    uint8_t* out = raw.data() + r * stride;
    const uint8_t* in = image.rgba.data() + r * w * 4;
    *out++ = 0;
    if (!opaque) {
      std::memcpy(out, in, w * 4);
      continue;
    }
    // Four bytes copied per pixel, the fourth overwritten by the next pixel (the row's last
    // pixel copies three: the next byte is the next row's filter type, or the end).
    for (std::size_t i = 0; i + 1 < w; ++i, in += 4, out += 3) std::memcpy(out, in, 4);
    std::memcpy(out, in, 3);
  }
}

void PutU32(std::string& out, uint32_t v) {
  const char b[4] = {static_cast<char>(v >> 24), static_cast<char>(v >> 16),
                     static_cast<char>(v >> 8), static_cast<char>(v)};
  out.append(b, 4);
}

// One chunk: length, type, data, CRC-32 of type and data.
void PutChunk(std::string& out, const char type[4], const uint8_t* data, std::size_t n) {
  PutU32(out, static_cast<uint32_t>(n));
  out.append(type, 4);
  out.append(reinterpret_cast<const char*>(data), n);
  uLong crc = crc32(0, reinterpret_cast<const Bytef*>(type), 4);
  crc = crc32(crc, data, static_cast<uInt>(n));
  PutU32(out, crc);
}

// Per thread, reused: the buffers of the last figure.
struct EncoderBuffers {
  PixelBytes raw, compressed;
};

// zlib stream of `in` at level 1 (the fastest that compresses) into `out`; its size, 0 on failure.
std::size_t Deflate(const PixelBytes& in, PixelBytes& out) {
  z_stream z{};
  if (deflateInit(&z, Z_BEST_SPEED) != Z_OK) return 0;
  out.resize(deflateBound(&z, static_cast<uLong>(in.size())));
  z.next_in = const_cast<Bytef*>(in.data());
  z.avail_in = static_cast<uInt>(in.size());
  z.next_out = out.data();
  z.avail_out = static_cast<uInt>(out.size());
  const int status = deflate(&z, Z_FINISH);
  const std::size_t n = z.total_out;
  deflateEnd(&z);
  return status == Z_STREAM_END ? n : 0;
}

// The PNG file's bytes; "" with `why` set when the image cannot be encoded.
std::string Encode(const Image& image, std::string& why) {
  thread_local EncoderBuffers buffers;
  const bool opaque = Opaque(image);
  Scanlines(image, opaque, buffers.raw);
  const std::size_t n = Deflate(buffers.raw, buffers.compressed);
  if (n == 0) {
    why = "zlib could not compress the image";
    return {};
  }
  std::string png("\x89PNG\r\n\x1a\n", 8);
  png.reserve(8 + 25 + 12 + n + 12);
  uint8_t ihdr[13] = {};
  const uint32_t w = static_cast<uint32_t>(image.width), h = static_cast<uint32_t>(image.height);
  for (int i = 0; i < 4; ++i) {
    ihdr[i] = static_cast<uint8_t>(w >> (24 - 8 * i));
    ihdr[4 + i] = static_cast<uint8_t>(h >> (24 - 8 * i));
  }
  ihdr[8] = 8;                // bit depth
  ihdr[9] = opaque ? 2 : 6;   // colour type: RGB or RGBA; compression, filter, interlace 0
  PutChunk(png, "IHDR", ihdr, sizeof ihdr);
  PutChunk(png, "IDAT", buffers.compressed.data(), n);
  PutChunk(png, "IEND", nullptr, 0);
  return png;
}

}  // namespace

void WritePng(const Image& image, const std::string& path) {
  CheckShape(image, "Cannot write PNG '" + path + "'");
  std::string why;
  const std::string bytes = Encode(image, why);
  if (!why.empty()) throw RenderError("Cannot write PNG '" + path + "': " + why + ".");
  FILE* file = std::fopen(path.c_str(), "wb");
  if (file == nullptr)
    throw RenderError("Cannot write PNG '" + path + "': " + std::strerror(errno) + ".");
  if (std::fwrite(bytes.data(), 1, bytes.size(), file) != bytes.size()) why = std::strerror(errno);
  if (std::fclose(file) != 0 && why.empty()) why = std::strerror(errno);
  if (!why.empty()) {
    std::remove(path.c_str());
    throw RenderError("Cannot write PNG '" + path + "': " + why + ".");
  }
}

std::string EncodePng(const Image& image) {
  CheckShape(image, "Cannot encode PNG");
  std::string why;
  std::string bytes = Encode(image, why);
  if (!why.empty()) throw RenderError("Cannot encode PNG: " + why + ".");
  return bytes;
}

Image ReadPng(const std::string& path) {
  png_image png;
  std::memset(&png, 0, sizeof png);
  png.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&png, path.c_str())) {
    const std::string why = png.message;
    png_image_free(&png);
    throw RenderError("Cannot read PNG '" + path + "': " + why + ".");
  }
  png.format = PNG_FORMAT_RGBA;
  Image image{static_cast<int>(png.width), static_cast<int>(png.height), {}};
  image.rgba.resize(PNG_IMAGE_SIZE(png));
  if (!png_image_finish_read(&png, nullptr, image.rgba.data(), 0, nullptr)) {
    const std::string why = png.message;
    png_image_free(&png);
    throw RenderError("Cannot read PNG '" + path + "': " + why + ".");
  }
  return image;
}

}  // namespace smc::render
