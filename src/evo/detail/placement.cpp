#include "evo/detail/placement.h"

#include "robot/validate.h"

namespace adam::evo {

bool limb_intersects(const robot::Robot& robot, int module, const robot::Geometry& geometry) {
  const int end = robot::subtree_end(robot, module);
  const auto inside = [&](int i) { return i >= module && i < end; };
  for (const auto& p : robot::find_intersections(robot, geometry))
    if (inside(p.module) != inside(p.other)) return true;
  return false;
}

}  // namespace adam::evo
