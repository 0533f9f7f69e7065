#pragma once
// Robots racing: the independent episodes of several robots in one scene, each in a lane
// of its own beside the others, labelled with its rank and distance, the camera following
// the pack.

#include <string>
#include <vector>

#include "core/result.h"
#include "media/movie.h"
#include "render/scene.h"
#include "robot/robot.h"
#include "sim/trajectory.h"

namespace adam::media {

struct RaceEntry {
  robot::Robot robot;
  sim::Trajectory trajectory;
  std::string label;  ///< its name in the picture, e.g. the robot's
};

/// The entry with its episode turned about the vertical through its centre of mass at the
/// end of settling, so that its displacement over the timed phase points along +x: in a
/// race every robot runs the same way, along its lane (its distance does not change).
RaceEntry heading_along_x(RaceEntry entry);

/// m, the sideways (y) shift of each entry's episode: entry i's lane is centred on
/// y = i x the lane width, which holds the widest robot's sideways reach over its whole
/// episode and a gap, so that no two robots ever overlap.
std::vector<double> race_lanes(const std::vector<RaceEntry>& entries);

/// Each entry's place at a moment: 1 for the farthest, ties in entry order.
std::vector<int> race_ranks(const std::vector<double>& distances);

/// Draws the race into the movie `path`: as long as the longest episode (a finished one
/// stays where it ended), each robot turned by heading_along_x and in its lane, a camera
/// that looks across the lanes from above their near side and follows the pack, each robot
/// labelled "RANK. LABEL DISTANCE m" with its rank by the distance it has come since its
/// settling ended. Of options, camera and labels are ignored. On failure nothing is left
/// behind.
core::Result<Movie> write_race(const std::vector<RaceEntry>& entries, const std::string& path,
                               const MovieOptions& options = {});

/// The scene of the race at `t` s (camera unset): every robot in its lane (no trails).
render::Scene race_scene(const std::vector<RaceEntry>& entries, const std::vector<double>& lanes, double t);

}  // namespace adam::media
