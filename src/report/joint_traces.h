#pragma once
// The dossier's joint traces: for every hinge, what the controller asked for and what the
// hinge did over the whole episode: target and actual angle, torque, and mechanical power
// (torque x rate), with the moments the hinge reached its stop at +-90 degrees marked.

#include <string>

#include "sim/trajectory.h"

namespace adam::report {

/// The traces as a standalone SVG document: one panel per hinge (a rect of class "joint"
/// whose data-label is the module path), each with an angle, a torque and a power strip;
/// every series is a polyline of class "series", every stop hit (the first frame of each
/// run of frames at or past the stop) a circle of class "stop".
std::string joint_traces_svg(const sim::Trajectory& trajectory);

}  // namespace adam::report
