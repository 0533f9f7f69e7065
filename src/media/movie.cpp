#include "media/movie.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "core/atomic_file.h"
#include "core/interrupt.h"
#include "core/numbers.h"
#include "media/scene.h"
#include "render/renderer.h"
#include "video/caption.h"
#include "video/png.h"
#include "video/video_writer.h"

namespace adam::media {

namespace {

namespace fs = std::filesystem;

core::Diagnostic fail(const std::string& where, const std::string& message) {
  return core::error_at(where, 0, 0, message);
}

// the trajectory's own checks: cubes of every frame match the robot
core::Result<bool> check_trajectory(const robot::Robot& robot, const sim::Trajectory& trajectory,
                                    const std::string& path) {
  if (trajectory.frames.empty()) return fail(path, "the trajectory has no frames");
  if (!(trajectory.fps > 0.0))
    return fail(path, "the trajectory's frame rate " + core::format_fixed(trajectory.fps, 3) + " is not positive");
  if (!(trajectory.edge > 0.0))
    return fail(path, "the trajectory's cube edge " + core::format_fixed(trajectory.edge, 4) + " is not positive");
  const std::size_t cubes = 2 * robot.modules.size();
  for (std::size_t i = 0; i < trajectory.frames.size(); ++i)
    if (trajectory.frames[i].cubes.size() != cubes)
      return fail(path, "trajectory frame " + std::to_string(i) + " has " +
                            std::to_string(trajectory.frames[i].cubes.size()) + " cube poses, the robot has " +
                            std::to_string(cubes) + " cubes");
  return true;
}

// the sphere that holds the robot in every frame, for the fixed camera
render::Sphere whole_motion(const sim::Trajectory& trajectory) {
  std::vector<render::Cube> all;
  for (const auto& f : trajectory.frames)
    for (const auto& pose : f.cubes) all.push_back({pose, trajectory.edge, {}});
  return render::bounding_sphere(all);
}

// draws the movie's frames in order: the robot, its trail so far, the following camera
// and the caption
class FrameDrawer {
 public:
  FrameDrawer(render::Renderer& renderer, const robot::Robot& robot, const sim::Trajectory& trajectory,
              const MovieOptions& options)
      : m_renderer(renderer),
        m_robot(robot),
        m_trajectory(trajectory),
        m_options(options),
        m_rig(camera_def(options)),
        m_everywhere(whole_motion(trajectory)) {
    const double settle_time = std::max(trajectory.settle, trajectory.frames.front().time);
    m_settled_com = sample_trajectory(trajectory, settle_time).com;
  }

  core::Result<core::Image> draw(double t) {
    const sim::TrajectoryFrame frame = sample_trajectory(m_trajectory, t);
    // the trail: every recorded centre of mass so far, then the current one
    while (m_trail_frames < m_trajectory.frames.size() && m_trajectory.frames[m_trail_frames].time <= t)
      m_trail.push_back(m_trajectory.frames[m_trail_frames++].com);
    std::vector<core::Vec3> path_now = m_trail;
    path_now.push_back(frame.com);

    render::Scene scene = make_scene(m_robot, frame.cubes, m_trajectory.edge, path_now);
    const bool fixed = m_options.camera == render::CameraMode::fixed;
    scene.camera = m_rig.update(fixed ? m_everywhere : render::bounding_sphere(scene.cubes), 1.0 / m_options.fps);
    auto image = m_renderer.render(scene);
    if (!image) return image;
    const double settle = m_trajectory.settle;
    const double moved = t < settle ? 0.0 : (frame.com - m_settled_com).head<2>().norm();
    video::draw_caption(*image, movie_caption(t, settle, moved));
    return image;
  }

 private:
  static render::CameraDef camera_def(const MovieOptions& o) {
    render::CameraDef def;
    def.mode = o.camera;
    def.aspect = static_cast<double>(o.width) / o.height;
    return def;
  }

  render::Renderer& m_renderer;
  const robot::Robot& m_robot;
  const sim::Trajectory& m_trajectory;
  const MovieOptions& m_options;
  render::CameraRig m_rig;
  render::Sphere m_everywhere;
  core::Vec3 m_settled_com = core::Vec3::Zero();
  std::vector<core::Vec3> m_trail;
  std::size_t m_trail_frames = 0;
};

// the stills of one call: written as their frames come, all removed if the call fails
class StillWriter {
 public:
  explicit StillWriter(const MovieOptions& options) : m_options(options) {}
  ~StillWriter() {
    if (m_kept) return;
    std::error_code ignored;
    for (const auto& s : m_stills) fs::remove(s.path, ignored);
    if (m_made_folder) fs::remove(m_options.frames_dir, ignored);  // only if still empty
  }
  StillWriter(const StillWriter&) = delete;
  StillWriter& operator=(const StillWriter&) = delete;

  core::Result<bool> open() {
    if (m_options.frames_dir.empty() || m_options.still_times.empty()) return true;
    std::error_code ec;
    m_made_folder = !fs::exists(m_options.frames_dir, ec);
    fs::create_directories(m_options.frames_dir, ec);
    if (ec || !fs::is_directory(m_options.frames_dir))
      return fail(m_options.frames_dir, "cannot create the stills directory: " +
                                            (ec ? ec.message() : std::string("a file of that name exists")));
    return true;
  }

  /// Writes `image` once for every still time that `since_start`, the frame's time since
  /// the movie's start, has reached; the still records the episode time `t`.
  core::Result<bool> offer(const core::Image& image, double since_start, double t) {
    if (m_options.frames_dir.empty()) return true;
    while (m_next < m_options.still_times.size() && since_start + 1e-9 >= m_options.still_times[m_next]) {
      char name[32];
      std::snprintf(name, sizeof name, "frame_%04d.png", static_cast<int>(m_stills.size()));
      const std::string path = (fs::path(m_options.frames_dir) / name).string();
      auto png = video::encode_png(image);
      if (!png) return png.diagnostics();
      if (auto w = core::write_file_atomic(path, *png); !w) return w;
      m_stills.push_back({path, t});
      ++m_next;
    }
    return true;
  }

  std::vector<Still> keep() {
    m_kept = true;
    return m_stills;
  }

 private:
  const MovieOptions& m_options;
  std::vector<Still> m_stills;
  std::size_t m_next = 0;
  bool m_kept = false;
  bool m_made_folder = false;  ///< the folder is this call's own
};

}  // namespace

std::vector<double> stills_every(double every, double duration) {
  std::vector<double> times;
  if (!(every > 0.0)) return times;
  for (int k = 0; k * every < duration - 1e-9; ++k) times.push_back(k * every);
  return times;
}

std::vector<std::string> movie_caption(double time, double settle, double distance) {
  std::vector<std::string> lines = {"t " + core::format_fixed(time, 2) + " s"};
  if (time < settle)
    lines.push_back("settling");
  else
    lines.push_back("distance " + core::format_fixed(distance, 3) + " m");
  return lines;
}

sim::TrajectoryFrame sample_trajectory(const sim::Trajectory& trajectory, double time) {
  const auto& frames = trajectory.frames;
  const double u = (time - frames.front().time) * trajectory.fps;
  if (!(u > 0.0)) return frames.front();
  const auto last = static_cast<double>(frames.size() - 1);
  if (u >= last) return frames.back();
  const auto i = static_cast<std::size_t>(std::floor(u));
  const double f = u - static_cast<double>(i);
  if (f == 0.0) return frames[i];
  const auto& a = frames[i];
  const auto& b = frames[i + 1];
  sim::TrajectoryFrame out;
  out.time = time;
  out.com = a.com + (b.com - a.com) * f;
  out.cubes.resize(a.cubes.size());
  for (std::size_t c = 0; c < a.cubes.size(); ++c) {
    const Eigen::Quaterniond qa(a.cubes[c].rotation);
    const Eigen::Quaterniond qb(b.cubes[c].rotation);
    out.cubes[c].rotation = qa.slerp(f, qb).toRotationMatrix();
    out.cubes[c].position = a.cubes[c].position + (b.cubes[c].position - a.cubes[c].position) * f;
  }
  return out;
}

core::Result<Movie> write_movie(const robot::Robot& robot, const sim::Trajectory& trajectory, const std::string& path,
                                const MovieOptions& options) {
  // 1. everything that can be checked before any work
  if (auto ok = check_trajectory(robot, trajectory, path); !ok) return ok.diagnostics();
  video::VideoDef video_def;
  video_def.width = options.width;
  video_def.height = options.height;
  video_def.fps = options.fps;
  if (auto ok = video::check_video_def(video_def, path); !ok) return ok.diagnostics();
  render::RendererDef render_def;
  render_def.width = options.width;
  render_def.height = options.height;
  auto renderer = render::Renderer::create(render_def, options.shaders ? *options.shaders : render::builtin_shaders());
  if (!renderer) return renderer.diagnostics();
  StillWriter stills(options);
  if (auto ok = stills.open(); !ok) return ok.diagnostics();
  auto writer = video::VideoWriter::open(path, video_def);
  if (!writer) return writer.diagnostics();

  // 2. the frames, each also offered as a still
  const double start = trajectory.frames.front().time;
  const double duration = static_cast<double>(trajectory.frames.size()) / trajectory.fps;
  const int count = std::max(1, static_cast<int>(std::lround(duration * options.fps)));
  FrameDrawer drawer(*renderer, robot, trajectory, options);
  for (int k = 0; k < count; ++k) {
    if (core::interrupted()) return fail(path, "interrupted: the unfinished movie and its stills were removed");
    const double t = start + k / options.fps;
    auto image = drawer.draw(t);
    if (!image) return image.diagnostics();
    if (auto ok = stills.offer(*image, t - start, t); !ok) return ok.diagnostics();
    if (auto written = writer->write(std::move(image).value()); !written) return written.diagnostics();
  }

  // 3. the movie under its final name
  auto finished = writer->finish();
  if (!finished) return finished.diagnostics();
  Movie movie;
  movie.path = *finished;
  movie.frames = count;
  movie.seconds = count / options.fps;
  movie.notes = writer->notes();
  movie.stills = stills.keep();
  return movie;
}

}  // namespace adam::media
