#include "app/movie.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "app/scene.h"
#include "core/atomic_file.h"
#include "render/renderer.h"
#include "video/caption.h"
#include "video/png.h"
#include "video/video_writer.h"

namespace adam::app {

namespace {

namespace fs = std::filesystem;

core::Diagnostic fail(const std::string& where, const std::string& message) {
  return core::error_at(where, 0, 0, message);
}

std::string fixed(double value, int decimals) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, value);
  return buf;
}

// the trajectory's own checks: cubes of every frame match the robot
std::string check_trajectory(const robot::Robot& robot, const sim::Trajectory& trajectory) {
  if (trajectory.frames.empty()) return "the trajectory has no frames";
  if (!(trajectory.fps > 0.0)) return "the trajectory's frame rate " + fixed(trajectory.fps, 3) + " is not positive";
  if (!(trajectory.edge > 0.0)) return "the trajectory's cube edge " + fixed(trajectory.edge, 4) + " is not positive";
  const std::size_t cubes = 2 * robot.modules.size();
  for (std::size_t i = 0; i < trajectory.frames.size(); ++i)
    if (trajectory.frames[i].cubes.size() != cubes)
      return "trajectory frame " + std::to_string(i) + " has " + std::to_string(trajectory.frames[i].cubes.size()) +
             " cube poses, the robot has " + std::to_string(cubes) + " cubes";
  return "";
}

// the sphere that holds the robot in every frame, for the fixed camera
render::Sphere whole_motion(const sim::Trajectory& trajectory, double edge) {
  std::vector<render::Cube> all;
  for (const auto& f : trajectory.frames)
    for (const auto& pose : f.cubes) all.push_back({pose, edge, {}});
  return render::bounding_sphere(all);
}

// removes the stills of a failed call
void remove_all(const std::vector<Still>& stills) {
  std::error_code ignored;
  for (const auto& s : stills) fs::remove(s.path, ignored);
}

}  // namespace

std::vector<std::string> movie_caption(double time, double settle, double distance) {
  std::vector<std::string> lines = {"t " + fixed(time, 2) + " s"};
  if (time < settle)
    lines.push_back("settling");
  else
    lines.push_back("distance " + fixed(distance, 3) + " m");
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

core::Result<Movie> write_movie(const robot::Robot& robot, const sim::Trajectory& trajectory,
                                const std::string& path, const MovieOptions& options) {
  // 1. everything that can be checked before any work
  if (const std::string bad = check_trajectory(robot, trajectory); !bad.empty()) return fail(path, bad);
  video::VideoDef video_def;
  video_def.width = options.width;
  video_def.height = options.height;
  video_def.fps = options.fps;
  if (const std::string bad = video::check_video_def(video_def); !bad.empty()) return fail(path, bad);
  if (!options.frames_dir.empty() && !(options.frame_every > 0.0))
    return fail(options.frames_dir, "the time between stills must be positive, got " + fixed(options.frame_every, 3));

  render::RendererDef render_def;
  render_def.width = options.width;
  render_def.height = options.height;
  auto renderer = render::Renderer::create(render_def, options.shaders ? *options.shaders : render::builtin_shaders());
  if (!renderer) return renderer.diagnostics();
  if (!options.frames_dir.empty()) {
    std::error_code ec;
    fs::create_directories(options.frames_dir, ec);
    if (ec || !fs::is_directory(options.frames_dir))
      return fail(options.frames_dir, "cannot create the stills directory: " +
                                          (ec ? ec.message() : std::string("a file of that name exists")));
  }
  auto writer = video::VideoWriter::open(path, video_def);
  if (!writer) return writer.diagnostics();

  // 2. the frames
  const double start = trajectory.frames.front().time;
  const double duration = static_cast<double>(trajectory.frames.size()) / trajectory.fps;
  const int count = std::max(1, static_cast<int>(std::lround(duration * options.fps)));
  const double settle_time = std::max(trajectory.settle, start);
  const core::Vec3 settled_com = sample_trajectory(trajectory, settle_time).com;

  render::CameraDef camera_def;
  camera_def.mode = options.camera;
  camera_def.aspect = static_cast<double>(options.width) / options.height;
  render::CameraRig rig(camera_def);
  const render::Sphere everywhere = whole_motion(trajectory, trajectory.edge);

  Movie movie;
  std::vector<core::Vec3> trail;
  std::size_t trail_frames = 0;
  double next_still = start;
  for (int k = 0; k < count; ++k) {
    const double t = start + k / options.fps;
    const sim::TrajectoryFrame frame = sample_trajectory(trajectory, t);
    // the trail: every recorded centre of mass so far, then the current one
    while (trail_frames < trajectory.frames.size() && trajectory.frames[trail_frames].time <= t)
      trail.push_back(trajectory.frames[trail_frames++].com);
    std::vector<core::Vec3> path_now = trail;
    path_now.push_back(frame.com);

    render::Scene scene = make_scene(robot, frame.cubes, trajectory.edge, path_now);
    const render::Sphere subject =
        options.camera == render::CameraMode::fixed ? everywhere : render::bounding_sphere(scene.cubes);
    scene.camera = rig.update(subject, 1.0 / options.fps);
    auto rendered = renderer->render(scene);
    if (!rendered) {
      remove_all(movie.stills);
      return rendered.diagnostics();
    }
    core::Image& image = rendered.value();
    const Eigen::Vector2d moved = (frame.com - settled_com).head<2>();
    video::draw_caption(image, movie_caption(t, trajectory.settle, t < trajectory.settle ? 0.0 : moved.norm()));
    if (!options.frames_dir.empty() && t + 1e-9 >= next_still) {
      char name[32];
      std::snprintf(name, sizeof name, "frame_%04d.png", static_cast<int>(movie.stills.size()));
      const std::string still = (fs::path(options.frames_dir) / name).string();
      auto png = video::encode_png(image);
      const std::string failure = png ? core::write_file_atomic(still, *png) : core::format_all(png.diagnostics());
      if (!failure.empty()) {
        remove_all(movie.stills);
        return fail(still, "cannot write the still: " + failure);
      }
      movie.stills.push_back({still, t});
      next_still += options.frame_every;
    }
    if (auto written = writer->write(std::move(image)); !written) {
      remove_all(movie.stills);
      return written.diagnostics();
    }
  }

  // 3. the movie under its final name
  auto finished = writer->finish();
  if (!finished) {
    remove_all(movie.stills);
    return finished.diagnostics();
  }
  movie.path = *finished;
  movie.frames = count;
  movie.seconds = count / options.fps;
  movie.notes = writer->notes();
  return movie;
}

}  // namespace adam::app
