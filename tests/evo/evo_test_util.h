#pragma once
// Shared pieces of the evo tests: a small, fast config and fitness functions that need no
// physics.

#include <cmath>

#include "evo/config.h"
#include "evo/evaluator.h"
#include "robot/validate.h"

namespace adam::evo::testing {

inline Config small_config(int population = 12, int iterations = 6) {
  Config c;
  c.population = population;
  c.iterations = iterations;
  return c;
}

/// Rewards powered modules with large amplitudes and a body of about 12 modules; the
/// optimum (12 powered modules at the largest amplitude) is far from a random robot.
inline Evaluation analytic_fitness(const robot::Robot& r) {
  double f = 0;
  for (const auto& m : r.modules)
    if (m.kind == robot::Kind::powered) f += m.amplitude / 60.0 + 0.1 * std::cos(core::deg_to_rad(m.phase));
  f -= 0.1 * std::abs(static_cast<double>(r.modules.size()) - 12.0);
  return {f, ""};
}

/// Whether `r` passes every check of robot::validate under `c`.
inline bool valid_under(const robot::Robot& r, const Config& c) {
  return robot::is_valid(r, c.geometry, robot::Limits{c.max_modules});
}

}  // namespace adam::evo::testing
