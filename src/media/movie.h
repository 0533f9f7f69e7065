#pragma once
// Movies of a recorded episode: every frame drawn by the renderer with a caption, and
// PNG stills of some of them.

#include <string>
#include <vector>

#include "core/result.h"
#include "render/camera.h"
#include "render/shaders.h"
#include "robot/robot.h"
#include "sim/trajectory.h"

namespace adam::media {

struct MovieOptions {
  int width = 640;    ///< px, even
  int height = 480;   ///< px, even
  double fps = 30.0;  ///< movie frames per second; the trajectory is resampled to it
  render::CameraMode camera = render::CameraMode::chase;
  std::string frames_dir;  ///< folder of the stills (created if needed); empty: no stills
  /// s since the movie's start, ascending: each still is the first frame at or after its time
  std::vector<double> still_times;
  const render::ShaderSources* shaders = nullptr;  ///< nullptr: the built-in shaders
  /// a text per module drawn next to it (e.g. script::Loaded::paths); empty: none
  std::vector<std::string> labels;
};

/// Still times every `every` seconds from the start of a movie of `duration` seconds.
std::vector<double> stills_every(double every, double duration);

struct Still {
  std::string path;
  double time = 0.0;  ///< s since the start of the episode
};

struct Movie {
  std::string path;  ///< as written: the target, or its .webm twin after a fallback
  int frames = 0;
  double seconds = 0.0;  ///< frames / fps
  std::vector<Still> stills;
  core::Diagnostics notes;  ///< warnings, e.g. that VP9 replaced H.264
};

/// Draws `trajectory` of `robot` into the movie `path` (.mp4 or .webm). The movie lasts as
/// long as the trajectory: round(nframe / trajectory.fps * fps) frames. On failure nothing
/// is left behind: no movie, and none of this call's stills.
core::Result<Movie> write_movie(const robot::Robot& robot, const sim::Trajectory& trajectory, const std::string& path,
                                const MovieOptions& options = {});

/// The caption of a frame at `time`: the time, and the distance since the settling ended.
std::vector<std::string> movie_caption(double time, double settle, double distance);

/// Poses and centre of mass at `time`, interpolated between the trajectory's frames
/// (positions linearly, rotations along the shortest arc); clamped to its ends.
sim::TrajectoryFrame sample_trajectory(const sim::Trajectory& trajectory, double time);

}  // namespace adam::media
