#pragma once
// Where a limb fits. Operators that put a limb somewhere new (a grown module, a new
// attachment, a crossover graft) draw again while it would intersect the rest of the
// robot: a face another module blocks is not a free face. After kPlacementDraws draws
// the last one stands, and the caller's validity check throws the child away if needed.

#include "robot/assemble.h"
#include "robot/robot.h"

namespace adam::evo {

inline constexpr int kPlacementDraws = 10;

/// Whether the subtree rooted at `module` intersects a module outside it (pairs inside
/// the subtree or outside it do not count). Needs a sound tree.
bool limb_intersects(const robot::Robot& robot, int module, const robot::Geometry& geometry);

}  // namespace adam::evo
