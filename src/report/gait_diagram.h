#pragma once
// The dossier's gait diagram: which cubes touch the ground when, over an episode's timed
// phase. One row per cube (module path and A or B), a bar for every ground contact and the
// cube's duty factor at the right, as in the footfall diagrams of animal locomotion.

#include <string>

#include "sim/gait.h"
#include "sim/trajectory.h"

namespace adam::report {

/// The diagram as a standalone SVG document. Every contact is a rect of class "contact"
/// whose data-label names the cube and the interval; rows are labelled with the
/// trajectory's module paths (m0, m1, ... when it has none).
std::string gait_diagram_svg(const sim::Trajectory& trajectory, const sim::GaitStats& gait);

}  // namespace adam::report
