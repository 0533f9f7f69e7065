#pragma once
// Whether a Robot is a robot that can be built: a sound tree, values in range, no face
// used twice, not too many modules, and no two modules inside one another once assembled
// (an overlap of up to 1 % of L is touching, not intersecting).

#include <string>
#include <vector>

#include "robot/assemble.h"
#include "robot/robot.h"

namespace adam::robot {

inline constexpr double kIntersectionTolerance = 0.01;  ///< fraction of L

struct Limits {
  int max_modules = 1000;  ///< in [1, 1000]
};

enum class Check { structure, value, face, size, intersection };

struct Problem {
  Check check = Check::structure;
  int module = -1;      ///< the module at fault, -1 for the whole robot
  int other = -1;       ///< the second module (shared face, intersection), else -1
  std::string message;  ///< a full sentence naming modules by their paths
};

/// Every problem of `robot`. `names` are the modules' paths for messages (default
/// m0, m1, ...). Intersections are only looked for when the rest is sound.
std::vector<Problem> validate(const Robot& robot, const Geometry& geometry, const Limits& limits,
                              const std::vector<std::string>& names = {});

/// Only the checks assemble() relies on: tree order, face, orient and kind ranges.
std::vector<Problem> validate_structure(const Robot& robot, const std::vector<std::string>& names = {});

/// Pairs of modules that intersect once assembled (each pair once, lower index first).
std::vector<Problem> find_intersections(const Robot& robot, const Geometry& geometry,
                                        const std::vector<std::string>& names = {});

bool is_valid(const Robot& robot, const Geometry& geometry, const Limits& limits);

}  // namespace adam::robot
