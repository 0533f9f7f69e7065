#pragma once
// One episode seen through several cameras in one pass over its frames: a movie per
// camera, and a composite movie whose picture tiles the views beside a caption.

#include <string>
#include <vector>

#include "core/result.h"
#include "media/movie.h"
#include "render/camera.h"
#include "robot/robot.h"
#include "sim/trajectory.h"

namespace adam::media {

inline constexpr std::size_t kMaxViews = 3;  ///< a composite is 2 x 2 cells: the views and the caption

struct View {
  render::CameraMode camera = render::CameraMode::chase;
  std::string path;  ///< its movie (.mp4 or .webm)
};

struct Views {
  std::vector<Movie> movies;  ///< one per view, in the order asked
  Movie composite;            ///< with the stills, if any were asked for
};

/// Draws `trajectory` of `robot` once per frame through each view's camera into the
/// view's movie, each frame as write_movie draws it (options.camera is ignored), and all
/// of them into `composite`, a movie of options' size whose four cells show the views at
/// half size, named, and the caption. The stills of options are taken from the composite.
/// On failure nothing is left behind.
core::Result<Views> write_views(const robot::Robot& robot, const sim::Trajectory& trajectory,
                                const std::vector<View>& views, const std::string& composite,
                                const MovieOptions& options = {});

}  // namespace adam::media
