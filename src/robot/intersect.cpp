#include "robot/intersect.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace adam::robot {

using core::Vec3;

namespace {
// overlap of the two cubes' projections on `axis` (any length; normalised here)
double overlap_on(const Vec3& axis, const core::Pose& a, const core::Pose& b, double half) {
  const double len = axis.norm();
  const Vec3 n = axis / len;
  double ra = 0, rb = 0;
  for (int k = 0; k < 3; ++k) {
    ra += half * std::fabs(n.dot(a.rotation.col(k)));
    rb += half * std::fabs(n.dot(b.rotation.col(k)));
  }
  return ra + rb - std::fabs(n.dot(b.position - a.position));
}
}  // namespace

double cube_overlap(const core::Pose& a, const core::Pose& b, double edge) {
  const double half = edge / 2;
  double depth = std::numeric_limits<double>::infinity();
  for (int k = 0; k < 3; ++k) {
    depth = std::min(depth, overlap_on(a.rotation.col(k), a, b, half));
    depth = std::min(depth, overlap_on(b.rotation.col(k), a, b, half));
  }
  // edge-edge axes; parallel edges give no new axis
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      const Vec3 axis = a.rotation.col(i).cross(b.rotation.col(j));
      if (axis.squaredNorm() < 1e-12) continue;
      depth = std::min(depth, overlap_on(axis, a, b, half));
    }
  return depth;
}

}  // namespace adam::robot
