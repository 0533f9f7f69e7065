#pragma once
// The robots the interop tests export: every example script, and random valid robots of
// 1 to 20 modules made by the evolution's generator.

#include <filesystem>
#include <string>
#include <vector>

#include "evo/random_robot.h"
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

inline std::vector<TestRobot> random_robots(int count, std::uint64_t seed, const robot::Geometry& geometry = {}) {
  evo::Config config;
  config.min_random_modules = 1;
  config.max_random_modules = 20;
  config.geometry = geometry;
  std::vector<TestRobot> out;
  for (int i = 0; i < count; ++i) {
    core::Rng rng(core::derive_seed({seed, static_cast<std::uint64_t>(i)}));
    out.push_back({"random " + std::to_string(i), evo::random_robot(rng, config), {}});
  }
  return out;
}

/// Largest |a - b| over the entries, relative to the largest |b|.
inline double relative_error(const core::Mat3& a, const core::Mat3& b) {
  return (a - b).cwiseAbs().maxCoeff() / b.cwiseAbs().maxCoeff();
}

}  // namespace adam::testing
