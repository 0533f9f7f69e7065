#pragma once
// The pieces every movie of media is made of: checks of a request, the scene of an episode
// at a moment (its trail so far, how far it has come), a camera per view, module labels,
// and the movie file a sequence of frames goes into.

#include <optional>
#include <string>
#include <vector>

#include "core/result.h"
#include "media/movie.h"
#include "render/camera.h"
#include "render/renderer.h"
#include "video/caption.h"
#include "video/video_writer.h"

namespace adam::media::detail {

core::Diagnostic fail(const std::string& where, const std::string& message);

/// The trajectory has frames, a rate and an edge, and every frame the robot's cubes.
core::Result<bool> check_trajectory(const robot::Robot& robot, const sim::Trajectory& trajectory,
                                    const std::string& path);
/// No labels, or one per module.
core::Result<bool> check_labels(const robot::Robot& robot, const std::vector<std::string>& labels,
                                const std::string& path);

/// s, as long as the recording: nframe / fps.
double duration_of(const sim::Trajectory& trajectory);
/// Frames of a movie of `duration` s at `fps`: round(duration x fps), at least 1.
int frame_count(double duration, double fps);

video::VideoDef video_def(const MovieOptions& options, int width, int height);
core::Result<render::Renderer> open_renderer(const MovieOptions& options);

/// The sphere that holds the robot in every frame, for the fixed camera.
render::Sphere whole_motion(const sim::Trajectory& trajectory, const core::Vec3& offset = core::Vec3::Zero());

/// An episode at increasing times: the robot's scene (camera unset) with its trail so far,
/// shifted by `offset`, and the horizontal distance its centre of mass has come since the
/// settling ended.
class EpisodeScenes {
 public:
  EpisodeScenes(const robot::Robot& robot, const sim::Trajectory& trajectory,
                const core::Vec3& offset = core::Vec3::Zero());

  struct Moment {
    render::Scene scene;
    sim::TrajectoryFrame frame;  ///< shifted by the offset
    double distance = 0.0;       ///< m, 0 while settling
    bool settling = true;
  };
  /// `t` s since the episode's start; not less than the previous call's.
  Moment at(double t);

 private:
  const robot::Robot& m_robot;
  const sim::Trajectory& m_trajectory;
  core::Vec3 m_offset;
  core::Vec3 m_settled_com = core::Vec3::Zero();
  std::vector<core::Vec3> m_trail;
  std::size_t m_trail_frames = 0;
};

/// One camera of a movie: it follows the subject it is shown each frame, or, when fixed,
/// frames `everywhere` once.
class ViewCamera {
 public:
  ViewCamera(render::CameraMode mode, double aspect, double fps, const render::Sphere& everywhere);
  /// A camera of `def` that follows its subject (a chase camera placed as `def` says).
  ViewCamera(const render::CameraDef& def, double fps);
  render::Camera next(const render::Sphere& subject);

 private:
  render::CameraRig m_rig;
  double m_dt;
  std::optional<render::Sphere> m_everywhere;
};

/// The label of each module at the middle of its two cubes, a little above, in the
/// picture of `camera`; none behind it. `names` has one text per module (or is empty).
std::vector<video::Label> module_labels(const render::Camera& camera, int width, int height,
                                        const sim::TrajectoryFrame& frame, double edge,
                                        const std::vector<std::string>& names);

/// `labels` moved into a copy of the picture scaled by `scale` (for tiles).
std::vector<video::Label> scaled(std::vector<video::Label> labels, double scale);

/// A movie being written: its frames and, on finish(), its record. Destroyed unfinished,
/// it leaves nothing behind.
class MovieFile {
 public:
  static core::Result<MovieFile> open(const std::string& path, const video::VideoDef& def);
  core::Result<bool> write(core::Image frame) { return m_writer.write(std::move(frame)); }
  core::Result<Movie> finish();

 private:
  MovieFile(video::VideoWriter writer, double fps) : m_writer(std::move(writer)), m_fps(fps) {}
  video::VideoWriter m_writer;
  double m_fps;
};

}  // namespace adam::media::detail
