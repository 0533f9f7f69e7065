#pragma once
// A recorded trajectory as CSV: one row per frame with the time, the centre of mass and
// every cube's position and orientation quaternion. Numbers are printed exactly, so two
// identical runs give byte-identical files.

#include <string>

#include "sim/trajectory.h"

namespace adam::runs {

std::string trajectory_csv(const sim::Trajectory& trajectory);

}  // namespace adam::runs
