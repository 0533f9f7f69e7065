#include "render/detail/composite.h"

#include <algorithm>
#include <cstddef>

namespace adam::render::detail {

void lay_over(std::span<std::uint8_t> background, int width, const PixelRect& rect,
              std::span<const std::uint8_t> layer) {
  if (rect.empty()) return;
  const auto row_stride = static_cast<std::size_t>(width) * 4;
  const auto layer_stride = static_cast<std::size_t>(rect.width()) * 4;
  for (int y = rect.y0; y < rect.y1; ++y) {
    std::uint8_t* dst =
        background.data() + static_cast<std::size_t>(y) * row_stride + static_cast<std::size_t>(rect.x0) * 4;
    const std::uint8_t* src = layer.data() + static_cast<std::size_t>(y - rect.y0) * layer_stride;
    for (int x = rect.x0; x < rect.x1; ++x, dst += 4, src += 4) {
      const unsigned keep = 255u - src[3];
      if (keep == 255u) continue;
      for (int c = 0; c < 3; ++c)
        dst[c] = static_cast<std::uint8_t>(std::min(255u, src[c] + (dst[c] * keep + 127u) / 255u));
    }
  }
}

core::Image top_down_rgb(std::span<const std::uint8_t> rgba, int width, int height) {
  const auto row_stride = static_cast<std::size_t>(width) * 4;
  core::Image image(width, height);
  for (int y = 0; y < height; ++y) {
    const std::uint8_t* src = rgba.data() + static_cast<std::size_t>(height - 1 - y) * row_stride;
    std::uint8_t* dst = image.pixel(0, y);
    for (int x = 0; x < width; ++x, src += 4, dst += 3) {
      dst[0] = src[0];
      dst[1] = src[1];
      dst[2] = src[2];
    }
  }
  return image;
}

}  // namespace adam::render::detail
