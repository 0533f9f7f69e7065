#pragma once
// A made-up episode for tests and benchmarks of the movie pipeline: the robot at rest,
// sliding and turning slowly across the ground while its cubes bob, so that every frame
// differs from the one before.

#include <algorithm>
#include <cmath>

#include "robot/assemble.h"
#include "robot/robot.h"
#include "sim/trajectory.h"

namespace adam::testing {

inline sim::Trajectory synthetic_trajectory(const robot::Robot& robot, double seconds, double fps = 30.0,
                                            double settle = 0.5, double speed = 0.2) {
  const robot::Geometry geometry;
  const robot::Assembly rest = robot::assemble(robot, geometry);
  sim::Trajectory t;
  t.fps = fps;
  t.settle = settle;
  t.edge = geometry.edge;
  const int n = static_cast<int>(std::lround(seconds * fps));
  for (int k = 0; k < n; ++k) {
    sim::TrajectoryFrame f;
    f.time = k / fps;
    const double moving = std::max(0.0, f.time - settle);
    const core::Mat3 turn = core::rotation_about(core::Vec3::UnitZ(), 8.0 * moving);
    const core::Vec3 shift(speed * moving, 0.3 * speed * moving, 0.0);
    core::Vec3 com = core::Vec3::Zero();
    for (std::size_t c = 0; c < rest.cubes.size(); ++c) {
      core::Pose p = rest.cubes[c];
      const double bob = 0.004 * (1.0 + std::sin(2.0 * core::kPi * f.time + 0.7 * static_cast<double>(c)));
      p.position = turn * p.position + shift + core::Vec3(0.0, 0.0, bob);
      p.rotation = turn * p.rotation;
      f.cubes.push_back(p);
      com += p.position;
    }
    f.com = com / static_cast<double>(rest.cubes.size());
    t.frames.push_back(f);
  }
  return t;
}

/// A chain of `modules` powered modules, each attached P5 -> P0 orient 1 to the last.
inline robot::Robot powered_chain(int modules) {
  robot::Robot r;
  r.name = "chain";
  robot::Module root;
  root.kind = robot::Kind::powered;
  r.modules.push_back(root);
  for (int i = 1; i < modules; ++i) {
    robot::Module m;
    m.kind = robot::Kind::powered;
    m.parent_face = 5;
    m.child_face = 0;
    m.orient = 1;
    robot::add_child(r, i - 1, m);
  }
  return r;
}

}  // namespace adam::testing
