#include "runs/trajectory_csv.h"

#include <algorithm>

#include "core/math.h"
#include "core/numbers.h"

namespace adam::runs {

namespace {

std::string comments(const sim::Trajectory& t, std::size_t ncube) {
  const auto num = [](double v) { return core::format_double(v); };
  std::string out = "# adam trajectory (docs/trajectory.md): " + num(t.fps) + " frames per second, physics step " +
                    num(t.dt) + " s, settling until " + num(t.settle) + " s, cube edge " + num(t.edge) +
                    " m, total mass " + num(t.total_mass) + " kg, gravity " + num(t.gravity) + " m/s^2\n";
  out += "# modules (module i has cubes 2i (A) and 2i+1 (B)):";
  const std::size_t nmodule = std::max(t.modules.size(), ncube / 2);
  for (std::size_t m = 0; m < nmodule; ++m) out += " " + std::to_string(m) + "=" + sim::module_path(t, m);
  out += "\n";
  out += "# units: time s; com_*, cube*_x/y/z and penetration m; cube*_qw/qx/qy/qz unit quaternion; "
         "*_angle and *_target deg; *_rate deg/s; *_torque N m; *_work J since the start; "
         "cube*_contact 1 when the ground pushed the cube in the step that ended at the frame\n";
  return out;
}

}  // namespace

std::string trajectory_csv(const sim::Trajectory& trajectory) {
  const std::size_t ncube = trajectory.frames.empty() ? 0 : trajectory.frames.front().cubes.size();
  const std::size_t nhinge = trajectory.hinge_modules.size();
  std::string out = comments(trajectory, ncube);
  out += "time,com_x,com_y,com_z";
  for (std::size_t c = 0; c < ncube; ++c) {
    const std::string p = "cube" + std::to_string(c) + "_";
    for (const char* f : {"x", "y", "z", "qw", "qx", "qy", "qz"}) out += "," + p + f;
  }
  for (int m : trajectory.hinge_modules)
    for (const char* f : {"_angle", "_target", "_rate", "_torque", "_work"}) out += "," + sim::module_path(trajectory, static_cast<std::size_t>(m)) + f;
  for (std::size_t c = 0; c < ncube; ++c) out += ",cube" + std::to_string(c) + "_contact";
  out += ",penetration\n";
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
    // a frame without hinge samples (a trajectory made elsewhere) leaves their fields empty
    const bool sampled = frame.hinges.size() == nhinge;
    for (std::size_t j = 0; j < nhinge; ++j) {
      if (!sampled) {
        out += ",,,,,";
        continue;
      }
      const sim::HingeSample& h = frame.hinges[j];
      for (double v : {h.angle, h.target, h.rate, h.torque, h.positive_work}) num(v);
    }
    for (std::size_t c = 0; c < ncube; ++c) {
      const auto& on = frame.ground_contacts;
      out += std::binary_search(on.begin(), on.end(), static_cast<int>(c)) ? ",1" : ",0";
    }
    num(frame.penetration);
    out += "\n";
  }
  return out;
}

}  // namespace adam::runs
