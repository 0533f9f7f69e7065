#pragma once
// The scripts a run saves of its robots: the robot in canonical form under a new name,
// with what the run knows of it in the header comment.

#include <string>
#include <vector>

#include "evo/individual.h"
#include "evo/run_log.h"
#include "robot/robot.h"

namespace adam::runs {

/// The script of `robot`, named `name`, with `comments` at its head.
std::string robot_script(const robot::Robot& robot, const std::string& name, std::vector<std::string> comments);

/// The header line of a saved robot: "fitness F m: the distance covered in S s".
std::string fitness_line(double fitness, double seconds);

/// The script of a new best robot, for best/.
std::string best_script(const evo::NewBest& best, std::uint64_t seed, double seconds);

/// The script of the robot of rank `rank` (1 = best) of the final population.
std::string fame_script(const evo::Individual& ind, int rank, double seconds);

}  // namespace adam::runs
