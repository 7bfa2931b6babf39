// PNG files through libpng's simplified API (png_image), which reports failures as
// a message instead of a longjmp.
#include <png.h>

#include <cstring>

#include "pipeline/render/figure.h"

namespace smc::render {

void WritePng(const Image& image, const std::string& path) {
  if (image.width <= 0 || image.height <= 0 ||
      image.rgba.size() != static_cast<std::size_t>(image.width) * image.height * 4) {
    throw RenderError("Cannot write PNG '" + path + "': the image is " +
                      std::to_string(image.width) + " x " + std::to_string(image.height) +
                      " px with " + std::to_string(image.rgba.size()) +
                      " bytes, not width * height * 4.");
  }
  png_image png;
  std::memset(&png, 0, sizeof png);
  png.version = PNG_IMAGE_VERSION;
  png.width = static_cast<png_uint_32>(image.width);
  png.height = static_cast<png_uint_32>(image.height);
  png.format = PNG_FORMAT_RGBA;
  if (!png_image_write_to_file(&png, path.c_str(), 0, image.rgba.data(), 0, nullptr)) {
    const std::string why = png.message;
    png_image_free(&png);
    throw RenderError("Cannot write PNG '" + path + "': " + why + ".");
  }
}

std::string EncodePng(const Image& image) {
  if (image.width <= 0 || image.height <= 0 ||
      image.rgba.size() != static_cast<std::size_t>(image.width) * image.height * 4) {
    throw RenderError("Cannot encode PNG: the image is " + std::to_string(image.width) + " x " +
                      std::to_string(image.height) + " px with " +
                      std::to_string(image.rgba.size()) + " bytes, not width * height * 4.");
  }
  png_image png;
  std::memset(&png, 0, sizeof png);
  png.version = PNG_IMAGE_VERSION;
  png.width = static_cast<png_uint_32>(image.width);
  png.height = static_cast<png_uint_32>(image.height);
  png.format = PNG_FORMAT_RGBA;
  png_alloc_size_t size = 0;  // first call: the size needed
  if (!png_image_write_to_memory(&png, nullptr, &size, 0, image.rgba.data(), 0, nullptr)) {
    const std::string why = png.message;
    png_image_free(&png);
    throw RenderError("Cannot encode PNG: " + why + ".");
  }
  std::string bytes(size, '\0');
  if (!png_image_write_to_memory(&png, bytes.data(), &size, 0, image.rgba.data(), 0, nullptr)) {
    const std::string why = png.message;
    png_image_free(&png);
    throw RenderError("Cannot encode PNG: " + why + ".");
  }
  bytes.resize(size);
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
