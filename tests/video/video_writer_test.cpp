// Movies read back: H.264 in .mp4, every frame there, the right size; clear errors and
// no partial files; VP9 when H.264 cannot be had.

#include "video/video_writer.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "support/mp4_boxes.h"
#include "support/video_probe.h"
#include "video/detail/faststart.h"

namespace adam::video {
namespace {

namespace fs = std::filesystem;

// a frame whose colour depends on its number, with a bar that moves
core::Image frame(int w, int h, int k) {
  core::Image image(w, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      std::uint8_t* p = image.pixel(x, y);
      const bool bar = (x + 4 * k) % w < w / 8;
      p[0] = bar ? 250 : static_cast<std::uint8_t>(40 + 3 * k);
      p[1] = static_cast<std::uint8_t>(y);
      p[2] = bar ? 20 : 200;
    }
  return image;
}

VideoDef small(double fps = 30.0) {
  VideoDef def;
  def.width = 160;
  def.height = 120;
  def.fps = fps;
  return def;
}

class Video : public ::testing::Test {
 protected:
  void SetUp() override {
    char tmpl[] = "/tmp/adam_video_XXXXXX";
    dir = mkdtemp(tmpl);
  }
  void TearDown() override { fs::remove_all(dir); }
  // a movie of `count` frames of frame(), written and finished
  void film(const std::string& path, const VideoDef& def, int count) {
    auto writer = VideoWriter::open(path, def);
    ASSERT_TRUE(writer.ok()) << core::format_all(writer.diagnostics());
    for (int k = 0; k < count; ++k) ASSERT_TRUE(writer->write(frame(def.width, def.height, k)).ok());
    const auto finished = writer->finish();
    ASSERT_TRUE(finished.ok()) << core::format_all(finished.diagnostics());
  }
  int files() const {
    int n = 0;
    for (const auto& e : fs::directory_iterator(dir)) n += e.is_regular_file() ? 1 : 0;
    return n;
  }
  std::string dir;
};

TEST_F(Video, WritesH264InMp4WithEveryFrame) {
  const std::string path = dir + "/movie.mp4";
  auto writer = VideoWriter::open(path, small());
  ASSERT_TRUE(writer.ok()) << core::format_all(writer.diagnostics());
  EXPECT_EQ(writer->codec().fourcc, "avc1");
  EXPECT_TRUE(writer->notes().empty());
  for (int k = 0; k < 45; ++k) ASSERT_TRUE(writer->write(frame(160, 120, k)).ok());
  EXPECT_FALSE(fs::exists(path)) << "only finish() gives the movie its name";
  const auto finished = writer->finish();
  ASSERT_TRUE(finished.ok()) << core::format_all(finished.diagnostics());
  EXPECT_EQ(*finished, path);
  EXPECT_EQ(files(), 1) << "no temporary file left";

  const auto info = testing::probe_movie(path);
  ASSERT_TRUE(info.opened);
  EXPECT_NEAR(info.frames, 45, 1);
  EXPECT_EQ(info.width, 160);
  EXPECT_EQ(info.height, 120);
  EXPECT_NEAR(info.fps, 30.0, 0.01);
  EXPECT_EQ(info.fourcc, "avc1");
  EXPECT_EQ(testing::ffprobe_codec(path), "h264");
  // frames differ as the bar moves, and the colours survive (BGR as decoded)
  EXPECT_GT(testing::mean_difference(info.first, info.last), 10.0);
  const cv::Vec3b px = info.first.at<cv::Vec3b>(60, 100);
  EXPECT_NEAR(px[0], 200, 12);
  EXPECT_NEAR(px[2], 40, 12);
}

TEST_F(Video, AnMp4HasItsIndexBeforeItsDataAndStillDecodes) {
  const std::string path = dir + "/fast.mp4";
  ASSERT_NO_FATAL_FAILURE(film(path, small(), 40));
  EXPECT_EQ(files(), 1) << "neither temporary file is left";

  const auto boxes = testing::mp4_top_level_boxes(path);
  const std::string types = testing::box_types(boxes);
  ASSERT_FALSE(boxes.empty());
  EXPECT_EQ(boxes.front().type, "ftyp") << types;
  const auto moov = types.find("moov");
  const auto mdat = types.find("mdat");
  ASSERT_NE(moov, std::string::npos) << types;
  ASSERT_NE(mdat, std::string::npos) << types;
  EXPECT_LT(moov, mdat) << types;
  EXPECT_EQ(types.find("!bad"), std::string::npos) << types;
  EXPECT_EQ(boxes.back().offset + boxes.back().size, fs::file_size(path)) << "the boxes cover the file";

  const auto info = testing::probe_movie(path);
  ASSERT_TRUE(info.opened);
  EXPECT_EQ(info.frames, 40);
  EXPECT_NEAR(info.fps, 30.0, 0.01);
  EXPECT_EQ(testing::ffprobe_codec(path), "h264");
}

TEST_F(Video, TheFastStartCopyOfSomethingNotAMovieFails) {
  const std::string junk = dir + "/junk.mp4";
  { std::ofstream(junk) << "this is not a movie"; }
  const detail::Remux r = detail::remux_faststart(junk, dir + "/out.mp4");
  EXPECT_NE(r.failure.find("cannot read the encoded movie back"), std::string::npos) << r.failure;
  EXPECT_TRUE(r.input_broken);
}

// a movie whose copy cannot be written (here: into a folder that does not exist) is not
// broken itself, and says so
TEST_F(Video, AFastStartCopyThatCannotBeWrittenSaysTheMovieIsWhole) {
  const std::string path = dir + "/movie.mp4";
  ASSERT_NO_FATAL_FAILURE(film(path, small(), 10));
  const detail::Remux r = detail::remux_faststart(path, dir + "/no/such/folder/out.mp4");
  EXPECT_NE(r.failure.find("cannot open the fast-start movie for writing"), std::string::npos) << r.failure;
  EXPECT_FALSE(r.input_broken);
}

TEST_F(Video, TheFrameRateSetsTheLength) {
  const std::string path = dir + "/slow.mp4";
  ASSERT_NO_FATAL_FAILURE(film(path, small(10.0), 20));
  const auto duration = testing::run_command("ffprobe -v error -show_entries format=duration -of csv=p=0 '" + path + "'");
  EXPECT_NEAR(std::stod(duration), 2.0, 0.11);
}

TEST_F(Video, OddSizesAreRefused) {
  VideoDef def = small();
  def.width = 161;
  const auto writer = VideoWriter::open(dir + "/odd.mp4", def);
  ASSERT_FALSE(writer.ok());
  EXPECT_NE(core::format_all(writer.diagnostics()).find("161x120 has an odd side"), std::string::npos)
      << core::format_all(writer.diagnostics());
  EXPECT_EQ(files(), 0);
  EXPECT_FALSE(check_video_def(def).ok());
  def.width = 160;
  EXPECT_TRUE(check_video_def(def).ok());
  def.fps = 0;
  EXPECT_FALSE(check_video_def(def).ok());
}

TEST_F(Video, AnUnwritablePlaceIsAClearError) {
  const std::string path = dir + "/no/such/dir/movie.mp4";
  const auto writer = VideoWriter::open(path, small());
  ASSERT_FALSE(writer.ok());
  const std::string text = core::format_all(writer.diagnostics());
  EXPECT_NE(text.find(path + ": error: cannot create the movie: No such file or directory"), std::string::npos)
      << text;
  EXPECT_EQ(files(), 0);
}

TEST_F(Video, AnUnfinishedMovieLeavesNothingBehind) {
  {
    auto writer = VideoWriter::open(dir + "/abandoned.mp4", small());
    ASSERT_TRUE(writer.ok());
    for (int k = 0; k < 5; ++k) ASSERT_TRUE(writer->write(frame(160, 120, k)).ok());
    EXPECT_EQ(files(), 1) << "the temporary file";
  }
  EXPECT_EQ(files(), 0);
}

TEST_F(Video, WrongFramesAndEmptyMoviesAreErrors) {
  auto writer = VideoWriter::open(dir + "/m.mp4", small());
  ASSERT_TRUE(writer.ok());
  const auto wrong = writer->write(frame(80, 60, 0));
  ASSERT_FALSE(wrong.ok());
  EXPECT_NE(core::format_all(wrong.diagnostics()).find("frame of 80x60 in a movie of 160x120"), std::string::npos);
  EXPECT_FALSE(writer->finish().ok()) << "no frames";
  EXPECT_FALSE(fs::exists(dir + "/m.mp4"));
}

TEST_F(Video, AnUnknownExtensionIsRefused) {
  const auto writer = VideoWriter::open(dir + "/movie.avi", small());
  ASSERT_FALSE(writer.ok());
  EXPECT_NE(core::format_all(writer.diagnostics()).find("extension '.avi' (use .mp4, .webm)"), std::string::npos)
      << core::format_all(writer.diagnostics());
}

TEST_F(Video, WebmTargetsGetVp9) {
  const std::string path = dir + "/movie.webm";
  auto writer = VideoWriter::open(path, small());
  ASSERT_TRUE(writer.ok());
  EXPECT_EQ(writer->codec().name, "VP9");
  EXPECT_TRUE(writer->notes().empty());
  for (int k = 0; k < 6; ++k) ASSERT_TRUE(writer->write(frame(160, 120, k)).ok());
  ASSERT_TRUE(writer->finish().ok());
  EXPECT_EQ(testing::ffprobe_codec(path), "vp9");
}

TEST_F(Video, FallsBackToVp9WhenH264CannotBeOpenedAndSaysSo) {
  // an encoder FFmpeg does not have stands in for a missing H.264
  VideoDef def = small();
  def.codecs = {Codec{"H.264", "zzzz", ".mp4", ""}, vp9()};
  const std::string path = dir + "/movie.mp4";
  auto writer = VideoWriter::open(path, def);
  ASSERT_TRUE(writer.ok()) << core::format_all(writer.diagnostics());
  EXPECT_EQ(writer->codec().name, "VP9");
  EXPECT_EQ(writer->path(), dir + "/movie.webm");
  const std::string notes = core::format_all(writer->notes());
  EXPECT_NE(notes.find("warning: the H.264 encoder (fourcc zzzz, .mp4) cannot be opened"), std::string::npos) << notes;
  EXPECT_NE(notes.find("writing VP9 to " + dir + "/movie.webm instead"), std::string::npos) << notes;
  for (int k = 0; k < 6; ++k) ASSERT_TRUE(writer->write(frame(160, 120, k)).ok());
  ASSERT_TRUE(writer->finish().ok());
  EXPECT_FALSE(fs::exists(path));
  EXPECT_EQ(testing::ffprobe_codec(dir + "/movie.webm"), "vp9");
  EXPECT_EQ(files(), 1);
}

TEST_F(Video, NoEncoderAtAllIsAnError) {
  VideoDef def = small();
  def.codecs = {Codec{"nothing", "zzzz", ".mp4", ""}};
  const auto writer = VideoWriter::open(dir + "/movie.mp4", def);
  ASSERT_FALSE(writer.ok());
  EXPECT_NE(core::format_all(writer.diagnostics()).find("no video encoder could be opened"), std::string::npos);
  EXPECT_EQ(files(), 0);
}

}  // namespace
}  // namespace adam::video
