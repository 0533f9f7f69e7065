#include "core/image_size.h"

#include <charconv>

#include "core/image.h"

namespace adam::core {

namespace {

int whole_number(std::string_view text) {
  if (text.empty() || text.size() > 6) return -1;
  int value = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  return ec == std::errc() && end == text.data() + text.size() ? value : -1;
}

}  // namespace

core::Result<ImageSize> parse_image_size(std::string_view text, bool even) {
  const std::string sides = "[" + std::to_string(core::kMinImageSide) + ", " + std::to_string(core::kMaxImageSide) + "]";
  const auto fail = [&](const std::string& why) {
    return core::error_at("", 0, 0, "size '" + std::string(text) + "': " + why);
  };
  const auto x = text.find('x');
  const int w = x == std::string_view::npos ? -1 : whole_number(text.substr(0, x));
  const int h = x == std::string_view::npos ? -1 : whole_number(text.substr(x + 1));
  if (w < 0 || h < 0) return fail("expected WxH, two whole numbers such as 640x480");
  const auto in = [](int v) { return v >= core::kMinImageSide && v <= core::kMaxImageSide; };
  if (!in(w) || !in(h)) return fail("each side must be in " + sides + " pixels");
  if (even && (w % 2 != 0 || h % 2 != 0)) return fail("a movie's sides must be even (H.264 and VP9 need it)");
  return ImageSize{w, h};
}

std::string format_image_size(const ImageSize& size) {
  return std::to_string(size.width) + "x" + std::to_string(size.height);
}

}  // namespace adam::core
