#pragma once
// Recorded motion of one episode: the pose of every cube and the centre of mass at a
// fixed frame rate. Plain data with no ODE in it, so that the renderer's wiring in app can
// consume it.

#include <vector>

#include "core/math.h"

namespace adam::sim {

struct TrajectoryFrame {
  double time = 0.0;              ///< s since the start of the episode (settling included)
  std::vector<core::Pose> cubes;  ///< (2*nmodule) cube centres: A of module i at 2i, B at 2i+1
  core::Vec3 com = core::Vec3::Zero();  ///< m, centre of mass
};

struct Trajectory {
  double fps = 30.0;     ///< frames per second of simulated time
  double settle = 1.0;   ///< s; frames before this time belong to the settling phase
  double edge = 0.06;    ///< m, cube edge
  std::vector<TrajectoryFrame> frames;
};

}  // namespace adam::sim
