#pragma once
// The robots the interop tests export: every example script, and random valid robots
// (1 to 20 modules unless asked otherwise) made by the evolution's generator.

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include "core/rng.h"
#include "evo/random_robot.h"
#include "robot/assemble.h"
#include "script/script.h"
#include "support/files.h"

namespace adam::testing {

struct TestRobot {
  std::string label;               ///< the example's file name, or "random N"
  robot::Robot robot;
  std::vector<std::string> paths;  ///< empty for random robots (m0, m1, ...)
};

inline std::vector<TestRobot> example_robots(const robot::Geometry& geometry = {}) {
  std::vector<TestRobot> out;
  std::vector<std::filesystem::path> files;
  for (const auto& e : std::filesystem::directory_iterator(source_path("examples")))
    if (e.path().extension() == ".adam") files.push_back(e.path());
  std::sort(files.begin(), files.end());
  for (const auto& f : files) {
    auto loaded = script::load(read_file(f), f.string(), geometry);
    if (!loaded) continue;  // the examples test reports it
    out.push_back({f.filename().string(), loaded->robot, loaded->paths});
  }
  return out;
}

inline std::vector<TestRobot> random_robots(int count, std::uint64_t seed, const robot::Geometry& geometry = {},
                                            int min_modules = 1, int max_modules = 20) {
  evo::Config config;
  config.min_random_modules = min_modules;
  config.max_random_modules = max_modules;
  config.max_modules = std::max(config.max_modules, max_modules);
  config.geometry = geometry;
  std::vector<TestRobot> out;
  for (int i = 0; i < count; ++i) {
    core::Rng rng(core::derive_seed({seed, static_cast<std::uint64_t>(i)}));
    out.push_back({"random " + std::to_string(i), evo::random_robot(rng, config), {}});
  }
  return out;
}

/// The robot with every powered and elastic hinge at a random angle in [-90, 90] deg, and
/// its cubes placed as the start pose's root places them (what an exported robot's
/// joints at those angles must show).
struct Bent {
  robot::Robot robot;
  std::vector<core::Pose> cubes;  ///< (ncube) world poses
};

inline Bent bent(const robot::Robot& r, const robot::Geometry& geometry, core::Rng& rng) {
  Bent out{r, {}};
  for (auto& m : out.robot.modules)
    if (m.kind != robot::Kind::rigid) m.angle = rng.uniform(-90, 90);
  // the start pose's root module frame has the world's axes: only its place moves
  const core::Vec3 root = robot::assemble(r, geometry).modules.front().position;
  for (auto cube : robot::assemble_local(out.robot, geometry).cubes) {
    cube.position += root;
    out.cubes.push_back(cube);
  }
  return out;
}

/// Largest |a - b| over the entries, relative to the largest |b|.
inline double relative_error(const core::Mat3& a, const core::Mat3& b) {
  return (a - b).cwiseAbs().maxCoeff() / b.cwiseAbs().maxCoeff();
}

}  // namespace adam::testing
