#pragma once
// Movies from RGB frames, through OpenCV: H.264 in .mp4, which every browser plays (by
// OpenCV's GStreamer backend, which lets x264 run at a fast preset, or else by its FFmpeg
// backend), or VP9 in .webm (FFmpeg) when H.264 cannot be opened. The file is written under
// a temporary name next to the target and renamed only by finish(), so a failed or
// abandoned movie leaves no partial file behind.
// NOTE: frames are encoded on a thread of the writer's own, so that the caller can draw
// the next frame meanwhile; write() blocks only while a few frames are waiting. A
// VideoWriter itself is used from one thread.

#include <memory>
#include <string>
#include <vector>

#include "core/image.h"
#include "core/result.h"

namespace adam::video {

struct Codec {
  std::string name;       ///< for messages: "H.264"
  std::string fourcc;     ///< OpenCV's four-character code for its FFmpeg backend: "avc1"
  std::string extension;  ///< container: ".mp4"
  /// GStreamer elements from I420 frames to the container (encoder ! muxer), which OpenCV's
  /// GStreamer backend tries before its FFmpeg backend; empty: FFmpeg only
  std::string gstreamer;
};

/// avc1 in .mp4 (not mp4v: browsers do not play MPEG-4 Part 2), by x264 through GStreamer
Codec h264();
Codec vp9();   ///< VP90 in .webm

/// The MIME type of a movie by its file name, for a page's <source type>: "video/webm" for
/// .webm, else "video/mp4".
std::string mime_type(const std::string& path);

struct VideoDef {
  int width = 640;     ///< px, even, in [core::kMinImageSide, core::kMaxImageSide]
  int height = 480;    ///< px, even, in [core::kMinImageSide, core::kMaxImageSide]
  double fps = 30.0;   ///< frames per second, in (0, 240]
  /// Tried in order, except that one whose extension the target has goes first.
  std::vector<Codec> codecs = {h264(), vp9()};
};

/// Whether `def`'s size and rate are acceptable, else why not (at `path`).
core::Result<bool> check_video_def(const VideoDef& def, const std::string& path = "");

class VideoWriter {
 public:
  /// Starts a movie that finish() turns into `path`, or into `path` with the extension of
  /// a fallback codec (the notes then say so).
  static core::Result<VideoWriter> open(const std::string& path, const VideoDef& def = {});

  VideoWriter(VideoWriter&&) noexcept;
  VideoWriter& operator=(VideoWriter&&) noexcept;
  ~VideoWriter();  ///< an unfinished movie is deleted

  /// Appends a frame; it must have the movie's size. An encoder failure on an earlier
  /// frame is reported here or by finish().
  core::Result<bool> write(core::Image frame);

  /// Closes the movie and gives it its final name; returns that name.
  core::Result<std::string> finish();

  const std::string& path() const;    ///< the name finish() gives the movie
  const Codec& codec() const;
  int frames() const;                  ///< written so far
  const core::Diagnostics& notes() const;  ///< warnings, e.g. that a fallback codec is used

 private:
  struct Impl;
  explicit VideoWriter(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> m_impl;
};

}  // namespace adam::video
