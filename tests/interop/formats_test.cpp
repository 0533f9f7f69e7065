// The interop entry point: formats by name and extension, and robots or settings it
// refuses with a message instead of a file.

#include "interop/formats.h"

#include <gtest/gtest.h>

#include "test_robots.h"

namespace adam::interop {
namespace {

TEST(Formats, TheExtensionNamesTheFormat) {
  EXPECT_EQ(format_from_path("out/robot.xml"), Format::mjcf);
  EXPECT_EQ(format_from_path("robot.MJCF"), Format::mjcf);
  EXPECT_EQ(format_from_path("a.b/robot.urdf"), Format::urdf);
  EXPECT_EQ(format_from_path("robot.Urdf"), Format::urdf);
  EXPECT_EQ(format_from_path("robot.sdf"), std::nullopt);
  EXPECT_EQ(format_from_path("robot"), std::nullopt);
  EXPECT_EQ(format_from_path("dir.xml/robot"), std::nullopt);
  EXPECT_EQ(format_name(Format::mjcf), "MJCF");
  EXPECT_EQ(format_name(Format::urdf), "URDF");
}

TEST(Formats, BothFormatsOfAValidRobot) {
  const auto robots = testing::example_robots();
  ASSERT_FALSE(robots.empty());
  const auto& t = robots.front();
  const auto mjcf = export_robot(Format::mjcf, t.robot, t.paths, sim::Settings{});
  const auto urdf = export_robot(Format::urdf, t.robot, t.paths, sim::Settings{});
  ASSERT_TRUE(mjcf.ok() && urdf.ok());
  EXPECT_NE(mjcf->find("<mujoco model=\"" + t.robot.name + "\">"), std::string::npos);
  EXPECT_NE(urdf->find("<robot name=\"" + t.robot.name + "\""), std::string::npos);
  // the same robot gives the same text
  EXPECT_EQ(*mjcf, *export_robot(Format::mjcf, t.robot, t.paths, sim::Settings{}));
}

std::string messages(const core::Result<std::string>& r) { return core::format_all(r.diagnostics()); }

TEST(Formats, AnInvalidRobotGivesItsProblemsAndNoText) {
  robot::Robot r;
  r.name = "pair";
  r.modules.resize(2);
  r.modules[1].parent = 0;
  r.modules[1].parent_face = 5;
  r.modules[1].child_face = 0;
  r.modules[0].angle = 120;  // out of range
  for (const Format f : {Format::mjcf, Format::urdf}) {
    const auto made = export_robot(f, r, {}, sim::Settings{});
    ASSERT_FALSE(made.ok());
    EXPECT_NE(messages(made).find("robot 'pair': module 'm0': angle 120 outside [-90, 90]"), std::string::npos)
        << messages(made);
  }
}

TEST(Formats, IntersectingModulesAreRefused) {
  // a module folded up by 90 degrees onto the one under it
  robot::Robot r;
  r.name = "folded";
  r.modules.resize(2);
  r.modules[0].kind = robot::Kind::powered;
  r.modules[0].angle = 90;
  r.modules[1].parent = 0;
  r.modules[1].parent_face = 4;
  r.modules[1].child_face = 3;
  const auto made = export_robot(Format::mjcf, r, {}, sim::Settings{});
  ASSERT_FALSE(made.ok());
  EXPECT_NE(messages(made).find("intersect"), std::string::npos) << messages(made);
}

TEST(Formats, EmptyRobotsBadPathsAndBadSettingsAreRefused) {
  robot::Robot empty;
  empty.name = "nothing";
  EXPECT_NE(messages(export_robot(Format::urdf, empty, {}, sim::Settings{})).find("robot 'nothing': it has no modules"),
            std::string::npos);

  const auto t = testing::example_robots().front();
  auto paths = t.paths;
  paths.pop_back();
  EXPECT_NE(messages(export_robot(Format::mjcf, t.robot, paths, sim::Settings{})).find("module paths for"),
            std::string::npos);
  paths = t.paths;
  paths.front() = "a\"b";
  EXPECT_NE(messages(export_robot(Format::mjcf, t.robot, paths, sim::Settings{})).find("'a\"b' is not a module path"),
            std::string::npos);

  sim::Settings s;
  s.dt = 0.5;
  EXPECT_NE(messages(export_robot(Format::mjcf, t.robot, t.paths, s)).find("simulation.dt: value 0.5 outside [0.0005, 0.02]"),
            std::string::npos);
}

}  // namespace
}  // namespace adam::interop
