#include "runs/trajectory_csv.h"

#include "core/math.h"
#include "core/numbers.h"

namespace adam::runs {

std::string trajectory_csv(const sim::Trajectory& trajectory) {
  std::string out = "time,com_x,com_y,com_z";
  const std::size_t ncube = trajectory.frames.empty() ? 0 : trajectory.frames.front().cubes.size();
  for (std::size_t c = 0; c < ncube; ++c) {
    const std::string p = "cube" + std::to_string(c) + "_";
    for (const char* f : {"x", "y", "z", "qw", "qx", "qy", "qz"}) out += "," + p + f;
  }
  out += "\n";
  const auto num = [&](double v) { out += "," + core::format_double(v); };
  for (const auto& frame : trajectory.frames) {
    out += core::format_double(frame.time);
    for (int k = 0; k < 3; ++k) num(frame.com[k]);
    for (const auto& cube : frame.cubes) {
      for (int k = 0; k < 3; ++k) num(cube.position[k]);
      const Eigen::Quaterniond q(cube.rotation);
      num(q.w());
      num(q.x());
      num(q.y());
      num(q.z());
    }
    out += "\n";
  }
  return out;
}

}  // namespace adam::runs
