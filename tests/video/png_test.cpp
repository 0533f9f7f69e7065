// PNG stills: written with libpng and read back with libpng, exactly and the right way up.

#include "video/png.h"

#include <gtest/gtest.h>

namespace adam::video {
namespace {

core::Image test_pattern(int w, int h) {
  core::Image image(w, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      std::uint8_t* p = image.pixel(x, y);
      p[0] = static_cast<std::uint8_t>(x * 7);
      p[1] = static_cast<std::uint8_t>(y * 13);
      p[2] = static_cast<std::uint8_t>(x ^ y);
    }
  // the top row red, the bottom row blue
  for (int x = 0; x < w; ++x) {
    std::uint8_t* top = image.pixel(x, 0);
    top[0] = 255, top[1] = 0, top[2] = 0;
    std::uint8_t* bottom = image.pixel(x, h - 1);
    bottom[0] = 0, bottom[1] = 0, bottom[2] = 255;
  }
  return image;
}

TEST(Png, RoundTripsExactlyAndKeepsTheTopAtTheTop) {
  const core::Image image = test_pattern(37, 21);
  const auto bytes = encode_png(image);
  ASSERT_TRUE(bytes.ok()) << core::format_all(bytes.diagnostics());
  EXPECT_EQ(bytes->substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
  const auto back = decode_png(*bytes);
  ASSERT_TRUE(back.ok()) << core::format_all(back.diagnostics());
  EXPECT_EQ(back->width, 37);
  EXPECT_EQ(back->height, 21);
  EXPECT_TRUE(back->rgb == image.rgb);
  EXPECT_EQ(back->pixel(5, 0)[0], 255);
  EXPECT_EQ(back->pixel(5, 20)[2], 255);
}

TEST(Png, IsEightBitRgbInTheHeader) {
  const auto bytes = encode_png(test_pattern(4, 3));
  ASSERT_TRUE(bytes.ok());
  // IHDR: width, height (big-endian), bit depth 8, colour type 2 (RGB)
  const std::string ihdr = bytes->substr(12, 4);
  EXPECT_EQ(ihdr, "IHDR");
  EXPECT_EQ(static_cast<unsigned char>((*bytes)[19]), 4);
  EXPECT_EQ(static_cast<unsigned char>((*bytes)[23]), 3);
  EXPECT_EQ((*bytes)[24], 8);
  EXPECT_EQ((*bytes)[25], 2);
}

TEST(Png, BadInputIsAnError) {
  EXPECT_FALSE(decode_png("not a png").ok());
  EXPECT_FALSE(decode_png("").ok());
  core::Image wrong(4, 4);
  wrong.rgb.resize(5);
  const auto r = encode_png(wrong);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(core::format_all(r.diagnostics()).find("4x4"), std::string::npos);
  EXPECT_FALSE(encode_png(core::Image()).ok());
}

}  // namespace
}  // namespace adam::video
