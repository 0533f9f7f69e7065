#include "video/png.h"

#include <png.h>

namespace adam::video {

namespace {
core::Diagnostic png_error(const std::string& what, const png_image& png) {
  return core::error_at("", 0, 0, what + ": " + (png.message[0] ? png.message : "libpng failed"));
}
}  // namespace

core::Result<std::string> encode_png(const core::Image& image) {
  const std::size_t expected = static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height) * 3;
  if (image.width <= 0 || image.height <= 0 || image.rgb.size() != expected)
    return core::error_at("", 0, 0,
                          "cannot encode a PNG of " + std::to_string(image.width) + "x" + std::to_string(image.height) +
                              " pixels from " + std::to_string(image.rgb.size()) + " bytes");
  png_image png{};
  png.version = PNG_IMAGE_VERSION;
  png.width = static_cast<png_uint_32>(image.width);
  png.height = static_cast<png_uint_32>(image.height);
  png.format = PNG_FORMAT_RGB;
  // a positive row stride means the first row in memory is the top of the picture
  const png_int_32 stride = image.width * 3;
  png_alloc_size_t size = 0;
  if (!png_image_write_to_memory(&png, nullptr, &size, 0, image.rgb.data(), stride, nullptr))
    return png_error("cannot encode PNG", png);
  std::string bytes(size, '\0');
  if (!png_image_write_to_memory(&png, bytes.data(), &size, 0, image.rgb.data(), stride, nullptr))
    return png_error("cannot encode PNG", png);
  bytes.resize(size);
  return bytes;
}

core::Result<core::Image> decode_png(std::string_view bytes) {
  png_image png{};
  png.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_memory(&png, bytes.data(), bytes.size())) return png_error("cannot read PNG", png);
  png.format = PNG_FORMAT_RGB;
  core::Image image(static_cast<int>(png.width), static_cast<int>(png.height));
  const png_color black{0, 0, 0};
  if (!png_image_finish_read(&png, &black, image.rgb.data(), static_cast<png_int_32>(png.width * 3), nullptr)) {
    png_image_free(&png);
    return png_error("cannot read PNG", png);
  }
  return image;
}

}  // namespace adam::video
