#pragma once
// The robot as other simulators' files describe it: the rigid bodies of the physics
// (sim::rigid_bodies) at the start pose, as a tree rooted at the body of the root
// module's cube A, each body joined to its parent by one hinge, with the names that map
// back to the script. Both exporters write from it.
//
// Names: a module's path ("front_left.hip"; m0, m1, ... for robots without names) names
// its hinge; a cube is "PATH/A" or "PATH/B"; a body is named after its first cube. Paths
// never hold '/', so no cube or body name can be a hinge's.

#include <string>
#include <vector>

#include "core/result.h"
#include "robot/assemble.h"
#include "robot/robot.h"
#include "sim/controller.h"
#include "sim/rigid_bodies.h"
#include "sim/settings.h"

namespace adam::interop {

struct TreeBody {
  int body = 0;          ///< index into BodyTree::rigid.bodies
  int parent = -1;       ///< index into BodyTree::order of its parent; -1 for the root
  int hinge = -1;        ///< index into BodyTree::rigid.hinges joining it to its parent; -1 for the root
  bool holds_b = false;  ///< it holds the hinge's cube B: it turns by +theta about the hinge axis
                         ///< relative to its parent (else it holds A and turns about -axis)
  std::string name;      ///< its first cube's name
};

struct BodyTree {
  std::string robot;                     ///< the robot's name
  robot::Assembly assembly;              ///< the start pose, as the physics places the robot
  sim::RigidBodies rigid;                ///< the bodies at the start pose
  std::vector<TreeBody> order;           ///< (nbody) depth-first, a parent before its children; [0] is the root
  std::vector<std::string> paths;        ///< (nmodule) module paths
  std::vector<std::string> cube_names;   ///< (ncube) "PATH/A", "PATH/B"
  std::vector<sim::HingeControl> controls;  ///< (nhinge) what drives each hinge, as the physics reads the robot
  sim::Settings settings;
};

/// The tree of a robot under `settings`. `paths` are the modules' paths (empty: m0,
/// m1, ...). An invalid robot or settings, or paths that do not fit the robot, give
/// diagnostics naming the robot and the problem.
core::Result<BodyTree> body_tree(const robot::Robot& robot, const std::vector<std::string>& paths,
                                 const sim::Settings& settings);

/// The hinge axis a body turns about relative to its parent, in world axes at the start
/// pose (the hinge's axis, or its opposite for a body on the A side).
core::Vec3 joint_axis(const BodyTree& tree, const TreeBody& body);

}  // namespace adam::interop
