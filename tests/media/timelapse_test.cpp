// Timelapses: the new best robots one after the other, each from the end of its settling
// for a few seconds or until its recording ends, each segment with its own caption.

#include "media/timelapse.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <opencv2/videoio.hpp>

#include "support/mp4_boxes.h"
#include "support/synthetic_motion.h"
#include "support/video_probe.h"

namespace adam::media {
namespace {

namespace fs = std::filesystem;

// the first two share robot and episode and differ only in their captions; the third's
// recording ends before seconds_each is up
std::vector<TimelapseEntry> three_entries() {
  const robot::Robot chain = testing::powered_chain(4);
  const robot::Robot short_chain = testing::powered_chain(2);
  const sim::Trajectory walk = testing::synthetic_trajectory(chain, 2.0, 30.0, 0.5, 0.2);
  return {{chain, walk, {"new best 1 of 3", "iteration 0", "robot 7: 0.300 m"}},
          {chain, walk, {"new best 2 of 3", "iteration 12", "robot 345: 0.300 m"}},
          {short_chain, testing::synthetic_trajectory(short_chain, 1.2, 30.0, 0.5, 0.4),
           {"new best 3 of 3", "iteration 40", "robot 901: 0.280 m"}}};
}

std::vector<cv::Mat> all_frames(const std::string& path) {
  std::vector<cv::Mat> frames;
  cv::VideoCapture capture(path, cv::CAP_FFMPEG);
  cv::Mat frame;
  while (capture.read(frame)) frames.push_back(frame.clone());
  return frames;
}

class TimelapseMovie : public ::testing::Test {
 protected:
  void SetUp() override {
    char tmpl[] = "/tmp/adam_timelapse_XXXXXX";
    dir = mkdtemp(tmpl);
    options.width = 192;
    options.height = 144;
  }
  void TearDown() override { fs::remove_all(dir); }
  std::string dir;
  MovieOptions options;
};

TEST_F(TimelapseMovie, EachEntryForItsSecondsOrUntilItsRecordingEnds) {
  options.frames_dir = dir + "/frames";  // ignored: a timelapse has no stills
  options.still_times = {0.0};
  const double seconds_each = 1.0;
  const auto movie = write_timelapse(three_entries(), dir + "/timelapse.mp4", seconds_each, options);
  ASSERT_TRUE(movie.ok()) << core::format_all(movie.diagnostics());
  // timed phases 1.5, 1.5 and 0.7 s: 30 + 30 + 21 frames
  const int expected = static_cast<int>(std::lround(std::min(seconds_each, 2.0 - 0.5) * 30.0)) * 2 +
                       static_cast<int>(std::lround(std::min(seconds_each, 1.2 - 0.5) * 30.0));
  EXPECT_EQ(expected, 81);
  EXPECT_EQ(movie->frames, expected);
  EXPECT_DOUBLE_EQ(movie->seconds, expected / 30.0);
  EXPECT_TRUE(movie->stills.empty());
  EXPECT_FALSE(fs::exists(dir + "/frames"));
  EXPECT_EQ(testing::ffprobe_codec(movie->path), "h264");
  EXPECT_EQ(testing::box_types(testing::mp4_top_level_boxes(movie->path)).rfind("ftyp moov", 0), 0u)
      << testing::box_types(testing::mp4_top_level_boxes(movie->path));

  const std::vector<cv::Mat> frames = all_frames(movie->path);
  ASSERT_EQ(static_cast<int>(frames.size()), expected);
  // the first frames of segments 1 and 2 show the same robot at the same moment through a
  // fresh camera each: the caption's first lines (over the sky, top left) change between
  // them, and hardly between two frames of one segment
  const cv::Rect caption(0, 0, 112, 40);
  const double between = testing::mean_difference(frames[0](caption), frames[30](caption));
  const double within = testing::mean_difference(frames[30](caption), frames[31](caption));
  EXPECT_GT(between, 1.0);  // 2.8 measured; 0.02 with the same caption
  EXPECT_LT(within, 0.5);   // 0.01 measured
  // the picture below the caption: alike up to the encoder's noise at the two segments'
  // starts, changed by the walk within a segment
  const cv::Rect below(0, options.height / 2, options.width, options.height / 2);
  const double restart = testing::mean_difference(frames[0](below), frames[30](below));
  const double walked = testing::mean_difference(frames[0](below), frames[29](below));
  EXPECT_GT(walked, 2.0 * restart) << walked << " vs " << restart;  // 18.8 vs 3.2 measured
}

TEST_F(TimelapseMovie, BadRequestsFailAndWriteNothing) {
  EXPECT_FALSE(write_timelapse({}, dir + "/timelapse.mp4", 1.0, options).ok());
  EXPECT_FALSE(write_timelapse(three_entries(), dir + "/timelapse.mp4", 0.0, options).ok());
  const auto missing = write_timelapse(three_entries(), dir + "/missing/timelapse.mp4", 0.2, options);
  EXPECT_FALSE(missing.ok());
  EXPECT_FALSE(write_timelapse(three_entries(), dir + "/timelapse.avi", 0.2, options).ok());
  auto entries = three_entries();
  entries[2].trajectory.frames[3].cubes.pop_back();  // a frame short of a cube
  const auto bad = write_timelapse(entries, dir + "/timelapse.mp4", 0.2, options);
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(core::format_all(bad.diagnostics()).find("cube poses"), std::string::npos);
  EXPECT_TRUE(fs::is_empty(dir));
}

}  // namespace
}  // namespace adam::media
