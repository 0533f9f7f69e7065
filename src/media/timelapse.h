#pragma once
// An evolution in a movie: the new best robots of a run one after the other, each walking
// for a few seconds from the end of its settling, captioned with where it came from.

#include <string>
#include <vector>

#include "core/result.h"
#include "media/movie.h"
#include "robot/robot.h"
#include "sim/trajectory.h"

namespace adam::media {

struct TimelapseEntry {
  robot::Robot robot;
  sim::Trajectory trajectory;
  std::vector<std::string> caption;  ///< its lines, e.g. "new best 3 of 7", "iteration 12"
};

/// Draws each entry's recorded episode from the end of its settling for `seconds_each` s (or
/// until its recording ends), one after the other into the movie `path`, each with a fresh
/// chase camera and its caption lines (e.g. "new best 3 of 7", "iteration 12", "robot 345: 1.234 m"),
/// plus the running distance. Of options, size/fps/shaders are used. On failure nothing is left behind.
core::Result<Movie> write_timelapse(const std::vector<TimelapseEntry>& entries, const std::string& path,
                                    double seconds_each, const MovieOptions& options = {});

}  // namespace adam::media
