// `adam race`: robots simulated under one set of settings, ranked, and filmed side by side.

#include <gtest/gtest.h>

#include <filesystem>

#include "support/cli_run.h"
#include "support/mp4_boxes.h"
#include "support/video_probe.h"

namespace adam::app {
namespace {

namespace fs = std::filesystem;

std::string example(const std::string& name) { return std::string(ADAM_SOURCE_DIR) + "/examples/" + name + ".adam"; }

class RaceCommand : public ::testing::Test {
 protected:
  void SetUp() override {
    char tmpl[] = "/tmp/adam_race_cmd_XXXXXX";
    dir = mkdtemp(tmpl);
  }
  void TearDown() override { fs::remove_all(dir); }
  std::string dir;
};

TEST_F(RaceCommand, TwoRobotsRankedAndFilmed) {
  const std::string movie = dir + "/race.mp4";
  const testing::CliRun r = testing::run_cli({"race", example("quadruped"), example("snake"), "--seconds", "1",
                                              "--fps", "10", "--size", "160x120", "--video", movie});
  ASSERT_EQ(r.code, 0) << r.err;
  // both robots in the standings, one first and one second
  EXPECT_NE(r.out.find("1. "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("2. "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("quadruped: "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("snake: "), std::string::npos) << r.out;
  // settle 1 s + 1 s at 10 fps, first frame included
  EXPECT_NE(r.out.find("movie " + movie + ": 21 frames, 2.10 s, 2 lanes"), std::string::npos) << r.out;
  const auto info = testing::probe_movie(movie);
  ASSERT_TRUE(info.opened);
  EXPECT_EQ(info.frames, 21);
  EXPECT_EQ(info.width, 160);
  const std::string boxes = testing::box_types(testing::mp4_top_level_boxes(movie));
  EXPECT_LT(boxes.find("moov"), boxes.find("mdat")) << boxes;
}

TEST_F(RaceCommand, BadRequestsWriteNothing) {
  const std::string movie = dir + "/race.mp4";
  EXPECT_EQ(testing::run_cli({"race", example("snake")}).code, 2) << "--video is required";
  EXPECT_EQ(testing::run_cli({"race", example("snake"), "--video", dir + "/race.gif"}).code, 1);
  const testing::CliRun missing = testing::run_cli({"race", example("snake"), dir + "/nope.adam", "--video", movie});
  EXPECT_EQ(missing.code, 1);
  EXPECT_NE(missing.err.find("nope.adam"), std::string::npos) << missing.err;
  EXPECT_EQ(testing::run_cli({"race", example("snake"), "--size", "161x120", "--video", movie}).code, 2);
  EXPECT_TRUE(fs::is_empty(dir));
}

}  // namespace
}  // namespace adam::app
