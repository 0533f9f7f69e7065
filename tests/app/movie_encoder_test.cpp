// Which encoder writes the movies: x264 at its superfast preset through OpenCV's GStreamer
// backend, and, where GStreamer's plugins are missing, OpenCV's FFmpeg backend, silently and
// to the same format. x264 writes its settings into the stream, so the file says which.

#include <gtest/gtest.h>

#include <string>

#include "support/files.h"
#include "support/run_folder.h"
#include "support/video_probe.h"

namespace adam::app {
namespace {

using namespace adam::testing;

// the settings x264 records in the stream ("... options: cabac=1 ref=1 ..."), or ""
std::string x264_options(const std::string& movie) {
  const std::string bytes = read_file(movie);
  const auto core = bytes.find("x264 - core");
  if (core == std::string::npos) return "";
  const auto from = bytes.find("options: ", core);
  if (from == std::string::npos) return "";
  return bytes.substr(from, bytes.find('\0', from) - from);
}

class MovieEncoder : public ::testing::Test {
 protected:
  int film(const std::string& movie, const std::vector<std::string>& env = {}) {
    return run_adam({"simulate", source_path("examples/caterpillar.adam"), "--seconds", "1", "--video", movie},
                    tmp / "film.log", env);
  }
  TempDir tmp;
};

TEST_F(MovieEncoder, H264IsX264AtItsSuperfastPreset) {
  ASSERT_EQ(film(tmp / "fast.mp4"), 0) << read_file(tmp / "film.log");
  const std::string options = x264_options(tmp / "fast.mp4");
  ASSERT_FALSE(options.empty()) << "no x264 settings in the stream";
  // what sets superfast apart from x264's default (medium) and from veryfast: diamond
  // search and subpixel refinement 1 (veryfast: hexagon, 2), one reference frame, no trellis
  for (const char* setting : {" me=dia ", " subme=1 ", " ref=1 ", " trellis=0 ", " rc=crf ", " crf=23.0 "})
    EXPECT_NE(options.find(setting), std::string::npos) << setting << " not in " << options;
}

TEST_F(MovieEncoder, WithoutGStreamersPluginsFFmpegWritesTheSameFormatQuietly) {
  const std::string movie = tmp / "fallback.mp4";
  ASSERT_EQ(film(movie, {"GST_PLUGIN_SYSTEM_PATH_1_0=/nonexistent", "GST_PLUGIN_PATH=/nonexistent",
                         "GST_REGISTRY=" + (tmp / "registry.bin")}),
            0)
      << read_file(tmp / "film.log");
  const std::string log = read_file(tmp / "film.log");
  EXPECT_EQ(log.find("GStreamer"), std::string::npos) << log;
  EXPECT_EQ(log.find("warning"), std::string::npos) << log;
  EXPECT_EQ(ffprobe_codec(movie), "h264");
  const std::string options = x264_options(movie);
  EXPECT_NE(options.find(" subme=7 "), std::string::npos) << "x264's default preset, as FFmpeg opens it: " << options;
}

}  // namespace
}  // namespace adam::app
