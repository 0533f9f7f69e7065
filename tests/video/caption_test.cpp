// The caption lands in the top-left corner, legible, and leaves the rest alone.

#include "video/caption.h"

#include <gtest/gtest.h>

namespace adam::video {
namespace {

core::Image grey(int w, int h) {
  core::Image image(w, h);
  std::fill(image.rgb.begin(), image.rgb.end(), std::uint8_t{128});
  return image;
}

TEST(Caption, WritesWhiteTextOnADarkBandTopLeft) {
  core::Image image = grey(640, 480);
  draw_caption(image, {"t 1.23 s", "distance 0.456 m"});
  int white = 0;
  int dark = 0;
  for (int y = 0; y < 80; ++y)
    for (int x = 0; x < 240; ++x) {
      const std::uint8_t v = image.pixel(x, y)[0];
      white += v > 230;
      dark += v < 70;
    }
  EXPECT_GT(white, 80);
  EXPECT_GT(dark, 2000);
  // the bottom right is untouched
  for (int y = 240; y < 480; y += 7)
    for (int x = 320; x < 640; x += 7) ASSERT_EQ(image.pixel(x, y)[0], 128);
}

TEST(Caption, LongerTextNeedsAWiderBand) {
  const auto band_width = [](const std::string& line) {
    core::Image image = grey(640, 480);
    draw_caption(image, {line});
    int right = 0;
    for (int x = 0; x < 640; ++x)
      if (image.pixel(x, 20)[0] != 128) right = x;
    return right;
  };
  EXPECT_GT(band_width("distance 10.000 m"), band_width("t 1 s"));
}

TEST(Caption, NothingToWriteChangesNothing) {
  core::Image image = grey(64, 48);
  draw_caption(image, {});
  for (const auto v : image.rgb) ASSERT_EQ(v, 128);
}

}  // namespace
}  // namespace adam::video
