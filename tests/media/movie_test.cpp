// Trajectories become movies: as long as the episode, H.264, moving, with stills; bad
// requests fail clearly and leave nothing behind.

#include "media/movie.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "media/shader_files.h"
#include "script/script.h"
#include "support/synthetic_motion.h"
#include "support/video_probe.h"
#include "video/png.h"

namespace adam::media {
namespace {

namespace fs = std::filesystem;

robot::Robot three_kinds() {
  auto loaded = script::load(
      "robot r body { module a rigid { P5 -> P0 : module b powered { P5 -> P0 : module c elastic } } }", "r");
  EXPECT_TRUE(loaded.ok());
  return loaded->robot;
}

class MovieTest : public ::testing::Test {
 protected:
  void SetUp() override {
    char tmpl[] = "/tmp/adam_movie_XXXXXX";
    dir = mkdtemp(tmpl);
  }
  void TearDown() override { fs::remove_all(dir); }
  int entries(const std::string& in) const {
    int n = 0;
    for ([[maybe_unused]] const auto& e : fs::directory_iterator(in)) ++n;
    return n;
  }
  static MovieOptions small() {
    MovieOptions o;
    o.width = 192;
    o.height = 144;
    return o;
  }
  std::string dir;
};

TEST_F(MovieTest, LastsAsLongAsTheTrajectoryAndShowsTheRobotMoving) {
  const robot::Robot robot = three_kinds();
  const sim::Trajectory trajectory = testing::synthetic_trajectory(robot, 2.0);  // 60 frames at 30 fps
  MovieOptions options = small();
  options.frames_dir = dir + "/frames";
  options.still_times = stills_every(0.5, 2.0);
  const auto movie = write_movie(robot, trajectory, dir + "/m.mp4", options);
  ASSERT_TRUE(movie.ok()) << core::format_all(movie.diagnostics());
  EXPECT_EQ(movie->path, dir + "/m.mp4");
  EXPECT_EQ(movie->frames, 60);
  EXPECT_DOUBLE_EQ(movie->seconds, 2.0);
  EXPECT_TRUE(movie->notes.empty());

  const auto info = testing::probe_movie(movie->path);
  ASSERT_TRUE(info.opened);
  EXPECT_NEAR(info.frames, 60, 1);
  EXPECT_EQ(info.width, 192);
  EXPECT_EQ(info.height, 144);
  EXPECT_EQ(testing::ffprobe_codec(movie->path), "h264");
  EXPECT_GT(testing::mean_difference(info.first, info.last), 2.0) << "the ground scrolls by as the camera follows";

  // stills at 0, 0.5, 1 and 1.5 s, each a PNG of the movie's size
  ASSERT_EQ(movie->stills.size(), 4u);
  for (std::size_t i = 0; i < movie->stills.size(); ++i) {
    EXPECT_NEAR(movie->stills[i].time, 0.5 * static_cast<double>(i), 1e-9);
    std::ifstream in(movie->stills[i].path, std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const auto png = video::decode_png(bytes);
    ASSERT_TRUE(png.ok()) << movie->stills[i].path;
    EXPECT_EQ(png->width, 192);
    EXPECT_EQ(png->height, 144);
  }
  EXPECT_EQ(entries(dir + "/frames"), 4);
}

TEST_F(MovieTest, StillsAreTheFirstFramesAtOrAfterTheirTimes) {
  const robot::Robot robot = three_kinds();
  MovieOptions options = small();
  options.frames_dir = dir + "/frames";
  options.still_times = {0.01, 0.5, 0.5};  // frames come every 1/30 s
  const auto movie = write_movie(robot, testing::synthetic_trajectory(robot, 1.0), dir + "/m.mp4", options);
  ASSERT_TRUE(movie.ok()) << core::format_all(movie.diagnostics());
  ASSERT_EQ(movie->stills.size(), 3u);
  EXPECT_NEAR(movie->stills[0].time, 1.0 / 30.0, 1e-9);
  EXPECT_NEAR(movie->stills[1].time, 0.5, 1e-9);
  EXPECT_NEAR(movie->stills[2].time, 0.5, 1e-9);
  EXPECT_EQ(entries(dir + "/frames"), 3);
}

TEST(StillsEvery, SpansTheMovie) {
  EXPECT_EQ(stills_every(1.0, 3.0), (std::vector<double>{0.0, 1.0, 2.0}));
  EXPECT_EQ(stills_every(1.0, 3.1), (std::vector<double>{0.0, 1.0, 2.0, 3.0}));
  EXPECT_TRUE(stills_every(0.0, 3.0).empty());
}

TEST_F(MovieTest, TheMovieRateMayDifferFromTheTrajectory) {
  const robot::Robot robot = three_kinds();
  const sim::Trajectory trajectory = testing::synthetic_trajectory(robot, 1.0, 30.0);
  MovieOptions options = small();
  options.fps = 20.0;
  const auto movie = write_movie(robot, trajectory, dir + "/m.mp4", options);
  ASSERT_TRUE(movie.ok()) << core::format_all(movie.diagnostics());
  EXPECT_EQ(movie->frames, 20);
  const auto info = testing::probe_movie(movie->path);
  EXPECT_NEAR(info.frames, 20, 1);
  EXPECT_NEAR(info.fps, 20.0, 0.01);
}

TEST_F(MovieTest, EveryCameraWorks) {
  const robot::Robot robot = three_kinds();
  const sim::Trajectory trajectory = testing::synthetic_trajectory(robot, 0.4);
  for (auto mode : {render::CameraMode::side, render::CameraMode::top, render::CameraMode::fixed}) {
    MovieOptions options = small();
    options.camera = mode;
    const std::string path = dir + "/" + std::string(render::camera_mode_name(mode)) + ".mp4";
    const auto movie = write_movie(robot, trajectory, path, options);
    ASSERT_TRUE(movie.ok()) << core::format_all(movie.diagnostics());
    EXPECT_NEAR(testing::probe_movie(path).frames, 12, 1);
  }
}

TEST_F(MovieTest, LabelsAreDrawnNextToTheModules) {
  const robot::Robot robot = three_kinds();
  const sim::Trajectory trajectory = testing::synthetic_trajectory(robot, 0.2);
  MovieOptions plain = small();
  plain.frames_dir = dir + "/plain";
  plain.still_times = {0.0};
  MovieOptions labelled = plain;
  labelled.frames_dir = dir + "/labelled";
  labelled.labels = {"a", "a.b", "a.b.c"};
  const auto one = write_movie(robot, trajectory, dir + "/plain.mp4", plain);
  const auto two = write_movie(robot, trajectory, dir + "/labelled.mp4", labelled);
  ASSERT_TRUE(one.ok() && two.ok()) << core::format_all(two.diagnostics());
  const auto read = [](const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return video::decode_png(std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>()));
  };
  const auto a = read(one->stills.at(0).path);
  const auto b = read(two->stills.at(0).path);
  ASSERT_TRUE(a.ok() && b.ok());
  // the labels change pixels around the middle of the picture, where the robot is, and
  // leave the corners alone
  int changed_middle = 0;
  int changed_corner = 0;
  for (int y = 0; y < 144; ++y)
    for (int x = 0; x < 192; ++x) {
      const bool differs = a->pixel(x, y)[0] != b->pixel(x, y)[0];
      if (x > 48 && x < 144 && y > 20 && y < 124) changed_middle += differs;
      if (x > 170 && y > 120) changed_corner += differs;
    }
  EXPECT_GT(changed_middle, 100);
  EXPECT_EQ(changed_corner, 0);

  labelled.labels = {"too", "few"};
  const auto bad = write_movie(robot, trajectory, dir + "/bad.mp4", labelled);
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(core::format_all(bad.diagnostics()).find("2 module labels for a robot of 3 modules"), std::string::npos);
  EXPECT_FALSE(fs::exists(dir + "/bad.mp4"));
}

TEST_F(MovieTest, AnOddSizeFailsAndWritesNothing) {
  const robot::Robot robot = three_kinds();
  MovieOptions options = small();
  options.width = 191;
  options.frames_dir = dir + "/frames";
  options.still_times = {0.0};
  const auto movie = write_movie(robot, testing::synthetic_trajectory(robot, 0.2), dir + "/m.mp4", options);
  ASSERT_FALSE(movie.ok());
  EXPECT_NE(core::format_all(movie.diagnostics()).find("odd side"), std::string::npos);
  EXPECT_EQ(entries(dir), 0);
}

TEST_F(MovieTest, AnUnwritablePathFailsAndWritesNothing) {
  const robot::Robot robot = three_kinds();
  const auto movie = write_movie(robot, testing::synthetic_trajectory(robot, 0.2), dir + "/missing/m.mp4", small());
  ASSERT_FALSE(movie.ok());
  EXPECT_NE(core::format_all(movie.diagnostics()).find("No such file or directory"), std::string::npos);
  EXPECT_EQ(entries(dir), 0);
}

TEST_F(MovieTest, ABrokenShaderFailsWithTheLogAndWritesNothing) {
  const robot::Robot robot = three_kinds();
  render::ShaderSources shaders = render::builtin_shaders();
  shaders["ground.frag"] = "#version 330 core\nout vec4 o;\nvoid main() { o = vec4(no_such_variable); }\n";
  MovieOptions options = small();
  options.shaders = &shaders;
  const auto movie = write_movie(robot, testing::synthetic_trajectory(robot, 0.2), dir + "/m.mp4", options);
  ASSERT_FALSE(movie.ok());
  const std::string text = core::format_all(movie.diagnostics());
  EXPECT_NE(text.find("ground.frag: error: shader does not compile"), std::string::npos) << text;
  EXPECT_NE(text.find("no_such_variable"), std::string::npos) << text;
  EXPECT_EQ(entries(dir), 0);
}

TEST_F(MovieTest, ATrajectoryOfAnotherRobotIsRefused) {
  const robot::Robot robot = three_kinds();
  const sim::Trajectory other = testing::synthetic_trajectory(testing::powered_chain(2), 0.2);
  const auto movie = write_movie(robot, other, dir + "/m.mp4", small());
  ASSERT_FALSE(movie.ok());
  EXPECT_NE(core::format_all(movie.diagnostics()).find("has 4 cube poses, the robot has 6 cubes"), std::string::npos)
      << core::format_all(movie.diagnostics());
  EXPECT_FALSE(write_movie(robot, sim::Trajectory{}, dir + "/m.mp4", small()).ok());
  EXPECT_EQ(entries(dir), 0);
}

TEST(MovieCaption, TimeAndDistanceFromTheEndOfSettling) {
  EXPECT_EQ(movie_caption(0.5, 1.0, 0.0), (std::vector<std::string>{"t 0.50 s", "settling"}));
  EXPECT_EQ(movie_caption(3.25, 1.0, 0.1234), (std::vector<std::string>{"t 3.25 s", "distance 0.123 m"}));
}

TEST(SampleTrajectory, InterpolatesBetweenFramesAndClampsAtTheEnds) {
  sim::Trajectory t;
  t.fps = 10.0;
  for (int k = 0; k < 3; ++k) {
    sim::TrajectoryFrame f;
    f.time = k * 0.1;
    f.com = core::Vec3(k, 0, 0);
    f.cubes = {core::Pose{core::rotation_about(core::Vec3::UnitZ(), 90.0 * k), core::Vec3(k, 0, 0)}};
    t.frames.push_back(f);
  }
  const auto mid = sample_trajectory(t, 0.05);
  EXPECT_NEAR(mid.com.x(), 0.5, 1e-12);
  EXPECT_NEAR(mid.cubes[0].position.x(), 0.5, 1e-12);
  EXPECT_TRUE(mid.cubes[0].rotation.isApprox(core::rotation_about(core::Vec3::UnitZ(), 45.0), 1e-12));
  EXPECT_EQ(sample_trajectory(t, 0.1).com.x(), 1.0);
  EXPECT_EQ(sample_trajectory(t, -1.0).com.x(), 0.0);
  EXPECT_EQ(sample_trajectory(t, 5.0).com.x(), 2.0);
}

}  // namespace
}  // namespace adam::media
