#include "robot/assemble.h"

#include <algorithm>
#include <limits>

namespace adam::robot {

using core::Pose;
using core::Vec3;

Assembly assemble_local(const Robot& robot, const Geometry& geometry) {
  Assembly out;
  const std::size_t n = robot.modules.size();
  out.modules.resize(n);
  out.cubes.resize(2 * n);
  for (std::size_t i = 0; i < n; ++i) {
    const Module& m = robot.modules[i];
    if (m.parent >= 0) {
      const auto p = static_cast<std::size_t>(m.parent);
      out.modules[i] = attach_pose(out.modules[p], robot.modules[p].angle, m.parent_face,
                                   m.child_face, m.orient, m.angle, geometry.edge);
    }
    out.cubes[2 * i] = out.modules[i] * cube_pose(Cube::a, m.angle, geometry.edge);
    out.cubes[2 * i + 1] = out.modules[i] * cube_pose(Cube::b, m.angle, geometry.edge);
  }
  Vec3 sum = Vec3::Zero();
  for (const auto& c : out.cubes) sum += c.position;
  if (!out.cubes.empty()) out.com = sum / static_cast<double>(out.cubes.size());
  return out;
}

std::vector<Vec3> cube_corners(const Pose& pose, double edge) {
  std::vector<Vec3> corners;
  corners.reserve(8);
  const double h = edge / 2;
  for (int i = 0; i < 8; ++i)
    corners.push_back(pose.apply(Vec3(i & 1 ? h : -h, i & 2 ? h : -h, i & 4 ? h : -h)));
  return corners;
}

Assembly assemble(const Robot& robot, const Geometry& geometry) {
  Assembly out = assemble_local(robot, geometry);
  double lowest = std::numeric_limits<double>::infinity();
  for (const auto& c : out.cubes)
    for (const auto& corner : cube_corners(c, geometry.edge)) lowest = std::min(lowest, corner.z());
  if (out.cubes.empty()) return out;
  const Vec3 shift(-out.com.x(), -out.com.y(), -lowest);
  for (auto& p : out.modules) p.position += shift;
  for (auto& p : out.cubes) p.position += shift;
  out.com += shift;
  return out;
}

}  // namespace adam::robot
