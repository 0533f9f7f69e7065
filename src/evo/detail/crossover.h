#pragma once
// Crossover: a copy of the mother with one of her limbs replaced by a subtree of the
// father. The result may be invalid (modules that intersect, too many modules); the caller
// checks it.

#include "core/rng.h"
#include "robot/assemble.h"
#include "robot/robot.h"

namespace adam::evo {

struct Crossover {
  robot::Robot child;
  int mother_module = 0;  ///< the mother's subtree that was replaced (also its index in the child)
  int father_module = 0;  ///< root of the father's subtree that took its place
};

/// The mother's limb is a non-root module chosen uniformly (the root only when she has no
/// other module: the child is then the father's subtree alone). The father's subtree is
/// rooted at a uniformly chosen module that can be attached. It is attached where the
/// limb was: same parent face and orient, by the face its root used in the father (for
/// the father's root: the limb's own face when free, else a random free one). A graft
/// that would intersect the rest of the child is drawn again (placement.h).
Crossover crossover(const robot::Robot& mother, const robot::Robot& father, core::Rng& rng,
                    const robot::Geometry& geometry);

}  // namespace adam::evo
