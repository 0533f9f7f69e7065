// A robot becomes a scene: its cubes where the poses say, coloured by kind, with a mark
// on each hinge axis.

#include "media/scene.h"

#include <gtest/gtest.h>

#include "robot/assemble.h"
#include "script/script.h"

namespace adam::media {
namespace {

bool same(const render::Rgb& a, const render::Rgb& b) { return a.r == b.r && a.g == b.g && a.b == b.b; }

TEST(Scene, CubesHingesAndColoursFollowTheRobot) {
  const auto loaded = script::load(
      "robot r body { module a rigid { P5 -> P0 : module b powered angle 30 { P5 -> P0 : module c elastic } } }", "r");
  ASSERT_TRUE(loaded.ok()) << core::format_all(loaded.diagnostics());
  const robot::Geometry geometry;
  const auto assembly = robot::assemble(loaded->robot, geometry);
  const std::vector<core::Vec3> path = {{0, 0, 0}, {0.1, 0, 0}};
  const render::Scene scene = make_scene(loaded->robot, assembly.cubes, geometry.edge, path);

  ASSERT_EQ(scene.cubes.size(), 6u);
  ASSERT_EQ(scene.hinges.size(), 3u);
  EXPECT_EQ(scene.path.size(), 2u);
  const robot::Kind kinds[] = {robot::Kind::rigid, robot::Kind::powered, robot::Kind::elastic};
  for (std::size_t i = 0; i < 3; ++i) {
    for (std::size_t c = 2 * i; c < 2 * i + 2; ++c) {
      EXPECT_TRUE(scene.cubes[c].pose.position.isApprox(assembly.cubes[c].position));
      EXPECT_TRUE(same(scene.cubes[c].colour, module_colour(kinds[i])));
      EXPECT_EQ(scene.cubes[c].edge, geometry.edge);
    }
    // the mark sits midway between A and B (at the bent module too) across their line
    const core::Vec3 a = assembly.cubes[2 * i].position;
    const core::Vec3 b = assembly.cubes[2 * i + 1].position;
    const render::HingeMark& m = scene.hinges[i];
    EXPECT_NEAR((m.center - a).norm(), geometry.edge / 2, 1e-9);
    EXPECT_NEAR((m.center - b).norm(), geometry.edge / 2, 1e-9);
    EXPECT_NEAR(m.axis.dot(b - a), 0.0, 1e-9);
    EXPECT_NEAR(m.axis.norm(), 1.0, 1e-12);
    EXPECT_GT(m.length, geometry.edge) << "pokes out of both sides";
  }
}

TEST(Scene, KindsHaveThePaperColours) {
  const auto brightness = [](const render::Rgb& c) { return c.r + c.g + c.b; };
  EXPECT_LT(brightness(module_colour(robot::Kind::rigid)), 0.5f);
  EXPECT_GT(brightness(module_colour(robot::Kind::elastic)), 2.6f);
  const float powered = brightness(module_colour(robot::Kind::powered));
  EXPECT_GT(powered, 1.0f);
  EXPECT_LT(powered, 2.0f);
}

}  // namespace
}  // namespace adam::media
