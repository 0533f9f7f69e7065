#pragma once
// A recorded trajectory as CSV (docs/trajectory.md): leading `# ` lines with the frame
// rate, the physics step, the module paths and the units, then one row per frame with the
// time, the centre of mass, every cube's position and orientation quaternion, every
// hinge's angle, target, rate, torque and positive work, which cubes touch the ground and
// the deepest penetration. Numbers are printed exactly, so two identical runs give
// byte-identical files.

#include <string>

#include "sim/trajectory.h"

namespace adam::runs {

std::string trajectory_csv(const sim::Trajectory& trajectory);

}  // namespace adam::runs
