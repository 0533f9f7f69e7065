#pragma once
// Which cubes move together. Cubes joined rigidly (the two cubes of a rigid module, and
// any two cubes attached face to face) form one rigid body with several box geoms; only
// powered and elastic hinges become ODE joints. Merging is exact and faster than fixed
// joints (docs/platform.md: 1.1-2.7x).

#include <vector>

#include "robot/robot.h"

namespace adam::sim::detail {

struct HingePlan {
  int module = 0;  ///< index of the powered or elastic module
  int body_a = 0;  ///< the body holding the module's cube A
  int body_b = 0;  ///< the body holding its cube B
};

struct BodyPlan {
  int nbody = 0;
  std::vector<int> cube_body;            ///< (2*nmodule) body of each cube; A of module i at 2i, B at 2i+1
  std::vector<std::vector<int>> bodies;  ///< (nbody) cubes of each body, ascending
  std::vector<HingePlan> hinges;         ///< (nhinge) in module order
};

/// Bodies numbered in the order of their first cube, so the plan is deterministic.
BodyPlan plan_bodies(const robot::Robot& robot);

}  // namespace adam::sim::detail
