#pragma once
// A random valid robot of exactly `modules` modules, as evolution makes them
// (evo::random_robot), from a fixed seed per size: the benchmarks' robot of a given size.

#include <cstdint>
#include <string>

#include "core/rng.h"
#include "evo/config.h"
#include "evo/random_robot.h"

namespace adam::testing {

inline robot::Robot sized_robot(int modules) {
  evo::Config config;
  config.max_modules = modules;
  config.max_random_modules = modules;
  config.min_random_modules = modules;
  core::Rng rng(1000 + static_cast<std::uint64_t>(modules));
  robot::Robot r = evo::random_robot(rng, config);
  r.name = "random" + std::to_string(modules);
  return r;
}

}  // namespace adam::testing
