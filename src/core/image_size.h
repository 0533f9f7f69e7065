#pragma once
// Picture sizes as written on the command line: "640x480", each side a whole number in
// [core::kMinImageSide, core::kMaxImageSide]; a movie's sides are also even.

#include <string>
#include <string_view>

#include "core/result.h"

namespace adam::core {

struct ImageSize {
  int width = 640;   ///< px
  int height = 480;  ///< px
};

/// The size, or why `text` is not one (its message quotes `text` and the allowed sides).
core::Result<ImageSize> parse_image_size(std::string_view text, bool even = false);

std::string format_image_size(const ImageSize& size);

}  // namespace adam::core
