// PNG files through libpng. Writing uses libpng's low-level API, tuned for speed
// over size: zlib level 1, the Up filter on every row (a row equal to the one above
// compresses to nothing), and 8-bit RGB when every pixel is opaque (the alpha channel
// is stripped while writing; a reader gets alpha 255 back). Reading uses the
// simplified API (png_image), which converts any 8-bit PNG to RGBA.
#include <png.h>
#include <zlib.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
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

bool Opaque(const Image& image) {
  for (std::size_t i = 3; i < image.rgba.size(); i += 4)
    if (image.rgba[i] != 255) return false;
  return true;
}

// Where the encoded bytes go: a string or a FILE. libpng reports failures by
// longjmp, so the frame that calls setjmp (Encode) holds only trivially
// destructible state; the message lands in error.
struct Sink {
  std::string* bytes = nullptr;
  FILE* file = nullptr;
  bool write_failed = false;
  char error[256] = {0};
};

void WriteBytes(png_structp png, png_bytep data, png_size_t n) {
  Sink* sink = static_cast<Sink*>(png_get_io_ptr(png));
  if (sink->bytes != nullptr) {
    sink->bytes->append(reinterpret_cast<const char*>(data), n);
  } else if (std::fwrite(data, 1, n, sink->file) != n) {
    sink->write_failed = true;
    png_error(png, "write failed");
  }
}

void Flush(png_structp) {}

void OnError(png_structp png, png_const_charp message) {
  Sink* sink = static_cast<Sink*>(png_get_error_ptr(png));
  std::snprintf(sink->error, sizeof sink->error, "%s", message);
  png_longjmp(png, 1);
}

void OnWarning(png_structp, png_const_charp) {}

// Returns false with sink->error set when libpng fails.
bool Encode(const Image& image, bool opaque, png_bytep* rows, Sink* sink) {
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, sink, OnError, OnWarning);
  if (png == nullptr) return std::snprintf(sink->error, sizeof sink->error, "out of memory"), false;
  png_infop info = png_create_info_struct(png);
  if (info == nullptr || setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    return false;
  }
  png_set_write_fn(png, sink, WriteBytes, Flush);
  png_set_IHDR(png, info, static_cast<png_uint_32>(image.width),
               static_cast<png_uint_32>(image.height), 8,
               opaque ? PNG_COLOR_TYPE_RGB : PNG_COLOR_TYPE_RGBA, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_set_compression_level(png, Z_BEST_SPEED);
  png_set_filter(png, PNG_FILTER_TYPE_BASE, PNG_FILTER_UP);
  png_write_info(png, info);
  if (opaque) png_set_filler(png, 0, PNG_FILLER_AFTER);  // drop the 4th byte of each pixel
  png_write_image(png, rows);
  png_write_end(png, info);
  png_destroy_write_struct(&png, &info);
  return true;
}

// Encodes image into sink; returns libpng's message on failure, "" on success.
std::string EncodeInto(const Image& image, Sink& sink) {
  std::vector<png_bytep> rows(static_cast<std::size_t>(image.height));
  const std::size_t stride = static_cast<std::size_t>(image.width) * 4;
  for (std::size_t r = 0; r < rows.size(); ++r)
    rows[r] = const_cast<png_bytep>(image.rgba.data() + r * stride);  // libpng only reads
  return Encode(image, Opaque(image), rows.data(), &sink) ? std::string() : std::string(sink.error);
}

}  // namespace

void WritePng(const Image& image, const std::string& path) {
  CheckShape(image, "Cannot write PNG '" + path + "'");
  Sink sink;
  sink.file = std::fopen(path.c_str(), "wb");
  if (sink.file == nullptr)
    throw RenderError("Cannot write PNG '" + path + "': " + std::strerror(errno) + ".");
  std::string why = EncodeInto(image, sink);
  if (std::fclose(sink.file) != 0 && why.empty()) why = std::strerror(errno);
  if (!why.empty()) {
    std::remove(path.c_str());
    throw RenderError("Cannot write PNG '" + path + "': " + why + ".");
  }
}

std::string EncodePng(const Image& image) {
  CheckShape(image, "Cannot encode PNG");
  std::string bytes;
  bytes.reserve(image.rgba.size() / 32);
  Sink sink;
  sink.bytes = &bytes;
  const std::string why = EncodeInto(image, sink);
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
