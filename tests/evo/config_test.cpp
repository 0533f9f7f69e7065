#include "evo/config.h"

#include <gtest/gtest.h>

#include <cmath>

namespace adam::evo {
namespace {

std::string messages(const core::Diagnostics& d) { return core::format_all(d); }

TEST(Config, DefaultsAreValid) {
  const Config c;
  EXPECT_TRUE(validate(c).empty()) << messages(validate(c));
  EXPECT_EQ(c.population, 50);
  EXPECT_EQ(c.iterations, 300);
  EXPECT_EQ(c.min_random_modules, 2);
  EXPECT_EQ(c.max_random_modules, 8);
  EXPECT_EQ(c.max_modules, 20);
}

TEST(Config, ErrorsNameTheFieldTheValueAndTheRange) {
  Config c;
  c.population = 1;
  c.crossover_rate = 1.5;
  c.mutation.angle_sigma = -0.1;
  c.worker_time_limit = 0;
  c.workers = 300;
  const auto d = validate(c);
  ASSERT_EQ(d.size(), 5u) << messages(d);
  EXPECT_EQ(d[0].message, "population 1 outside [2, 10000]");
  EXPECT_EQ(d[1].message, "crossover_rate 1.5 outside [0, 1]");
  EXPECT_EQ(d[2].message, "mutation.angle_sigma -0.1 outside [0, 1]");
  EXPECT_EQ(d[3].message, "workers 300 outside [0, 256]");
  EXPECT_EQ(d[4].message, "worker_time_limit 0 outside (0, 86400]");
  for (const auto& x : d) EXPECT_EQ(x.severity, core::Severity::error);
}

TEST(Config, ModuleCountsMustNest) {
  Config c;
  c.max_random_modules = 25;
  EXPECT_EQ(messages(validate(c)), "error: max_random_modules 25 outside [1, 20]\n");
  c = Config{};
  c.min_random_modules = 9;
  EXPECT_EQ(messages(validate(c)), "error: min_random_modules 9 outside [1, 8]\n");
  c = Config{};
  c.genes.min_frequency = 3;
  EXPECT_EQ(messages(validate(c)), "error: genes.max_frequency 2 outside [3, 10]\n");
}

TEST(Config, NonFiniteValuesAreRefused) {
  Config c;
  c.mutation.grow_rate = std::nan("");
  c.genes.max_amplitude = INFINITY;
  const auto d = validate(c);
  ASSERT_EQ(d.size(), 2u);
  EXPECT_EQ(d[0].message, "mutation.grow_rate nan outside [0, 1]");
  EXPECT_EQ(d[1].message, "genes.max_amplitude inf outside [0, 180]");
}

}  // namespace
}  // namespace adam::evo
