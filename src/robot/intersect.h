#pragma once
// Overlap of two equal cubes by the separating-axis test over the 15 candidate axes of
// two boxes. The smallest overlap over all axes is the depth one cube must move to free
// the other: 0 or less for cubes that are apart or only touch.

#include "core/math.h"

namespace adam::robot {

/// Penetration depth (m) of two cubes of edge `edge` centred at `a` and `b`;
/// <= 0 when they are separate or touch face to face, edge to edge or at a corner.
double cube_overlap(const core::Pose& a, const core::Pose& b, double edge);

}  // namespace adam::robot
