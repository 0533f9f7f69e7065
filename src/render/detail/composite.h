#pragma once
// The CPU end of a frame, free of GL: the robot's layer laid over the background, and
// the RGBA rows GL reads back (bottom row first) turned into a picture (top row first).

#include <cstdint>
#include <span>

#include "core/image.h"
#include "render/detail/frame.h"

namespace adam::render::detail {

/// Lays `layer` (rect.width() x rect.height() RGBA, colours premultiplied by its alpha a)
/// over the pixels of `rect` in `background` (RGBA, `width` pixels a row, rows in the same
/// order as the layer's): each colour becomes min(255, layer + round(background x (255 - a)
/// / 255)); a = 0 leaves the pixel as it was. The background's alpha and every pixel
/// outside `rect` are left alone. Nothing happens when `rect` is empty.
void lay_over(std::span<std::uint8_t> background, int width, const PixelRect& rect,
              std::span<const std::uint8_t> layer);

/// The RGB picture of a width x height RGBA buffer whose rows run from the bottom up.
core::Image top_down_rgb(std::span<const std::uint8_t> rgba, int width, int height);

}  // namespace adam::render::detail
