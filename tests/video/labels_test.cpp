// Labels land at their points, stay inside the picture and do not cover each other;
// tiles hold their pictures scaled into their cells.

#include <gtest/gtest.h>

#include "video/caption.h"
#include "video/tile.h"

namespace adam::video {
namespace {

core::Image filled(int w, int h, std::uint8_t r, std::uint8_t g, std::uint8_t b) {
  core::Image image(w, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      std::uint8_t* p = image.pixel(x, y);
      p[0] = r;
      p[1] = g;
      p[2] = b;
    }
  return image;
}

struct Box {
  int x0 = 1 << 30, y0 = 1 << 30, x1 = -1, y1 = -1;
  bool empty() const { return x1 < 0; }
};

// the pixels a label changed, within [x0, x1) x [y0, y1)
Box changed(const core::Image& image, int x0, int y0, int x1, int y1) {
  Box b;
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x)
      if (image.pixel(x, y)[1] != 128) {
        b.x0 = std::min(b.x0, x);
        b.y0 = std::min(b.y0, y);
        b.x1 = std::max(b.x1, x);
        b.y1 = std::max(b.y1, y);
      }
  return b;
}

TEST(Labels, ALabelSitsCentredAboveItsPoint) {
  core::Image image = filled(640, 480, 128, 128, 128);
  draw_labels(image, {{300.0, 200.0, "front_left.hip"}});
  const Box b = changed(image, 0, 0, 640, 480);
  ASSERT_FALSE(b.empty());
  EXPECT_NEAR((b.x0 + b.x1) / 2.0, 300.0, 2.0);
  EXPECT_LE(b.y1, 200);
  EXPECT_GT(b.y1, 190);
  EXPECT_GT(b.x1 - b.x0, 60) << "fourteen letters";
  EXPECT_LT(b.y1 - b.y0, 30) << "small";
  int white = 0;
  for (int y = b.y0; y <= b.y1; ++y)
    for (int x = b.x0; x <= b.x1; ++x) white += image.pixel(x, y)[0] > 200;
  EXPECT_GT(white, 40) << "white text on its dark box";
}

TEST(Labels, LabelsAtOnePointAreStackedNotPiledUp) {
  core::Image one = filled(640, 480, 128, 128, 128);
  draw_labels(one, {{320.0, 300.0, "m0"}});
  core::Image three = filled(640, 480, 128, 128, 128);
  draw_labels(three, {{320.0, 300.0, "m0"}, {320.0, 300.0, "m1"}, {320.0, 300.0, "m2"}});
  const Box a = changed(one, 0, 0, 640, 480);
  const Box b = changed(three, 0, 0, 640, 480);
  EXPECT_GE(b.y1 - b.y0 + 1, 3 * (a.y1 - a.y0 + 1)) << "three boxes one above the other";
}

TEST(Labels, StayInsideThePictureAndSkipFarAwayPoints) {
  core::Image image = filled(320, 240, 128, 128, 128);
  draw_labels(image, {{-5.0, 3.0, "left_edge"}, {5000.0, 100.0, "far away"}});
  const Box b = changed(image, 0, 0, 320, 240);
  ASSERT_FALSE(b.empty());
  EXPECT_EQ(b.x0, 0);
  EXPECT_EQ(b.y0, 0);
  EXPECT_LT(b.x1, 160) << "only the first label";
}

TEST(Tile, EachPictureFillsItsCell) {
  const core::Image red = filled(64, 48, 250, 0, 0);
  const core::Image green = filled(32, 24, 0, 250, 0);
  const core::Image out = tile({&red, &green, nullptr}, 2, 2, 100, 60);
  ASSERT_EQ(out.width, 100);
  ASSERT_EQ(out.height, 60);
  const auto is = [&](int x, int y, int r, int g, int b) {
    const std::uint8_t* p = out.pixel(x, y);
    return p[0] == r && p[1] == g && p[2] == b;
  };
  EXPECT_TRUE(is(0, 0, 250, 0, 0));
  EXPECT_TRUE(is(49, 29, 250, 0, 0));
  EXPECT_TRUE(is(50, 0, 0, 250, 0));
  EXPECT_TRUE(is(99, 29, 0, 250, 0));
  EXPECT_TRUE(is(10, 40, 0, 0, 0)) << "a null cell is black";
  EXPECT_TRUE(is(90, 50, 0, 0, 0)) << "a missing cell is black";
}

}  // namespace
}  // namespace adam::video
