// A known scene drawn offscreen: sky, ground checker, module colours, shadows, and
// pixel-exact repeatability.

#include <gtest/gtest.h>

#include <cmath>
#include <utility>
#include <vector>

#include "render/camera.h"
#include "render/renderer.h"
#include "render/scene.h"

namespace adam::render {
namespace {

constexpr double kEdge = 0.06;
constexpr int kWidth = 320;
constexpr int kHeight = 240;

double luminance(const core::Image& image, const Eigen::Vector2d& at) {
  const int x = static_cast<int>(at.x());
  const int y = static_cast<int>(at.y());
  EXPECT_TRUE(x >= 0 && y >= 0 && x < image.width && y < image.height) << "pixel " << x << "," << y << " outside";
  if (x < 0 || y < 0 || x >= image.width || y >= image.height) return -1.0;
  const std::uint8_t* p = image.pixel(x, y);
  return 0.2126 * p[0] + 0.7152 * p[1] + 0.0722 * p[2];
}

Cube cube_at(const core::Vec3& position, const Rgb& colour) { return {core::Pose{core::Mat3::Identity(), position}, kEdge, colour}; }

// three cubes on the ground, one of each module colour, and one floating high so that
// its shadow lies clear of everything
Scene known_scene() {
  Scene scene;
  scene.cubes = {cube_at({-0.1, 0.0, kEdge / 2}, kRigidColour), cube_at({0.0, 0.0, kEdge / 2}, kPoweredColour),
                 cube_at({0.1, 0.0, kEdge / 2}, kElasticColour), cube_at({-0.3, -0.25, 0.2}, kPoweredColour)};
  scene.light_direction = {0.45, 0.35, -1.0};
  CameraDef def;
  def.aspect = static_cast<double>(kWidth) / kHeight;
  scene.camera = CameraRig(def).update(bounding_sphere(scene.cubes), 0.0);
  return scene;
}

class KnownScene : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    RendererDef def;
    def.width = kWidth;
    def.height = kHeight;
    auto created = Renderer::create(def, builtin_shaders());
    ASSERT_TRUE(created.ok()) << core::format_all(created.diagnostics());
    renderer = new Renderer(std::move(created).value());
    auto drawn = renderer->render(known_scene());
    ASSERT_TRUE(drawn.ok()) << core::format_all(drawn.diagnostics());
    image = new core::Image(std::move(drawn).value());
  }
  static void TearDownTestSuite() {
    delete image;
    delete renderer;
    image = nullptr;
    renderer = nullptr;
  }
  static Eigen::Vector2d at(const core::Vec3& world) {
    const auto p = project(known_scene().camera, kWidth, kHeight, world);
    EXPECT_TRUE(p.has_value());
    return p.value_or(Eigen::Vector2d(-1, -1));
  }
  static Renderer* renderer;
  static core::Image* image;
};

Renderer* KnownScene::renderer = nullptr;
core::Image* KnownScene::image = nullptr;

TEST_F(KnownScene, HasTheRendererSize) {
  ASSERT_NE(image, nullptr);
  EXPECT_EQ(image->width, kWidth);
  EXPECT_EQ(image->height, kHeight);
  EXPECT_EQ(image->rgb.size(), static_cast<std::size_t>(kWidth * kHeight * 3));
  EXPECT_NE(renderer->description().find("Core Profile"), std::string::npos) << renderer->description();
}

TEST_F(KnownScene, SkyAtTheTopGroundBelow) {
  ASSERT_NE(image, nullptr);
  // the top rows are sky: blue above red, and deeper blue higher up
  for (int x = 0; x < kWidth; x += 16) {
    const std::uint8_t* top = image->pixel(x, 0);
    EXPECT_GT(top[2], top[0] + 40) << "x " << x;
    EXPECT_GT(top[2], 150) << "x " << x;
    const std::uint8_t* lower = image->pixel(x, kHeight / 8);
    EXPECT_LT(top[0], lower[0]) << "the sky pales toward the horizon, x " << x;
  }
  // the bottom rows are the sandy ground: red above blue
  for (int x = 0; x < kWidth; x += 16) {
    const std::uint8_t* p = image->pixel(x, kHeight - 1);
    EXPECT_GT(p[0], p[2] + 10) << "x " << x;
  }
}

TEST_F(KnownScene, TheCheckerVariesAcrossTheGround) {
  ASSERT_NE(image, nullptr);
  // tile centres in front of the robot (the camera is on the -y side), away from the
  // metre lines; neighbouring tiles alternate light and dark
  for (int row = 0; row < 2; ++row) {
    const double y = -0.15 - 0.1 * row;
    for (int k = 0; k < 5; ++k) {
      const double x = 0.05 + 0.1 * k;
      const double a = luminance(*image, at({x, y, 0.0}));
      const double b = luminance(*image, at({x + 0.1, y, 0.0}));
      EXPECT_GT(std::abs(a - b), 8.0) << "tiles at x " << x << " and " << x + 0.1 << ", y " << y;
    }
  }
}

TEST_F(KnownScene, EachModuleKindShowsItsColour) {
  ASSERT_NE(image, nullptr);
  // the middle of each cube's top face
  const double rigid = luminance(*image, at({-0.1, 0.0, kEdge}));
  const double powered = luminance(*image, at({0.0, 0.0, kEdge}));
  const double elastic = luminance(*image, at({0.1, 0.0, kEdge}));
  EXPECT_LT(rigid, 70.0);
  EXPECT_GT(powered, 100.0);
  EXPECT_LT(powered, 190.0);
  EXPECT_GT(elastic, 215.0);
  // grey, not tinted
  const Eigen::Vector2d p = at({0.0, 0.0, kEdge});
  const std::uint8_t* px = image->pixel(static_cast<int>(p.x()), static_cast<int>(p.y()));
  EXPECT_LT(std::abs(px[0] - px[2]), 30);
}

TEST_F(KnownScene, AShadowIsDarkerThanTheLitGroundBesideIt) {
  ASSERT_NE(image, nullptr);
  // where the light through the floating cube's centre meets the ground
  const core::Vec3 centre(-0.3, -0.25, 0.2);
  const core::Vec3 d = core::Vec3(0.45, 0.35, -1.0).normalized();
  const core::Vec3 shadow = centre + d * (-centre.z() / d.z());
  // two tiles along x: the same checker colour, and clear of every cube's shadow
  const core::Vec3 lit = shadow - core::Vec3(0.2, 0.0, 0.0);
  const double in_shadow = luminance(*image, at(shadow));
  const double in_light = luminance(*image, at(lit));
  EXPECT_LT(in_shadow, 0.8 * in_light) << "shadow " << in_shadow << ", lit " << in_light;
}

TEST_F(KnownScene, TheSameSceneTwiceGivesIdenticalPixels) {
  ASSERT_NE(image, nullptr);
  auto again = renderer->render(known_scene());
  ASSERT_TRUE(again.ok());
  EXPECT_TRUE(again->rgb == image->rgb);
}

TEST_F(KnownScene, TheTrailAndHingeMarksAreDrawn) {
  ASSERT_NE(image, nullptr);
  Scene scene = known_scene();
  const core::Vec3 a(0.05, -0.1, 0.0);
  const core::Vec3 b(0.35, -0.1, 0.0);
  scene.path = {a, b};
  HingeMark mark;
  mark.center = {-0.05, 0.0, kEdge / 2};
  mark.axis = core::Vec3::UnitY();
  scene.hinges = {mark};
  auto drawn = renderer->render(scene);
  ASSERT_TRUE(drawn.ok());
  // the trail is red on the sandy ground
  const Eigen::Vector2d mid = at((a + b) / 2.0);
  const std::uint8_t* p = drawn->pixel(static_cast<int>(mid.x()), static_cast<int>(mid.y()));
  EXPECT_GT(p[0], p[1] + 60) << int(p[0]) << "," << int(p[1]) << "," << int(p[2]);
  // the rod pokes out of the front face between the two cubes, orange
  const Eigen::Vector2d end = at(mark.center + core::Vec3(0.0, -mark.length / 2 + 0.001, 0.0));
  const std::uint8_t* q = drawn->pixel(static_cast<int>(end.x()), static_cast<int>(end.y()));
  EXPECT_GT(q[0], q[2] + 60) << int(q[0]) << "," << int(q[1]) << "," << int(q[2]);
}

TEST(Renderer, MultisamplingSmoothsEdges) {
  Scene scene = known_scene();
  const auto draw = [&](int samples) {
    RendererDef def;
    def.width = kWidth;
    def.height = kHeight;
    def.samples = samples;
    auto r = Renderer::create(def, builtin_shaders());
    EXPECT_TRUE(r.ok()) << core::format_all(r.diagnostics());
    return r.ok() ? r->render(scene).value() : core::Image();
  };
  const core::Image one = draw(1);
  const core::Image four = draw(4);
  ASSERT_EQ(one.rgb.size(), four.rgb.size());
  // smoothed edges hold in-between values the aliased picture lacks: some pixels differ
  // clearly, but the multisampled robot laid over the background is otherwise the same
  // picture as the one drawn straight in
  int differ = 0;
  double total = 0.0;
  for (std::size_t i = 0; i < one.rgb.size(); ++i) {
    const int d = std::abs(one.rgb[i] - four.rgb[i]);
    differ += d > 20;
    total += d;
  }
  EXPECT_GT(differ, 50);
  EXPECT_LT(total / static_cast<double>(one.rgb.size()), 1.5);
}

// the shadow map is kept while the same moment is drawn from another camera, and drawn
// again when what casts or the light changes: each picture equals a fresh renderer's
TEST(Renderer, EachPictureIsAFreshRenderersWhateverWasDrawnBefore) {
  RendererDef def;
  def.width = kWidth;
  def.height = kHeight;
  const auto make = [&] {
    auto r = Renderer::create(def, builtin_shaders());
    EXPECT_TRUE(r.ok()) << core::format_all(r.diagnostics());
    return std::move(r).value();
  };
  const Scene first = known_scene();
  Scene other_camera = first;
  other_camera.camera.eye = first.camera.eye + core::Vec3(0.3, -0.2, 0.1);
  Scene moved = other_camera;
  moved.cubes[3].pose.position += core::Vec3(0.05, 0.0, 0.0);
  Scene other_light = moved;
  other_light.light_direction = {-0.3, 0.35, -1.0};
  Renderer kept = make();
  ASSERT_TRUE(kept.render(first).ok());
  const std::vector<std::pair<const char*, const Scene*>> after = {
      {"another camera", &other_camera}, {"a cube moved", &moved}, {"another light", &other_light}};
  for (const auto& [what, scene] : after) {
    auto drawn = kept.render(*scene);
    auto fresh = make().render(*scene);
    ASSERT_TRUE(drawn.ok() && fresh.ok());
    EXPECT_TRUE(drawn->rgb == fresh->rgb) << what;
  }
}

}  // namespace
}  // namespace adam::render
