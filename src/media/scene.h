#pragma once
// A robot in a given posture as a render::Scene: its cubes coloured by module kind, a
// mark on every hinge axis, and optionally the trail of its centre of mass.

#include <vector>

#include "core/math.h"
#include "render/scene.h"
#include "robot/robot.h"

namespace adam::media {

/// Colour of a module kind: rigid near-black, powered grey, elastic white.
render::Rgb module_colour(robot::Kind kind);

/// The scene of `robot` with its cubes at `cubes` (2*nmodule world poses: A of module i at
/// 2i, B at 2i+1) and the trail `path` (may be empty). The camera is left at its default.
render::Scene make_scene(const robot::Robot& robot, const std::vector<core::Pose>& cubes, double edge,
                         const std::vector<core::Vec3>& path = {});

}  // namespace adam::media
