#pragma once
// A robot's film for a report: a new simulation under the run's settings, its movie and a
// filmstrip of stills from it.

#include <string>
#include <vector>

#include "core/result.h"
#include "media/movie.h"
#include "robot/robot.h"
#include "sim/episode.h"
#include "sim/settings.h"
#include "sim/trajectory.h"

namespace adam::media {

inline constexpr int kFilmstripFrames = 8;
inline constexpr int kMovieWidth = 640;   ///< px
inline constexpr int kMovieHeight = 480;  ///< px

struct Film {
  sim::EpisodeResult episode;
  sim::Trajectory trajectory;
  std::string movie;             ///< the movie's name in the folder ("best.mp4", or .webm)
  std::string movie_type;        ///< its MIME type
  std::vector<Still> filmstrip;  ///< (kFilmstripFrames) evenly spaced over the episode; paths relative to the folder
  core::Diagnostics notes;       ///< e.g. that VP9 replaced H.264
};

/// Simulates `robot` under `settings` and writes `folder`/best.mp4 and its filmstrip
/// frames in `folder`/frames/.
core::Result<Film> film_robot(const robot::Robot& robot, const sim::Settings& settings, const std::string& folder);

}  // namespace adam::media
