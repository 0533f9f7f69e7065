#pragma once
// An 8-bit RGB picture, rows from top to bottom: what the renderer produces and the video
// and PNG writers consume.

#include <cstdint>
#include <vector>

namespace adam::core {

/// The sides of every picture and movie Adam draws, px: the renderer's limits.
inline constexpr int kMinImageSide = 16;
inline constexpr int kMaxImageSide = 4096;

struct Image {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgb;  ///< (height x width x 3), row 0 is the top

  Image() = default;
  Image(int w, int h) : width(w), height(h), rgb(static_cast<std::size_t>(w) * static_cast<std::size_t>(h) * 3, 0) {}

  std::uint8_t* pixel(int x, int y) {
    return rgb.data() + (static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x)) * 3;
  }
  const std::uint8_t* pixel(int x, int y) const {
    return rgb.data() + (static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x)) * 3;
  }
};

}  // namespace adam::core
