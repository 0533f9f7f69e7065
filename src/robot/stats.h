#pragma once
// What `adam check` and the report say about a robot's body.

#include <array>

#include "core/math.h"
#include "robot/assemble.h"
#include "robot/robot.h"

namespace adam::robot {

struct Stats {
  std::array<int, kKindCount> modules_by_kind{};  ///< indexed by Kind
  int modules = 0;
  double mass = 0.0;                              ///< kg
  core::Vec3 box_min = core::Vec3::Zero();        ///< m, axis-aligned bounds at rest
  core::Vec3 box_max = core::Vec3::Zero();
  core::Vec3 size() const { return box_max - box_min; }
};

Stats compute_stats(const Robot& robot, const Assembly& assembly, const Geometry& geometry);

}  // namespace adam::robot
