// One pass over an episode gives a movie per camera and the composite that tiles them:
// each as long as the episode, index first, each view its own picture.

#include "media/views.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <opencv2/imgproc.hpp>

#include "script/script.h"
#include "support/mp4_boxes.h"
#include "support/synthetic_motion.h"
#include "support/video_probe.h"

namespace adam::media {
namespace {

namespace fs = std::filesystem;

class ViewsTest : public ::testing::Test {
 protected:
  void SetUp() override {
    char tmpl[] = "/tmp/adam_views_XXXXXX";
    dir = mkdtemp(tmpl);
    auto loaded = script::load(
        "robot r body { module a rigid { P5 -> P0 : module b powered { P5 -> P0 : module c elastic } } }", "r");
    ASSERT_TRUE(loaded.ok());
    robot = loaded->robot;
    options.width = 192;
    options.height = 144;
  }
  void TearDown() override { fs::remove_all(dir); }
  int entries() const {
    int n = 0;
    for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir)) ++n;
    return n;
  }
  std::string dir;
  robot::Robot robot;
  MovieOptions options;
};

TEST_F(ViewsTest, ChaseSideAndTopAndTheirComposite) {
  const sim::Trajectory trajectory = testing::synthetic_trajectory(robot, 1.0);  // 30 frames
  const std::vector<View> views = {{render::CameraMode::chase, dir + "/chase.mp4"},
                                   {render::CameraMode::side, dir + "/side.mp4"},
                                   {render::CameraMode::top, dir + "/top.mp4"}};
  options.labels = {"a", "a.b", "a.b.c"};
  const auto made = write_views(robot, trajectory, views, dir + "/views.mp4", options);
  ASSERT_TRUE(made.ok()) << core::format_all(made.diagnostics());
  ASSERT_EQ(made->movies.size(), 3u);
  EXPECT_EQ(entries(), 4) << "four movies and no temporary file";

  std::vector<testing::MovieInfo> infos;
  for (const std::string& path : {views[0].path, views[1].path, views[2].path, dir + "/views.mp4"}) {
    SCOPED_TRACE(path);
    const auto info = testing::probe_movie(path);
    ASSERT_TRUE(info.opened);
    EXPECT_EQ(info.frames, 30);
    EXPECT_EQ(info.width, 192);
    EXPECT_EQ(info.height, 144);
    const std::string boxes = testing::box_types(testing::mp4_top_level_boxes(path));
    EXPECT_LT(boxes.find("moov"), boxes.find("mdat")) << boxes;
    infos.push_back(info);
  }
  EXPECT_EQ(made->composite.frames, 30);
  // three different pictures of one moment
  EXPECT_GT(testing::mean_difference(infos[0].first, infos[1].first), 5.0);
  EXPECT_GT(testing::mean_difference(infos[1].first, infos[2].first), 5.0);
  EXPECT_GT(testing::mean_difference(infos[0].first, infos[2].first), 5.0);
  // the composite's cells are those pictures at half size (their captions and labels
  // aside), each more like its own view than like the others; the caption cell is dark
  const cv::Mat& c = infos[3].first;
  for (int v = 0; v < 3; ++v) {
    cv::Mat half;
    cv::resize(infos[static_cast<std::size_t>(v)].first, half, cv::Size(96, 72), 0, 0, cv::INTER_AREA);
    const cv::Mat cell = c(cv::Rect(96 * (v % 2), 72 * (v / 2), 96, 72));
    EXPECT_LT(testing::mean_difference(half, cell.clone()), 30.0) << "view " << v;
    for (int w = 0; w < 3; ++w)
      if (w != v) {
        cv::Mat other;
        cv::resize(infos[static_cast<std::size_t>(w)].first, other, cv::Size(96, 72), 0, 0, cv::INTER_AREA);
        EXPECT_GT(testing::mean_difference(other, cell.clone()), testing::mean_difference(half, cell.clone()))
            << "cell " << v << " is more like view " << w;
      }
  }
  const cv::Scalar caption = cv::mean(c(cv::Rect(96, 72, 96, 72)));
  EXPECT_LT(caption[1], 40.0);
}

TEST_F(ViewsTest, BadRequestsFailAndWriteNothing) {
  const sim::Trajectory trajectory = testing::synthetic_trajectory(robot, 0.2);
  const auto same = write_views(robot, trajectory, {{render::CameraMode::chase, dir + "/a.mp4"},
                                                    {render::CameraMode::top, dir + "/a.mp4"}},
                                dir + "/v.mp4", options);
  ASSERT_FALSE(same.ok());
  EXPECT_NE(core::format_all(same.diagnostics()).find("two movies of the views would have this name"),
            std::string::npos);
  EXPECT_FALSE(write_views(robot, trajectory, {}, dir + "/v.mp4", options).ok());
  // the last file cannot be opened: the ones opened before it are removed
  const auto unwritable = write_views(robot, trajectory, {{render::CameraMode::chase, dir + "/a.mp4"}},
                                      dir + "/missing/v.mp4", options);
  ASSERT_FALSE(unwritable.ok());
  EXPECT_EQ(entries(), 0);
}

}  // namespace
}  // namespace adam::media
