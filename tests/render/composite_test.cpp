// The robot's layer laid over the background, and GL's bottom-up rows turned into the
// picture, on buffers small enough to check by hand.

#include "render/detail/composite.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <vector>

namespace adam::render::detail {
namespace {

using Rgba = std::vector<std::uint8_t>;

// a width x height RGBA buffer whose pixel (x, y) is {x + 10 y, 100 + x, 200 - y, 255}
Rgba numbered(int width, int height) {
  Rgba out;
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x)
      for (int v : {x + 10 * y, 100 + x, 200 - y, 255}) out.push_back(static_cast<std::uint8_t>(v));
  return out;
}

const std::uint8_t* at(const Rgba& rgba, int width, int x, int y) {
  return rgba.data() +
         (static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x)) * 4;
}

TEST(Composite, ClearLayerKeepsTheBackground) {
  Rgba background = numbered(4, 3);
  const Rgba before = background;
  // a = 0 with colour in it too: a layer pixel nothing covers leaves the pixel alone
  const Rgba layer = {9, 9, 9, 0, 0, 0, 0, 0, 50, 60, 70, 0, 0, 0, 0, 0};
  lay_over(background, 4, PixelRect{1, 1, 3, 3}, layer);
  EXPECT_EQ(background, before);
}

TEST(Composite, OpaqueLayerReplacesTheColourButNotTheAlpha) {
  Rgba background(2 * 2 * 4, 0);
  for (std::size_t i = 3; i < background.size(); i += 4) background[i] = 77;
  for (std::size_t i = 0; i < background.size(); i += 4) background[i] = 200;
  const Rgba layer = {10, 20, 30, 255, 40, 50, 60, 255, 70, 80, 90, 255, 0, 0, 255, 255};
  lay_over(background, 2, PixelRect{0, 0, 2, 2}, layer);
  const Rgba expected = {10, 20, 30, 77, 40, 50, 60, 77, 70, 80, 90, 77, 0, 0, 255, 77};
  EXPECT_EQ(background, expected);
}

TEST(Composite, PartCoverageBlendsPremultipliedColour) {
  // c = min(255, layer + round(background x (255 - a) / 255))
  Rgba background = {200, 100, 1, 255, 255, 255, 255, 255, 254, 0, 128, 9};
  const Rgba layer = {60, 0, 0, 128, 200, 128, 0, 128, 0, 0, 0, 1};
  lay_over(background, 3, PixelRect{0, 0, 3, 1}, layer);
  // keep 127: 200 x 127 / 255 = 99.6 -> 100, 100 -> 49.8 -> 50, 1 -> 0.498 -> 0
  EXPECT_EQ((Rgba{background.begin(), background.begin() + 4}), (Rgba{160, 50, 0, 255}));
  // 255 x 127 / 255 = 127; 200 + 127 is held at 255
  EXPECT_EQ((Rgba{background.begin() + 4, background.begin() + 8}), (Rgba{255, 255, 127, 255}));
  // keep 254: 254 x 254 / 255 = 253.004 -> 253, 128 -> 127.498 -> 127
  EXPECT_EQ((Rgba{background.begin() + 8, background.end()}), (Rgba{253, 0, 127, 9}));
}

TEST(Composite, OnlyTheRectangleIsTouched) {
  constexpr int kWidth = 5;
  constexpr int kHeight = 4;
  Rgba background = numbered(kWidth, kHeight);
  const Rgba before = background;
  const PixelRect rect{1, 2, 4, 3};  // x in [1, 4), y in [2, 3)
  // three opaque pixels, told apart by their red
  const Rgba layer = {1, 0, 0, 255, 2, 0, 0, 255, 3, 0, 0, 255};
  lay_over(background, kWidth, rect, layer);
  for (int y = 0; y < kHeight; ++y)
    for (int x = 0; x < kWidth; ++x) {
      const std::uint8_t* p = at(background, kWidth, x, y);
      const std::uint8_t* was = at(before, kWidth, x, y);
      if (x >= rect.x0 && x < rect.x1 && y >= rect.y0 && y < rect.y1) {
        EXPECT_EQ(p[0], x - rect.x0 + 1) << x << "," << y;
        EXPECT_EQ(p[1], 0) << x << "," << y;
        EXPECT_EQ(p[3], was[3]) << x << "," << y;
      } else {
        EXPECT_TRUE(std::equal(p, p + 4, was)) << x << "," << y << " lies outside the rectangle";
      }
    }
}

TEST(Composite, LayerRowsFollowTheRectangle) {
  // a two-row rectangle: the layer's first row lands on the rectangle's first row y0
  constexpr int kWidth = 3;
  Rgba background(kWidth * 3 * 4, 0);
  const Rgba layer = {11, 0, 0, 255, 12, 0, 0, 255, 21, 0, 0, 255, 22, 0, 0, 255};
  lay_over(background, kWidth, PixelRect{1, 1, 3, 3}, layer);
  EXPECT_EQ(at(background, kWidth, 1, 1)[0], 11);
  EXPECT_EQ(at(background, kWidth, 2, 1)[0], 12);
  EXPECT_EQ(at(background, kWidth, 1, 2)[0], 21);
  EXPECT_EQ(at(background, kWidth, 2, 2)[0], 22);
  EXPECT_EQ(at(background, kWidth, 0, 1)[0], 0);
  EXPECT_EQ(at(background, kWidth, 1, 0)[0], 0);
}

TEST(Composite, EmptyRectangleChangesNothing) {
  Rgba background = numbered(3, 3);
  const Rgba before = background;
  lay_over(background, 3, PixelRect{}, {});
  lay_over(background, 3, PixelRect{2, 0, 2, 3}, {});
  lay_over(background, 3, PixelRect{0, 1, 3, 1}, {});
  EXPECT_EQ(background, before);
}

TEST(Composite, RowsAreFlippedAndAlphaDropped) {
  constexpr int kWidth = 3;
  constexpr int kHeight = 2;
  const Rgba rgba = numbered(kWidth, kHeight);
  const core::Image image = top_down_rgb(rgba, kWidth, kHeight);
  ASSERT_EQ(image.width, kWidth);
  ASSERT_EQ(image.height, kHeight);
  ASSERT_EQ(image.rgb.size(), std::size_t{kWidth * kHeight * 3});
  // GL's bottom row (y = 0) is the picture's last row
  for (int y = 0; y < kHeight; ++y)
    for (int x = 0; x < kWidth; ++x) {
      const std::uint8_t* p = image.pixel(x, y);
      const std::uint8_t* gl = at(rgba, kWidth, x, kHeight - 1 - y);
      EXPECT_TRUE(std::equal(p, p + 3, gl)) << x << "," << y;
    }
  EXPECT_EQ(image.pixel(0, 0)[0], 10);  // x + 10 x (GL row 1)
  EXPECT_EQ(image.pixel(2, 1)[0], 2);
  EXPECT_EQ(image.pixel(2, 1)[2], 200);
}

}  // namespace
}  // namespace adam::render::detail
