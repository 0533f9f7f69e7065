#pragma once
// Reading movies back in tests: OpenCV for frames and properties, ffprobe for the codec
// as a browser would see it.

#include <array>
#include <cstdio>
#include <memory>
#include <opencv2/videoio.hpp>
#include <string>

namespace adam::testing {

struct MovieInfo {
  bool opened = false;
  int frames = 0;       ///< decoded one by one, not the container's claim
  int width = 0;
  int height = 0;
  double fps = 0.0;
  std::string fourcc;   ///< as OpenCV reports it
  cv::Mat first;        ///< BGR
  cv::Mat last;         ///< BGR
};

inline MovieInfo probe_movie(const std::string& path) {
  MovieInfo info;
  cv::VideoCapture capture(path, cv::CAP_FFMPEG);
  info.opened = capture.isOpened();
  if (!info.opened) return info;
  info.width = static_cast<int>(capture.get(cv::CAP_PROP_FRAME_WIDTH));
  info.height = static_cast<int>(capture.get(cv::CAP_PROP_FRAME_HEIGHT));
  info.fps = capture.get(cv::CAP_PROP_FPS);
  const auto code = static_cast<unsigned>(capture.get(cv::CAP_PROP_FOURCC));
  for (int i = 0; i < 4; ++i) info.fourcc += static_cast<char>((code >> (8 * i)) & 0xff);
  cv::Mat frame;
  while (capture.read(frame)) {
    if (info.frames == 0) info.first = frame.clone();
    info.last = frame.clone();
    ++info.frames;
  }
  return info;
}

/// Output of a shell command (stdout), trailing newline removed.
inline std::string run_command(const std::string& command) {
  std::string out;
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen(command.c_str(), "r"), pclose);
  if (!pipe) return out;
  std::array<char, 256> buf{};
  while (fgets(buf.data(), static_cast<int>(buf.size()), pipe.get())) out += buf.data();
  while (!out.empty() && (out.back() == '\n' || out.back() == '\r')) out.pop_back();
  return out;
}

/// The codec name of the first video stream as ffprobe says it: "h264", "vp9".
inline std::string ffprobe_codec(const std::string& path) {
  return run_command("ffprobe -v error -select_streams v:0 -show_entries stream=codec_name -of csv=p=0 '" + path +
                     "' 2>/dev/null");
}

/// Mean absolute difference of two same-sized 8-bit pictures, per channel value.
inline double mean_difference(const cv::Mat& a, const cv::Mat& b) {
  if (a.size() != b.size() || a.type() != b.type()) return -1.0;
  cv::Mat diff;
  cv::absdiff(a, b, diff);
  const cv::Scalar m = cv::mean(diff);
  return (m[0] + m[1] + m[2]) / 3.0;
}

}  // namespace adam::testing
