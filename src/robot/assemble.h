#pragma once
// The robot at rest: the world pose of every module and cube at its initial angles,
// placed with its lowest point on the ground (z = 0) and its centre of mass above the
// origin. Requires a robot whose structure passed validate_structure().

#include <vector>

#include "core/math.h"
#include "robot/robot.h"

namespace adam::robot {

/// Physical size of the modules.
struct Geometry {
  double edge = 0.06;        ///< m, cube edge L, in (0, 1]
  double cube_mass = 0.15;   ///< kg per cube, in (0, 100]
};

struct Assembly {
  std::vector<core::Pose> modules;  ///< (nmodule) world pose of each module frame (= cube A's)
  std::vector<core::Pose> cubes;    ///< (2*nmodule) cube centres: A of module i at 2i, B at 2i+1
  core::Vec3 com = core::Vec3::Zero();  ///< centre of mass (every cube weighs the same)
};

/// Poses in the root module's frame, before placing on the ground.
Assembly assemble_local(const Robot& robot, const Geometry& geometry);

/// Poses with the robot resting on the ground, centre of mass above the origin.
Assembly assemble(const Robot& robot, const Geometry& geometry);

/// The 8 corners of a cube of edge `edge` centred at `pose`.
std::vector<core::Vec3> cube_corners(const core::Pose& pose, double edge);

}  // namespace adam::robot
