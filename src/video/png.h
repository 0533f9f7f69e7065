#pragma once
// PNG pictures in memory (libpng): 8-bit RGB, the first row at the top.

#include <string>
#include <string_view>

#include "core/image.h"
#include "core/result.h"

namespace adam::video {

/// The bytes of a PNG file holding `image`.
core::Result<std::string> encode_png(const core::Image& image);

/// The picture in a PNG file's bytes, as 8-bit RGB (alpha composited onto black,
/// 16-bit and palette images converted).
core::Result<core::Image> decode_png(std::string_view bytes);

}  // namespace adam::video
