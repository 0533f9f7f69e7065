#pragma once
// The robot dossier's 3D replay: a page that plays a recorded episode with three.js
// (compiled into adam), opened straight from the disk. The folder gets
//   replay.html      the page (templates/replay.html), links or iframes to it work
//   replay.js        its script (templates/replay.js)
//   episode.js       the episode as `window.ADAM_EPISODE = {...};` (no fetch() from file://)
//   three.min.js, OrbitControls.js   three.js r111 (Debian's libjs-three)

#include <array>
#include <string>
#include <string_view>

#include "core/result.h"
#include "robot/robot.h"
#include "sim/trajectory.h"

namespace adam::report {

inline constexpr std::array<std::string_view, 5> kReplayFiles = {"replay.html", "replay.js", "episode.js",
                                                                 "three.min.js", "OrbitControls.js"};

/// The text of episode.js: edge, fps, settle, module paths (the trajectory's, or m0, m1,
/// ... when it has none), kinds and colours, and per frame its time, every cube's pose
/// (x y z qx qy qz qw, flat) and the centre of mass (x y z, flat), to 5 significant digits.
/// Frames whose cube count is not twice the robot's module count are an error.
core::Result<std::string> episode_script(const robot::Robot& robot, const sim::Trajectory& trajectory);

/// Writes the files of kReplayFiles into `folder` (made if missing); returns the path of
/// replay.html.
core::Result<std::string> write_replay(const std::string& folder, const robot::Robot& robot,
                                       const sim::Trajectory& trajectory);

}  // namespace adam::report
