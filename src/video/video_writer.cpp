#include "video/video_writer.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <condition_variable>
#include <deque>
#include <filesystem>
#include <mutex>
#include <optional>
#include <thread>
#include <cstdio>
#include <cstring>
#include <opencv2/core/utils/logger.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include "core/interrupt.h"
#include "video/detail/faststart.h"

namespace adam::video {

namespace {

core::Diagnostic error(const std::string& path, const std::string& message) {
  return core::error_at(path, 0, 0, message);
}

std::string extension_of(const std::string& path) {
  const auto slash = path.find_last_of('/');
  const auto dot = path.find_last_of('.');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return "";
  return path.substr(dot);
}

std::string with_extension(const std::string& path, const std::string& extension) {
  const std::string old = extension_of(path);
  return path.substr(0, path.size() - old.size()) + extension;
}

// "dir/.name.tmp-PID-N.ext": hidden, unique within the process, same directory (so the
// final rename is atomic) and the extension that tells FFmpeg the container
std::string temp_name(const std::string& path, const std::string& extension) {
  static std::atomic<int> counter{0};
  const auto slash = path.find_last_of('/');
  const std::string dir = slash == std::string::npos ? "" : path.substr(0, slash + 1);
  const std::string base = slash == std::string::npos ? path : path.substr(slash + 1);
  return dir + "." + base + ".tmp-" + std::to_string(::getpid()) + "-" + std::to_string(counter++) + extension;
}

int fourcc_of(const Codec& codec) {
  const std::string& c = codec.fourcc;
  return cv::VideoWriter::fourcc(c[0], c[1], c[2], c[3]);
}

// a value in a GStreamer pipeline description: quoted, with its quotes and backslashes escaped
std::string pipeline_quoted(const std::string& text) {
  std::string out = "\"";
  for (const char c : text) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

// `codec` through OpenCV's GStreamer backend, into `temp`
bool open_gstreamer(cv::VideoWriter& writer, const std::string& temp, const VideoDef& def, const Codec& codec) {
  const std::string pipeline = "appsrc ! videoconvert ! video/x-raw,format=I420 ! " + codec.gstreamer +
                               " ! filesink location=" + pipeline_quoted(temp);
  // a pipeline that cannot be built is an expected outcome here, not a message for the user
  const auto level = cv::utils::logging::setLogLevel(cv::utils::logging::LOG_LEVEL_SILENT);
  const bool opened =
      writer.open(pipeline, cv::CAP_GSTREAMER, 0, def.fps, cv::Size(def.width, def.height), true) && writer.isOpened();
  cv::utils::logging::setLogLevel(level);
  return opened;
}

}  // namespace

// x264's superfast preset at constant quality 23 (x264's default quality). OpenCV's FFmpeg
// backend opens x264 at its slow default preset with a bit rate of 1.5 bits per pixel and
// passes it no options (OpenCV 4.6 reads OPENCV_FFMPEG_WRITER_OPTIONS only to choose
// hardware acceleration), and more than half of x264's time then goes to trellis
// quantisation. Against the veryfast preset, superfast takes a dossier (four streams) 15 %
// less processor time for movies a third larger (docs/performance.md). One thread per
// stream: each writer already encodes beside the drawing in a streaming thread of its own,
// and a dossier writes four streams at once, so x264's frame threads would only compete
// for the same cores. The elements come from gstreamer1.0-plugins-ugly (x264enc) and -good
// (mp4mux); without them the FFmpeg backend writes the same format.
Codec h264() {
  return {"H.264", "avc1", ".mp4",
          "x264enc speed-preset=superfast pass=qual quantizer=23 threads=1 ! video/x-h264,profile=high ! mp4mux"};
}
Codec vp9() { return {"VP9", "VP90", ".webm", ""}; }

std::string mime_type(const std::string& path) {
  return std::filesystem::path(path).extension() == vp9().extension ? "video/webm" : "video/mp4";
}

core::Result<bool> check_video_def(const VideoDef& def, const std::string& path) {
  const auto bad = [&](const std::string& why) { return core::error_at(path, 0, 0, why); };
  const std::string size = std::to_string(def.width) + "x" + std::to_string(def.height);
  const auto in = [](int v) { return v >= core::kMinImageSide && v <= core::kMaxImageSide; };
  if (!in(def.width) || !in(def.height))
    return bad("video size " + size + " outside [" + std::to_string(core::kMinImageSide) + ", " +
               std::to_string(core::kMaxImageSide) + "] per side");
  if (def.width % 2 != 0 || def.height % 2 != 0)
    return bad("video size " + size + " has an odd side; width and height must be even (H.264 and VP9 need it)");
  if (!(def.fps > 0.0 && def.fps <= 240.0)) return bad("frame rate " + std::to_string(def.fps) + " outside (0, 240]");
  if (def.codecs.empty()) return bad("no codec to try");
  for (const auto& c : def.codecs)
    if (c.fourcc.size() != 4) return bad("codec " + c.name + " has fourcc '" + c.fourcc + "', not four characters");
  return true;
}

struct VideoWriter::Impl {
  VideoDef def;
  Codec codec;
  std::string path;
  std::string temp;
  std::optional<core::TempFileMark> temp_mark;  // so that a second Ctrl-C removes it too
  cv::VideoWriter writer;  // touched only by the encoding thread once it runs
  int frames = 0;
  bool finished = false;
  core::Diagnostics notes;

  // frames handed to the encoding thread
  static constexpr std::size_t kQueued = 3;
  std::mutex mutex;
  std::condition_variable changed;
  std::deque<core::Image> queue;
  bool closing = false;
  std::string failure;  // set by the encoding thread
  std::thread encoder;

  void start() { encoder = std::thread([this] { encode_all(); }); }

  void encode_all() {
    cv::Mat bgr;
    for (;;) {
      core::Image frame;
      {
        std::unique_lock lock(mutex);
        changed.wait(lock, [&] { return !queue.empty() || closing; });
        if (queue.empty()) return;
        frame = std::move(queue.front());
        queue.pop_front();
      }
      changed.notify_all();
      try {
        const cv::Mat rgb(frame.height, frame.width, CV_8UC3, frame.rgb.data());
        cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
        writer.write(bgr);
      } catch (const cv::Exception& e) {
        std::lock_guard lock(mutex);
        if (failure.empty()) failure = std::string("the encoder failed: ") + e.what();
      }
    }
  }

  // waits for the queue to drain and the thread to end; the encoder's error, if any
  std::string stop() {
    if (encoder.joinable()) {
      {
        std::lock_guard lock(mutex);
        closing = true;
      }
      changed.notify_all();
      encoder.join();
    }
    writer.release();
    return failure;
  }

  ~Impl() {
    stop();
    if (!finished) ::unlink(temp.c_str());
  }
};

core::Result<VideoWriter> VideoWriter::open(const std::string& path, const VideoDef& def) {
  if (auto checked = check_video_def(def, path); !checked) return checked.diagnostics();

  // the codec that matches the target's extension goes first
  std::vector<Codec> order;
  const std::string extension = extension_of(path);
  for (const auto& c : def.codecs)
    if (c.extension == extension) order.push_back(c);
  if (order.empty()) {
    std::string known;
    for (const auto& c : def.codecs) known += (known.empty() ? "" : ", ") + c.extension;
    return error(path, "cannot write a movie with extension '" + extension + "' (use " + known + ")");
  }
  for (const auto& c : def.codecs)
    if (c.extension != extension) order.push_back(c);

  auto impl = std::make_unique<Impl>();
  impl->def = def;
  core::Diagnostics failures;
  for (const auto& codec : order) {
    const std::string target = with_extension(path, codec.extension);
    const std::string temp = temp_name(path, codec.extension);
    // creating the file ourselves first gives a precise reason when the place is not writable
    const int fd = ::open(temp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
    if (fd < 0) return error(target, std::string("cannot create the movie: ") + std::strerror(errno));
    ::close(fd);
    // marked at once: opening an encoder can take a second (GStreamer reads its plugins),
    // and a second Ctrl-C meanwhile must remove the file too
    impl->temp_mark.emplace(temp);
    if ((!codec.gstreamer.empty() && open_gstreamer(impl->writer, temp, def, codec)) ||
        (impl->writer.open(temp, cv::CAP_FFMPEG, fourcc_of(codec), def.fps, cv::Size(def.width, def.height), true) &&
         impl->writer.isOpened())) {
      impl->codec = codec;
      impl->path = target;
      impl->temp = temp;
      break;
    }
    ::unlink(temp.c_str());
    impl->temp_mark.reset();
    failures.push_back({core::Severity::warning, target, 0, 0,
                        "the " + codec.name + " encoder (fourcc " + codec.fourcc + ", " + codec.extension +
                            ") cannot be opened through OpenCV/FFmpeg"});
  }
  if (impl->path.empty()) {
    failures.push_back(error(path, "no video encoder could be opened; the movie was not written"));
    return failures;
  }
  for (auto& f : failures) {
    f.message += "; writing " + impl->codec.name + " to " + impl->path + " instead";
    impl->notes.push_back(f);
  }
  impl->start();
  return VideoWriter(std::move(impl));
}

VideoWriter::VideoWriter(std::unique_ptr<Impl> impl) : m_impl(std::move(impl)) {}
VideoWriter::VideoWriter(VideoWriter&&) noexcept = default;
VideoWriter& VideoWriter::operator=(VideoWriter&&) noexcept = default;
VideoWriter::~VideoWriter() = default;

core::Result<bool> VideoWriter::write(core::Image frame) {
  Impl& v = *m_impl;
  if (v.finished) return error(v.path, "the movie is already finished");
  if (frame.width != v.def.width || frame.height != v.def.height ||
      frame.rgb.size() != static_cast<std::size_t>(frame.width) * static_cast<std::size_t>(frame.height) * 3)
    return error(v.path, "frame of " + std::to_string(frame.width) + "x" + std::to_string(frame.height) +
                             " in a movie of " + std::to_string(v.def.width) + "x" + std::to_string(v.def.height));
  {
    std::unique_lock lock(v.mutex);
    v.changed.wait(lock, [&] { return v.queue.size() < Impl::kQueued || !v.failure.empty(); });
    if (!v.failure.empty()) return error(v.path, v.failure);
    v.queue.push_back(std::move(frame));
  }
  v.changed.notify_all();
  ++v.frames;
  return true;
}

core::Result<std::string> VideoWriter::finish() {
  Impl& v = *m_impl;
  if (v.finished) return v.path;
  if (v.frames == 0) return error(v.path, "a movie needs at least one frame");
  if (const std::string failure = v.stop(); !failure.empty()) {
    ::unlink(v.temp.c_str());
    v.finished = true;
    return error(v.path, failure + "; the movie was not written");
  }
  struct stat st {};
  if (::stat(v.temp.c_str(), &st) != 0 || st.st_size == 0) {
    ::unlink(v.temp.c_str());
    v.finished = true;
    return error(v.path, "the encoder wrote nothing; the movie was not written");
  }
  // an MP4 gets its index ahead of the data under a second temp name, which replaces the
  // first; if that copy fails, the encoded movie still plays (once loaded whole) and is kept
  std::string finished = v.temp;
  std::optional<core::TempFileMark> fast_mark;
  if (v.codec.extension == ".mp4") {
    const std::string fast = temp_name(v.path, v.codec.extension);
    fast_mark.emplace(fast);
    const detail::Remux remux = detail::remux_faststart(v.temp, fast);
    if (remux.failure.empty()) {
      ::unlink(v.temp.c_str());
      finished = fast;
    } else {
      ::unlink(fast.c_str());  // a partial copy
      if (remux.input_broken) {
        ::unlink(v.temp.c_str());
        v.finished = true;
        return error(v.path, remux.failure + "; the movie was not written");
      }
      v.notes.push_back({core::Severity::warning, v.path, 0, 0,
                         remux.failure + "; the movie keeps its index at the end, so a browser plays it only once "
                                         "it has loaded it whole"});
    }
  }
  v.finished = true;
  if (::rename(finished.c_str(), v.path.c_str()) != 0) {
    const std::string reason = std::strerror(errno);
    ::unlink(finished.c_str());
    return error(v.path, "cannot rename the finished movie into place: " + reason);
  }
  return v.path;
}

const std::string& VideoWriter::path() const { return m_impl->path; }
const Codec& VideoWriter::codec() const { return m_impl->codec; }
int VideoWriter::frames() const { return m_impl->frames; }
const core::Diagnostics& VideoWriter::notes() const { return m_impl->notes; }

}  // namespace adam::video
