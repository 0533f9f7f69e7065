#pragma once
// A robot and its settings as an MJCF model for MuJoCo (written for 2.2).
//
// What the file holds (docs/export.md has the full reference):
//   <compiler angle="radian" inertiafromgeom="false">: angles in radians, and the
//     inertias are Adam's own, not MuJoCo's from the geoms;
//   <option>: MuJoCo's own step (Adam's divided until it resolves the contacts' time
//     constant), gravity, and the implicit integrator (the servo's damping is stable at
//     Adam's steps only when taken implicitly, as ODE's motor does);
//   <default>: every geom a cube with the contact time constant of a hard floor;
//   the ground plane, and the robot at its start pose: one <body> per rigid body, nested
//     along the hinges, the root free; each with its <inertial> (mass, principal moments
//     and axes of its inertia about its centre) and one box <geom> per cube, all with the settings' friction;
//   a hinge <joint> per powered or elastic module, named by its path, whose value is the
//     hinge angle theta (ref = its initial angle), range +-pi/2; elastic hinges carry
//     stiffness, springref and damping;
//   a <general> actuator per powered hinge (see interop/servo.h);
//   <custom><numeric>: "phases" (settle, seconds), "servo" (kp, kv, force_limit,
//     speed_limit) and "oscillator/PATH" (amplitude, frequency, phase, initial angle) per
//     powered hinge, from which a controller rebuilds Adam's gait.

#include <string>

#include "interop/body_tree.h"

namespace adam::interop {

/// MuJoCo's step for Adam's step `dt`: dt divided by the fewest whole steps that make
/// it at most a quarter of the contacts' time constant (0.0005 s), so that Adam's phases
/// still end on a step.
double mujoco_step(double dt);

/// The MJCF text of `tree`.
std::string write_mjcf(const BodyTree& tree);

}  // namespace adam::interop
