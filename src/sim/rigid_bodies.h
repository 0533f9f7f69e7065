#pragma once
// The robot as the physics sees it, as plain data: one rigid body per group of rigidly
// joined cubes (sim::detail::plan_bodies), each with its mass, centre and inertia, and a
// hinge for every powered or elastic module with its world anchor and axis. The numbers
// are those the ODE world builds its bodies from (dMassSetBoxTotal, dMassRotate,
// dMassTranslate and dMassAdd over the cubes), computed without ODE, for exporters and
// checks that need the bodies but no world.

#include <vector>

#include "core/math.h"
#include "robot/assemble.h"
#include "robot/robot.h"

namespace adam::sim {

struct RigidBody {
  std::vector<int> cubes;                    ///< its cubes, ascending (A of module i at 2i, B at 2i+1)
  core::Vec3 centre = core::Vec3::Zero();    ///< m, world; the mean of its cube centres, its centre of mass
  double mass = 0.0;                         ///< kg
  core::Mat3 inertia = core::Mat3::Zero();   ///< kg·m², about the centre, in world axes
};

struct RigidHinge {
  int module = 0;                          ///< the powered or elastic module
  int body_a = 0;                          ///< the body holding its cube A
  int body_b = 0;                          ///< the body holding its cube B
  core::Vec3 anchor = core::Vec3::Zero();  ///< m, world; the module frame's origin, on the hinge axis
  core::Vec3 axis = core::Vec3::UnitY();   ///< unit, world; B turns about it as the angle grows
};

/// The bodies' frames are their centres with the world's axes (as in the ODE world), so a
/// cube's offset is its world pose less the centre.
struct RigidBodies {
  std::vector<RigidBody> bodies;         ///< (nbody) in the order of their first cube; 0 holds the root's cube A
  std::vector<int> cube_body;            ///< (ncube) body of each cube
  std::vector<core::Pose> cube_offset;   ///< (ncube) cube pose in its body's frame
  std::vector<RigidHinge> hinges;        ///< (nhinge) in module order
  double total_mass = 0.0;               ///< kg
};

/// The bodies of `robot` at the poses of `assembly` (robot::assemble(robot, geometry) for
/// the start pose). The robot's structure must be sound (robot::validate_structure).
RigidBodies rigid_bodies(const robot::Robot& robot, const robot::Assembly& assembly,
                         const robot::Geometry& geometry);

}  // namespace adam::sim
