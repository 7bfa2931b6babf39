// PNG files. Writing, tuned for speed over size (docs/building.md): the rows unfiltered
// (filter type None: on these figures, mostly flat colour, it compresses better than Up and
// costs nothing), 8-bit RGB when every pixel is opaque (a reader gets alpha 255 back) and
// RGBA otherwise, compressed by zlib at level 1, framed by the few lines below (IHDR, one
// IDAT, IEND, each with its CRC-32): without libpng's row-by-row copies, 15 % less time than
// libpng at the same level. (libdeflate's level 1 executes half the instructions of zlib's
// but took 15 % longer here.)
//
// The compression runs in parallel, as pigz does: the rows are cut into kBands horizontal
// bands, each band is deflated on its own (raw deflate; every band but the last ends with a
// sync flush, so the band streams concatenate into one valid deflate stream), and the zlib
// stream is the 2-byte header, the bands in order and the Adler-32 of all the scanlines
// (adler32_combine of the bands'). The bands are fixed, so the file's bytes do not depend on
// how many threads encode them; the threads (up to kBands, no more than the cores) only take
// bands in turn. A band cannot refer back to the rows before it, which costs < 0.1 % in size.
// Reading uses libpng's simplified API (png_image), which converts any 8-bit PNG to RGBA.
#include <png.h>
#include <zlib.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <memory>
#include <new>
#include <string>
#include <system_error>
#include <thread>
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

// Rows [row_begin, row_end) as PNG stores them: per row the filter type byte (0, None), then
// the pixels, RGB (alpha dropped) when `opaque`, else RGBA. `raw` is reused between figures
// of a thread: its pages are mapped once, and never zero-filled (every byte is written here).
void Scanlines(const Image& image, bool opaque, std::size_t row_begin, std::size_t row_end,
               PixelBytes& raw) {
  const std::size_t w = static_cast<std::size_t>(image.width), channels = opaque ? 3 : 4;
  const std::size_t stride = 1 + w * channels;
  raw.resize(stride * (row_end - row_begin));
  for (std::size_t r = row_begin; r < row_end; ++r) {
    uint8_t* out = raw.data() + (r - row_begin) * stride;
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

inline constexpr std::size_t kBands = 4;

// One band's work: its scanlines, their raw deflate stream and Adler-32. The bands of a
// calling thread, with their buffers, are reused from its last figure.
struct Band {
  std::size_t row_begin = 0, row_end = 0;
  PixelBytes raw, compressed;
  std::size_t compressed_bytes = 0;  // 0: zlib failed
  uLong adler = 0;
  std::size_t raw_bytes = 0;
  const char* failure = nullptr;  // why the band has no stream, nullptr when it has one
};

// Raw deflate (no zlib header or trailer) of `in` at level 1 into band.compressed; the last
// band finishes the stream, the others end on a byte boundary with a sync flush.
void DeflateBand(const PixelBytes& in, bool last, Band& band) {
  band.compressed_bytes = 0;
  z_stream z{};
  if (deflateInit2(&z, Z_BEST_SPEED, Z_DEFLATED, -15, 8, Z_DEFAULT_STRATEGY) != Z_OK) return;
  band.compressed.resize(deflateBound(&z, static_cast<uLong>(in.size())) + 16);
  z.next_in = const_cast<Bytef*>(in.data());
  z.avail_in = static_cast<uInt>(in.size());
  z.next_out = band.compressed.data();
  z.avail_out = static_cast<uInt>(band.compressed.size());
  const int status = deflate(&z, last ? Z_FINISH : Z_SYNC_FLUSH);
  const bool done = last ? status == Z_STREAM_END : status == Z_OK && z.avail_in == 0;
  if (done) band.compressed_bytes = z.total_out;
  deflateEnd(&z);
}

// Never throws (it may run on a helper thread): a failure is left in band.failure.
void EncodeBand(const Image& image, bool opaque, bool last, Band& band) noexcept {
  band.failure = nullptr;
  band.compressed_bytes = 0;
  try {
    Scanlines(image, opaque, band.row_begin, band.row_end, band.raw);
    band.raw_bytes = band.raw.size();
    band.adler = adler32(adler32(0, nullptr, 0), band.raw.data(), static_cast<uInt>(band.raw_bytes));
    DeflateBand(band.raw, last, band);
    if (band.compressed_bytes == 0) band.failure = "zlib could not compress the image";
  } catch (const std::bad_alloc&) {
    band.failure = "out of memory while compressing the image";
  }
}

// Every band encoded, on up to bands.size() threads (the calling one among them); without a
// thread (a resource limit) the calling thread encodes them all.
void EncodeBands(const Image& image, bool opaque, std::vector<Band>& bands) {
  std::atomic<std::size_t> next{0};
  auto work = [&] {
    for (std::size_t i; (i = next.fetch_add(1)) < bands.size();)
      EncodeBand(image, opaque, i + 1 == bands.size(), bands[i]);
  };
  const std::size_t cores = std::max(1u, std::thread::hardware_concurrency());
  std::vector<std::thread> helpers;
  try {
    for (std::size_t t = 1; t < std::min(cores, bands.size()); ++t) helpers.emplace_back(work);
  } catch (const std::system_error&) {
    // Fewer threads: the bands are shared among those there are.
  }
  work();
  for (auto& t : helpers) t.join();
}

// The zlib stream of the image's scanlines (RFC 1950: header 0x78 0x01, level 1; the bands'
// deflate data; the Adler-32 of the whole, big-endian); "" with `why` set when it fails.
std::string CompressedScanlines(const Image& image, bool opaque, std::string& why) {
  thread_local std::vector<Band> bands;
  const std::size_t rows = static_cast<std::size_t>(image.height);
  bands.resize(std::min(kBands, rows));
  for (std::size_t i = 0; i < bands.size(); ++i) {
    bands[i].row_begin = rows * i / bands.size();
    bands[i].row_end = rows * (i + 1) / bands.size();
  }
  EncodeBands(image, opaque, bands);
  std::string z("\x78\x01", 2);
  uLong adler = adler32(0, nullptr, 0);
  for (const Band& band : bands) {
    if (band.failure != nullptr) {
      why = band.failure;
      return {};
    }
    z.append(reinterpret_cast<const char*>(band.compressed.data()), band.compressed_bytes);
    adler = adler32_combine(adler, band.adler, static_cast<z_off_t>(band.raw_bytes));
  }
  PutU32(z, static_cast<uint32_t>(adler));
  return z;
}

// The PNG file's bytes; "" with `why` set when the image cannot be encoded.
std::string Encode(const Image& image, std::string& why) {
  const bool opaque = Opaque(image);
  const std::string idat = CompressedScanlines(image, opaque, why);
  if (idat.empty()) return {};
  const std::size_t n = idat.size();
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
  PutChunk(png, "IDAT", reinterpret_cast<const uint8_t*>(idat.data()), n);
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
