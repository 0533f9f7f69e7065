#pragma once
// The pictures of a report: the best robot's movie and filmstrip from a new simulation
// under the run's settings, and stills of robots at rest.

#include <memory>
#include <string>
#include <vector>

#include "core/result.h"
#include "render/renderer.h"
#include "report/page.h"
#include "robot/assemble.h"
#include "robot/robot.h"
#include "sim/episode.h"
#include "sim/settings.h"
#include "sim/trajectory.h"

namespace adam::app {

inline constexpr int kFilmstripFrames = 8;
inline constexpr int kMovieWidth = 640;
inline constexpr int kMovieHeight = 480;
inline constexpr int kStillWidth = 480;
inline constexpr int kStillHeight = 360;

struct Film {
  sim::EpisodeResult episode;
  sim::Trajectory trajectory;
  std::string movie;                         ///< the movie's name in the folder ("best.mp4", or .webm)
  std::string movie_type;                    ///< its MIME type
  std::vector<report::FilmFrame> filmstrip;  ///< (kFilmstripFrames) evenly spaced over the episode
  report::Picture poster;                    ///< a frame from the middle of the episode
  core::Diagnostics notes;                   ///< e.g. that VP9 replaced H.264
};

/// Simulates `robot` under `settings` and writes `folder`/best.mp4 and its filmstrip
/// frames in `folder`/frames/; the paths in the result are relative to `folder`.
core::Result<Film> film_robot(const robot::Robot& robot, const sim::Settings& settings, const std::string& folder);

/// Draws robots at rest into PNG pictures of kStillWidth x kStillHeight.
class StillCamera {
 public:
  static core::Result<StillCamera> create();
  /// The PNG bytes of `robot` at rest.
  core::Result<std::string> png(const robot::Robot& robot, const robot::Geometry& geometry);

 private:
  explicit StillCamera(render::Renderer renderer) : m_renderer(std::move(renderer)) {}
  render::Renderer m_renderer;
};

}  // namespace adam::app
