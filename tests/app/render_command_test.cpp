// `adam render`: a PNG of the robot at rest, and clear failures that write nothing.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <sys/wait.h>

#include "app/commands.h"
#include "render/shaders.h"
#include "support/cli_run.h"
#include "support/files.h"
#include "video/png.h"

namespace adam::app {
namespace {

namespace fs = std::filesystem;

testing::CliRun adam(std::vector<std::string> args) { return testing::run_cli(std::move(args)); }

using testing::read_file;

const std::string kQuadruped = std::string(ADAM_SOURCE_DIR) + "/examples/quadruped.adam";

class RenderCommand : public ::testing::Test {
 protected:
  void SetUp() override {
    char tmpl[] = "/tmp/adam_render_XXXXXX";
    dir = mkdtemp(tmpl);
  }
  void TearDown() override { fs::remove_all(dir); }
  int entries() const {
    int n = 0;
    for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir)) ++n;
    return n;
  }
  // a copy of the built-in shaders in a directory, for --shaders
  std::string shader_dir(const std::string& broken_name = "", const std::string& broken_text = "") {
    const std::string d = dir + "/shaders";
    fs::create_directories(d);
    for (const auto& [name, text] : render::builtin_shaders())
      std::ofstream(d + "/" + name) << (name == broken_name ? broken_text : text);
    return d;
  }
  std::string dir;
};

TEST_F(RenderCommand, WritesAPngOfTheRobot) {
  const std::string png = dir + "/q.png";
  const testing::CliRun r = adam({"render", kQuadruped, "--png", png, "--size", "320x240"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.out, png + ": 320x240 picture of robot 'quadruped' (chase camera)\n");
  const auto image = video::decode_png(read_file(png));
  ASSERT_TRUE(image.ok());
  EXPECT_EQ(image->width, 320);
  EXPECT_EQ(image->height, 240);
  // sky above (blue over red), sandy ground below (red over blue)
  const std::uint8_t* sky = image->pixel(10, 2);
  EXPECT_GT(sky[2], sky[0] + 40);
  const std::uint8_t* ground = image->pixel(10, 235);
  EXPECT_GT(ground[0], ground[2] + 10);
  // the robot in the middle: grey and near-black cubes, far from the sandy ground
  int robot_pixels = 0;
  for (int y = 80; y < 200; ++y)
    for (int x = 80; x < 240; ++x) {
      const std::uint8_t* p = image->pixel(x, y);
      robot_pixels += std::abs(p[0] - p[2]) < 12 && p[0] < 150;
    }
  EXPECT_GT(robot_pixels, 400);
  EXPECT_EQ(entries(), 1);
}

TEST_F(RenderCommand, EveryCameraAndTheShaderDirectoryWork) {
  for (const char* camera : {"chase", "side", "top", "fixed"}) {
    const std::string png = dir + "/" + camera + ".png";
    const testing::CliRun r = adam({"render", kQuadruped, "--png", png, "--size", "160x120", "--camera", camera});
    EXPECT_EQ(r.code, 0) << camera << ": " << r.err;
  }
  const std::string from_files = dir + "/files.png";
  const std::string builtin = dir + "/builtin.png";
  ASSERT_EQ(adam({"render", kQuadruped, "--png", from_files, "--size", "160x120", "--shaders", shader_dir()}).code, 0);
  ASSERT_EQ(adam({"render", kQuadruped, "--png", builtin, "--size", "160x120"}).code, 0);
  EXPECT_EQ(read_file(from_files), read_file(builtin)) << "the same shaders give the same picture";
}

TEST_F(RenderCommand, LabelsNameTheModulesNearThem) {
  const std::string plain = dir + "/plain.png";
  const std::string labelled = dir + "/labelled.png";
  ASSERT_EQ(adam({"render", kQuadruped, "--png", plain, "--size", "640x480"}).code, 0);
  const testing::CliRun r = adam({"render", kQuadruped, "--png", labelled, "--size", "640x480", "--labels"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.out, labelled + ": 640x480 picture of robot 'quadruped' (chase camera, labelled)\n");
  const auto a = video::decode_png(read_file(plain));
  const auto b = video::decode_png(read_file(labelled));
  ASSERT_TRUE(a.ok() && b.ok());
  // the labels darken boxes and write white text over the robot in the middle of the
  // picture; the sky in the corners stays as it was
  int changed = 0;
  int white = 0;
  for (int y = 0; y < 480; ++y)
    for (int x = 0; x < 640; ++x) {
      const std::uint8_t* p = a->pixel(x, y);
      const std::uint8_t* q = b->pixel(x, y);
      if (p[0] != q[0] || p[1] != q[1] || p[2] != q[2]) {
        ++changed;
        EXPECT_TRUE(x > 80 && x < 560 && y > 40 && y < 440) << x << "," << y;
        white += q[0] > 230 && q[1] > 230 && q[2] > 230;
      }
    }
  EXPECT_GT(changed, 11 * 300) << "eleven labels";
  EXPECT_GT(white, 11 * 40);
}

TEST_F(RenderCommand, AnUnwritableOutputIsInvalidAndLeavesNothing) {
  const std::string png = dir + "/no/such/dir/q.png";
  const testing::CliRun r = adam({"render", kQuadruped, "--png", png, "--size", "64x48"});
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find(png + ": error: --png: no such folder " + dir + "/no/such/dir"), std::string::npos) << r.err;
  EXPECT_EQ(entries(), 0);
}

TEST_F(RenderCommand, AMissingShaderDirectoryIsInvalid) {
  const std::string png = dir + "/q.png";
  const testing::CliRun r = adam({"render", kQuadruped, "--png", png, "--shaders", dir + "/nowhere"});
  EXPECT_EQ(r.code, 1);
  EXPECT_EQ(r.err, dir + "/nowhere: error: cannot read the shader directory: No such file or directory\n");
  EXPECT_FALSE(fs::exists(png));
}

TEST_F(RenderCommand, AShaderDirectoryWithAFileMissingNamesIt) {
  const std::string shaders = shader_dir();
  fs::remove(shaders + "/sky.frag");
  const testing::CliRun r = adam({"render", kQuadruped, "--png", dir + "/q.png", "--shaders", shaders});
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find(shaders + "/sky.frag: error: cannot read file"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir + "/q.png"));
}

TEST_F(RenderCommand, ABrokenShaderIsInvalidWithTheLogAndLeavesNothing) {
  const std::string shaders = shader_dir("scene.frag", "#version 330 core\nvoid main() { nonsense; }\n");
  const std::string png = dir + "/q.png";
  const testing::CliRun r = adam({"render", kQuadruped, "--png", png, "--shaders", shaders});
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("scene.frag: error: shader does not compile"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("nonsense"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(png));
}

TEST_F(RenderCommand, AnInvalidRobotIsInvalidInput) {
  const std::string robot = dir + "/bad.adam";
  std::ofstream(robot) << "robot b body { module a rigid angle 100 }";
  const testing::CliRun r = adam({"render", robot, "--png", dir + "/q.png"});
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("angle 100 outside [-90, 90]"), std::string::npos);
  EXPECT_FALSE(fs::exists(dir + "/q.png"));
  EXPECT_EQ(adam({"render", dir + "/none.adam", "--png", dir + "/q.png"}).code, 1);
}

TEST_F(RenderCommand, ASizeTheRendererCannotMakeIsBadUsage) {
  const testing::CliRun r = adam({"render", kQuadruped, "--png", dir + "/q.png", "--size", "8x8"});
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("size '8x8': each side must be in [16, 4096] pixels"), std::string::npos) << r.err;
}

TEST_F(RenderCommand, BadUsageExitsTwo) {
  EXPECT_EQ(adam({"render", kQuadruped}).code, 2) << "--png is required";
  EXPECT_EQ(adam({"render", "--png", dir + "/q.png"}).code, 2);
  const testing::CliRun size = adam({"render", kQuadruped, "--png", dir + "/q.png", "--size", "640by480"});
  EXPECT_EQ(size.code, 2);
  EXPECT_NE(size.err.find("size '640by480': expected WxH, two whole numbers such as 640x480"), std::string::npos)
      << size.err;
  const testing::CliRun camera = adam({"render", kQuadruped, "--png", dir + "/q.png", "--camera", "front"});
  EXPECT_EQ(camera.code, 2);
  EXPECT_NE(camera.err.find("got 'front'"), std::string::npos) << camera.err;
  EXPECT_EQ(entries(), 0);
  const testing::CliRun help = adam({"render", "--help"});
  EXPECT_EQ(help.code, 0);
  EXPECT_NE(help.out.find("--camera"), std::string::npos);
}

}  // namespace
}  // namespace adam::app
