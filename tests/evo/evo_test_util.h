#pragma once
// Shared pieces of the evo tests: a small, fast config and fitness functions that need no
// physics.

#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "evo/config.h"
#include "evo/evaluator.h"
#include "robot/validate.h"

namespace adam::evo::testing {

inline Config small_config(int population = 12, int iterations = 6) {
  Config c;
  c.population = population;
  c.iterations = iterations;
  c.verify_top = 0;  // the analytic fitness has no reference conditions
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

/// The frequencies of the powered modules of `r`, each once.
inline std::set<double> frequencies(const robot::Robot& r) {
  std::set<double> out;
  for (const auto& m : r.modules)
    if (m.kind == robot::Kind::powered) out.insert(m.frequency);
  return out;
}

/// Expects the module's genes within the ranges of `c`, and a module that is not powered
/// to keep the default control (so that its printed form reads back identically).
inline void expect_genes_in_range(const robot::Module& m, const Config& c) {
  EXPECT_GE(m.angle, -90);
  EXPECT_LE(m.angle, 90);
  if (m.kind != robot::Kind::powered) {
    EXPECT_EQ(m.amplitude, robot::kDefaultAmplitude);
    EXPECT_EQ(m.frequency, robot::kDefaultFrequency);
    EXPECT_EQ(m.phase, robot::kDefaultPhase);
    return;
  }
  EXPECT_GE(m.amplitude, 0);
  EXPECT_LE(m.amplitude, c.genes.max_amplitude);
  EXPECT_GE(m.frequency, c.genes.min_frequency);
  EXPECT_LE(m.frequency, c.genes.max_frequency);
  EXPECT_GE(m.phase, 0);
  EXPECT_LT(m.phase, 360);
}

}  // namespace adam::evo::testing
