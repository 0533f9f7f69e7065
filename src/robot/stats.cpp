#include "robot/stats.h"

#include <limits>

namespace adam::robot {

Stats compute_stats(const Robot& robot, const Assembly& assembly, const Geometry& geometry) {
  Stats s;
  s.modules = static_cast<int>(robot.modules.size());
  for (const auto& m : robot.modules) ++s.modules_by_kind[static_cast<std::size_t>(m.kind)];
  s.mass = 2.0 * geometry.cube_mass * s.modules;
  if (assembly.cubes.empty()) return s;
  const double inf = std::numeric_limits<double>::infinity();
  s.box_min = core::Vec3::Constant(inf);
  s.box_max = core::Vec3::Constant(-inf);
  for (const auto& c : assembly.cubes)
    for (const auto& p : cube_corners(c, geometry.edge)) {
      s.box_min = s.box_min.cwiseMin(p);
      s.box_max = s.box_max.cwiseMax(p);
    }
  return s;
}

}  // namespace adam::robot
