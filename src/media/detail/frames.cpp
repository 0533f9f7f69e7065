#include "media/detail/frames.h"

#include <algorithm>
#include <cmath>

#include "core/numbers.h"
#include "media/scene.h"

namespace adam::media::detail {

core::Diagnostic fail(const std::string& where, const std::string& message) {
  return core::error_at(where, 0, 0, message);
}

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

core::Result<bool> check_labels(const robot::Robot& robot, const std::vector<std::string>& labels,
                                const std::string& path) {
  if (labels.empty() || labels.size() == robot.modules.size()) return true;
  return fail(path, std::to_string(labels.size()) + " module labels for a robot of " +
                        std::to_string(robot.modules.size()) + " modules");
}

double duration_of(const sim::Trajectory& trajectory) {
  return static_cast<double>(trajectory.frames.size()) / trajectory.fps;
}

int frame_count(double duration, double fps) { return std::max(1, static_cast<int>(std::lround(duration * fps))); }

video::VideoDef video_def(const MovieOptions& options, int width, int height) {
  video::VideoDef def;
  def.width = width;
  def.height = height;
  def.fps = options.fps;
  return def;
}

core::Result<render::Renderer> open_renderer(const MovieOptions& options) {
  render::RendererDef def;
  def.width = options.width;
  def.height = options.height;
  return render::Renderer::create(def, options.shaders ? *options.shaders : render::builtin_shaders());
}

render::Sphere whole_motion(const sim::Trajectory& trajectory, const core::Vec3& offset) {
  std::vector<render::Cube> all;
  for (const auto& f : trajectory.frames)
    for (auto pose : f.cubes) {
      pose.position += offset;
      all.push_back({pose, trajectory.edge, {}});
    }
  return render::bounding_sphere(all);
}

EpisodeScenes::EpisodeScenes(const robot::Robot& robot, const sim::Trajectory& trajectory, const core::Vec3& offset)
    : m_robot(robot), m_trajectory(trajectory), m_offset(offset) {
  const double settle_time = std::max(trajectory.settle, trajectory.frames.front().time);
  m_settled_com = sample_trajectory(trajectory, settle_time).com;
}

EpisodeScenes::Moment EpisodeScenes::at(double t) {
  Moment m;
  m.frame = sample_trajectory(m_trajectory, t);
  m.settling = t < m_trajectory.settle;
  m.distance = m.settling ? 0.0 : (m.frame.com - m_settled_com).head<2>().norm();
  // the trail: every recorded centre of mass so far, then the current one
  while (m_trail_frames < m_trajectory.frames.size() && m_trajectory.frames[m_trail_frames].time <= t)
    m_trail.push_back(m_trajectory.frames[m_trail_frames++].com + m_offset);
  for (auto& pose : m.frame.cubes) pose.position += m_offset;
  m.frame.com += m_offset;
  std::vector<core::Vec3> path_now = m_trail;
  path_now.push_back(m.frame.com);
  m.scene = make_scene(m_robot, m.frame.cubes, m_trajectory.edge, path_now);
  return m;
}

ViewCamera::ViewCamera(render::CameraMode mode, double aspect, double fps, const render::Sphere& everywhere)
    : m_rig([&] {
        render::CameraDef def;
        def.mode = mode;
        def.aspect = aspect;
        return def;
      }()),
      m_dt(1.0 / fps) {
  if (mode == render::CameraMode::fixed) m_everywhere = everywhere;
}

ViewCamera::ViewCamera(const render::CameraDef& def, double fps) : m_rig(def), m_dt(1.0 / fps) {}

render::Camera ViewCamera::next(const render::Sphere& subject) { return m_rig.update(m_everywhere.value_or(subject), m_dt); }

std::vector<video::Label> module_labels(const render::Camera& camera, int width, int height,
                                        const sim::TrajectoryFrame& frame, double edge,
                                        const std::vector<std::string>& names) {
  std::vector<video::Label> labels;
  for (std::size_t i = 0; i < names.size() && 2 * i + 1 < frame.cubes.size(); ++i) {
    const core::Vec3 middle = (frame.cubes[2 * i].position + frame.cubes[2 * i + 1].position) / 2.0;
    const auto at = render::project(camera, width, height, middle + core::Vec3(0.0, 0.0, 0.6 * edge));
    if (at) labels.push_back({at->x(), at->y(), names[i]});
  }
  return labels;
}

std::vector<video::Label> scaled(std::vector<video::Label> labels, double scale) {
  for (auto& l : labels) {
    l.x *= scale;
    l.y *= scale;
  }
  return labels;
}

core::Result<MovieFile> MovieFile::open(const std::string& path, const video::VideoDef& def) {
  auto writer = video::VideoWriter::open(path, def);
  if (!writer) return writer.diagnostics();
  return MovieFile(std::move(writer).value(), def.fps);
}

core::Result<Movie> MovieFile::finish() {
  auto finished = m_writer.finish();
  if (!finished) return finished.diagnostics();
  Movie movie;
  movie.path = *finished;
  movie.frames = m_writer.frames();
  movie.seconds = movie.frames / m_fps;
  movie.notes = m_writer.notes();
  return movie;
}

}  // namespace adam::media::detail
