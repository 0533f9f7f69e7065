#pragma once
// Picture sizes as written on the command line: "640x480".

#include <optional>
#include <string>
#include <string_view>

namespace adam::app {

struct ImageSize {
  int width = 640;   ///< px
  int height = 480;  ///< px
};

/// "WxH" with two positive whole numbers of at most 5 digits; nullopt otherwise.
std::optional<ImageSize> parse_image_size(std::string_view text);

std::string format_image_size(const ImageSize& size);

}  // namespace adam::app
