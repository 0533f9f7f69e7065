// `adam export`: both formats, the format from the extension, and bad robots, configs
// and outputs refused with a clear message and no file left behind.

#include <gtest/gtest.h>

#include <filesystem>

#include "support/cli_run.h"
#include "support/files.h"
#include "support/xml_check.h"

namespace adam::app {
namespace {

namespace fs = std::filesystem;
using adam::testing::read_file;
using adam::testing::run_cli;

std::string example(const std::string& name) { return adam::testing::source_path("examples/" + name + ".adam"); }

// every entry of `dir` (temp files included)
std::vector<std::string> listing(const std::string& dir) {
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator(dir)) out.push_back(e.path().filename().string());
  std::sort(out.begin(), out.end());
  return out;
}

class Export : public ::testing::Test {
 protected:
  adam::testing::TempDir tmp;
};

TEST_F(Export, WritesMjcfAndUrdf) {
  const auto r = run_cli({"export", example("quadruped"), "--mjcf", tmp / "q.xml", "--urdf", tmp / "q.urdf"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.out, "quadruped: MJCF written to " + tmp / "q.xml" + "\nquadruped: URDF written to " + tmp / "q.urdf" + "\n");
  const adam::testing::XmlDocument mjcf(read_file(tmp / "q.xml"));
  ASSERT_TRUE(mjcf.ok()) << mjcf.error();
  EXPECT_EQ(mjcf.count("/mujoco/worldbody//body"), 9u);
  EXPECT_EQ(mjcf.count("/mujoco/actuator/general"), 8u);
  EXPECT_EQ(mjcf.values("/mujoco/worldbody/body/body/joint/@name").front(), "front_left.hip");
  const adam::testing::XmlDocument urdf(read_file(tmp / "q.urdf"));
  ASSERT_TRUE(urdf.ok()) << urdf.error();
  EXPECT_EQ(urdf.count("/robot/link"), 9u);
  EXPECT_EQ(urdf.count("/robot/joint[@type='revolute']"), 8u);
  EXPECT_EQ(listing(tmp.path()), (std::vector<std::string>{"q.urdf", "q.xml"}));
}

TEST_F(Export, TheExtensionOfOutNamesTheFormat) {
  ASSERT_EQ(run_cli({"export", example("snake"), "--out", tmp / "s.urdf"}).code, 0);
  ASSERT_EQ(run_cli({"export", example("snake"), "-o", tmp / "s.mjcf"}).code, 0);
  EXPECT_EQ(adam::testing::XmlDocument(read_file(tmp / "s.urdf")).count("/robot"), 1u);
  EXPECT_EQ(adam::testing::XmlDocument(read_file(tmp / "s.mjcf")).count("/mujoco"), 1u);
  const auto r = run_cli({"export", example("snake"), "--out", tmp / "s.sdf"});
  EXPECT_EQ(r.code, kExitUsage);
  EXPECT_NE(r.err.find("cannot tell the format of '" + tmp / "s.sdf" + "'"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(tmp / "s.sdf"));
}

TEST_F(Export, NothingToWriteIsBadUsage) {
  const auto r = run_cli({"export", example("snake")});
  EXPECT_EQ(r.code, kExitUsage);
  EXPECT_NE(r.err.find("nothing to write"), std::string::npos) << r.err;
  EXPECT_EQ(run_cli({"export", example("snake"), "--out", tmp / "a.xml", "--mjcf", tmp / "b.xml"}).code, kExitUsage);
  EXPECT_TRUE(listing(tmp.path()).empty());
}

TEST_F(Export, TheConfigSetsThePhysics) {
  adam::testing::write_file(tmp / "c.toml", "[simulation]\ndt = 0.0007\ngravity = 3.5\nfriction = 0.25\n");
  ASSERT_EQ(run_cli({"export", example("star"), "--config", tmp / "c.toml", "--mjcf", tmp / "s.xml"}).code, 0);
  const adam::testing::XmlDocument mjcf(read_file(tmp / "s.xml"));
  EXPECT_EQ(mjcf.values("/mujoco/option/@timestep"), (std::vector<std::string>{"0.00035"}));
  EXPECT_EQ(mjcf.values("/mujoco/option/@gravity"), (std::vector<std::string>{"0 0 -3.5"}));
  EXPECT_EQ(mjcf.values("/mujoco/worldbody/geom[@name='ground']/@friction"), (std::vector<std::string>{"0.25 0 0"}));
}

TEST_F(Export, AnInvalidRobotIsRefusedWithItsPlaceAndNoFile) {
  const std::string bad = adam::testing::source_path("tests/data/malformed_intersecting_modules.adam");
  adam::testing::write_file(tmp / "old.xml", "previous");
  const auto r = run_cli({"export", bad, "--mjcf", tmp / "old.xml", "--urdf", tmp / "new.urdf"});
  EXPECT_EQ(r.code, kExitInvalid);
  EXPECT_NE(r.err.find(bad + ":5:23: error: modules 'a' and 'b' intersect"), std::string::npos) << r.err;
  EXPECT_TRUE(r.out.empty());
  EXPECT_EQ(read_file(tmp / "old.xml"), "previous");
  EXPECT_EQ(listing(tmp.path()), (std::vector<std::string>{"old.xml"}));
}

TEST_F(Export, AMissingRobotOrABadConfigIsRefused) {
  auto r = run_cli({"export", tmp / "none.adam", "--mjcf", tmp / "x.xml"});
  EXPECT_EQ(r.code, kExitInvalid);
  EXPECT_NE(r.err.find(tmp / "none.adam" + ": error: cannot read file"), std::string::npos) << r.err;
  adam::testing::write_file(tmp / "c.toml", "[simulation]\ndt = 1\n");
  r = run_cli({"export", example("star"), "--config", tmp / "c.toml", "--mjcf", tmp / "x.xml"});
  EXPECT_EQ(r.code, kExitInvalid);
  EXPECT_NE(r.err.find("dt"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("outside [0.0005, 0.02]"), std::string::npos) << r.err;
  EXPECT_EQ(listing(tmp.path()), (std::vector<std::string>{"c.toml"}));
}

TEST_F(Export, AnUnwritableOutputIsRefusedAndLeavesNothing) {
  // a folder that does not exist, and a folder where the file should be
  auto r = run_cli({"export", example("biped"), "--urdf", tmp / "no/such/dir/b.urdf"});
  EXPECT_EQ(r.code, kExitInvalid);
  EXPECT_NE(r.err.find(tmp / "no/such/dir/b.urdf" + ": error: output: no such folder"), std::string::npos)
      << r.err;
  fs::create_directory(tmp / "taken.xml");
  r = run_cli({"export", example("biped"), "--mjcf", tmp / "taken.xml"});
  EXPECT_EQ(r.code, kExitInvalid);
  EXPECT_NE(r.err.find(tmp / "taken.xml" + ": error: output: is a folder"), std::string::npos) << r.err;
  EXPECT_TRUE(fs::is_directory(tmp / "taken.xml"));
  EXPECT_TRUE(fs::is_empty(tmp / "taken.xml"));
  EXPECT_EQ(listing(tmp.path()), (std::vector<std::string>{"taken.xml"}));
}

}  // namespace
}  // namespace adam::app
