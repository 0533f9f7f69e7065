#pragma once
// A robot and its settings as a URDF robot description.
//
// What the file holds (docs/export.md has the full reference):
//   a <link> per rigid body, named after its first cube, with its <inertial> (mass and
//     the inertia tensor about its centre) and a <visual> and a <collision> box per cube;
//   a revolute <joint> per powered or elastic module, named by its path, from the body
//     nearer the root to the other, with the hinge angle theta as its value (0 = every
//     hinge straight), limits +-pi/2, and for powered hinges the servo's torque and speed
//     limits, for elastic ones the spring's damping;
//   Adam's own tags in the namespace urn:adam:export:1, which URDF tools ignore:
//     <adam:oscillator amplitude frequency phase rest> in powered joints,
//     <adam:spring stiffness damping rest> in elastic joints, and at the top
//     <adam:start> (the root link's pose at the start, every joint at its rest angle),
//     <adam:servo> and <adam:simulation> (the settings the gait was evolved under).

#include <string>

#include "interop/body_tree.h"

namespace adam::interop {

/// The URDF namespace of Adam's own tags.
inline constexpr const char* kUrdfNamespace = "urn:adam:export:1";

/// The URDF text of `tree`.
std::string write_urdf(const BodyTree& tree);

}  // namespace adam::interop
